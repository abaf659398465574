// Scan conversion, the reference form: scan_triangle draws a set-up triangle into a frame
// or one band of it.
//   - per row: the covered columns [lo, hi] from the exact edge functions (covered_span,
//     covered_span.hpp: contract rule 3);
//   - per span: depth and the shading's attributes evaluated at its first centre from the
//     plane, never stepped across rows, so every value depends only on the pixel position
//     and bands of any height give the frame's bytes (contract rules 4 and 8);
//   - per pixel: the incremental z-buffer (z(x+1, y) = z(x, y) + dz/dx, rounded and
//     clamped to the depth format; contract rule 5), the shading's colour (span_shading.hpp)
//     and the compile-time pixel format's store; a shading with a blend stage (kBlends,
//     blend_span.hpp: rule 14) takes the span through blend_span instead.
// Two hooks try the measured fast paths first, which give the same bytes or refuse:
// scan_triangle_unclamped (unclamped_triangle.hpp) per triangle, scan_span_fast
// (fast_span.hpp) per span; a build without fast paths (FXR_FAST_PATHS=0, code_size.hpp)
// leaves both out. Also here: the setup the draw calls share (setup_for_target) and their
// dispatch on the shade model (scan_affine_triangle, draw_classified_triangle).
//
// Namespace fxr::scan: internal to the core: used by the mesh pipeline and the tests; not
// a stable user API (the draw calls of fxr/scan_conversion.hpp are).
#ifndef FXR_SCAN_SCAN_TRIANGLE_HPP
#define FXR_SCAN_SCAN_TRIANGLE_HPP

#include <stdint.h>

#include "fxr/code_size.hpp"
#include "fxr/depth_buffer.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/render_target.hpp"
#include "fxr/scan/blend_span.hpp"
#include "fxr/scan/covered_span.hpp"
#include "fxr/scan/fast_span.hpp"
#include "fxr/scan/span_shading.hpp"
#include "fxr/scan/unclamped_triangle.hpp"
#include "fxr/triangle_setup.hpp"

