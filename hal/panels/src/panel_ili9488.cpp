#include "fxr/hal/panels/panel_ili9488.hpp"

#include "fxr/hal/panels/dcs.hpp"

namespace fxr::hal {

namespace {

// clang-format off
constexpr uint8_t kIli9488Init[] = {
    0xB0, 1, 0x00,                    // interface mode control
    0xB1, 1, 0xA0,                    // frame rate
    0xB4, 1, 0x02,                    // inversion control
    0xB6, 3, 0x02, 0x02, 0x3B,        // display function control
    0xB7, 1, 0xC6,                    // entry mode
    0xF7, 4, 0xA9, 0x51, 0x2C, 0x82,  // adjust control 3
    dcs::kExitSleep, 0,               //
    0x00, 1, 120,                     // delay 120 ms
};
// clang-format on

constexpr DcsModel kModel = {
    "ILI9488",             // name
    PixelFormat::kRgb666,  // pixel format
    dcs::kColmod18,        // COLMOD
    dcs::kMadctlMX,        // MADCTL at rotation 0
    kIli9488Init,          // built-in init records
    sizeof kIli9488Init,   // their size
    120,                   // ms after reset
    120,                   // ms after SWRESET
    120,                   // ms after SLPOUT
    25,                    // ms after DISPON
};

}  // namespace

const DcsModel& PanelIli9488::model_data() { return kModel; }

}  // namespace fxr::hal
