// Rectangles, rotations and colour orders as the HAL uses them.
//
// Coordinates are the renderer's: origin top-left, x right, y down, in pixels of the display
// *as rotated* (a 240x320 panel at 90 degrees is 320 wide and 240 tall).
//
// Rotation r means: the frame appears on the glass turned clockwise by r degrees from the
// panel's native (0 degree) orientation. With W x H the native glass size, the glass pixel
// (gx, gy) shows frame pixel
//     0: (gx, gy)      90: (gy, W-1-gx)      180: (W-1-gx, H-1-gy)      270: (H-1-gy, gx).
// (Reference drivers disagree on whether "90" turns clockwise; this one rule holds for every
// panel driver here and is what the emulator tests check.)
#ifndef FXR_HAL_GEOMETRY_HPP
#define FXR_HAL_GEOMETRY_HPP

#include <stdint.h>

namespace fxr::hal {

/// A rectangle of pixels: columns [x, x + width), rows [y, y + height).
struct Rect {
  int32_t x = 0;
  int32_t y = 0;
  int32_t width = 0;
  int32_t height = 0;

  constexpr bool empty() const { return width <= 0 || height <= 0; }
  constexpr int32_t right() const { return x + width; }    ///< one past the last column
  constexpr int32_t bottom() const { return y + height; }  ///< one past the last row
  /// Pixels covered (0 when empty). Sides are at most 2^15 in practice, so the product fits.
  constexpr uint32_t area() const {
    return empty() ? 0u : static_cast<uint32_t>(width) * static_cast<uint32_t>(height);
  }
  /// True when this rectangle lies inside [0, w) x [0, h).
  constexpr bool inside(int32_t w, int32_t h) const {
    return x >= 0 && y >= 0 && width >= 0 && height >= 0 && width <= w - x && height <= h - y;
  }
};

constexpr bool operator==(const Rect& a, const Rect& b) {
  return a.x == b.x && a.y == b.y && a.width == b.width && a.height == b.height;
}
constexpr bool operator!=(const Rect& a, const Rect& b) { return !(a == b); }

/// Smallest rectangle holding both (an empty one is ignored).
constexpr Rect bounding_union(const Rect& a, const Rect& b) {
  if (a.empty()) {
    return b;
  }
  if (b.empty()) {
    return a;
  }
  const int32_t x0 = a.x < b.x ? a.x : b.x;
  const int32_t y0 = a.y < b.y ? a.y : b.y;
  const int32_t x1 = a.right() > b.right() ? a.right() : b.right();
  const int32_t y1 = a.bottom() > b.bottom() ? a.bottom() : b.bottom();
  return Rect{x0, y0, x1 - x0, y1 - y0};
}

/// Clockwise rotation of the frame on the glass (see the header comment).
enum class Rotation : uint8_t { k0 = 0, k90 = 1, k180 = 2, k270 = 3 };

constexpr bool swaps_axes(Rotation r) { return r == Rotation::k90 || r == Rotation::k270; }
constexpr uint32_t rotation_degrees(Rotation r) { return 90u * static_cast<uint32_t>(r); }

/// The order of the colour filters on the glass relative to the controller's native order.
/// kBgr makes the driver set the controller's swap bit (MADCTL BGR, SSD1351 remap bit 2).
enum class ColourOrder : uint8_t { kRgb = 0, kBgr = 1 };

/// Granularity a panel needs for rectangles at its current rotation: x and width multiples
/// of `x`, y and height multiples of `y` (the SSD0323 packs two pixels per byte).
struct RectAlignment {
  uint8_t x = 1;
  uint8_t y = 1;
};

/// Grow `r` outwards to the alignment, clipped to [0, w) x [0, h) (w, h multiples of it).
constexpr Rect align_outwards(const Rect& r, RectAlignment a, int32_t w, int32_t h) {
  const int32_t ax = a.x;
  const int32_t ay = a.y;
  int32_t x0 = r.x - r.x % ax;
  int32_t y0 = r.y - r.y % ay;
  int32_t x1 = r.right() + (ax - r.right() % ax) % ax;
  int32_t y1 = r.bottom() + (ay - r.bottom() % ay) % ay;
  x0 = x0 < 0 ? 0 : x0;
  y0 = y0 < 0 ? 0 : y0;
  x1 = x1 > w ? w : x1;
  y1 = y1 > h ? h : y1;
  return Rect{x0, y0, x1 - x0, y1 - y0};
}

constexpr bool is_aligned(const Rect& r, RectAlignment a) {
  return r.x % a.x == 0 && r.width % a.x == 0 && r.y % a.y == 0 && r.height % a.y == 0;
}

}  // namespace fxr::hal

#endif  // FXR_HAL_GEOMETRY_HPP
