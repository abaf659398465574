// Scan conversion: covered pixel spans from the exact edge functions, then the incremental
// z-buffer and Gouraud (or flat) colour along each span (lecture 4.4: z(x+1, y) = z(x, y) +
// dz/dx), written through the compile-time pixel format into a frame or band.
//
// Per row, each edge's inequality E(i) - bias >= 0 is solved for the column i exactly (one
// integer floor division per edge), so the span [lo, hi] holds exactly the covered centres;
// no pixel outside it is touched. The attribute values at the span start are evaluated
// from the plane (never stepped across rows), so they depend only on the pixel position:
// bands of any height give the frame's bytes. Along the span they are stepped by the
// per-pixel gradient.
#ifndef FXR_SCAN_CONVERSION_HPP
#define FXR_SCAN_CONVERSION_HPP

#include <stdint.h>

#include "fxr/depth_buffer.hpp"
#include "fxr/render_target.hpp"
#include "fxr/triangle_setup.hpp"

namespace fxr {

/// Counts kept by draw calls (optional).
struct RasterStats {
  uint32_t drawn = 0;
  uint32_t culled = 0;
  uint32_t degenerate = 0;
  uint32_t outside_guard_band = 0;
  uint32_t outside_target = 0;  ///< no pixel centre of the target in the box
  uint32_t fragments = 0;  ///< covered pixel centres scanned (before the depth test)
  uint32_t written = 0;    ///< fragments that passed the depth test
};

namespace detail {

/// Clamp a Q.16 value to [0, max] after rounding to an integer (nearest, ties up).
inline uint32_t round_q16_clamped(int64_t v, uint32_t max) {
  const int64_t i = (v + (int64_t{1} << 15)) >> 16;
  return i < 0 ? 0u : i > int64_t{max} ? max : static_cast<uint32_t>(i);
}

/// Columns [lo, hi] of row `iy` whose centres are covered, clipped to [clip_lo, clip_hi].
/// Returns false when the row is empty.
template <int S>
inline bool covered_span(const TriangleSetup& t, int32_t iy, int32_t clip_lo, int32_t clip_hi,
                         int32_t* lo, int32_t* hi) {
  const int64_t half = int64_t{1} << (S - 1);
  const int64_t Y = (int64_t{iy} << S) + half;
  int64_t l = clip_lo;
  int64_t h = clip_hi;
  for (const EdgeFunction& e : t.edge) {
    // E(i) = e0 + i * step: e0 at the centre of column 0, step = a * 2^S (|step| < 2^28).
    const int64_t e0 = e.a * half + e.b * Y + e.c - e.bias;
    const int64_t step = e.a * (int64_t{1} << S);
    if (step > 0) {  // need i >= ceil(-e0 / step)
      const int64_t first = -floor_div_pos(e0, step);
      l = first > l ? first : l;
    } else if (step < 0) {  // need i <= floor(e0 / -step)
      const int64_t last = floor_div_pos(e0, -step);
      h = last < h ? last : h;
    } else if (e0 < 0) {
      return false;
    }
    if (l > h) {
      return false;
    }
  }
  *lo = static_cast<int32_t>(l);
  *hi = static_cast<int32_t>(h);
  return true;
}

template <int S, bool kGouraud, class Format, class Depth>
void scan_triangle(const RenderTarget<Format, Depth>& target, const RasterState& state,
                   const TriangleSetup& t, const RasterVertex& provoking, RasterStats* stats) {
  const int32_t row_first = t.iy_min > target.band_y0 ? t.iy_min : target.band_y0;
  const int32_t row_last = t.iy_max < target.band_end() - 1 ? t.iy_max : target.band_end() - 1;
  const int32_t col_first = t.ix_min > 0 ? t.ix_min : 0;
  const int32_t col_last = t.ix_max < target.frame_width - 1 ? t.ix_max : target.frame_width - 1;
  const uint32_t flat_r = round_q16_clamped(int64_t{provoking.r} << 8, 255);
  const uint32_t flat_g = round_q16_clamped(int64_t{provoking.g} << 8, 255);
  const uint32_t flat_b = round_q16_clamped(int64_t{provoking.b} << 8, 255);
  const int64_t half = int64_t{1} << (S - 1);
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
    int64_t z = evaluate_attribute<S>(t.z, t, X, Y, w1, w2);
    int64_t r = 0;
    int64_t g = 0;
    int64_t b = 0;
    if constexpr (kGouraud) {
      r = evaluate_attribute<S>(t.r, t, X, Y, w1, w2);
      g = evaluate_attribute<S>(t.g, t, X, Y, w1, w2);
      b = evaluate_attribute<S>(t.b, t, X, Y, w1, w2);
    }
    const int32_t band_row = iy - target.band_y0;
    const PlaneRows rows = target.rows_at(band_row);
    typename Depth::value_type* depth_row =
        Depth::kEnabled ? target.depth + static_cast<uint32_t>(band_row) *
                                             static_cast<uint32_t>(target.frame_width)
                        : nullptr;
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
        if constexpr (kGouraud) {
          Format::store(rows, ix, iy, round_q16_clamped(r, 255), round_q16_clamped(g, 255),
                        round_q16_clamped(b, 255));
        } else {
          Format::store(rows, ix, iy, flat_r, flat_g, flat_b);
        }
        ++written;
      }
      z += t.z.ddx;
      if constexpr (kGouraud) {
        r += t.r.ddx;
        g += t.g.ddx;
        b += t.b.ddx;
      }
    }
    fragments += static_cast<uint32_t>(hi - lo + 1);
  }
  if (stats != nullptr) {
    stats->fragments += fragments;
    stats->written += written;
  }
}

}  // namespace detail

/// Draw one triangle of snapped vertices into the target (the frame or one band of it).
/// Cost: setup (8 divides, ~60 multiplies), then per covered row 3 divides and the span
/// start, then per covered pixel one depth test and one format store.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
TriangleResult draw_triangle(const RenderTarget<Format, Depth>& target, const RasterState& state,
                             const RasterVertex& v0, const RasterVertex& v1,
                             const RasterVertex& v2, RasterStats* stats = nullptr) {
  if (!target.valid()) {
    return TriangleResult::kOutsideTarget;
  }
  const TargetBounds bounds{0, target.frame_width - 1, target.band_y0, target.band_end() - 1};
  TriangleSetup setup{};
  const TriangleResult result = setup_triangle<S, Depth>(v0, v1, v2, state.cull, bounds, &setup);
  if (stats != nullptr) {
    stats->drawn += result == TriangleResult::kDrawn ? 1u : 0u;
    stats->culled += result == TriangleResult::kCulled ? 1u : 0u;
    stats->degenerate += result == TriangleResult::kDegenerate ? 1u : 0u;
    stats->outside_guard_band += result == TriangleResult::kOutsideGuardBand ? 1u : 0u;
    stats->outside_target += result == TriangleResult::kOutsideTarget ? 1u : 0u;
  }
  if (result != TriangleResult::kDrawn) {
    return result;
  }
  if (state.shade == ShadeModel::kGouraud) {
    detail::scan_triangle<S, true>(target, state, setup, v0, stats);
  } else {
    detail::scan_triangle<S, false>(target, state, setup, v0, stats);
  }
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
