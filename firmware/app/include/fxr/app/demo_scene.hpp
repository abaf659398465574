// The demo scene: an eight-bladed pinwheel spinning in front of three tilted quads that
// drift around the centre and cut through each other (and through the blade tips) in depth,
// so every frame exercises coverage, the z-buffer and Gouraud shading.
//
// Freestanding (no heap, no libc, no floating point, no exceptions): positions come from the
// integer sine of sine_table.hpp and are already snapped to 8 subpixel bits; depth is Q1.30
// and colour Q8.8, as RasterVertex wants them. The same frame number gives the same vertices
// on every target. The quads go once around their orbit every 8 frames (the default length
// of `fxr run`) while the pinwheel turns 1/64 of a turn a frame; the whole scene repeats
// every 64 frames.
#ifndef FXR_APP_DEMO_SCENE_HPP
#define FXR_APP_DEMO_SCENE_HPP

#include <stdint.h>

#include "fxr/app/sine_table.hpp"
#include "fxr/raster_types.hpp"

namespace fxr::app {

constexpr int kDemoSubpixelBits = 8;  ///< the scene's vertices are snapped for S = 8
constexpr uint32_t kDemoQuads = 3;
constexpr uint32_t kDemoBlades = 8;
/// Vertices of one frame: two triangles per quad, one per blade.
constexpr uint32_t kDemoMaxVertices = 6 * kDemoQuads + 3 * kDemoBlades;
constexpr uint32_t kDemoOrbitFrames = 8;  ///< frames per orbit of the quads
constexpr uint32_t kDemoLoopFrames = 64;  ///< frames per turn of the pinwheel: the whole loop

namespace demo_detail {

struct Colour {
  uint8_t r;
  uint8_t g;
  uint8_t b;
};

/// Writes whole triangles while they fit.
struct VertexSink {
  RasterVertex* out;
  uint32_t max;
  uint32_t count;

