#include "fxr/hal/panels/panel_gc9a01.hpp"

#include "fxr/hal/panels/dcs.hpp"

namespace fxr::hal {

namespace {

// clang-format off
constexpr uint8_t kGc9a01Init[] = {
    0xFE, 0,              // inter register enable 1
    0xEF, 0,              // inter register enable 2
    dcs::kExitSleep, 0,   //
    0x00, 1, 120,         // delay 120 ms (TFT_eSPI)
};
// clang-format on

constexpr DcsModel kModel = {
    "GC9A01",              // name
    PixelFormat::kRgb565,  // pixel format
    dcs::kColmod16,        // COLMOD
    0x00,                  // MADCTL at rotation 0
    kGc9a01Init,           // built-in init records
    sizeof kGc9a01Init,    // their size
    120,                   // ms after reset
    120,                   // ms after SWRESET
    120,                   // ms after SLPOUT
    120,                   // ms after DISPON
};

}  // namespace

const DcsModel& PanelGc9a01::model_data() { return kModel; }

}  // namespace fxr::hal
