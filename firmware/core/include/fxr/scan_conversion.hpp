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
  uint32_t fragments = 0;       ///< covered pixel centres scanned (before the depth test)
  uint32_t written = 0;         ///< fragments that passed the depth test
};

/// Extra fraction bits varyings carry while they are interpolated.
constexpr int kVaryingFracBits = 8;

namespace detail {

/// uint32_t when true, uint64_t otherwise (no <type_traits> in a freestanding build).
template <bool kNarrow>
struct conditional_int {
  using type = uint32_t;
};
template <>
struct conditional_int<false> {
  using type = uint64_t;
};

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

/// N further varyings (e.g. normals for Phong shading) interpolated like colour and handed
/// to a shader functor per pixel, which returns the colour.
template <int S, int N, class Shader>
struct VaryingShading {
  static constexpr bool kAffineColour = false;
  const TriangleSetup& t;
  const AttributePlane* planes;  // N planes, values carry kVaryingFracBits extra bits
  const Shader& shader;
  int64_t acc[N] = {};
  void begin_span(int64_t X, int64_t Y, int64_t w1, int64_t w2) {
    for (int i = 0; i < N; ++i) {
      acc[i] = evaluate_attribute<S>(planes[i], t, X, Y, w1, w2);
    }
  }
  void colour(uint32_t rgb[3]) const {
    int64_t values[N];
    for (int i = 0; i < N; ++i) {
      values[i] = shift_round(acc[i], kVaryingFracBits);
    }
    shader(values, rgb);
  }
  void step() {
    for (int i = 0; i < N; ++i) {
      acc[i] += planes[i].ddx;
    }
  }
};

/// A Q.16 value stepped along a span of n pixels, rounded (ties up) to [0, max] at each
/// pixel. When both ends of the span round inside [0, max] without clamping, so does every
/// pixel between them (the value is affine along the span), and the value biased by 1/2
/// fits `Int`: the pixel's integer is then one shift of the biased value, exactly what
/// round_q16_clamped gives. `Int` is uint32_t when (max + 1) * 2^16 <= 2^32.
template <typename Int>
struct UnclampedRamp {
  Int biased;
  Int step;
  /// False when the span needs the clamped path (or a gradient is too steep to check).
  static bool make(int64_t start, int64_t gradient, int32_t n, uint32_t max, UnclampedRamp* out) {
    constexpr int64_t kSteep = int64_t{1} << 40;  // n < 2^12: n * gradient < 2^52
    if (gradient <= -kSteep || gradient >= kSteep) {
      return false;
    }
    const int64_t limit = (int64_t{max} + 1) << 16;  // biased values in [0, limit)
    const int64_t first = start + (int64_t{1} << 15);
    const int64_t last = first + int64_t{n - 1} * gradient;
    if (first < 0 || first >= limit || last < 0 || last >= limit) {
      return false;
    }
    out->biased = static_cast<Int>(first);
    out->step = static_cast<Int>(gradient);  // modular: exact while the value stays in range
    return true;
  }
  uint32_t value() const { return static_cast<uint32_t>(biased >> 16); }
  void advance() { biased += step; }
};

/// The span loop of affine colour (Gouraud, flat) with depth test LESS (or no depth) when
/// no value needs clamping: per pixel one depth compare, the format store and four adds.
/// Returns false (having written nothing) when the span must take the general loop.
template <class Shading, class Format, class Depth>
bool scan_span_fast(const RasterState& state, const Shading& shading, const AttributePlane& zp,
                    int64_t z, const PlaneRows& rows, typename Depth::value_type* depth_row,
                    int32_t iy, int32_t lo, int32_t hi, uint32_t* written) {
  using Ramp = UnclampedRamp<uint32_t>;
  const int32_t n = hi - lo + 1;
  Ramp r{};
  Ramp g{};
  Ramp b{};
  if (!Ramp::make(shading.start(0), shading.gradient(0), n, 255, &r) ||
      !Ramp::make(shading.start(1), shading.gradient(1), n, 255, &g) ||
      !Ramp::make(shading.start(2), shading.gradient(2), n, 255, &b)) {
    return false;
  }
  uint32_t count = 0;
  if constexpr (Depth::kEnabled) {
    static_assert(Depth::kMax <= 0xFFFFu || sizeof(typename Depth::value_type) == 4,
                  "depth ramp type");
    using DepthInt = typename conditional_int<(Depth::kMax <= 0xFFFFu)>::type;
    UnclampedRamp<DepthInt> zr{};
    if (state.depth_func != DepthFunc::kLess || !state.depth_write ||
        !UnclampedRamp<DepthInt>::make(z, zp.ddx, n, Depth::kMax, &zr)) {
      return false;
    }
    for (int32_t ix = lo; ix <= hi; ++ix) {
      const uint32_t zi = zr.value();
      if (zi < depth_row[ix]) {
        depth_row[ix] = static_cast<typename Depth::value_type>(zi);
        Format::store(rows, ix, iy, r.value(), g.value(), b.value());
        ++count;
      }
      zr.advance();
      r.advance();
      g.advance();
      b.advance();
    }
  } else {
    static_cast<void>(state);
    static_cast<void>(zp);
    static_cast<void>(z);
    static_cast<void>(depth_row);
    for (int32_t ix = lo; ix <= hi; ++ix) {
      Format::store(rows, ix, iy, r.value(), g.value(), b.value());
      r.advance();
      g.advance();
      b.advance();
    }
    count = static_cast<uint32_t>(n);
  }
  *written += count;
  return true;
}

/// Whether an add can take its second operand from memory (x86). The row loops then read
/// their loop-invariant steps from memory (keep_in_memory): one add a step, where GCC,
/// short of registers, reloads a spilled step into one first (two instructions).
#if defined(__x86_64__) || defined(__i386__)
inline constexpr bool kAddsFromMemory = true;
#else
inline constexpr bool kAddsFromMemory = false;
#endif

/// Publishes v's address to an empty asm: v then lives in memory that any store through a
/// pointer may alias, so a loop after this reads it where it is used, not from a register.
/// Emits no instruction.
template <class T>
[[gnu::always_inline]] inline void keep_in_memory(const T& v) {
  asm volatile("" : : "r"(&v) : "memory");
}

/// Makes v opaque to the optimizer at this point (no instruction), so what follows is
/// computed from v as it stands rather than rewritten into its operands.
template <class T>
[[gnu::always_inline]] inline void keep_as_value(T& v) {
  asm("" : "+r"(v));
}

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

/// A plane on the direct path, evaluated at the start of a row's span: at_v0 +
/// round((ddx * X + ddy * (Y - y0) - ddx * x0) / 2^S) + 1/2 (biased so rounding the pixel is
/// a shift) for the span's first column l on row iy, X = l 2^S + 2^(S-1), Y = iy 2^S +
/// 2^(S-1). The two products are whole multiples of 2^S, ddx l 2^S and ddy iy 2^S, so they
/// leave the floor division and everything else folds into one constant:
///   value(l, iy) = c + ddx l + ddy iy,  c = at_v0 + 2^15 + floor(k / 2^S),
///   k = (ddx + ddy) 2^(S-1) - ddx x0 - ddy y0 + 2^(S-1),
/// the same integer as evaluate_attribute, and an empty row costs nothing. With |gradient| <
/// 2^40, coordinates in the guard band and columns and rows < 2^11, each term is < 2^60.
/// The span fills keep colour and D16 depth modulo 2^32 or 2^64 (a covered pixel's value
/// lies in [0, 2^32)), so a span start is two multiply-adds (ChannelSpans, PackedRamp).
///
/// No member initializers: begin() sets every member, and zeroing the four ramps of each
/// triangle first is a memset on a microcontroller.
struct SpanStartRamp {
  int64_t c;    ///< the value at column 0 of row 0, biased by 1/2, Q.16
  int64_t ddx;  ///< per column, Q.16
  int64_t ddy;  ///< per row, Q.16
  template <int S>
  [[gnu::always_inline]] void begin(const AttributePlane& p, int32_t x0, int32_t y0) {
    const int64_t half = int64_t{1} << (S - 1);
    const int64_t k = (p.ddx + p.ddy) * half - p.ddx * x0 - p.ddy * y0 + half;
    c = p.at_v0 + (int64_t{1} << 15) + (k >> S);  // >> is floor (arithmetic shift)
    ddx = p.ddx;
    ddy = p.ddy;
  }
};

/// SpanStartRamp's c for plane p times 2^8, modulo 2^32 (what ChannelSpans keeps), in
/// 32-bit arithmetic: c 2^8 mod 2^32 needs c mod 2^24, and with k = h 2^32 + l (0 <= l <
/// 2^32), floor(k / 2^S) = h 2^(32-S) + floor(l / 2^S), so for S <= 8 it needs only k mod
/// 2^32: every product of k is taken modulo 2^32 (one 32-bit multiply on a 32-bit core,
/// where the 64-bit terms cost three each).
template <int S>
[[gnu::always_inline]] inline uint32_t span_start_scaled_low(const AttributePlane& p, int32_t x0,
                                                             int32_t y0) {
  static_assert(S >= 1 && S <= 8, "floor(k / 2^S) mod 2^24 must depend on k mod 2^32 only");
  const uint32_t half = uint32_t{1} << (S - 1);
  const uint32_t ddx = static_cast<uint32_t>(p.ddx);
  const uint32_t ddy = static_cast<uint32_t>(p.ddy);
  const uint32_t k = (ddx + ddy) * half - ddx * static_cast<uint32_t>(x0) -
                     ddy * static_cast<uint32_t>(y0) + half;  // k mod 2^32
  const uint32_t c = static_cast<uint32_t>(p.at_v0) + (uint32_t{1} << 15) + (k >> S);
  return c << 8;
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

/// Which edges bound the rows a walk_rows call runs over: a left and a right one, plus the
/// other edge of a side that has two (on the row through the middle vertex, or on every
/// row where the rows are not split there).
enum class ThirdBound { kNone, kLeft, kRight };

/// Rows [row_first, row_last] of a triangle on the unclamped path: per row the exact span
/// [lo, hi] from the stepped column bounds, clipped to [col_first, col_last], handed to
/// span.fill(cursor, lo, hi, iy, hidden) when it is not empty (it adds the pixels the depth
/// test hid to `hidden`; the span's cursor is set on row_first and stepped every row).
/// Edges were classified once: `left` bounds the first column, `right` the last, `third`
/// (kLeft or kRight) too, so a row is at most two maxima, two minima and three bound steps,
/// with no test of the edge kinds. Each bound is on row_first on entry and is stepped past
/// row_last. The counts are kept in locals for the loop and added to `counts` at the end.
/// kClipColumns false: the caller knows [col_first, col_last] holds the triangle's box, so
/// the clip is skipped (a covered centre lies in the box; an empty span stays empty).
template <ThirdBound kThird, bool kClipColumns, class Bound, class T, class Span>
[[gnu::always_inline]] inline void walk_rows(Bound& left, Bound& right, Bound& third,
                                             int32_t row_first, int32_t row_last, T col_first,
                                             T col_last, const Span& span, RasterStats& counts) {
  uint32_t fragments = 0;
  // Hidden pixels, not written ones: a count of the written pixels would take an add a span
  // (their number), this one an add only where the depth test fails (rare in a mesh).
  uint32_t hidden = 0;
  // The row in the bounds' width too: on 64-bit hosts it then needs no sign extension
  // (and no second register) where the span start multiplies by it.
  typename Span::Cursor row = span.first_row(row_first);
  struct {
    typename Bound::Step bound[3];
    typename Span::Steps span;
  } const step = {{left.row_step(), right.row_step(), third.row_step()}, span.row_steps()};
  if constexpr (kAddsFromMemory) {
    keep_in_memory(step);  // x86: each row adds its steps from memory (measured: 7 fewer)
  }
  // Where the fill ignores the row (PackedSpans with an undithered format), the rows are
  // counted down and the count is the loop's only induction variable. Where it needs the
  // row (a dithered store, ChannelSpans' span starts) the count would be a second one
  // (measured on the M4's board firmware: 1 % more).
  constexpr bool kCountDown = Span::kRowUnused;
  T rows_left = T{row_last} - row_first + 1;  // dead unless kCountDown
  for (T iy = row_first; kCountDown ? rows_left != 0 : iy <= row_last; ++iy, --rows_left) {
    // Two bounds of a side: the larger of -u and -v is -min(u, v).
    T l = kThird == ThirdBound::kLeft ? -Bound::lower_of(left, third) : -left.value();
    T h = kThird == ThirdBound::kRight ? Bound::lower_of(right, third) : right.value();
    if constexpr (kClipColumns) {
      l = l > col_first ? l : col_first;
      h = h < col_last ? h : col_last;
    } else {
      static_cast<void>(col_first);
      static_cast<void>(col_last);
    }
    left.next_row(step.bound[0]);
    right.next_row(step.bound[1]);
    if constexpr (kThird != ThirdBound::kNone) {
      third.next_row(step.bound[2]);
    }
    if (l <= h) {
      fragments += static_cast<uint32_t>(h - l + 1);
      span.fill(row, step.span, static_cast<int32_t>(l), static_cast<int32_t>(h), iy, hidden);
    }
    span.next_row(row, step.span);
  }
  counts.fragments += fragments;
  counts.written += fragments - hidden;
}

/// A ThirdBound as a type, to pass it through a generic lambda.
template <ThirdBound K>
struct ThirdKind {
  static constexpr ThirdBound kKind = K;
};

/// The rows of a triangle on the unclamped path, handed span by span to `span`: the edges
/// are classified once (left a > 0, right a < 0, horizontal a = 0, which only narrows the
/// rows; a triangle of positive area has at least one left and one right edge) and walked
/// with `Bound` (ColumnBound<T> or FixedColumnBound). kSplit: rows are split at the middle
/// vertex so every bound stays within its edge's rows (required unless Bound::kAnyRows).
/// kClipColumns: as walk_rows' (false only when the box lies in [col_first, col_last]).
template <int S, bool kSplit, class Bound, class Span, bool kClipColumns = true>
[[gnu::always_inline]] inline void walk_triangle_rows(const TriangleSetup& t, int32_t row_first,
                                                      int32_t row_last, int32_t col_first,
                                                      int32_t col_last, const Span& span,
                                                      RasterStats& counts) {
  static_assert(kSplit || Bound::kAnyRows, "these bounds need the split at the middle vertex");
  using T = decltype(Bound{}.value());
  const int64_t half = int64_t{1} << (S - 1);
  int left[2] = {0, 0};
  int right[2] = {0, 0};
  int lefts = 0;
  int rights = 0;
#pragma GCC unroll 3
  for (int k = 0; k < 3; ++k) {
    const EdgeFunction& e = t.edge[k];
    if (e.a > 0) {
      left[lefts++] = k;
    } else if (e.a < 0) {
      right[rights++] = k;
    } else {
      const int64_t e0 = e.b * ((int64_t{row_first} << S) + half) + e.c - e.bias;
      if (!narrow_rows_to_edge(e0, e.b * (int64_t{1} << S), &row_first, &row_last)) {
        return;  // no covered row
      }
    }
  }
  if (row_first > row_last) {
    return;
  }
  const int64_t first_y = (int64_t{row_first} << S) + half;
  const T lo = static_cast<T>(col_first);
  const T hi = static_cast<T>(col_last);
  // The columns by value: the out-of-line walk then reads them from its closure, not
  // through a pointer to this frame.
  auto rows = [&span, &counts, lo, hi](auto third_kind, Bound& l, Bound& r, Bound& third,
                                       int32_t first, int32_t last) {
    walk_rows<decltype(third_kind)::kKind, kClipColumns>(l, r, third, first, last, lo, hi, span,
                                                         counts);
  };
  Bound side[2];  // the two edges of one side (or one), then the opposite edge
  Bound opposite;
  if (lefts + rights == 2) {  // a horizontal edge narrowed the rows: one left, one right
    side[0].template begin<S>(t.edge[left[0]], first_y, col_first);
    opposite.template begin<S>(t.edge[right[0]], first_y, col_first);
    rows(ThirdKind<ThirdBound::kNone>{}, side[0], opposite, side[0], row_first, row_last);
    return;
  }
  if constexpr (!kSplit) {  // every row takes all three edges
    side[0].template begin<S>(t.edge[left[0]], first_y, col_first);
    opposite.template begin<S>(t.edge[right[0]], first_y, col_first);
    if (lefts == 2) {
      side[1].template begin<S>(t.edge[left[1]], first_y, col_first);
      rows(ThirdKind<ThirdBound::kLeft>{}, side[0], opposite, side[1], row_first, row_last);
    } else {
      side[1].template begin<S>(t.edge[right[1]], first_y, col_first);
      rows(ThirdKind<ThirdBound::kRight>{}, side[0], opposite, side[1], row_first, row_last);
    }
  } else {
    // Two edges on one side meet at the middle vertex m. On rows whose centre is above m
    // only the upper one bounds the span, below m only the lower one: by convexity the
    // other's line lies strictly outside there, where its integer edge value is >= 1 >=
    // bias. The row through m itself, if any, takes both.
    const bool two_left = lefts == 2;
    const int i = two_left ? left[0] : right[0];
    const int j = two_left ? left[1] : right[1];
    const int m = 3 - i - j;
    // Vertex y from v0 and the edges (edge[2] runs v0 -> v1, edge[1] v2 -> v0; a = -dy).
    const int64_t vy[3] = {t.y0, t.y0 - t.edge[2].a, t.y0 + t.edge[1].a};
    const int upper = vy[j] < vy[i] ? i : j;  // edge i joins m and j, edge j joins m and i
    const int lower = upper == i ? j : i;
    side[0].template begin<S>(t.edge[upper], first_y, col_first);
    opposite.template begin<S>(t.edge[two_left ? right[0] : left[0]], first_y, col_first);
    // Rows with centre iy 2^S + 2^(S-1) < y_m: iy <= floor((y_m - 2^(S-1) - 1) / 2^S).
    const int64_t last_above = (vy[m] - half - 1) >> S;  // floor: arithmetic shift
    const int32_t above_end = last_above < row_last ? static_cast<int32_t>(last_above) : row_last;
    Bound& l0 = two_left ? side[0] : opposite;
    Bound& r0 = two_left ? opposite : side[0];
    if (above_end >= row_first) {
      rows(ThirdKind<ThirdBound::kNone>{}, l0, r0, l0, row_first, above_end);
    }
    int32_t below_first = above_end >= row_first ? above_end + 1 : row_first;
    if (below_first <= row_last) {
      const int64_t y = (int64_t{below_first} << S) + half;
      side[1].template begin<S>(t.edge[lower], y, col_first);
      Bound& l1 = two_left ? side[1] : opposite;
      Bound& r1 = two_left ? opposite : side[1];
      if (y == vy[m]) {  // the row through m: both edges of the side
        if (two_left) {
          rows(ThirdKind<ThirdBound::kLeft>{}, l1, r1, side[0], below_first, below_first);
        } else {
          rows(ThirdKind<ThirdBound::kRight>{}, l1, r1, side[0], below_first, below_first);
        }
        ++below_first;
      }
      if (below_first <= row_last) {
        rows(ThirdKind<ThirdBound::kNone>{}, l1, r1, l1, below_first, row_last);
      }
    }
  }
}

/// Two attributes of the unclamped path in one 64-bit word, hi 2^40 + lo 2^k, for 64-bit
/// hosts: the word is affine in the pixel position like each value, so stepping it is
/// exact modulo 2^64, and where both values are in range (hi < 2^24, lo 2^k < 2^40: a
/// covered pixel's biased colour or D16 depth) it holds them side by side. Then one add
/// steps two attributes and the pixel loop needs half the registers.
struct PackedRamp {
  uint64_t c;
  uint64_t ddx;
  uint64_t ddy;
  static PackedRamp pack(const SpanStartRamp& hi, const SpanStartRamp& lo, int lo_shift) {
    auto word = [lo_shift](int64_t h, int64_t l) {
      return (static_cast<uint64_t>(h) << 40) + (static_cast<uint64_t>(l) << lo_shift);
    };
    return PackedRamp{word(hi.c, lo.c), word(hi.ddx, lo.ddx), word(hi.ddy, lo.ddy)};
  }
};

/// The plane starts of band row `band_row` of a valid target (no plane is null, so no test
/// per plane as in RenderTarget::rows_at).
template <class Format, class Depth>
[[gnu::always_inline]] inline PlaneRows valid_rows_at(const RenderTarget<Format, Depth>& target,
                                                      uint32_t band_row) {
  PlaneRows rows{};
#pragma GCC unroll 3
  for (int p = 0; p < Format::kPlanes; ++p) {
    rows.row[p] = target.plane[p] + band_row * target.plane_stride[p];
  }
  return rows;
}

/// Span fill of the unclamped path on 64-bit hosts (D16 or no depth): red and green in one
/// PackedRamp (r 2^40 + g 2^8), blue and depth in the other (b 2^40 + z). A channel is the
/// top byte of its lane: r = word >> 56, g = low half >> 24; z is the low half >> 16.
template <class Format, class Depth, bool kColourRamps>
struct PackedSpans {
  /// fill() uses the row only for the format's store: unused where the store ignores it.
  static constexpr bool kRowUnused = row_invariant<Format>::value;
  const RenderTarget<Format, Depth>& target;
  PackedRamp rg;
  PackedRamp bz;
  /// Row iy's plane and depth rows and both words at column 0 (c + ddy iy), stepped row by
  /// row; a span start adds ddx lo. Every sum is exact modulo 2^64, like the words.
  struct Cursor {
    PlaneRows rows;
    typename Depth::value_type* depth_row;
    uint64_t a;
    uint64_t b;
  };
  /// What next_row adds to a cursor, copied from the target and the ramps, and the words'
  /// steps along a row (walk_rows keeps them in one place, see keep_in_memory: on x86 the
  /// pixel loop then adds its steps from memory, and the two registers they took keep the
  /// row loop's values).
  struct Steps {
    intptr_t plane[Format::kPlanes];
    intptr_t depth;  ///< in bytes: on x86 one add from memory, no scaling
    uint64_t a;
    uint64_t b;
    uint64_t da;  ///< per column
    uint64_t db;
  };
  [[gnu::always_inline]] Cursor first_row(int64_t iy) const {
    const uint32_t band_row = static_cast<uint32_t>(iy - target.band_y0);
    Cursor c;
    c.rows = valid_rows_at(target, band_row);
    c.depth_row = Depth::kEnabled
                      ? target.depth + band_row * static_cast<uint32_t>(target.frame_width)
                      : nullptr;
    c.a = kColourRamps ? rg.c + rg.ddy * static_cast<uint64_t>(iy) : rg.c;
    c.b = bz.c + bz.ddy * static_cast<uint64_t>(iy);
    return c;
  }
  [[gnu::always_inline]] Steps row_steps() const {
    Steps s;  // NOLINT(cppcoreguidelines-pro-type-member-init): every member is set below
#pragma GCC unroll 3
    for (int p = 0; p < Format::kPlanes; ++p) {
      s.plane[p] = static_cast<intptr_t>(target.plane_stride[p]);
    }
    s.depth = static_cast<intptr_t>(sizeof(typename Depth::value_type)) * target.frame_width;
    s.a = rg.ddy;
    s.b = bz.ddy;
    s.da = rg.ddx;
    s.db = bz.ddx;
    return s;
  }
  [[gnu::always_inline]] void next_row(Cursor& c, const Steps& s) const {
#pragma GCC unroll 3
    for (int p = 0; p < Format::kPlanes; ++p) {
      c.rows.row[p] += s.plane[p];
    }
    if constexpr (Depth::kEnabled) {
      c.depth_row = reinterpret_cast<typename Depth::value_type*>(
          reinterpret_cast<uint8_t*>(c.depth_row) + s.depth);
    }
    if constexpr (kColourRamps) {
      c.a += s.a;
    }
    c.b += s.b;
  }
  /// Fills the span [lo, hi] of the cursor's row iy, lo <= hi (walk_rows calls it only for
  /// a span that is not empty: the pixel loops test at their end, not before the first
  /// pixel); adds the pixels it hides to `hidden`.
  [[gnu::always_inline]] void fill(const Cursor& c, const Steps& s, int32_t lo, int32_t hi,
                                   int64_t iy, uint32_t& hidden) const {
    const auto y = static_cast<int32_t>(iy);
    const PlaneRows& rows = c.rows;
    uint64_t a = kColourRamps ? c.a + s.da * static_cast<uint64_t>(lo) : c.a;
    uint64_t b = c.b + s.db * static_cast<uint64_t>(lo);
    if constexpr (Depth::kEnabled) {
      typename Depth::value_type* depth_row = c.depth_row;
      int32_t ix = lo;
      do {
        const uint32_t zi = static_cast<uint32_t>(b) >> 16;
        // Expected to pass, so the written pixel's path falls through (measured: GCC laid
        // it out as the branch target otherwise, one jump more a pixel).
        if (__builtin_expect(zi < depth_row[ix], 1)) {
          depth_row[ix] = static_cast<typename Depth::value_type>(zi);
          Format::store(rows, ix, y, static_cast<uint32_t>(a >> 56), static_cast<uint32_t>(a) >> 24,
                        static_cast<uint32_t>(b >> 56));
        } else {
          ++hidden;  // most pixels of a mesh pass: the count is off their path
        }
        a += s.da;
        b += s.db;
      } while (++ix <= hi);
    } else {
      int32_t ix = lo;
      do {
        Format::store(rows, ix, y, static_cast<uint32_t>(a >> 56), static_cast<uint32_t>(a) >> 24,
                      static_cast<uint32_t>(b >> 56));
        a += s.da;
        b += s.db;
      } while (++ix <= hi);
    }
  }
};

/// Span fill of the unclamped path where a 64-bit add costs two (32-bit cores) or depth
/// does not fit a lane (D24): each channel its own uint32_t ramp, scaled by 2^8 so the
/// channel is the top byte (one shift, no mask), and depth its own DepthInt ramp.
template <class Format, class Depth, bool kColourRamps>
struct ChannelSpans {
  using DepthInt = typename conditional_int<(Depth::kMax <= 0xFFFFu)>::type;
  static constexpr bool kRowUnused = false;  ///< fill() forms each span from its row
  const RenderTarget<Format, Depth>& target;
  uint32_t c[3];  ///< modulo 2^32, as every term of a colour start
  uint32_t ddx[3];
  uint32_t ddy[3];
  DepthInt zc;
  DepthInt zdx;
  DepthInt zdy;
  /// No state per row: each span start is formed from its row and column (on 32-bit cores
  /// two multiply-accumulates a channel; a stepped cursor would carry four more values from
  /// row to row, and this path has not been measured with one).
  struct Cursor {};
  struct Steps {};
  [[gnu::always_inline]] Cursor first_row(int64_t /*iy*/) const { return Cursor{}; }
  [[gnu::always_inline]] Steps row_steps() const { return Steps{}; }
  [[gnu::always_inline]] void next_row(Cursor& /*c*/, const Steps& /*s*/) const {}
  /// Fills row iy's span [lo, hi]; adds the pixels it hides to `hidden`.
  [[gnu::always_inline]] void fill(const Cursor& /*c*/, const Steps& /*s*/, int32_t lo, int32_t hi,
                                   int64_t iy, uint32_t& hidden) const {
    const uint32_t band_row = static_cast<uint32_t>(iy - target.band_y0);
    const auto y = static_cast<int32_t>(iy);
    const PlaneRows rows = valid_rows_at(target, band_row);
    const uint32_t ulo = static_cast<uint32_t>(lo);
    const uint32_t uiy = static_cast<uint32_t>(iy);
    uint32_t r = c[0];
    uint32_t g = c[1];
    uint32_t b = c[2];
    if constexpr (kColourRamps) {
      r += ddx[0] * ulo + ddy[0] * uiy;
      g += ddx[1] * ulo + ddy[1] * uiy;
      b += ddx[2] * ulo + ddy[2] * uiy;
    }
    const uint32_t dr = kColourRamps ? ddx[0] : 0;
    const uint32_t dg = kColourRamps ? ddx[1] : 0;
    const uint32_t db = kColourRamps ? ddx[2] : 0;
    if constexpr (Depth::kEnabled) {
      typename Depth::value_type* depth_row =
          target.depth + band_row * static_cast<uint32_t>(target.frame_width);
      DepthInt z = zc + zdx * static_cast<DepthInt>(ulo) + zdy * static_cast<DepthInt>(uiy);
      const DepthInt dz = zdx;
      for (int32_t ix = lo; ix <= hi; ++ix) {
        const uint32_t zi = static_cast<uint32_t>(z >> 16);
        if (zi < depth_row[ix]) {
          depth_row[ix] = static_cast<typename Depth::value_type>(zi);
          Format::store(rows, ix, y, r >> 24, g >> 24, b >> 24);
        } else {
          ++hidden;  // as in PackedSpans::fill
        }
        z += dz;
        r += dr;
        g += dg;
        b += db;
      }
    } else {
      for (int32_t ix = lo; ix <= hi; ++ix) {
        Format::store(rows, ix, y, r >> 24, g >> 24, b >> 24);
        r += dr;
        g += dg;
        b += db;
      }
    }
  }
};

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
  RasterStats counts;  // fragments and written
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
    using DepthInt = typename ChannelSpans<Format, Depth, kColourRamps>::DepthInt;
    auto u32 = [](int64_t v) { return static_cast<uint32_t>(v); };
    // Colour starts modulo 2^32 from 32-bit products (the ramps' c is then dead code).
    auto colour_c = [&](int c) {
      if constexpr (kColourRamps && S <= 8) {
        return span_start_scaled_low<S>(colour_plane(c), t.x0, t.y0);
      } else {
        return u32(ramp[1 + c].c) << 8;
      }
    };
    const ChannelSpans<Format, Depth, kColourRamps> spans{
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
    } else {
      walk_triangle_rows<S, true, ColumnBound<int32_t>>(t, row_first, row_last, col_first, col_last,
                                                        spans, counts);
    }
  }
  if (stats != nullptr) {
    stats->fragments += counts.fragments;
    stats->written += counts.written;
  }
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
  if constexpr (Shading::kAffineColour) {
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
    if constexpr (Shading::kAffineColour) {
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
  if (stats != nullptr) {
    stats->fragments += fragments;
    stats->written += written;
  }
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
  if (!target.valid()) {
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

}  // namespace detail

/// Draw one triangle of snapped vertices into the target (the frame or one band of it).
/// Cost: setup (8 divides, ~60 multiplies), then per covered row 3 divides and the span
/// start, then per covered pixel one depth test and one format store.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
TriangleResult draw_triangle(const RenderTarget<Format, Depth>& target, const RasterState& state,
                             const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                             RasterStats* stats = nullptr) {
  TriangleSetup setup;  // filled by setup when it returns kDrawn, never read otherwise
  const TriangleResult result =
      detail::setup_for_target<S>(target, state, v0, v1, v2, &setup, stats);
  if (result != TriangleResult::kDrawn) {
    return result;
  }
  detail::scan_affine_triangle<S>(target, state, setup, v0, stats);
  return result;
}

namespace detail {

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
  const TriangleResult result = setup_classified_triangle<S, Depth, kChannelsInRange>(
      v0, v1, v2, area2, target_bounds(target), &setup);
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
  if (state.shade != ShadeModel::kFlat) {
    const GouraudShading<S> shading{setup};
    if (scan_triangle_unclamped<S>(target, state, setup, shading, stats)) {
      return result;
    }
  }
  scan_affine_triangle<S>(target, state, setup, v0, stats);
  return result;
}

}  // namespace detail

/// Per-vertex values of N further varyings (raw integers, |value| < 2^31).
template <int N>
struct VertexVaryings {
  int32_t v[N];
};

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
  const TriangleResult result =
      detail::setup_for_target<S>(target, state, v0, v1, v2, &setup, stats);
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
  detail::VaryingShading<S, N, Shader> shading{setup, planes, shader};
  detail::scan_triangle<S>(target, state, setup, shading, stats);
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
