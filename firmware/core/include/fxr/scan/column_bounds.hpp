// Fast path: the column bounds of covered_span (covered_span.hpp) stepped from row to row
// instead of divided afresh. covered_span takes one 64-bit floor division per edge and
// row; an edge's bound floor((E - bias) / (|a| 2^S)) changes by a constant quotient and
// remainder per row, so after one division per edge and triangle a row costs a few adds.
//   - ColumnBound<T>: quotient and remainder, exact on any row (int64_t) or, in 32-bit
//     steps that halve a 32-bit core's work, on the rows of its own edge (int32_t);
//   - FixedColumnBound: the bound as one Q.32 value on 64-bit hosts, one add a row, exact
//     where fixed_bounds_fit says so (nearly every triangle: short_triangle_rows);
//   - narrow_rows_to_edge: the rows a horizontal edge leaves.
// They give the spans covered_span gives (the fill-rule tests compare them).
//
// Namespace fxr::scan: internal to the core: used by the mesh pipeline and the tests; not
// a stable user API (the draw calls of fxr/scan_conversion.hpp are).
#ifndef FXR_SCAN_COLUMN_BOUNDS_HPP
#define FXR_SCAN_COLUMN_BOUNDS_HPP

#include <stdint.h>

#include "fxr/scan/codegen_hints.hpp"
#include "fxr/triangle_setup.hpp"