  void triangle(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c) {
    if (out == nullptr || count + 3u > max) {  // count <= kDemoMaxVertices: no overflow
      return;
    }
    out[count] = a;
    out[count + 1u] = b;
    out[count + 2u] = c;
    count += 3u;
  }
};

/// Frame geometry in subpixels (8 bits). Vertices are clamped to [0, max]: max is one
/// subpixel short of the right and bottom edges, which keeps them inside the core's
/// half-open guard band [-2048, 2048) px even on a 2048-pixel frame (the last pixel centre
/// is half a pixel further in, so the frame still looks filled to its edge).
struct Frame {
  int32_t max_x;
  int32_t max_y;
  int32_t centre_x;
  int32_t centre_y;
  int32_t unit;  ///< the shorter side, in pixels: the scene scales with it
};

constexpr int32_t clamp(int32_t v, int32_t lo, int32_t hi) { return v < lo ? lo : v > hi ? hi : v; }

/// length * q15 / 32768, rounded (ties up): an offset in subpixels along a sine or cosine.
/// |length| < 2^20 subpixels and |q15| <= 2^15, so the product fits easily in 64 bits.
constexpr int32_t scale_q15(int32_t length, int32_t q15) {
  return static_cast<int32_t>((int64_t{length} * q15 + 16384) >> 15);
}

/// A vertex at subpixel (x, y) clamped into the frame, depth z / 1024, 8-bit colour.
inline RasterVertex vertex(const Frame& f, int32_t x, int32_t y, int32_t z_1024, Colour c) {
  RasterVertex v{};
  v.x = clamp(x, 0, f.max_x);
  v.y = clamp(y, 0, f.max_y);
  v.z = WindowDepth::from_raw(clamp(z_1024, 0, 1024) << 20);  // Q1.30: 1024 << 20 = 1.0
  v.r = static_cast<ChannelQ8_8>(c.r << 8);
  v.g = static_cast<ChannelQ8_8>(c.g << 8);
  v.b = static_cast<ChannelQ8_8>(c.b << 8);
  return v;
}

inline constexpr Colour kQuadCorners[kDemoQuads][4] = {
    {{230, 60, 40}, {250, 170, 40}, {200, 40, 90}, {250, 120, 60}},    // warm
    {{30, 170, 160}, {40, 90, 220}, {20, 120, 90}, {90, 200, 240}},    // sea
    {{140, 60, 200}, {220, 80, 200}, {70, 40, 150}, {180, 140, 240}},  // violet
};

inline constexpr Colour kBladeColours[kDemoBlades] = {
    {255, 64, 64},  {255, 160, 32}, {240, 230, 40}, {80, 220, 80},
    {40, 200, 220}, {60, 110, 255}, {150, 80, 255}, {240, 70, 200},
};

/// Quad k: a rectangle orbiting the centre (phase 120 deg apart), tilted in depth so the
/// quads cut through each other: its left side is at z0 and its right side at z1.
inline void emit_quad(const Frame& f, uint32_t k, uint32_t orbit_angle, VertexSink* sink) {
  const uint32_t angle = orbit_angle + k * (kAngleFullTurn / kDemoQuads);
  // Sizes are multiples of the shorter side in subpixels (unit * 256 * fraction, rounded):
  // constant multiplies only, because Cortex-M0+ has no divide instruction.
  const int32_t orbit = f.unit * 51;  // 0.2 of the shorter side
  const int32_t cx = f.centre_x + scale_q15(orbit, cos_q15(angle));
  const int32_t cy = f.centre_y + scale_q15(orbit >> 1, sin_q15(angle));
  const int32_t hw = f.unit * 77;  // half width: 0.3 of the shorter side
  const int32_t hh = f.unit * 43;  // half height: 1/6 of it
  const int32_t z0 = 300 + 100 * static_cast<int32_t>(k);
  const int32_t z1 = 700 - 100 * static_cast<int32_t>(k);
  const Colour* c = kQuadCorners[k];
  const RasterVertex tl = vertex(f, cx - hw, cy - hh, z0, c[0]);
  const RasterVertex tr = vertex(f, cx + hw, cy - hh, z1, c[1]);
  const RasterVertex bl = vertex(f, cx - hw, cy + hh, z0, c[2]);
  const RasterVertex br = vertex(f, cx + hw, cy + hh, z1, c[3]);
  sink->triangle(tl, tr, br);  // the shared diagonal tl-br is covered exactly once
  sink->triangle(tl, br, bl);
}

/// Blade k: from a near, pale centre out to two far tips 30 deg apart, so the tips dip
/// behind the quads while the hub stays in front.
inline void emit_blade(const Frame& f, uint32_t k, uint32_t spin_angle, VertexSink* sink) {
  const uint32_t lead = spin_angle + k * (kAngleFullTurn / kDemoBlades);
  const uint32_t trail = lead + kAngleFullTurn / 12;
  const int32_t radius = f.unit * 115;  // 0.45 of the shorter side
  const Colour c = kBladeColours[k];
  // About a third of the colour, by multiply and shift (85 / 256): no divide on M0+.
  const Colour dark = {static_cast<uint8_t>((c.r * 85) >> 8), static_cast<uint8_t>((c.g * 85) >> 8),
                       static_cast<uint8_t>((c.b * 85) >> 8)};
  const RasterVertex hub = vertex(f, f.centre_x, f.centre_y, 150, Colour{255, 250, 235});
  const RasterVertex a = vertex(f, f.centre_x + scale_q15(radius, cos_q15(lead)),
                                f.centre_y + scale_q15(radius, sin_q15(lead)), 560, c);
  const RasterVertex b = vertex(f, f.centre_x + scale_q15(radius, cos_q15(trail)),
                                f.centre_y + scale_q15(radius, sin_q15(trail)), 660, dark);
  sink->triangle(hub, a, b);
}

}  // namespace demo_detail

/// Write frame `frame` of the demo for a width x height screen (1..2048 px each) into `out`
/// and return the number of vertices written: whole triangles only (a multiple of 3), at
/// most max_vertices (kDemoMaxVertices is always enough). Vertices are snapped to 8
/// subpixel bits and lie inside the frame; screen-space Gouraud, z in [0, 1].
inline uint32_t demo_frame(uint32_t frame, int32_t width, int32_t height, RasterVertex* out,
                           uint32_t max_vertices) {
  using namespace demo_detail;
  if (width < 1 || height < 1 || width > 2048 || height > 2048) {
    return 0;
  }
  const Frame f{(width << kDemoSubpixelBits) - 1, (height << kDemoSubpixelBits) - 1,
                width << (kDemoSubpixelBits - 1), height << (kDemoSubpixelBits - 1),
                width < height ? width : height};
  // Unsigned arithmetic wraps modulo 2^32, a multiple of the 65536-unit turn, so the
  // animation stays periodic for every frame number.
  const uint32_t orbit_angle = frame * (kAngleFullTurn / kDemoOrbitFrames);
  const uint32_t spin_angle = frame * (kAngleFullTurn / kDemoLoopFrames);
  VertexSink sink{out, max_vertices, 0};
  for (uint32_t k = 0; k < kDemoQuads; ++k) {
    emit_quad(f, k, orbit_angle, &sink);
  }
  for (uint32_t k = 0; k < kDemoBlades; ++k) {
    emit_blade(f, k, spin_angle, &sink);
  }
  return sink.count;
}

}  // namespace fxr::app

#endif  // FXR_APP_DEMO_SCENE_HPP
