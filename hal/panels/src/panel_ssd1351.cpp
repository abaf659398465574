#include "fxr/hal/panels/panel_ssd1351.hpp"

namespace fxr::hal {

namespace {

constexpr uint8_t kSetColumn = 0x15;
constexpr uint8_t kSetRow = 0x75;
constexpr uint8_t kWriteRam = 0x5C;
constexpr uint8_t kRemap = 0xA0;
constexpr uint8_t kStartLine = 0xA1;
constexpr uint8_t kDisplayOffset = 0xA2;
constexpr uint8_t kAllOff = 0xA4;
constexpr uint8_t kNormal = 0xA6;
constexpr uint8_t kInverse = 0xA7;
constexpr uint8_t kSleepOn = 0xAE;   // display off
constexpr uint8_t kSleepOff = 0xAF;  // display on
constexpr uint8_t kCommandLock = 0xFD;

constexpr uint8_t kRemap65k = 0x40;       // bits 7..6 = 01: 65k colours
constexpr uint8_t kRemapComSplit = 0x20;  // odd/even COM split
constexpr uint8_t kRemapColourCba = 0x04;
// Address increment (bit 0), column remap (bit 1), COM scan reversed (bit 4) per rotation.
constexpr uint8_t kRemapRotation[4] = {0x10, 0x13, 0x02, 0x01};

}  // namespace

uint8_t PanelSsd1351::remap() const {
  uint8_t v = kRemap65k | kRemapComSplit | kRemapRotation[static_cast<uint8_t>(rotation())];
  if (options().colour_order == ColourOrder::kBgr) {
    v = static_cast<uint8_t>(v | kRemapColourCba);
  }
  return v;
}

Status PanelSsd1351::do_init() {
  if (has_pin(Pin::kReset)) {
    FXR_HAL_TRY(pulse_reset(20, 120));
  }
  FXR_HAL_TRY(command1(kCommandLock, 0x12));  // unlock the interface
  FXR_HAL_TRY(command1(kCommandLock, 0xB1));  // make A2 B1 B3 BB BE C1 accessible
  FXR_HAL_TRY(command(kSleepOn));
  FXR_HAL_TRY(command1(0xB3, 0xF1));  // clock divider / oscillator
  FXR_HAL_TRY(command1(0xCA, 127));   // MUX ratio: 128 rows
  FXR_HAL_TRY(command1(kRemap, remap()));
  FXR_HAL_TRY(command1(kStartLine, 0));
  FXR_HAL_TRY(command1(kDisplayOffset, 0));
  FXR_HAL_TRY(command1(0xB5, 0x00));  // GPIO
  FXR_HAL_TRY(command1(0xAB, 0x01));  // internal VDD regulator
  FXR_HAL_TRY(command1(0xB1, 0x32));  // phase length
  FXR_HAL_TRY(command1(0xBE, 0x05));  // VCOMH
  FXR_HAL_TRY(command(options().invert ? kInverse : kNormal));
  const uint8_t contrast[3] = {0xC8, 0x80, 0xC8};
  FXR_HAL_TRY(command(0xC1, contrast, 3));
  FXR_HAL_TRY(command1(0xC7, 0x0F));  // master contrast
  const uint8_t vsl[3] = {0xA0, 0xB5, 0x55};
  FXR_HAL_TRY(command(0xB4, vsl, 3));
  FXR_HAL_TRY(command1(0xB6, 0x01));  // second precharge
  FXR_HAL_TRY(command(kSleepOff));
  display_on_ = true;
  return kOkStatus;
}

Status PanelSsd1351::do_apply_orientation() { return command1(kRemap, remap()); }

Status PanelSsd1351::do_set_inversion(bool invert) {
  return display_on_ ? command(invert ? kInverse : kNormal) : kOkStatus;
}

Status PanelSsd1351::do_set_sleep(bool asleep) { return command(asleep ? kSleepOn : kSleepOff); }

Status PanelSsd1351::do_set_display_on(bool on) {
  display_on_ = on;
  return command(!on ? kAllOff : options().invert ? kInverse : kNormal);
}

Status PanelSsd1351::window(uint8_t cmd, int32_t first, int32_t count) {
  const uint8_t p[2] = {static_cast<uint8_t>(first), static_cast<uint8_t>(first + count - 1)};
  return command(cmd, p, 2);
}

Status PanelSsd1351::do_write_rect(const Rect& rect, const uint8_t* pixels, uint32_t stride) {
  if (swaps_axes(rotation())) {
    // Vertical increment: a host row runs down a RAM column.
    FXR_HAL_TRY(window(kSetColumn, rect.y, rect.height));
    FXR_HAL_TRY(window(kSetRow, rect.x, rect.width));
  } else {
    FXR_HAL_TRY(window(kSetColumn, rect.x, rect.width));
    FXR_HAL_TRY(window(kSetRow, rect.y, rect.height));
  }
  FXR_HAL_TRY(command(kWriteRam));
  const uint32_t bytes = row_bytes(pixel_format(), rect.width);
  if (stride == bytes) {
    return bus().write(DcLevel::kData, pixels, size_t{bytes} * static_cast<uint32_t>(rect.height));
  }
  for (int32_t r = 0; r < rect.height; ++r) {
    FXR_HAL_TRY(bus().write(DcLevel::kData, pixels + static_cast<uint32_t>(r) * stride, bytes));
  }
  return kOkStatus;
}

}  // namespace fxr::hal
