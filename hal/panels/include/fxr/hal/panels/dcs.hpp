// MIPI DCS command codes (include/video/mipi_display.h) and MADCTL bits, as the ST7789,
// ILI9341, ST7735, GC9A01 and ILI9488 take them.
#ifndef FXR_HAL_PANELS_DCS_HPP
#define FXR_HAL_PANELS_DCS_HPP

#include <stdint.h>

#include "fxr/hal/geometry.hpp"

namespace fxr::hal::dcs {

constexpr uint8_t kNop = 0x00;
constexpr uint8_t kSoftReset = 0x01;
constexpr uint8_t kEnterSleep = 0x10;  ///< SLPIN
constexpr uint8_t kExitSleep = 0x11;   ///< SLPOUT
constexpr uint8_t kNormalMode = 0x13;  ///< NORON
constexpr uint8_t kInvertOff = 0x20;
constexpr uint8_t kInvertOn = 0x21;
constexpr uint8_t kDisplayOff = 0x28;
constexpr uint8_t kDisplayOn = 0x29;
constexpr uint8_t kColumnAddress = 0x2A;  ///< CASET: XS, XE, 16-bit big-endian, end inclusive
constexpr uint8_t kPageAddress = 0x2B;    ///< RASET: YS, YE
constexpr uint8_t kMemoryWrite = 0x2C;    ///< RAMWR: pixels follow, pointer restarts at (XS, YS)
constexpr uint8_t kAddressMode = 0x36;    ///< MADCTL
constexpr uint8_t kPixelFormat = 0x3A;    ///< COLMOD

constexpr uint8_t kMadctlMY = 0x80;   ///< row address order reversed
constexpr uint8_t kMadctlMX = 0x40;   ///< column address order reversed
constexpr uint8_t kMadctlMV = 0x20;   ///< row/column exchange
constexpr uint8_t kMadctlML = 0x10;   ///< vertical refresh order (scan only)
constexpr uint8_t kMadctlBGR = 0x08;  ///< colour filter order B-G-R
constexpr uint8_t kMadctlMH = 0x04;   ///< horizontal refresh order (scan only)
constexpr uint8_t kMadctlOrientation = kMadctlMY | kMadctlMX | kMadctlMV;

constexpr uint8_t kColmod16 = 0x55;  ///< RGB565 on both interfaces
constexpr uint8_t kColmod18 = 0x66;  ///< RGB666, three bytes per pixel

/// One clockwise 90-degree step of the image: exchange rows and columns and mirror one axis.
/// Without MV the new host rows run along the old columns mirrored (toggle MX, set MV); with MV
/// the step back toggles MY and clears MV. This reproduces the reference tables (ST7789
/// 00 60 C0 A0, ILI9341 40 20 80 E0, ST7735 C0 A0 00 60) from their rotation-0 value alone.
constexpr uint8_t madctl_rotate_cw(uint8_t madctl) {
  const uint8_t other = static_cast<uint8_t>(madctl & ~kMadctlOrientation);
  const bool mv = (madctl & kMadctlMV) != 0;
  uint8_t o = static_cast<uint8_t>(madctl & kMadctlOrientation);
  o = mv ? static_cast<uint8_t>((o ^ kMadctlMY) & ~kMadctlMV)
         : static_cast<uint8_t>((o ^ kMadctlMX) | kMadctlMV);
  return static_cast<uint8_t>(o | other);
}

/// MADCTL orientation bits for `rotation`, given those of rotation 0.
constexpr uint8_t madctl_for_rotation(uint8_t rotation0, Rotation rotation) {
  uint8_t m = static_cast<uint8_t>(rotation0 & kMadctlOrientation);
  for (uint8_t i = 0; i < static_cast<uint8_t>(rotation); ++i) {
    m = madctl_rotate_cw(m);
  }
  return m;
}

}  // namespace fxr::hal::dcs

#endif  // FXR_HAL_PANELS_DCS_HPP
