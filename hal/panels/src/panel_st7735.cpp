#include "fxr/hal/panels/panel_st7735.hpp"

#include "fxr/hal/panels/dcs.hpp"

namespace fxr::hal {

namespace {

// Register values as the kernel's drivers/gpu/drm/sitronix/st7735r.c sends them.
// clang-format off
constexpr uint8_t kSt7735Init[] = {
    0x00, 1, 150,                                      // delay 150 ms after the reset
    dcs::kExitSleep, 0,                                //
    0x00, 1, 250, 0x00, 1, 250,                        // delay 500 ms
    0xB1, 3, 0x01, 0x2C, 0x2D,                         // FRMCTR1
    0xB2, 3, 0x01, 0x2C, 0x2D,                         // FRMCTR2
    0xB3, 6, 0x01, 0x2C, 0x2D, 0x01, 0x2C, 0x2D,       // FRMCTR3
    0xB4, 1, 0x07,                                     // INVCTR
    0xC0, 3, 0xA2, 0x02, 0x84,                         // PWCTR1
    0xC1, 1, 0xC5,                                     // PWCTR2
    0xC2, 2, 0x0A, 0x00,                               // PWCTR3
    0xC3, 2, 0x8A, 0x2A,                               // PWCTR4
    0xC4, 2, 0x8A, 0xEE,                               // PWCTR5
    0xC5, 1, 0x0E,                                     // VMCTR1
    0xE0, 16, 0x02, 0x1C, 0x07, 0x12, 0x37, 0x32, 0x29, 0x2D, 0x29, 0x25, 0x2B, 0x39, 0x00, 0x01,
    0x03, 0x10,                                        // GAMCTRP1
    0xE1, 16, 0x03, 0x1D, 0x07, 0x06, 0x2E, 0x2C, 0x29, 0x2D, 0x2E, 0x2E, 0x37, 0x3F, 0x00, 0x00,
    0x02, 0x10,                                        // GAMCTRN1
};
// clang-format on

constexpr DcsModel kModel = {
    "ST7735",                         // name
    PixelFormat::kRgb565,             // pixel format
    dcs::kColmod16,                   // COLMOD
    dcs::kMadctlMX | dcs::kMadctlMY,  // MADCTL at rotation 0
    kSt7735Init,                      // built-in init records
    sizeof kSt7735Init,               // their size
    120,                              // ms after reset
    120,                              // ms after SWRESET
    120,                              // ms after SLPOUT
    100,                              // ms after DISPON
};

}  // namespace

const DcsModel& PanelSt7735::model_data() { return kModel; }

PanelGeometry PanelSt7735::geometry_of(St7735Variant variant) {
  switch (variant) {
    case St7735Variant::k128x160:
      return PanelGeometry{132, 162, 128, 160, 0, 0};
    case St7735Variant::k128x160GreenTab:
      return PanelGeometry{132, 162, 128, 160, 2, 1};
    case St7735Variant::k80x160:
      return PanelGeometry{132, 162, 80, 160, 26, 1};
  }
  return PanelGeometry{};
}

PanelOptions PanelSt7735::default_options(St7735Variant variant) {
  PanelOptions o;
  o.colour_order = variant == St7735Variant::k128x160 ? ColourOrder::kRgb : ColourOrder::kBgr;
  o.invert = variant == St7735Variant::k80x160;
  return o;
}

}  // namespace fxr::hal