namespace fxr {

namespace scan {

/// q = floor(n / d), r = n - q d in [0, d) for 0 < d < 2^31. On 32-bit cores one 32-bit
/// divide when n fits int32_t (a hardware instruction on M3/M4/M7); else, and on 64-bit
/// hosts (one 64-bit divide), floor_divmod_pos.
inline void floor_divmod_small(int64_t n, int32_t d, int64_t* q, int64_t* r) {
#if UINTPTR_MAX <= 0xFFFFFFFFu
  if (n >= -INT32_MAX && n <= INT32_MAX) {
    const int32_t n32 = static_cast<int32_t>(n);
    int32_t quotient = n32 / d;  // truncates toward zero; the remainder has the sign of n
    int32_t rest = n32 - quotient * d;
    if (rest < 0) {
      --quotient;
      rest += d;
    }
    *q = quotient;
    *r = rest;
    return;
  }
#endif
  floor_divmod_pos(n, d, q, r);
}

/// q = floor(n / d), r = n - q d in [0, d) for d > 0, all in 32 bits: one 32-bit divide.
[[gnu::always_inline]] inline void floor_divmod_i32(int32_t n, int32_t d, int32_t* q, int32_t* r) {
  int32_t quotient = n / d;  // truncates toward zero; the remainder has the sign of n
  int32_t rest = n - quotient * d;
  if (rest < 0) {
    --quotient;
    rest += d;
  }
  *q = quotient;
  *r = rest;
}

/// One edge's column bound along the rows of a triangle: q = floor(e0 / d), r = e0 - q d
/// for d = |a| 2^S, where e0 is E - bias at the centre of column 0 of the current row; a
/// row step adds b 2^S to e0, i.e. a precomputed quotient and remainder to q and r. A left
/// edge (a > 0) bounds the span's first column by -q, a right edge (a < 0) its last by q.
/// begin() sets every member (no initializers: they would cost a copy per triangle).
///
/// `T` is int64_t, or int32_t when the bound is only stepped over rows whose centres lie
/// within its edge's vertical extent (plus the one step past the last): the edge then
/// crosses the row inside the guard band, so |q| < 2^12 + 2, and r, d < 2^28, |dq| <= 2^20
/// (|b 2^S| <= 2^28, d >= 2^S), |dr| < d. That is every bound of the split at the middle
/// vertex (scan_triangle_unclamped), where 32-bit steps halve a 32-bit core's work.
template <class T>
struct ColumnBound {
  /// 64-bit bounds are exact on every row of the triangle, 32-bit ones only on their edge's.
  static constexpr bool kAnyRows = sizeof(T) == 8;
  T q;
  T r;
  T d;
  T dq;
  T dr;
  [[gnu::always_inline]] T value() const { return q; }
  /// walk_rows' row step: none apart (dq, dr and d stay members).
  struct Step {};
  [[gnu::always_inline]] Step row_step() const { return Step{}; }
  /// The bound on the row whose centre is first_y. With 32-bit bounds E is evaluated at the
  /// centre of column box_col (the first of the triangle's box), not column 0: there it is small
  /// for all but large triangles, so the quotient usually takes one 32-bit divide; moving
  /// it to column 0 is an exact shift of q by col0 (E changes by a 2^S = +-d per column).
  template <int S>
  void begin(const EdgeFunction& e, int64_t first_y, int32_t box_col) {
    if constexpr (Profile<S>::kNarrow && sizeof(T) == 4) {
      begin_narrow<S>(e, static_cast<int32_t>(first_y), box_col);
      return;
    }
    // 64-bit hosts divide in 64 bits anyway: they start from column 0 (no shift of q).
    const int32_t col0 = sizeof(T) == 4 ? box_col : 0;
    const int64_t half = int64_t{1} << (S - 1);
    // |a|, |b| <= 2^20 and both centres < 2^20 in the guard band: 32x32 -> 64-bit products.
    const int64_t x0 = (int64_t{col0} << S) + half;
    const int64_t e_col0 = int64_t{static_cast<int32_t>(e.a)} * static_cast<int32_t>(x0) +
                           int64_t{static_cast<int32_t>(e.b)} * static_cast<int32_t>(first_y) +
                           e.c - e.bias;
    const int32_t a = static_cast<int32_t>(e.a);
    const int32_t d32 = (a > 0 ? a : -a) * (1 << S);  // < 2^28
    int64_t q64 = 0;
    int64_t r64 = 0;
    floor_divmod_small(e_col0, d32, &q64, &r64);
    q64 += a > 0 ? -int64_t{col0} : int64_t{col0};
    int64_t dq64 = 0;
    int64_t dr64 = 0;
    floor_divmod_small(int64_t{static_cast<int32_t>(e.b)} * (1 << S), d32, &dq64, &dr64);
    q = static_cast<T>(q64);
    r = static_cast<T>(r64);
    d = static_cast<T>(d32);
    dq = static_cast<T>(dq64);
    dr = static_cast<T>(dr64);
  }
  /// begin in the 32-bit profile: E at the centre of column box_col (in the frame) and
  /// first_y (a row of the frame, or the one past it) is below 2^31 in magnitude
  /// (triangle_setup.hpp), so it is evaluated and divided in 32 bits with no range test.
  template <int S>
  [[gnu::always_inline]] void begin_narrow(const EdgeFunction& e, int32_t first_y,
                                           int32_t box_col) {
    const int32_t a = static_cast<int32_t>(e.a);
    const int32_t b = static_cast<int32_t>(e.b);
    const int32_t x0 = box_col * (1 << S) + (1 << (S - 1));
    const int32_t e_col0 = a * x0 + b * first_y + static_cast<int32_t>(e.c - e.bias);
    const int32_t d32 = (a > 0 ? a : -a) * (1 << S);  // < 2^19
    int32_t q32 = 0;
    int32_t r32 = 0;
    floor_divmod_i32(e_col0, d32, &q32, &r32);
    q = static_cast<T>(a > 0 ? q32 - box_col : q32 + box_col);
    r = static_cast<T>(r32);
    d = static_cast<T>(d32);
    int32_t dq32 = 0;
    int32_t dr32 = 0;
    floor_divmod_i32(b * (1 << S), d32, &dq32, &dr32);
    dq = static_cast<T>(dq32);
    dr = static_cast<T>(dr32);
  }
  [[gnu::always_inline]] void next_row() {
    q += dq;
    r += dr;
    if (r >= d) {
      r -= d;
      ++q;
    }
  }
  [[gnu::always_inline]] void next_row(Step /*step*/) { next_row(); }
  /// The smaller of two bounds' values.
  [[gnu::always_inline]] static T lower_of(const ColumnBound& u, const ColumnBound& v) {
    return u.q < v.q ? u.q : v.q;
  }
};

/// A column bound on 64-bit hosts as one fixed-point value X ~ (E - bias) / d in Q.32,
/// approximated from above: X_0 = q_0 2^32 + ceil(r_0 2^32 / d), step D = dq 2^32 +
/// ceil(dr 2^32 / d), so after k steps X_k - e_k 2^32 / d lies in [0, k + 1). The bound is
/// floor(e_k / d) = X_k >> 32 exactly while that excess stays below 2^32 / d, the smallest
/// gap between e_k / d (a fraction of denominator d) and the next integer above it: true
/// for k + 1 <= 2^32 / d. A row step is then one add (and the bound one shift) instead of
/// ColumnBound's add, add, compare and carry. fixed_bounds_fit checks both conditions of
/// its use for every edge and every row of the triangle, this one and |q| < 2^31 (X in
/// int64): so a triangle's rows need not be split at its middle vertex.
struct FixedColumnBound {
  static constexpr bool kAnyRows = true;  ///< on every row fixed_bounds_fit was given
  int64_t x;
  int64_t step;
  // Inlined: left to itself GCC keeps it out of line in large frame loops, a call for
  // each of a triangle's three edges.
  template <int S>
  [[gnu::always_inline]] void begin(const EdgeFunction& e, int64_t first_y, int32_t /*box_col*/) {
    const int64_t half = int64_t{1} << (S - 1);
    const int64_t e0 = e.a * half + e.b * first_y + e.c - e.bias;  // at column 0's centre
    const int64_t d = (e.a > 0 ? e.a : -e.a) * (int64_t{1} << S);  // <= 2^32 (fit check)
    int64_t q = 0;
    int64_t r = 0;
    floor_divmod_pos(e0, d, &q, &r);
    // r < d <= 2^32: r 2^32 + d - 1 < 2^64.
    const uint64_t ud = static_cast<uint64_t>(d);
    x = q * (int64_t{1} << 32) +
        static_cast<int64_t>(((static_cast<uint64_t>(r) << 32) + ud - 1) / ud);
    // ceil(b 2^(S+32) / d) = dq 2^32 + ceil(dr 2^32 / d) for b 2^S = dq d + dr, in one
    // divide: |b 2^S| <= 2^28, so the numerator is below 2^60.
    const int64_t n = e.b * (int64_t{1} << (S + 32));
    const int64_t quotient = n / d;  // toward zero: the ceiling unless n > 0 leaves a rest
    step = quotient + (quotient * d < n ? 1 : 0);
  }
  [[gnu::always_inline]] int64_t value() const { return x >> 32; }  // floor: arithmetic
  [[gnu::always_inline]] void next_row() { x += step; }
  /// walk_rows' row step, held apart from x (keep_in_memory).
  using Step = int64_t;
  [[gnu::always_inline]] Step row_step() const { return step; }
  [[gnu::always_inline]] void next_row(Step row) { x += row; }
  /// The smaller of two bounds' values: floor(x / 2^32) is monotone, so the minimum of the
  /// two x, shifted once (one shift fewer than the two values).
  [[gnu::always_inline]] static int64_t lower_of(const FixedColumnBound& u,
                                                 const FixedColumnBound& v) {
    int64_t m = u.x < v.x ? u.x : v.x;
    keep_as_value(m);  // else GCC shifts both and selects (measured: two more a row)
    return m >> 32;
  }
};

/// ceil(r 2^32 / d) for 0 <= r < d < 2^19, from three 32-bit divides (a long division in
/// digits of 13, 13 and 6 bits: each partial numerator is below d 2^13 < 2^32). Below 2^32,
/// since r 2^32 / d <= 2^32 - 2^32 / d and 2^32 / d > 1. For d < 2^16 (|a| < 2^12, an edge
/// of fewer than 256 rows: most of a mesh's) two digits of 16 bits do (each partial
/// numerator below d 2^16 < 2^32, each digit below 2^16), one divide fewer.
[[gnu::always_inline]] inline uint32_t ceil_fraction_2_32(uint32_t r, uint32_t d) {
  if (d < (uint32_t{1} << 16)) {
    uint32_t m = r << 16;
    const uint32_t p1 = m / d;
    m = (m - p1 * d) << 16;
    const uint32_t p2 = m / d;
    const uint32_t left = m - p2 * d;
    return ((p1 << 16) | p2) + (left != 0 ? 1u : 0u);
  }
  uint32_t n = r << 13;
  const uint32_t q1 = n / d;
  n = (n - q1 * d) << 13;
  const uint32_t q2 = n / d;
  n = (n - q2 * d) << 6;
  const uint32_t q3 = n / d;
  const uint32_t rest = n - q3 * d;
  return ((q1 << 19) | (q2 << 6) | q3) + (rest != 0 ? 1u : 0u);
}

/// FixedColumnBound in the 32-bit profile (S = 4) on 32-bit cores with a divide
/// instruction: the same Q.32 value X, kept as the int64 q 2^32 + f, begun from 32-bit
/// divides only. There it is exact on every row of every triangle, with no check:
/// - d = |a| 2^S < 2^19 (|a| < 2^15), and a walk takes at most 1017 steps (frames of at most
///   1016 rows, plus the step past the last), so k + 1 <= 2^13 < 2^32 / d;
/// - on every row of the frame, and the one past it, |E| <= 2^30 (triangle_setup.hpp), so
///   the bound |q| = |floor((E - bias) / d)| <= 2^26 + 1, and q is the high word of X.
/// A row step is one 64-bit add (two instructions), the bound its high word: no split at the
/// middle vertex, no compare and carry.
struct NarrowFixedBound {
  static constexpr bool kAnyRows = true;
  int64_t x;
  int64_t step;
  template <int S>
  [[gnu::always_inline]] void begin(const EdgeFunction& e, int64_t first_y, int32_t /*box_col*/) {
    static_assert(Profile<S>::kNarrow, "exact only in the 32-bit profile");
    const int32_t a = static_cast<int32_t>(e.a);
    const int32_t b = static_cast<int32_t>(e.b);
    // At column 0's centre of row first_y: |E| <= 2^30.
    const int32_t e0 =
        a * (1 << (S - 1)) + b * static_cast<int32_t>(first_y) + static_cast<int32_t>(e.c - e.bias);
    const int32_t d = (a > 0 ? a : -a) * (1 << S);  // < 2^19
    int32_t q = 0;
    int32_t r = 0;
    floor_divmod_i32(e0, d, &q, &r);
    const auto ud = static_cast<uint32_t>(d);
    x = int64_t{q} * (int64_t{1} << 32) + ceil_fraction_2_32(static_cast<uint32_t>(r), ud);
    // ceil(b 2^(S+32) / d) = dq 2^32 + ceil(dr 2^32 / d) for b 2^S = dq d + dr.
    int32_t dq = 0;
    int32_t dr = 0;
    floor_divmod_i32(b * (1 << S), d, &dq, &dr);
    step = int64_t{dq} * (int64_t{1} << 32) + ceil_fraction_2_32(static_cast<uint32_t>(dr), ud);
  }
  [[gnu::always_inline]] int32_t value() const {
    return static_cast<int32_t>(static_cast<uint64_t>(x) >> 32);
  }
  [[gnu::always_inline]] void next_row() { x += step; }
  using Step = int64_t;
  [[gnu::always_inline]] Step row_step() const { return step; }
  [[gnu::always_inline]] void next_row(Step row) { x += row; }
  /// The smaller of two bounds: their high words (floor is monotone in X).
  [[gnu::always_inline]] static int32_t lower_of(const NarrowFixedBound& u,
                                                 const NarrowFixedBound& v) {
    const int32_t a = u.value();
    const int32_t b = v.value();
    return a < b ? a : b;
  }
};

/// True when FixedColumnBound is exact for every edge over rows [row_first, row_last]:
/// - each bound takes at most that many values, so rows * d <= 2^32 for the largest d;
/// - |q| < 2^31 on every row. q is the column where the edge's line crosses the row, give or
///   take 2 (bias and floor): E = a (X - X*) for the crossing X*. The line passes through a
///   vertex (|x| < 2^(11+S)), less than n + 1 rows from every row centre of the triangle
///   (n = iy_max - iy_min + 1, its rows, not only the band's), and moves |b| / |a| columns
///   a row; so |q| < 2^11 + 3 + (n + 1) |b| / |a|, below 2^31 when (n + 1) |b| <= 2^30 |a|.
///   Only an edge with a near zero and a long b fails it (its line leaves the guard band
///   within the triangle's rows); a horizontal edge (a = 0) is no bound.
/// Both checked edge by edge here; fixed_bounds_fit skips this for short triangles.
template <int S>
inline bool fixed_bounds_fit_by_edges(const TriangleSetup& t, int32_t row_first, int32_t row_last) {
  const int64_t rows = int64_t{row_last} - row_first + 1;
  const int64_t triangle_rows = int64_t{t.iy_max} - t.iy_min + 1;
  int64_t a_max = 0;
  bool small_slopes = true;
#pragma GCC unroll 3
  for (const EdgeFunction& e : t.edge) {
    const int64_t a = e.a > 0 ? e.a : -e.a;
    const int64_t b = e.b > 0 ? e.b : -e.b;
    a_max = a > a_max ? a : a_max;
    // |b| <= 2^20, triangle rows <= 2^12 + 1: both sides < 2^51.
    small_slopes = small_slopes & ((a == 0) | ((triangle_rows + 1) * b <= (a << 30)));
  }
  // |a| <= 2^20 and rows <= 2^12: the product < 2^41.
  return small_slopes & ((a_max << S) * rows <= (int64_t{1} << 32));
}

/// The most rows n a set-up triangle may span for fixed_bounds_fit to hold without looking
/// at its edges. Its rows contain the walked ones (rows <= n), and its vertices' y span is
/// below (n + 1) 2^S (rows iy_min..iy_max are those whose centres it contains), so every
/// |a| = |dy| < (n + 1) 2^S and rows * |a| 2^S < n (n + 1) 2^(2S) <= 2^32. In the guard band
/// |b| = |dx| < 2^(12+S), so (n + 1) |b| <= 2^30 <= 2^30 |a| for a != 0 when
/// n + 1 <= 2^(18-S). (S = 8: 255 rows, S = 4: 4095.)
template <int S>
constexpr int64_t short_triangle_rows() {
  int64_t n = 0;
  while ((n + 1) * (n + 2) <= (int64_t{1} << (32 - 2 * S)) && n + 2 <= (int64_t{1} << (18 - S))) {
    ++n;
  }
  return n;
}

/// fixed_bounds_fit_by_edges for a set-up triangle `t` (its edges join its vertices, in the
/// guard band) and rows within its own: a triangle of at most short_triangle_rows<S>() rows
/// fits whatever its edges (nearly every triangle of a mesh), so only taller ones are
/// checked edge by edge.
template <int S>
inline bool fixed_bounds_fit(const TriangleSetup& t, int32_t row_first, int32_t row_last) {
  if (int64_t{t.iy_max} - t.iy_min + 1 <= short_triangle_rows<S>()) {
    return true;
  }
  return fixed_bounds_fit_by_edges<S>(t, row_first, row_last);
}

/// Rows [first, last] of a triangle, narrowed to those where a horizontal edge (a = 0:
/// E - bias is the same for every column of a row) holds; e0 is E - bias on row `first`,
/// changing by de0 = b 2^S (never 0: b = 0 too would be a degenerate edge) per row.
/// Returns false when no row is left.
inline bool narrow_rows_to_edge(int64_t e0, int64_t de0, int32_t* first, int32_t* last) {
  const int64_t f = *first;
  int64_t lo = f;
  int64_t hi = *last;
  if (de0 > 0) {  // e0 + j de0 >= 0 for j >= ceil(-e0 / de0)
    const int64_t j = e0 >= 0 ? 0 : -floor_div_pos(e0, de0);
    lo = f + j;
  } else {  // e0 + j de0 >= 0 for j <= floor(e0 / -de0)
    if (e0 < 0) {
      return false;
    }
    const int64_t j = floor_div_pos(e0, -de0);
    hi = f + j < hi ? f + j : hi;
  }
  if (lo > hi) {
    return false;
  }
  *first = static_cast<int32_t>(lo);
  *last = static_cast<int32_t>(hi);
  return true;
}

}  // namespace scan
}  // namespace fxr

#endif  // FXR_SCAN_COLUMN_BOUNDS_HPP
