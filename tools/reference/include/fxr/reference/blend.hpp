// The reference of blending (docs/contract.md rule 14) in double: each mode's exact value
// from the real-valued formula, rounded to the nearest integer (half up: a value n / 255 is
// never a half, so the tie rule never acts), and translucent triangles drawn over the frame
// in order: depth-tested, never writing depth (the opaque mode writes it as the options say),
// alpha-tested. It shares the core's enums of fxr/blend.hpp (BlendMode, BlendState), never
// its arithmetic.
#ifndef FXR_REFERENCE_BLEND_HPP
#define FXR_REFERENCE_BLEND_HPP

#include <array>
#include <cstdint>
#include <vector>

#include "fxr/blend.hpp"  // BlendMode and BlendState only
#include "fxr/reference/raster.hpp"

namespace fxr::reference {

/// The exact blended value of one channel, a, s, d in 0..255 (alpha 255 = opaque): alpha
/// (a/255) s + (1 - a/255) d, additive min(255, (a/255) s + d), multiply s d / 255, opaque s.
double blend_exact(BlendMode mode, double a, double s, double d);

/// blend_exact rounded half up (floor(v + 1/2)) and clamped to 0..255.
uint8_t blend_rounded(BlendMode mode, uint32_t a, uint32_t s, uint32_t d);

/// Per-vertex alpha of a triangle, 0..255, in its vertex order.
using TriangleAlpha = std::array<double, 3>;

/// Clear, then draw the triangles in order, triangle k blended by blend[k]: a fragment's alpha is
/// the affine function of the vertices' alphas at the pixel centre (flat: the first
/// vertex's), rounded half up to 0..255 as colour is; colour as render_snapped's. Per
/// fragment: the depth test against the stored D16 (options.depth_func), the alpha test
/// (alpha >= alpha_test), the blend with the frame's RGB888 pixel; depth written only for
/// BlendMode::kOpaque with options.depth_write. counts.written: the pixels stored. Triangles
/// beyond the shorter of `alpha` and `blend` are not drawn.
RasterFrame render_snapped_blended(const std::vector<SnappedTriangle>& triangles,
                                   const std::vector<TriangleAlpha>& alpha, int32_t width,
                                   int32_t height, const RasterOptions& options,
                                   const std::vector<BlendState>& blend);

/// render_snapped_blended's drawing onto `frame_out` as it is (made by a render of the same size:
/// image, depth, depth_ambiguous and covered of width x height), adding to its counts.
void draw_snapped_blended(const std::vector<SnappedTriangle>& triangles,
                          const std::vector<TriangleAlpha>& alpha, const RasterOptions& options,
                          const std::vector<BlendState>& blend, RasterFrame* frame_out);

}  // namespace fxr::reference

#endif  // FXR_REFERENCE_BLEND_HPP
