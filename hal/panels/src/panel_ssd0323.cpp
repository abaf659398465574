#include "fxr/hal/panels/panel_ssd0323.hpp"

namespace fxr::hal {

namespace {

constexpr uint8_t kSetColumn = 0x15;  // byte columns 0..63
constexpr uint8_t kSetRow = 0x75;     // rows 0..79
constexpr uint8_t kRemap = 0xA0;
constexpr uint8_t kNormal = 0xA4;
constexpr uint8_t kInverse = 0xA7;
constexpr uint8_t kDisplayOff = 0xAE;
constexpr uint8_t kDisplayOn = 0xAF;
// Column swap 0x01, nibble swap 0x02, vertical increment 0x04, COM swap 0x10, per rotation.
constexpr uint8_t kRemapRotation[4] = {0x00, 0x07, 0x13, 0x14};
// Grey-scale table (0xB8): pulse widths of levels 1..15 (tuning, not checked on glass).
constexpr uint8_t kGreyTable[8] = {0x01, 0x11, 0x22, 0x32, 0x43, 0x54, 0x65, 0x76};

}  // namespace

uint8_t PanelSsd0323::remap() const { return kRemapRotation[static_cast<uint8_t>(rotation())]; }

Status PanelSsd0323::op(uint8_t cmd, uint8_t a) {
  const uint8_t bytes[2] = {cmd, a};
  return bus().write(DcLevel::kCommand, bytes, 2);
}

Status PanelSsd0323::op(uint8_t cmd, uint8_t a, uint8_t b) {
  const uint8_t bytes[3] = {cmd, a, b};
  return bus().write(DcLevel::kCommand, bytes, 3);
}

Status PanelSsd0323::do_init() {
  if (has_pin(Pin::kReset)) {
    FXR_HAL_TRY(pulse_reset(20, 120));
  }
  FXR_HAL_TRY(op(kDisplayOff));
  FXR_HAL_TRY(op(kRemap, remap()));
  FXR_HAL_TRY(op(0xA1, 0x00));  // start line
  FXR_HAL_TRY(op(0xA2, 0x00));  // display offset
  FXR_HAL_TRY(op(0xA8, 63));    // multiplex ratio: 64 rows
  FXR_HAL_TRY(op(0x81, 0x7F));  // contrast
  FXR_HAL_TRY(op(0x86));        // full current range
  uint8_t grey[9] = {0xB8};
  for (uint32_t i = 0; i < 8; ++i) {
    grey[i + 1] = kGreyTable[i];
  }
  FXR_HAL_TRY(bus().write(DcLevel::kCommand, grey, sizeof grey));
  FXR_HAL_TRY(op(options().invert ? kInverse : kNormal));
  display_on_ = true;
  asleep_ = false;
  return op(kDisplayOn);
}

Status PanelSsd0323::do_apply_orientation() { return op(kRemap, remap()); }

Status PanelSsd0323::do_set_inversion(bool invert) { return op(invert ? kInverse : kNormal); }

Status PanelSsd0323::update_power() {
  return op(display_on_ && !asleep_ ? kDisplayOn : kDisplayOff);
}

Status PanelSsd0323::do_set_sleep(bool asleep) {
  asleep_ = asleep;
  return update_power();
}

Status PanelSsd0323::do_set_display_on(bool on) {
  display_on_ = on;
  return update_power();
}

Status PanelSsd0323::do_write_rect(const Rect& rect, const uint8_t* pixels, uint32_t stride) {
  const bool vertical = swaps_axes(rotation());
  if (!vertical) {
    FXR_HAL_TRY(op(kSetColumn, static_cast<uint8_t>(rect.x / 2),
                   static_cast<uint8_t>((rect.right() / 2) - 1)));
    FXR_HAL_TRY(op(kSetRow, static_cast<uint8_t>(rect.y), static_cast<uint8_t>(rect.bottom() - 1)));
    const uint32_t bytes = row_bytes(PixelFormat::kGray4, rect.width);
    if (stride == bytes) {
      return bus().write(DcLevel::kData, pixels,
                         size_t{bytes} * static_cast<uint32_t>(rect.height));
    }
    for (int32_t r = 0; r < rect.height; ++r) {
      FXR_HAL_TRY(bus().write(DcLevel::kData, pixels + static_cast<uint32_t>(r) * stride, bytes));
    }
    return kOkStatus;
  }
  // Host rows y, y+1 become one byte column; host x runs down the RAM rows.
  FXR_HAL_TRY(op(kSetColumn, static_cast<uint8_t>(rect.y / 2),
                 static_cast<uint8_t>((rect.bottom() / 2) - 1)));
  FXR_HAL_TRY(op(kSetRow, static_cast<uint8_t>(rect.x), static_cast<uint8_t>(rect.right() - 1)));
  uint8_t buffer[64];
  uint32_t fill = 0;
  for (int32_t r = 0; r < rect.height; r += 2) {
    const uint8_t* upper = pixels + static_cast<uint32_t>(r) * stride;
    const uint8_t* lower = upper + stride;
    for (int32_t i = 0; i < rect.width; ++i) {
      const uint32_t shift = (i & 1) != 0 ? 0u : 4u;
      const uint32_t hi = (upper[i >> 1] >> shift) & 0x0Fu;
      const uint32_t lo = (lower[i >> 1] >> shift) & 0x0Fu;
      buffer[fill++] = static_cast<uint8_t>((hi << 4) | lo);
      if (fill == sizeof buffer) {
        FXR_HAL_TRY(bus().write(DcLevel::kData, buffer, fill));
        fill = 0;
      }
    }
  }
  return fill == 0 ? kOkStatus : bus().write(DcLevel::kData, buffer, fill);
}

}  // namespace fxr::hal
