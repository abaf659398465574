// Span shading (contract rule 4): how a span's colour is formed. The shading policies of
// scan_triangle (scan_triangle.hpp): per span begin_span(X, Y, w1, w2) at its first
// centre, per pixel colour(rgb) and step().
//   - GouraudShading: the r, g, b planes evaluated at the span start (from the plane, never
//     stepped across rows, so the value depends only on the pixel), stepped by d/dx;
//   - FlatShading: one colour for the triangle (the provoking vertex's);
//   - VaryingShading: N further varyings interpolated like colour and handed per pixel to
//     a shader: PerspectiveGouraudShader (perspective-correct Gouraud) or PhongShader
//     (per-pixel lighting), the mesh pipeline's.
// Affine shadings (kAffineColour) also expose start/gradient/plane/constant per channel
// for the fast paths (fast_span.hpp, unclamped_triangle.hpp).
//
// Namespace fxr::scan: internal to the core: used by the mesh pipeline and the tests; not
// a stable user API (the draw calls of fxr/scan_conversion.hpp are).
#ifndef FXR_SCAN_SPAN_SHADING_HPP
#define FXR_SCAN_SPAN_SHADING_HPP

#include <stdint.h>

#include "fxr/lighting.hpp"
#include "fxr/triangle_setup.hpp"

