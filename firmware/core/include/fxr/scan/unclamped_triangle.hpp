// Fast path: the scan loop of a whole triangle whose values never need clamping. Setup
// checks once, from the vertices, that every covered pixel's colour and depth round
// inside [0, max] (TriangleSetup::colour_unclamped, z_unclamped); such a triangle (nearly
// every one of a lit mesh) with depth test LESS and writes is scanned with stepped column
// bounds (column_bounds.hpp, row_walk.hpp) and ramps at each span start (span_fills.hpp):
// per pixel one compare, the store and the ramp adds, the same bytes as scan_triangle's
// general loop. Any other triangle is left to that loop.
//
// Namespace fxr::scan: internal to the core: used by the mesh pipeline and the tests; not
// a stable user API (the draw calls of fxr/scan_conversion.hpp are).
#ifndef FXR_SCAN_UNCLAMPED_TRIANGLE_HPP
#define FXR_SCAN_UNCLAMPED_TRIANGLE_HPP

#include <stdint.h>

#include "fxr/depth_buffer.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/render_target.hpp"
#include "fxr/scan/column_bounds.hpp"
#include "fxr/scan/row_walk.hpp"
#include "fxr/scan/span_fills.hpp"
#include "fxr/triangle_setup.hpp"

namespace fxr {

namespace scan {

/// Whether the unclamped loop takes the triangle: affine colour whose values never need
/// clamping (checked once by setup from its vertices), and depth test LESS with writes (or
/// no depth).
template <class Shading, class Depth>
[[gnu::always_inline]] inline bool unclamped_loop_applies(const RasterState& state,
                                                          const TriangleSetup& t) {
  if constexpr (Depth::kEnabled) {
    if (state.depth_func != DepthFunc::kLess || !state.depth_write || !t.z_unclamped) {
      return false;
    }
  }
  // An interpolating (Gouraud) shading's planes are t.r, t.g and t.b.
  return !Shading::kInterpolatesColour || t.colour_unclamped;
}

/// The scan loop of a triangle unclamped_loop_applies to: per row the exact span from
/// incrementally stepped column bounds and the four planes at its start; per pixel one
/// compare, the store and the ramp adds. Same bytes as the general loop.
template <int S, class Shading, class Format, class Depth>
void scan_unclamped_triangle(const RenderTarget<Format, Depth>& target, const TriangleSetup& t,
                             const Shading& shading, RasterStats* stats) {
  const int32_t row_first = t.iy_min > target.band_y0 ? t.iy_min : target.band_y0;
  const int32_t row_last = t.iy_max < target.band_end() - 1 ? t.iy_max : target.band_end() - 1;
  const int32_t col_first = t.ix_min > 0 ? t.ix_min : 0;
  const int32_t col_last = t.ix_max < target.frame_width - 1 ? t.ix_max : target.frame_width - 1;
  if (row_first > row_last) {
    return;  // nothing drawn, nothing counted
  }
  constexpr bool kColourRamps = Shading::kInterpolatesColour;
  // An interpolating (Gouraud) shading's planes are t's: read from t, not through the
  // shading's reference to it (one load fewer a plane, and the shading object unused).
  auto colour_plane = [&t](int c) -> const AttributePlane& {
    return c == 0 ? t.r : c == 1 ? t.g : t.b;
  };
  // Depth (zero when disabled), then the colour channels: interpolated ones as planes at
  // their span starts, flat ones as constant ramps (biased Q.16 < 2^24).
  SpanStartRamp ramp[4];
  if constexpr (Depth::kEnabled) {
    ramp[0].template begin<S>(t.z, t.x0, t.y0);
  } else {
    ramp[0] = SpanStartRamp{0, 0, 0};
  }
#pragma GCC unroll 3
  for (int c = 0; c < 3; ++c) {
    if constexpr (kColourRamps) {
      ramp[1 + c].template begin<S>(colour_plane(c), t.x0, t.y0);
    } else {
      ramp[1 + c] = SpanStartRamp{shading.constant(c) + (int64_t{1} << 15), 0, 0};
    }
  }
  // On 64-bit hosts a 64-bit bound step is a few instructions, and one loop over every row
  // with all three edges costs less than the split at the middle vertex's row (more loop
  // entries per triangle); on 32-bit cores the split lets every bound step be 32-bit. Both
  // give the same spans (the boards' golden hashes and the 32-bit builds' tests check it).
#if UINTPTR_MAX > 0xFFFFFFFFu
  constexpr bool kWide = true;
#else
  constexpr bool kWide = false;
#endif
  PixelCounts counts;
  if constexpr (kWide && (!Depth::kEnabled || Depth::kMax <= 0xFFFFu)) {
    const PackedSpans<Format, Depth, kColourRamps> spans{
        target, PackedRamp::pack(ramp[1], ramp[2], 8), PackedRamp::pack(ramp[3], ramp[0], 0)};
    // A triangle within the frame's columns (nearly every one) needs no clip per row.
    const bool within_columns = t.ix_min >= 0 && t.ix_max < target.frame_width;
    if (!fixed_bounds_fit<S>(t, row_first, row_last)) {
      walk_triangle_rows<S, false, ColumnBound<int64_t>>(t, row_first, row_last, col_first,
                                                         col_last, spans, counts);
    } else if (within_columns) {
      walk_triangle_rows<S, false, FixedColumnBound, decltype(spans), false>(
          t, row_first, row_last, col_first, col_last, spans, counts);
    } else {
      walk_triangle_rows<S, false, FixedColumnBound>(t, row_first, row_last, col_first, col_last,
                                                     spans, counts);
    }
  } else {
    // The 32-bit profile's loop with NarrowFixedBound forms its span starts from an opaque
    // row (ChannelSpans' kOpaqueRow).
    constexpr bool kNarrowWalk = Profile<S>::kNarrow && detail::kDivideInParts;
    using Spans = ChannelSpans<Format, Depth, kColourRamps, kNarrowWalk && !kWide>;
    using DepthInt = typename Spans::DepthInt;
    auto u32 = [](int64_t v) { return static_cast<uint32_t>(v); };
    // Colour starts modulo 2^32 from 32-bit products (the ramps' c is then dead code).
    auto colour_c = [&](int c) {
      if constexpr (kColourRamps && S <= 8) {
        return span_start_scaled_low<S>(colour_plane(c), t.x0, t.y0);
      } else {
        return u32(ramp[1 + c].c) << 8;
      }
    };
    const Spans spans{{},
                      target,
                      {colour_c(0), colour_c(1), colour_c(2)},
                      {u32(ramp[1].ddx) << 8, u32(ramp[2].ddx) << 8, u32(ramp[3].ddx) << 8},
                      {u32(ramp[1].ddy) << 8, u32(ramp[2].ddy) << 8, u32(ramp[3].ddy) << 8},
                      static_cast<DepthInt>(ramp[0].c),
                      static_cast<DepthInt>(ramp[0].ddx),
                      static_cast<DepthInt>(ramp[0].ddy)};
    if constexpr (kWide) {
      walk_triangle_rows<S, false, ColumnBound<int64_t>>(t, row_first, row_last, col_first,
                                                         col_last, spans, counts);
    } else if constexpr (kNarrowWalk) {
      if (t.ix_min >= 0 && t.ix_max < target.frame_width) {
        walk_triangle_rows<S, false, NarrowFixedBound, decltype(spans), false>(
            t, row_first, row_last, col_first, col_last, spans, counts);
      } else {
        walk_triangle_rows<S, false, NarrowFixedBound>(t, row_first, row_last, col_first, col_last,
                                                       spans, counts);
      }
    } else {
      walk_triangle_rows<S, true, ColumnBound<int32_t>>(t, row_first, row_last, col_first, col_last,
                                                        spans, counts);
    }
  }
  add_pixel_counts(stats, counts);
}

/// scan_unclamped_triangle when unclamped_loop_applies; returns false, having drawn nothing,
/// when the triangle does not qualify.
template <int S, class Shading, class Format, class Depth>
bool scan_triangle_unclamped(const RenderTarget<Format, Depth>& target, const RasterState& state,
                             const TriangleSetup& t, const Shading& shading, RasterStats* stats) {
  if (!unclamped_loop_applies<Shading, Depth>(state, t)) {
    return false;
  }
  scan_unclamped_triangle<S>(target, t, shading, stats);
  return true;
}

}  // namespace scan
}  // namespace fxr

#endif  // FXR_SCAN_UNCLAMPED_TRIANGLE_HPP
