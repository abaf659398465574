#include "fxr/hal/panels/panel_ili9341.hpp"

#include "fxr/hal/panels/dcs.hpp"

namespace fxr::hal {

namespace {

// Register values as the kernel's drivers/gpu/drm/tiny/ili9341.c sends them.
// clang-format off
constexpr uint8_t kIli9341Init[] = {
    dcs::kDisplayOff, 0,                       //
    0xCF, 3, 0x00, 0xC1, 0x30,                 // PWCTRLB
    0xED, 4, 0x64, 0x03, 0x12, 0x81,           // PWRSEQ
    0xE8, 3, 0x85, 0x00, 0x78,                 // DTCTRLA
    0xCB, 5, 0x39, 0x2C, 0x00, 0x34, 0x02,     // PWCTRLA
    0xF7, 1, 0x20,                             // PUMPCTRL
    0xEA, 2, 0x00, 0x00,                       // DTCTRLB
    0xC0, 1, 0x23,                             // PWCTRL1
    0xC1, 1, 0x10,                             // PWCTRL2
    0xC5, 2, 0x3E, 0x28,                       // VMCTRL1
    0xC7, 1, 0x86,                             // VMCTRL2
    0xB1, 2, 0x00, 0x1B,                       // FRMCTR1
    0xF2, 1, 0x00,                             // EN3GAM
    0x26, 1, 0x01,                             // GAMSET
    0xE0, 15, 0x0F, 0x31, 0x2B, 0x0C, 0x0E, 0x08, 0x4E, 0xF1, 0x37, 0x07, 0x10, 0x03, 0x0E, 0x09,
    0x00,                                      // PGAMCTRL
    0xE1, 15, 0x00, 0x0E, 0x14, 0x03, 0x11, 0x07, 0x31, 0xC1, 0x48, 0x08, 0x0F, 0x0C, 0x31, 0x36,
    0x0F,                                      // NGAMCTRL
    0xB7, 1, 0x07,                             // ETMOD
    0xB6, 4, 0x08, 0x82, 0x27, 0x00,           // DISCTRL
    dcs::kExitSleep, 0,                        //
    0x00, 1, 100,                              // delay 100 ms
};
// clang-format on

constexpr DcsModel kModel = {
    "ILI9341",             // name
    PixelFormat::kRgb565,  // pixel format
    dcs::kColmod16,        // COLMOD
    dcs::kMadctlMX,        // MADCTL at rotation 0
    kIli9341Init,          // built-in init records
    sizeof kIli9341Init,   // their size
    120,                   // ms after reset
    120,                   // ms after SWRESET
    100,                   // ms after SLPOUT
    100,                   // ms after DISPON
};

}  // namespace

const DcsModel& PanelIli9341::model_data() { return kModel; }

}  // namespace fxr::hal
