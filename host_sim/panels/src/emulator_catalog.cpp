#include "fxr/host_sim/panels/emulator_catalog.hpp"

#include "fxr/host_sim/panels/ssd0323_emulator.hpp"
#include "fxr/host_sim/panels/ssd1351_emulator.hpp"

namespace fxr::host_sim {

namespace {

// Vendor registers from docs/displays.md §5 and the controllers' register maps.
DcsControllerSpec st7789() {
  // RAMCTRL B0, RGBCTRL B1, PORCTRL B2, GCTRL B7, VCOMS BB, LCMCTRL C0, VDVVRHEN C2, VRHS C3,
  // VDVS C4, FRCTRL2 C6, PWCTRL1 D0, gamma E0/E1.
  return DcsControllerSpec{
      "ST7789", 240,
      320,      true,
      true,     {0xB0, 0xB1, 0xB2, 0xB7, 0xBB, 0xC0, 0xC2, 0xC3, 0xC4, 0xC6, 0xD0, 0xE0, 0xE1},
      false};
}

DcsControllerSpec ili9341() {
  return DcsControllerSpec{"ILI9341",
                           240,
                           320,
                           true,
                           true,
                           {0xCF, 0xED, 0xE8, 0xCB, 0xF7, 0xEA, 0xC0, 0xC1, 0xC5, 0xC7, 0xB1, 0xB6,
                            0xB7, 0xF2, 0xE0, 0xE1},
                           false};
}

DcsControllerSpec st7735() {
  return DcsControllerSpec{
      "ST7735", 132,  162,
      true,     true, {0xB1, 0xB2, 0xB3, 0xB4, 0xC0, 0xC1, 0xC2, 0xC3, 0xC4, 0xC5, 0xE0, 0xE1},
      false};
}

DcsControllerSpec gc9a01() { return DcsControllerSpec{"GC9A01", 240, 240, true, true, {}, true}; }

DcsControllerSpec ili9488() {
  // Over SPI the ILI9488 takes 18-bit pixels only.
  return DcsControllerSpec{
      "ILI9488", 320,  480,
      false,     true, {0xB0, 0xB1, 0xB4, 0xB6, 0xB7, 0xF7, 0xC0, 0xC1, 0xC5, 0xE0, 0xE1},
      false};
}

GlassSpec glass(int32_t w, int32_t h, int32_t x, int32_t y, bool mirror_x, bool mirror_y, bool bgr,
                bool inverted, bool round = false) {
  return GlassSpec{w, h, x, y, mirror_x, mirror_y, bgr, inverted, round};
}

std::vector<EmulatorModule> build() {
  using F = ControllerFamily;
  return {
      {"st7789-240x240", "ST7789 1.3\" 240x240 IPS", F::kDcs, st7789(),
       glass(240, 240, 0, 0, false, false, false, true)},
      {"st7789-240x320", "ST7789 2.0\" 240x320 IPS", F::kDcs, st7789(),
       glass(240, 320, 0, 0, false, false, false, true)},
      {"st7789-135x240", "ST7789 1.14\" 135x240 IPS", F::kDcs, st7789(),
       glass(135, 240, 52, 40, false, false, false, true)},
      {"st7789-172x320", "ST7789 1.47\" 172x320 IPS", F::kDcs, st7789(),
       glass(172, 320, 34, 0, false, false, false, true)},
      {"st7789-240x280", "ST7789 1.69\" 240x280 IPS", F::kDcs, st7789(),
       glass(240, 280, 0, 20, false, false, false, true)},
      {"ili9341-240x320", "ILI9341 2.4\"/2.8\" 240x320", F::kDcs, ili9341(),
       glass(240, 320, 0, 0, true, false, true, false)},
      {"st7735r-128x160", "ST7735R 1.8\" 128x160 red tab", F::kDcs, st7735(),
       glass(128, 160, 0, 0, true, true, false, false)},
      {"st7735r-128x160-greentab", "ST7735R 1.8\" 128x160 green tab", F::kDcs, st7735(),
       glass(128, 160, 2, 1, true, true, true, false)},
      {"st7735s-80x160", "ST7735S 0.96\" 80x160 IPS", F::kDcs, st7735(),
       glass(80, 160, 26, 1, true, true, true, true)},
      {"gc9a01-240x240", "GC9A01 1.28\" 240x240 round IPS", F::kDcs, gc9a01(),
       glass(240, 240, 0, 0, false, false, true, true, true)},
      {"ili9488-320x480", "ILI9488 3.5\" 320x480, 18-bit SPI", F::kDcs, ili9488(),
       glass(320, 480, 0, 0, true, false, true, false)},
      {"ssd1351-128x128", "SSD1351 1.5\" 128x128 RGB OLED", F::kSsd1351, DcsControllerSpec{},
       glass(128, 128, 0, 0, false, true, true, false)},
      {"ssd0323-128x64", "SSD0323 128x64 4-bit grey OLED", F::kSsd0323, DcsControllerSpec{},
       glass(128, 64, 0, 0, false, false, false, false)},
  };
}

}  // namespace

const std::vector<EmulatorModule>& emulator_modules() {
  static const std::vector<EmulatorModule> modules = build();
  return modules;
}

const EmulatorModule* find_emulator_module(const std::string& name) {
  for (const EmulatorModule& m : emulator_modules()) {
    if (m.name == name) {
      return &m;
    }
  }
  return nullptr;
}

std::unique_ptr<PanelEmulator> make_emulator(const EmulatorModule& module) {
  switch (module.family) {
    case ControllerFamily::kDcs:
      return std::make_unique<DcsEmulator>(module.dcs, module.glass);
    case ControllerFamily::kSsd1351:
      return std::make_unique<Ssd1351Emulator>(module.glass);
    case ControllerFamily::kSsd0323:
      return std::make_unique<Ssd0323Emulator>(module.glass);
  }
  return nullptr;
}

}  // namespace fxr::host_sim
