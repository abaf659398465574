// Scan conversion, the public draw calls: a triangle of snapped vertices drawn into a frame
// or one band of it (RenderTarget), with Gouraud or flat colour (draw_triangle,
// draw_triangles) or a per-pixel shader over further varyings (draw_triangle_varying).
// Coverage is exact (contract rule 3), attributes come from the plane at each pixel
// (rule 4), depth is the incremental z-buffer (rule 5), and a band gives the frame's bytes
// (rule 8).
//
// The implementation is in fxr/scan/ (namespace fxr::scan, internal to the core): the
// reference form in scan_triangle.hpp, covered_span.hpp and span_shading.hpp, the measured
// fast paths beside it (fast_span.hpp, unclamped_triangle.hpp, row_walk.hpp,
// column_bounds.hpp, span_fills.hpp, codegen_hints.hpp).
#ifndef FXR_SCAN_CONVERSION_HPP
#define FXR_SCAN_CONVERSION_HPP

#include <stdint.h>

#include "fxr/depth_buffer.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/render_target.hpp"
#include "fxr/scan/scan_triangle.hpp"
#include "fxr/scan/span_shading.hpp"
#include "fxr/triangle_setup.hpp"

namespace fxr {

/// Draw one triangle of snapped vertices into the target (the frame or one band of it),
/// Gouraud or flat in v0's colour (state.shade), with state's cull, depth test and depth
/// write. Returns what happened: kDrawn (it may still cover no pixel centre), kCulled,
/// kDegenerate (zero area on the snapped grid), kOutsideGuardBand (a vertex lies beyond
/// kGuardBandPx pixels of the frame's origin: the caller must clip), kOutsideTarget (an
/// invalid target, or no pixel centre of it in the triangle's box). `stats`, when given,
/// counts the result, the covered centres and the pixels written (RasterStats).
/// Cost: setup (8 divides, ~60 multiplies), then per covered row 3 divides and the span
/// start, then per covered pixel one depth test and one format store. A triangle whose
/// values need no clamping (nearly every one of a lit mesh) with depth test LESS takes the
/// unclamped loop instead (fxr/scan/unclamped_triangle.hpp): per row a few adds, per pixel
/// one compare, the store and the ramp adds.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
TriangleResult draw_triangle(const RenderTarget<Format, Depth>& target, const RasterState& state,
                             const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                             RasterStats* stats = nullptr) {
  TriangleSetup setup;  // filled by setup when it returns kDrawn, never read otherwise
  const TriangleResult result = scan::setup_for_target<S>(target, state, v0, v1, v2, &setup, stats);
  if (result != TriangleResult::kDrawn) {
    return result;
  }
  scan::scan_affine_triangle<S>(target, state, setup, v0, stats);
  return result;
}

/// Per-vertex values of N further varyings (raw integers, |value| < 2^31).
template <int N>
struct VertexVaryings {
  int32_t v[N];
};

/// The planes of N varyings over a set-up triangle, with kVaryingFracBits extra fraction bits
/// (what draw_triangle_varying interpolates).
template <int S, int N>
void make_varying_planes(const TriangleSetup& setup, const VertexVaryings<N>& a0,
                         const VertexVaryings<N>& a1, const VertexVaryings<N>& a2,
                         AttributePlane (&planes)[N]) {
  for (int i = 0; i < N; ++i) {
    // |value| < 2^31, so with 8 extra fraction bits < 2^39: inside the plane bound 2^40.
    planes[i] = make_attribute_plane<S>(setup, int64_t{a0.v[i]} * (1 << kVaryingFracBits),
                                        int64_t{a1.v[i]} * (1 << kVaryingFracBits),
                                        int64_t{a2.v[i]} * (1 << kVaryingFracBits));
  }
}

/// Draw one triangle whose pixel colour comes from `shader`: it is called once per pixel
/// that passes the depth test, as shader(const int64_t (&values)[N], uint32_t rgb[3]), with
/// the N varyings interpolated affinely in screen space at the pixel centre (raw units,
/// rounded) and must write r, g, b in 0..255. The vertices' own colours are not used.
/// Cost per pixel: N 64-bit adds plus the shader.
template <int S = kDefaultSubpixelBits, int N, class Shader, class Format, class Depth>
TriangleResult draw_triangle_varying(const RenderTarget<Format, Depth>& target,
                                     const RasterState& state, const RasterVertex& v0,
                                     const RasterVertex& v1, const RasterVertex& v2,
                                     const VertexVaryings<N>& a0, const VertexVaryings<N>& a1,
                                     const VertexVaryings<N>& a2, const Shader& shader,
                                     RasterStats* stats = nullptr) {
  TriangleSetup setup{};
  const TriangleResult result = scan::setup_for_target<S>(target, state, v0, v1, v2, &setup, stats);
  if (result != TriangleResult::kDrawn) {
    return result;
  }
  AttributePlane planes[N];
  make_varying_planes<S>(setup, a0, a1, a2, planes);
  scan::VaryingShading<S, N, Shader> shading{{setup, planes}, shader};
  scan::scan_triangle<S>(target, state, setup, shading, stats);
  return result;
}

/// Draw `count` triangles given as consecutive vertex triples.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
void draw_triangles(const RenderTarget<Format, Depth>& target, const RasterState& state,
                    const RasterVertex* vertices, uint32_t count, RasterStats* stats = nullptr) {
  for (uint32_t i = 0; i < count; ++i) {
    draw_triangle<S>(target, state, vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2],
                     stats);
  }
}

}  // namespace fxr

#endif  // FXR_SCAN_CONVERSION_HPP
