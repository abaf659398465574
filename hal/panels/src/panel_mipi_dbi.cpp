#include "fxr/hal/panels/panel_mipi_dbi.hpp"

#include "fxr/hal/panels/dcs.hpp"

namespace fxr::hal {

// No built-in records: everything comes from the file. Waits as the kernel's.
namespace {

constexpr DcsModel kModelRgb565 = {
    "panel-mipi-dbi",      // name
    PixelFormat::kRgb565,  // pixel format
    dcs::kColmod16,        // COLMOD
    0x00,                  // MADCTL at rotation 0
    nullptr,               // built-in init records
    0,                     // their size
    120,                   // ms after reset
    120,                   // ms after SWRESET
    120,                   // ms after SLPOUT
    0,                     // ms after DISPON
};
constexpr DcsModel kModelRgb666 = {
    "panel-mipi-dbi",      // name
    PixelFormat::kRgb666,  // pixel format
    dcs::kColmod18,        // COLMOD
    0x00,                  // MADCTL at rotation 0
    nullptr,               // built-in init records
    0,                     // their size
    120,                   // ms after reset
    120,                   // ms after SWRESET
    120,                   // ms after SLPOUT
    0,                     // ms after DISPON
};

}  // namespace

const DcsModel& PanelMipiDbi::model_data(PixelFormat format) {
  return format == PixelFormat::kRgb666 ? kModelRgb666 : kModelRgb565;
}

}  // namespace fxr::hal
