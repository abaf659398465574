// Coverage, the reference form (contract rule 3): the columns of one row whose pixel
// centres a triangle covers, from its three exact integer edge functions.
//
// A centre (X, Y) = (i 2^S + 2^(S-1), iy 2^S + 2^(S-1)) (subpixels) is covered when every
// edge has E(X, Y) - bias >= 0. The bias is the top-left rule, set per edge by
// triangle_setup.hpp's make_edge: 0 for a top or left edge, 1 otherwise, so a centre
// exactly on an edge shared by two triangles belongs to exactly one of them. Along a row
// E is affine in the column i, E(i) = e0 + i a 2^S, so each edge's inequality is solved
// for i with one integer floor division: a left edge (a > 0) bounds the first column, a
// right edge (a < 0) the last, and a horizontal edge (a = 0) holds on the whole row or on
// none. The span [lo, hi] then holds exactly the covered centres, and no pixel outside it
// is touched. Bounds: |a| 2^S < 2^28 and E fits int64_t for centres in the guard band.
//
// The fast paths (column_bounds.hpp, row_walk.hpp) step the same quotients from row to
// row instead of dividing; they give the same spans.
//
// Namespace fxr::scan: internal to the core: used by the mesh pipeline and the tests; not
// a stable user API (the draw calls of fxr/scan_conversion.hpp are).
#ifndef FXR_SCAN_COVERED_SPAN_HPP
#define FXR_SCAN_COVERED_SPAN_HPP

#include <stdint.h>

#include "fxr/triangle_setup.hpp"

namespace fxr {

namespace scan {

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

}  // namespace scan
}  // namespace fxr

#endif  // FXR_SCAN_COVERED_SPAN_HPP
