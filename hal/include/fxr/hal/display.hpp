// What the renderer talks to: a size, a pixel format, "write this rectangle", "flush".
// Pixels are in the format's wire layout (pixel_format.hpp), so a renderer using
// core_format_t<display.pixel_format()> writes bytes that go out unchanged.
//
// Implementations: PanelDisplay (straight to the panel, for band rendering on MCUs),
// DamageTrackingDisplay (a frame buffer that sends only what changed), and, on Linux, a GUD
// USB display (hal/usb, another backend).
#ifndef FXR_HAL_DISPLAY_HPP
#define FXR_HAL_DISPLAY_HPP

#include <stdint.h>

#include "fxr/hal/geometry.hpp"
#include "fxr/hal/pixel_format.hpp"
#include "fxr/hal/status.hpp"

namespace fxr::hal {

class Display {
 public:
  virtual int32_t width() const = 0;
  virtual int32_t height() const = 0;
  virtual PixelFormat pixel_format() const = 0;
  /// Pixels of `rect`: row r at `pixels + r * stride`, the rect's first pixel first (Gray4:
  /// high nibble of the first byte). The rect must lie inside the display.
  virtual Status write_rect(const Rect& rect, const uint8_t* pixels, uint32_t stride) = 0;
  /// Make everything written so far visible.
  virtual Status flush() = 0;

 protected:
  Display() = default;
  Display(const Display&) = default;
  Display& operator=(const Display&) = default;
  Display(Display&&) = default;
  Display& operator=(Display&&) = default;
  ~Display() = default;
};

}  // namespace fxr::hal

#endif  // FXR_HAL_DISPLAY_HPP
