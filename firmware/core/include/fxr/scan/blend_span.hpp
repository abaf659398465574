// The blend stage of scan_triangle (contract rule 14): a shading policy that gives each pixel
// a colour and an alpha (BlendedShading), and the span loop that tests, blends and stores it
// (blend_span). Per pixel, in this order:
//   1. the depth test against the stored depth (rule 5), as for an opaque triangle;
//   2. the shader's colour and alpha; the alpha test discards the fragment when
//      alpha < threshold (nothing stored);
//   3. kOpaque: the depth written as state.depth_write says, the colour stored;
//      the blend modes: the target's colour read back through the format's load (its
//      stated decoding to 8 bits, rule 6), blended (blend.hpp), stored through the format's
//      store; depth never written.
// Every value depends only on the pixel's window position, the triangle and what the target
// holds there, so bands give the frame's bytes (rule 8) for the same order of draws.
//
// Namespace fxr::scan: internal to the core (the draw calls of fxr/blended_triangle.hpp are
// the API).
#ifndef FXR_SCAN_BLEND_SPAN_HPP
#define FXR_SCAN_BLEND_SPAN_HPP

#include <stdint.h>

#include "fxr/blend.hpp"
#include "fxr/depth_buffer.hpp"
#include "fxr/pixel_formats.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/scan/span_shading.hpp"
#include "fxr/triangle_setup.hpp"

namespace fxr {
namespace scan {

/// N varyings interpolated as VaryingShading's, handed per pixel to a shader that writes
/// the colour and returns the alpha: shader(const int64_t (&values)[N], uint32_t rgb[3])
/// -> uint32_t in 0..255.
template <int S, int N, class Shader>
struct BlendedShading {
  static constexpr bool kAffineColour = false;
  static constexpr bool kBlends = true;
  VaryingSpan<S, N> span;
  const Shader& shader;
  BlendState blend;
  void begin_span(int64_t X, int64_t Y, int64_t w1, int64_t w2) { span.begin_span(X, Y, w1, w2); }
  /// The pixel's colour in rgb; returns its alpha.
  uint32_t fragment(uint32_t rgb[3]) const {
    int64_t values[N];
    span.values(values);
    return shader(values, rgb);
  }
  void step() { span.step(); }
};

/// True for shading policies with a blend stage (kBlends).
template <class Shading, class = void>
struct blends {
  static constexpr bool value = false;
};
template <class Shading>
struct blends<Shading, decltype(static_cast<void>(Shading::kBlends))> {
  static constexpr bool value = Shading::kBlends;
};

/// Columns lo..hi of window row iy: depth test, alpha test, blend, store (see above). `z`
/// is the depth plane's value (Q.16) at column lo. Returns the pixels stored.
template <class Format, class Depth, class Shading>
uint32_t blend_span(const RasterState& state, Shading& shading, int64_t dz_dx, int64_t z,
                    const PlaneRows& rows, typename Depth::value_type* depth_row, int32_t iy,
                    int32_t lo, int32_t hi) {
  const BlendState blend = shading.blend;
  const bool reads_target = blend_reads_target(blend.mode);
  const bool write_depth = Depth::kEnabled && state.depth_write && !reads_target;
  uint32_t stored = 0;
  for (int32_t ix = lo; ix <= hi; ++ix) {
    uint32_t zi = 0;
    bool pass = true;
    if constexpr (Depth::kEnabled) {
      zi = round_q16_clamped(z, Depth::kMax);
      pass = depth_test_passes(state.depth_func, zi, depth_row[ix]);
    }
    if (pass) {
      uint32_t rgb[3];
      const uint32_t a = shading.fragment(rgb);
      if (alpha_test_passes(blend, a)) {
        if (write_depth) {
          depth_row[ix] = static_cast<typename Depth::value_type>(zi);
        }
        if (reads_target) {
          const Rgb8 dst = Format::load(rows, ix);
          rgb[0] = blend_channel(blend.mode, a, rgb[0], dst.r);
          rgb[1] = blend_channel(blend.mode, a, rgb[1], dst.g);
          rgb[2] = blend_channel(blend.mode, a, rgb[2], dst.b);
        }
        Format::store(rows, ix, iy, rgb[0], rgb[1], rgb[2]);
        ++stored;
      }
    }
    z += dz_dx;
    shading.step();
  }
  return stored;
}

/// Per-pixel colour and alpha of a blended Gouraud triangle: varyings r, g, b, a (Q8.8),
/// each rounded to 8 bits (nearest, ties up) and clamped, as a colour channel.
struct VertexAlphaShader {
  uint32_t operator()(const int64_t (&v)[4], uint32_t rgb[3]) const {
    rgb[0] = q8_8_to_u8(v[0]);
    rgb[1] = q8_8_to_u8(v[1]);
    rgb[2] = q8_8_to_u8(v[2]);
    return q8_8_to_u8(v[3]);
  }
};

}  // namespace scan
}  // namespace fxr

#endif  // FXR_SCAN_BLEND_SPAN_HPP
