// Translucent triangles (contract rule 14): an alpha per vertex (8 bits, 0 transparent ..
// 255 opaque) interpolated like a colour channel, and each pixel blended with the colour
// already in the target (fxr/blend.hpp) through the blend stage of the scan loop
// (fxr/scan/blend_span.hpp). Depth is tested as for an opaque triangle; the blend modes never
// write it, so a translucent triangle hides nothing drawn after it. The caller draws them
// back to front (the blend of two translucent layers depends on their order).
#ifndef FXR_BLENDED_TRIANGLE_HPP
#define FXR_BLENDED_TRIANGLE_HPP

#include <stdint.h>

#include "fxr/blend.hpp"
#include "fxr/scan/blend_span.hpp"
#include "fxr/scan_conversion.hpp"

namespace fxr {

/// draw_triangle_varying with the blend stage: `shader` is called once per pixel that
/// passes the depth test, as shader(const int64_t (&values)[N], uint32_t rgb[3]) returning
/// the alpha (0..255), with the N varyings interpolated as draw_triangle_varying's; the
/// fragment is then alpha-tested, blended and stored (scan/blend_span.hpp).
/// RasterStats::written counts the pixels stored (those that pass both tests).
template <int S = kDefaultSubpixelBits, int N, class Shader, class Format, class Depth>
TriangleResult draw_triangle_varying_blended(
    const RenderTarget<Format, Depth>& target, const RasterState& state, const RasterVertex& v0,
    const RasterVertex& v1, const RasterVertex& v2, const VertexVaryings<N>& a0,
    const VertexVaryings<N>& a1, const VertexVaryings<N>& a2, const Shader& shader,
    const BlendState& blend, RasterStats* stats = nullptr) {
  TriangleSetup setup{};
  const TriangleResult result = scan::setup_for_target<S>(target, state, v0, v1, v2, &setup, stats);
  if (result != TriangleResult::kDrawn) {
    return result;
  }
  AttributePlane planes[N];
  for (int i = 0; i < N; ++i) {
    // |value| < 2^31, so with 8 extra fraction bits < 2^39: inside the plane bound 2^40.
    planes[i] = make_attribute_plane<S>(setup, int64_t{a0.v[i]} * (1 << kVaryingFracBits),
                                        int64_t{a1.v[i]} * (1 << kVaryingFracBits),
                                        int64_t{a2.v[i]} * (1 << kVaryingFracBits));
  }
  scan::BlendedShading<S, N, Shader> shading{{setup, planes}, shader, blend};
  scan::scan_triangle<S>(target, state, setup, shading, stats);
  return result;
}

/// Draw one translucent triangle: the vertices' colours and alphas (`alpha`, in the order
/// of v0, v1, v2) interpolated in screen space (Gouraud), or v0's colour and alpha for the
/// whole triangle when state.shade is flat (the provoking vertex), each rounded to 8 bits
/// as a colour channel; then blended by `blend`. Returns as draw_triangle does.
/// Cost per pixel: 4 64-bit adds and roundings, the format's load and three blends (one or
/// two multiplies and a divide by 255 as a shift-add each), the store.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
TriangleResult draw_triangle_blended(const RenderTarget<Format, Depth>& target,
                                     const RasterState& state, const RasterVertex& v0,
                                     const RasterVertex& v1, const RasterVertex& v2,
                                     const uint8_t (&alpha)[3], const BlendState& blend,
                                     RasterStats* stats = nullptr) {
  const RasterVertex* v[3] = {&v0, &v1, &v2};
  const bool flat = state.shade == ShadeModel::kFlat;
  VertexVaryings<4> vv[3];
  for (int i = 0; i < 3; ++i) {
    const RasterVertex& s = flat ? v0 : *v[i];
    // Alpha as Q8.8, the unit of the colour channels.
    vv[i] = VertexVaryings<4>{{s.r, s.g, s.b, int32_t{alpha[flat ? 0 : i]} << 8}};
  }
  return draw_triangle_varying_blended<S>(target, state, v0, v1, v2, vv[0], vv[1], vv[2],
                                          scan::VertexAlphaShader{}, blend, stats);
}

}  // namespace fxr

#endif  // FXR_BLENDED_TRIANGLE_HPP