namespace fxr {

/// Extra fraction bits varyings carry while they are interpolated.
constexpr int kVaryingFracBits = 8;

namespace scan {

/// Clamp a Q.16 value to [0, max] after rounding to an integer (nearest, ties up).
inline uint32_t round_q16_clamped(int64_t v, uint32_t max) {
  const int64_t i = (v + (int64_t{1} << 15)) >> 16;
  return i < 0 ? 0u : i > int64_t{max} ? max : static_cast<uint32_t>(i);
}

/// Gouraud: colour planes evaluated at the span start, stepped by d/dx along the span.
template <int S>
struct GouraudShading {
  static constexpr bool kAffineColour = true;  ///< colour is r, g, b stepped by t.*.ddx
  static constexpr bool kInterpolatesColour = true;
  const TriangleSetup& t;
  int64_t r = 0;
  int64_t g = 0;
  int64_t b = 0;
  void begin_span(int64_t X, int64_t Y, int64_t w1, int64_t w2) {
    r = evaluate_attribute<S>(t.r, t, X, Y, w1, w2);
    g = evaluate_attribute<S>(t.g, t, X, Y, w1, w2);
    b = evaluate_attribute<S>(t.b, t, X, Y, w1, w2);
  }
  void colour(uint32_t rgb[3]) const {
    rgb[0] = round_q16_clamped(r, 255);
    rgb[1] = round_q16_clamped(g, 255);
    rgb[2] = round_q16_clamped(b, 255);
  }
  void step() {
    r += t.r.ddx;
    g += t.g.ddx;
    b += t.b.ddx;
  }
  int64_t start(int c) const { return c == 0 ? r : c == 1 ? g : b; }
  int64_t gradient(int c) const { return c == 0 ? t.r.ddx : c == 1 ? t.g.ddx : t.b.ddx; }
  const AttributePlane* plane(int c) const { return c == 0 ? &t.r : c == 1 ? &t.g : &t.b; }
  int64_t constant(int /*c*/) const { return 0; }
};

/// Flat: one colour for the whole triangle (the provoking vertex's).
struct FlatShading {
  static constexpr bool kAffineColour = true;
  static constexpr bool kInterpolatesColour = false;
  uint32_t rgb[3];
  void begin_span(int64_t, int64_t, int64_t, int64_t) {}
  void colour(uint32_t out[3]) const {
    out[0] = rgb[0];
    out[1] = rgb[1];
    out[2] = rgb[2];
  }
  void step() {}
  // As a Q.16 value that rounds to the channel, with a zero gradient.
  int64_t start(int c) const { return int64_t{rgb[c]} << 16; }
  int64_t gradient(int /*c*/) const { return 0; }
  const AttributePlane* plane(int /*c*/) const { return nullptr; }
  int64_t constant(int c) const { return int64_t{rgb[c]} << 16; }
};

/// N varyings interpolated like colour over a span: each plane evaluated at the span's start
/// and stepped a pixel, the pixel's values rounded to raw units (the shading policies with a
/// per-pixel shader build on it).
template <int S, int N>
struct VaryingSpan {
  const TriangleSetup& t;
  const AttributePlane* planes;  // N planes, values carry kVaryingFracBits extra bits
  int64_t acc[N] = {};
  void begin_span(int64_t X, int64_t Y, int64_t w1, int64_t w2) {
    for (int i = 0; i < N; ++i) {
      acc[i] = evaluate_attribute<S>(planes[i], t, X, Y, w1, w2);
    }
  }
  /// The pixel's varyings, rounded to raw units.
  void values(int64_t (&v)[N]) const {
    for (int i = 0; i < N; ++i) {
      v[i] = shift_round(acc[i], kVaryingFracBits);
    }
  }
  void step() {
    for (int i = 0; i < N; ++i) {
      acc[i] += planes[i].ddx;
    }
  }
};

/// N further varyings (e.g. normals for Phong shading) interpolated like colour and handed
/// to a shader functor per pixel, which returns the colour.
template <int S, int N, class Shader>
struct VaryingShading {
  static constexpr bool kAffineColour = false;
  VaryingSpan<S, N> span;
  const Shader& shader;
  void begin_span(int64_t X, int64_t Y, int64_t w1, int64_t w2) { span.begin_span(X, Y, w1, w2); }
  void colour(uint32_t rgb[3]) const {
    int64_t values[N];
    span.values(values);
    shader(values, rgb);
  }
  void step() { span.step(); }
};

/// Q8.8 channel -> 8-bit, nearest, clamped.
constexpr uint32_t q8_8_to_u8(int64_t v) {
  const int64_t i = (v + 128) >> 8;
  return i < 0 ? 0u : i > 255 ? 255u : static_cast<uint32_t>(i);
}

/// Per-pixel colour of perspective-correct Gouraud: varyings r q, g q, b q (Q8.8), q.
struct PerspectiveGouraudShader {
  void operator()(const int64_t (&v)[4], uint32_t rgb[3]) const {
    for (int c = 0; c < 3; ++c) {
      // |a q| < 2^16 * 2^30 / 2^30 and the quotient is a Q8.8 channel.
      rgb[c] = q8_8_to_u8(v[3] <= 0 ? 0 : div_round(v[c] * (int64_t{1} << 30), v[3]));
    }
  }
};

/// Per-pixel lighting (Phong shading). kPerspective: the varyings are weighted by q (the
/// 7th varying) and divided back first.
template <bool kPerspective>
struct PhongShader {
  const LightingModel& model;
  const Material& material;
  void operator()(const int64_t (&v)[kPerspective ? 7 : 6], uint32_t rgb[3]) const {
    int64_t a[6];
    for (int i = 0; i < 6; ++i) {
      if constexpr (kPerspective) {
        // a q with |a| < 2^31, q <= 2^30 in Q1.30: the product < 2^61 before the divide.
        a[i] = v[6] <= 0 ? 0 : div_round(v[i] * (int64_t{1} << 30), v[6]);
      } else {
        a[i] = v[i];
      }
    }
    const Unit3 n = normalize_raw(a[0], a[1], a[2]);
    const Vec3 p{saturate_to<int32_t>(a[3]), saturate_to<int32_t>(a[4]),
                 saturate_to<int32_t>(a[5])};
    ChannelQ8_8 out[3];
    light_vertex(model, material, p, n, out);
    for (int c = 0; c < 3; ++c) {
      rgb[c] = q8_8_to_u8(out[c]);
    }
  }
};

}  // namespace scan
}  // namespace fxr

#endif  // FXR_SCAN_SPAN_SHADING_HPP