namespace fxr {

namespace scan {

/// The scan loop shared by every shading policy: exact spans, the incremental z-buffer,
/// the format store.
template <int S, class Shading, class Format, class Depth>
void scan_triangle(const RenderTarget<Format, Depth>& target, const RasterState& state,
                   const TriangleSetup& t, Shading& shading, RasterStats* stats) {
  const int32_t row_first = t.iy_min > target.band_y0 ? t.iy_min : target.band_y0;
  const int32_t row_last = t.iy_max < target.band_end() - 1 ? t.iy_max : target.band_end() - 1;
  const int32_t col_first = t.ix_min > 0 ? t.ix_min : 0;
  const int32_t col_last = t.ix_max < target.frame_width - 1 ? t.ix_max : target.frame_width - 1;
  const int64_t half = int64_t{1} << (S - 1);
  if constexpr (Shading::kAffineColour && kFastPaths) {
    // Fast path (unclamped_triangle.hpp): the whole triangle when no value needs clamping.
    if (scan_triangle_unclamped<S>(target, state, t, shading, stats)) {
      return;
    }
  }
  uint32_t fragments = 0;
  uint32_t written = 0;
  for (int32_t iy = row_first; iy <= row_last; ++iy) {
    int32_t lo = 0;
    int32_t hi = 0;
    if (!covered_span<S>(t, iy, col_first, col_last, &lo, &hi)) {
      continue;
    }
    const int64_t X = (int64_t{lo} << S) + half;
    const int64_t Y = (int64_t{iy} << S) + half;
    const EdgeFunction& e1 = t.edge[1];
    const EdgeFunction& e2 = t.edge[2];
    const int64_t w1 = e1.a * X + e1.b * Y + e1.c;
    const int64_t w2 = e2.a * X + e2.b * Y + e2.c;
    int64_t z = Depth::kEnabled ? evaluate_attribute<S>(t.z, t, X, Y, w1, w2) : 0;
    shading.begin_span(X, Y, w1, w2);
    const int32_t band_row = iy - target.band_y0;
    const PlaneRows rows = target.rows_at(band_row);
    typename Depth::value_type* depth_row =
        Depth::kEnabled ? target.depth + static_cast<uint32_t>(band_row) *
                                             static_cast<uint32_t>(target.frame_width)
                        : nullptr;
    fragments += static_cast<uint32_t>(hi - lo + 1);
    if constexpr (blends<Shading>::value) {
      // The blend stage (blend_span.hpp): depth test, alpha test, read back, blend, store.
      written += blend_span<Format, Depth>(state, shading, t.z.ddx, z, rows, depth_row, iy, lo, hi);
    } else {
      if constexpr (Shading::kAffineColour && kFastPaths) {
        // Fast path (fast_span.hpp): this span when none of its values needs clamping.
        if (scan_span_fast<Shading, Format, Depth>(state, shading, t.z, z, rows, depth_row, iy, lo,
                                                   hi, &written)) {
          continue;
        }
      }
      for (int32_t ix = lo; ix <= hi; ++ix) {
        bool pass = true;
        if constexpr (Depth::kEnabled) {
          const uint32_t zi = round_q16_clamped(z, Depth::kMax);
          pass = depth_test_passes(state.depth_func, zi, depth_row[ix]);
          if (pass && state.depth_write) {
            depth_row[ix] = static_cast<typename Depth::value_type>(zi);
          }
        }
        if (pass) {
          uint32_t rgb[3];
          shading.colour(rgb);
          Format::store(rows, ix, iy, rgb[0], rgb[1], rgb[2]);
          ++written;
        }
        z += t.z.ddx;
        shading.step();
      }
    }
  }
  add_pixel_counts(stats, PixelCounts{fragments, written});
}

/// The pixel rows and columns a draw into a valid target may touch.
template <class Format, class Depth>
TargetBounds target_bounds(const RenderTarget<Format, Depth>& target) {
  return TargetBounds{0, target.frame_width - 1, target.band_y0, target.band_end() - 1};
}

/// Setup shared by the draw calls: bounds of the target, the counters.
template <int S, class Format, class Depth>
TriangleResult setup_for_target(const RenderTarget<Format, Depth>& target, const RasterState& state,
                                const RasterVertex& v0, const RasterVertex& v1,
                                const RasterVertex& v2, TriangleSetup* setup, RasterStats* stats) {
  if (!valid_in_profile<S>(target)) {
    return TriangleResult::kOutsideTarget;
  }
  const TriangleResult result =
      setup_triangle<S, Depth>(v0, v1, v2, state.cull, target_bounds(target), setup);
  if (stats != nullptr) {
    stats->drawn += result == TriangleResult::kDrawn ? 1u : 0u;
    stats->culled += result == TriangleResult::kCulled ? 1u : 0u;
    stats->degenerate += result == TriangleResult::kDegenerate ? 1u : 0u;
    stats->outside_guard_band += result == TriangleResult::kOutsideGuardBand ? 1u : 0u;
    stats->outside_target += result == TriangleResult::kOutsideTarget ? 1u : 0u;
  }
  return result;
}

/// The scan of a set-up triangle with the state's affine shading: Gouraud, or flat in v0's
/// colour (the provoking vertex).
template <int S, class Format, class Depth>
void scan_affine_triangle(const RenderTarget<Format, Depth>& target, const RasterState& state,
                          const TriangleSetup& setup, const RasterVertex& v0, RasterStats* stats) {
  if (state.shade != ShadeModel::kFlat) {
    GouraudShading<S> shading{setup};
    scan_triangle<S>(target, state, setup, shading, stats);
  } else {
    FlatShading shading{{round_q16_clamped(int64_t{v0.r} << 8, 255),
                         round_q16_clamped(int64_t{v0.g} << 8, 255),
                         round_q16_clamped(int64_t{v0.b} << 8, 255)}};
    scan_triangle<S>(target, state, setup, shading, stats);
  }
}

/// draw_triangle for vertices classify_triangle passed with this `area2` and state.cull (the
/// mesh loop's early cull) into a target the caller has found valid (the mesh loops check
/// it once): setup skips the guard band, area and facing checks, and only `drawn` and
/// `outside_target` can be counted. The same bytes and counts as draw_triangle.
/// kChannelsInRange: as setup_classified_triangle's (the mesh loops' lit vertices).
template <int S, bool kChannelsInRange = false, class Format, class Depth>
TriangleResult draw_classified_triangle(const RenderTarget<Format, Depth>& target,
                                        const RasterState& state, const RasterVertex& v0,
                                        const RasterVertex& v1, const RasterVertex& v2,
                                        int64_t area2, RasterStats* stats) {
  TriangleSetup setup;  // filled by setup when it returns kDrawn, never read otherwise
  TriangleResult result = TriangleResult::kOutsideTarget;  // set below
  if constexpr (kFastPaths) {
    result = setup_classified_triangle<S, Depth, kChannelsInRange>(v0, v1, v2, area2,
                                                                   target_bounds(target), &setup);
  } else {
    // Without fast paths the general setup: classify_triangle passed these vertices with
    // state.cull, so it can only draw them or find no pixel centre of the target in the box,
    // as setup_classified_triangle does, with the same TriangleSetup.
    static_cast<void>(area2);
    result = setup_triangle<S, Depth>(v0, v1, v2, state.cull, target_bounds(target), &setup);
  }
  if (result != TriangleResult::kDrawn) {
    if (stats != nullptr) {
      ++stats->outside_target;
    }
    return result;
  }
  if (stats != nullptr) {
    ++stats->drawn;
  }
  // Most Gouraud triangles of a mesh take the unclamped loop: tried first here, it skips
  // two calls of scan_affine_triangle's dispatch (which tries it again if it refuses).
  if constexpr (kFastPaths) {
    if (state.shade != ShadeModel::kFlat) {
      const GouraudShading<S> shading{setup};
      if (scan_triangle_unclamped<S>(target, state, setup, shading, stats)) {
        return result;
      }
    }
  }
  scan_affine_triangle<S>(target, state, setup, v0, stats);
  return result;
}

}  // namespace scan
}  // namespace fxr

#endif  // FXR_SCAN_SCAN_TRIANGLE_HPP
