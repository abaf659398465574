// Links every HAL library into one bare-metal image (see check_freestanding.sh): each panel
// driver initialised and fed a rectangle, the damage-tracking display, the firmware parser.
// The stubs do nothing; only what the link pulls in matters.
#include <stddef.h>
#include <stdint.h>

#include "fxr/hal/damage_tracking_display.hpp"
#include "fxr/hal/dc_pin_bus.hpp"
#include "fxr/hal/mipi_dbi_firmware.hpp"
#include "fxr/hal/panel_display.hpp"
#include "fxr/hal/panels/panel_gc9a01.hpp"
#include "fxr/hal/panels/panel_ili9341.hpp"
#include "fxr/hal/panels/panel_ili9488.hpp"
#include "fxr/hal/panels/panel_mipi_dbi.hpp"
#include "fxr/hal/panels/panel_ssd0323.hpp"
#include "fxr/hal/panels/panel_ssd1351.hpp"
#include "fxr/hal/panels/panel_st7735.hpp"
#include "fxr/hal/panels/panel_st7789.hpp"

namespace {

volatile uint32_t g_sink;

class StubSpi final : public fxr::hal::SpiTransport {
 public:
  fxr::hal::Status transfer(const uint8_t* bytes, size_t count) override {
    g_sink = g_sink + bytes[0] + static_cast<uint32_t>(count);
    return fxr::hal::kOkStatus;
  }
  size_t max_transfer_bytes() const override { return 64; }
};

class StubPins final : public fxr::hal::Pins {
 public:
  bool has(fxr::hal::Pin pin) const override { return pin != fxr::hal::Pin::kCs; }
  fxr::hal::Status set(fxr::hal::Pin pin, fxr::hal::Level level) override {
    g_sink = g_sink + static_cast<uint32_t>(pin) + static_cast<uint32_t>(level);
    return fxr::hal::kOkStatus;
  }
};

class StubClock final : public fxr::hal::Clock {
 public:
  uint64_t now_us() override { return t_; }
  fxr::hal::Status delay_us(uint32_t us) override {
    t_ += us;
    return fxr::hal::kOkStatus;
  }

 private:
  uint64_t t_ = 0;
};

uint8_t g_frame[128 * 128 * 2];
uint8_t g_fb[128 * 128 * 2];

uint32_t exercise(fxr::hal::Panel& panel) {
  uint32_t failures = panel.init().ok() ? 0u : 1u;
  const fxr::hal::Rect r{0, 0, 16, 16};
  failures += panel.write_rect(r, g_frame, 32).ok() ? 0u : 1u;
  failures += panel.set_rotation(fxr::hal::Rotation::k90).ok() ? 0u : 1u;
  failures += panel.set_sleep(true).ok() ? 0u : 1u;
  failures += panel.set_display_on(true).ok() ? 0u : 1u;
  failures += panel.set_inversion(true).ok() ? 0u : 1u;
  return failures;
}

}  // namespace

extern "C" uint32_t fxr_hal_probe(const uint8_t* firmware, size_t size) {
  StubSpi spi;
  StubPins pins;
  StubClock clock;
  fxr::hal::DcPinBus bus(spi, pins);
  const fxr::hal::PanelIo io{&bus, &pins, &clock};
  uint32_t failures = 0;
  fxr::hal::PanelSt7789 st7789(io);
  failures += exercise(st7789);
  fxr::hal::PanelIli9341 ili9341(io);
  failures += exercise(ili9341);
  fxr::hal::PanelSt7735 st7735(io, fxr::hal::St7735Variant::k80x160);
  failures += exercise(st7735);
  fxr::hal::PanelGc9a01 gc9a01(io);
  failures += exercise(gc9a01);
  fxr::hal::PanelIli9488 ili9488(io);
  failures += exercise(ili9488);
  fxr::hal::PanelSsd1351 ssd1351(io);
  failures += exercise(ssd1351);
  fxr::hal::PanelSsd0323 ssd0323(io);
  failures += exercise(ssd0323);
  fxr::hal::MipiDbiFirmware fw;
  if (fxr::hal::MipiDbiFirmware::parse(firmware, size, &fw).ok()) {
    fxr::hal::PanelMipiDbi generic(io, fxr::hal::PixelFormat::kRgb565,
                                   fxr::hal::PanelGeometry{240, 320, 240, 320, 0, 0});
    failures += generic.use_firmware(fw).ok() ? 0u : 1u;
    failures += exercise(generic);
  }
  fxr::hal::PanelSsd1351 oled(io);
  failures += oled.init().ok() ? 0u : 1u;
  fxr::hal::DamageTrackingDisplay display(oled, g_fb, sizeof g_fb);
  failures += display.write_rect(fxr::hal::Rect{0, 0, 128, 128}, g_frame, 256).ok() ? 0u : 1u;
  failures += display.flush().ok() ? 0u : 1u;
  fxr::hal::PanelDisplay direct(st7789);
  failures += direct.write_rect(fxr::hal::Rect{0, 0, 8, 8}, g_frame, 16).ok() ? 0u : 1u;
  return failures;
}
