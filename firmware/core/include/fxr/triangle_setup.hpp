// Triangle setup: snapped vertices -> exact integer edge functions and attribute planes.
// Kept apart from scan conversion (scan_conversion.hpp); TriangleSetup is the narrow
// struct between them.
//
// Guard band and overflow bounds in the 64-bit profile (S = subpixel bits; the bounds hold
// for 4 <= S <= 8):
//   vertex coordinates      |x|, |y| <= 2^(11+S)            (the guard band [-2048, 2048) px)
//   edge coefficients a, b  |a|, |b| <= 2^(12+S) <= 2^20    (differences of two coordinates)
//   twice the area          |area2|  <= 2 * 2^(24+2S) <= 2^41
//   edge value at a pixel   |E|      <  2^(25+2S) + 2 <= 2^42 for pixel centres in the frame
//                                                         (frame side <= 2048 px)
//   edge step per pixel     |A| = |a| * 2^S < 2^(12+2S) <= 2^28
// so every edge function is exact in int64 with more than 20 bits to spare.
//
// The 32-bit profile (S = 4, profile.hpp) has the guard band [-1024, 1024) px and frames up
// to 1016 px a side:
//   vertex coordinates      -2^14 <= x, y < 2^14
//   edge coefficients a, b  |a|, |b| <= 2^15 - 1
//   edge constant           |c| = |dy xj - dx yj| <= 2 (2^15 - 1) 2^14 < 2^30
//   edge value at a pixel   |E| <= 2^30 for centres 0 <= X, Y < 2^14 of the frame: E is
//                           twice the area of the triangle (edge, centre), three points of
//                           the guard band's square of side 2^15; the sum a X + b Y + c
//                           stays below |a X| + |b Y| + |c| < 2^30 + 2^30 = 2^31 on the way,
//                           with 2^16 to spare for the bias and the one step a bound takes
//                           past its last row (2^S |b| < 2^19)
//   twice the area          |area2| <= 2 (2^15 - 1)^2 < 2^31
// so every edge function, area and edge value the scan evaluates is exact in int32.
//
// Attributes are carried in Q.16 of their output unit (8-bit colour LSB, depth LSB):
//   value       colour <= 2^24, D24 depth <= 2^40
//   gradient    round((d1 * a1 + d2 * a2) * 2^S / area2) per pixel: the numerator < 2^61;
//               the quotient is clamped to +-2^62, which only happens when no two adjacent
//               pixel centres can both be inside (their values differ by at most the range),
//               so the one step the scan takes past a span's last pixel (value < 2^41, plus
//               the gradient) cannot overflow int64.
#ifndef FXR_TRIANGLE_SETUP_HPP
#define FXR_TRIANGLE_SETUP_HPP

#include <stdint.h>

#include "fxr/code_size.hpp"
#include "fxr/depth_buffer.hpp"
#include "fxr/profile.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/wide_math.hpp"

namespace fxr {

constexpr int kDefaultSubpixelBits = kProfile64;
/// The 64-bit profile's guard band; Profile<S>::kGuardBandPx in general.
constexpr int32_t kGuardBandPx = Profile<kProfile64>::kGuardBandPx;
constexpr int kAttributeFracBits = 16;

/// E(X, Y) = a * X + b * Y + c at subpixel position (X, Y); >= 0 inside. `bias` is 0 for a
/// top or left edge and 1 otherwise: a pixel centre is covered when E - bias >= 0 for all
/// three edges (the top-left rule: a centre exactly on an edge belongs to a top or left one).
struct EdgeFunction {
  int64_t a;
  int64_t b;
  int64_t c;
  int64_t bias;
};

/// An affine attribute over the snapped triangle, in Q.16 of its output unit.
struct AttributePlane {
  int64_t at_v0;  ///< value at vertex 0
  int64_t d1;     ///< value(v1) - value(v0)
  int64_t d2;     ///< value(v2) - value(v0)
  int64_t ddx;    ///< change per pixel step in x (rounded, saturated)
  int64_t ddy;    ///< change per pixel step in y (rounded, saturated)
  bool direct;    ///< gradients small enough to evaluate from v0 (see evaluate_attribute)
};

struct TriangleSetup {
  EdgeFunction edge[3];   ///< edge[k] is the edge opposite vertex k (its barycentric weight)
  int64_t area2;          ///< twice the signed area, > 0 after setup orders the vertices
  bool swapped;           ///< setup exchanged vertices 1 and 2 to make area2 positive
  bool z_unclamped;       ///< detail::plane_unclamped(z, Depth::kMax): set by setup
  bool colour_unclamped;  ///< detail::plane_unclamped of r, g and b with 255: set by setup
  int32_t x0;
  int32_t y0;
  int32_t ix_min;  ///< inclusive range of pixel columns whose centres the box contains
  int32_t ix_max;
  int32_t iy_min;  ///< inclusive range of pixel rows
  int32_t iy_max;
  AttributePlane z;
  AttributePlane r;
  AttributePlane g;
  AttributePlane b;
};

namespace detail {

/// floor(n / d) for d > 0 from the magnitudes with divmod_u64_in_parts: -ceil(|n| / d) for
/// n < 0, negated in unsigned arithmetic (the result >= -2^63 even for n = INT64_MIN, d = 1).
inline int64_t floor_div_pos_in_parts(int64_t n, int64_t d) {
  uint64_t r = 0;
  const uint64_t q = divmod_u64_in_parts(abs_u64(n), static_cast<uint64_t>(d), &r);
  return static_cast<int64_t>(n < 0 ? uint64_t{0} - q - (r != 0 ? 1u : 0u) : q);
}

}  // namespace detail

/// floor(n / d) for d > 0, with a 32-bit divide when both fit (hardware on M3/M4/M7), else
/// floor_div_pos_in_parts where a 64-bit divide is a library loop (kDivideInParts).
inline int64_t floor_div_pos(int64_t n, int64_t d) {
  if (n >= -INT32_MAX && n <= INT32_MAX && d <= INT32_MAX) {
    const int32_t n32 = static_cast<int32_t>(n);
    const int32_t d32 = static_cast<int32_t>(d);
    const int32_t q = n32 / d32;
    return q * d32 > n32 ? q - 1 : q;
  }
  if (detail::kDivideInParts) {
    return detail::floor_div_pos_in_parts(n, d);
  }
  const int64_t q = n / d;
  return q * d > n ? q - 1 : q;
}

/// q = floor(n / d) and r = n - q d in [0, d) for d > 0: one divide where a 64-bit divide
/// is an instruction (64-bit hosts), floor_div_pos's divide elsewhere (32-bit or in parts).
inline void floor_divmod_pos(int64_t n, int64_t d, int64_t* q, int64_t* r) {
#if UINTPTR_MAX > 0xFFFFFFFFu
  int64_t quotient = n / d;  // truncates toward zero; the remainder has the sign of n
  int64_t rest = n % d;
  if (rest < 0) {
    --quotient;
    rest += d;
  }
  *q = quotient;
  *r = rest;
#else
  *q = floor_div_pos(n, d);
  *r = n - *q * d;
#endif
}

namespace detail {

/// The edge through (xj, yj) and (xk, yk), inside the guard band: the differences fit in 21
/// bits and each product of c in 40, so the arithmetic is 32-bit but for two 32x32->64
/// multiplies (one each on a 32-bit core, where int64 products take three). kNarrow (the
/// 32-bit profile): c in 32 bits (|c| < 2^30, bounds at the top of the file), no 64-bit
/// product at all.
template <bool kNarrow = false>
[[gnu::always_inline]] inline EdgeFunction make_edge(int32_t xj, int32_t yj, int32_t xk,
                                                     int32_t yk) {
  const int32_t dx = xk - xj;
  const int32_t dy = yk - yj;
  // E(X, Y) = dx * (Y - yj) - dy * (X - xj); > 0 on the interior side for area2 > 0.
  EdgeFunction e{};
  e.a = -dy;
  e.b = dx;
  if constexpr (kNarrow) {
    e.c = dy * xj - dx * yj;
  } else {
    e.c = int64_t{dy} * xj - int64_t{dx} * yj;
  }
  // Top edge: horizontal with the interior below (dx > 0). Left edge: interior to the
  // right, i.e. E grows with X (dy < 0).
  // bias = not top-left, without branches (an edge is set up three times a triangle).
#if UINTPTR_MAX > 0xFFFFFFFFu
  // On 64-bit hosts as one sign: dy 2^32 - dx >= 0 exactly when dy > 0, or dy = 0 and
  // dx <= 0 (|dx| < 2^21 cannot reach 2^32).
  const uint64_t key = static_cast<uint64_t>(int64_t{dy} * (int64_t{1} << 32) - dx);
  e.bias = static_cast<int64_t>(~key >> 63);
#else
  const bool rising = dy > 0;
  const bool flat_leftward = (dy == 0) & (dx <= 0);
  e.bias = static_cast<int64_t>(rising | flat_leftward);
#endif
  return e;
}

/// The edge through (xj, yj) and (xk, yk) in the profile of S subpixel bits.
template <int S>
[[gnu::always_inline]] inline EdgeFunction make_profile_edge(int32_t xj, int32_t yj, int32_t xk,
                                                             int32_t yk) {
  return make_edge<Profile<S>::kNarrow>(xj, yj, xk, yk);
}

/// Whether setup divides a triangle's gradients by a reciprocal of twice its area, prepared
/// once (wide_divide.hpp): where a 64-bit divide is a library loop (kDivideInParts), and in
/// the 32-bit profile on every 32-bit core, ARMv6-M included, where a 64-bit divide is a
/// library call of some 350 instructions and the prepared reciprocal needs two 32-bit
/// divides a triangle and multiplies (twice the area is below 2^31 there, so always
/// prepared; a build without fast paths, FXR_FAST_PATHS=0, keeps the plain divides there,
/// 2.2 KB less code on ARMv6-M). The quotients are exact either way: only the instructions
/// differ.
template <int S>
constexpr bool kPreparedGradients = kDivideInParts || (kFastPaths && Profile<S>::kNarrow &&
                                                       UINTPTR_MAX <= 0xFFFFFFFFu);

/// Twice the triangle's area as the divisor of its attribute gradients. Where
/// kPreparedGradients and area2 < 2^32 (every triangle but the largest), prepared once for
/// the eight gradient divides of a triangle's four planes (ScaledInvariantDivisor, k = S).
struct AreaDivisor {
  int64_t area2;  ///< > 0
  bool prepared;  ///< scaled is valid; else its limit is 0
  ScaledInvariantDivisor scaled;
};

template <int S>
inline AreaDivisor prepare_area_divisor(int64_t area2) {
  // Built field by field: a zero-initialized aggregate costs a memset call at -Os.
  const bool prepared = kPreparedGradients<S> && area2 <= int64_t{0xFFFFFFFF};
  return AreaDivisor{area2, prepared,
                     prepared ? prepare_scaled_divisor<S>(static_cast<uint32_t>(area2))
                              : ScaledInvariantDivisor{kInvariantDivisorOne, 0, 0, 31}};
}

/// mul_div_round(num, 2^S, area2) clamped to +-2^62 for the steep planes make_plane's one
/// divide cannot take (kept out of line: it is rare and large).
template <int S>
[[gnu::noinline]] int64_t steep_gradient(int64_t num, int64_t area2) {
  constexpr int64_t kGradientLimit = int64_t{1} << 62;
  const int64_t g = mul_div_round(num, int64_t{1} << S, area2);
  return g > kGradientLimit ? kGradientLimit : g < -kGradientLimit ? -kGradientLimit : g;
}

/// plane_gradient_in_range's value where the reciprocal's one step does not apply (a gradient
/// of 2^32 or more, a tiny or an unprepared area): kept out of line, it is rare.
template <int S>
[[gnu::noinline]] int64_t gradient_beyond_limit(int64_t num, const AreaDivisor& area) {
  const int64_t n = num * (int64_t{1} << S);
  return area.prepared ? div_round_pos_invariant(n, area.scaled.inv) : div_round_pos(n, area.area2);
}

/// round(num * 2^S / area2) for |num| < 2^(62-S): one divide, whose quotient is then below
/// 2^62 already (area2 >= 1). Where kPreparedGradients, one reciprocal step when the
/// quotient fits in 32 bits (|num| below the prepared limit), else gradient_beyond_limit.
template <int S>
[[gnu::always_inline]] inline int64_t plane_gradient_in_range(int64_t num,
                                                              const AreaDivisor& area) {
  // Tested first: where it is false (hosts, M0+ in the 64-bit profile) the reciprocal path
  // is not emitted.
  if constexpr (kPreparedGradients<S>) {
    return abs_u64(num) < area.scaled.limit ? div_round_scaled_in_limit(num, area.scaled)
                                            : gradient_beyond_limit<S>(num, area);
  }
  return div_round_pos(num * (int64_t{1} << S), area.area2);
}

/// round(num * 2^S / area2): plane_gradient_in_range when |num * 2^S| < 2^62 (every colour
/// and depth plane of a triangle inside the guard band but the steepest), else
/// steep_gradient's exact 128-bit path. Both give mul_div_round's value.
template <int S>
[[gnu::always_inline]] inline int64_t plane_gradient(int64_t num, const AreaDivisor& area) {
  constexpr int64_t kFast = int64_t{1} << (62 - S);
  if (num > -kFast && num < kFast) {
    return plane_gradient_in_range<S>(num, area);
  }
  return steep_gradient<S>(num, area.area2);
}

/// Whether a gradient allows the plane's direct evaluation (its `direct` flag is that of both
/// gradients). Direct evaluation multiplies a gradient by a distance < 2^(12+S) subpixels:
/// with |gradient| < 2^40 the two products stay < 2^60 and their sum < 2^61.
[[gnu::always_inline]] inline bool direct_gradient(int64_t g) {
  // -2^40 < g < 2^40 as one unsigned compare: g + 2^40 - 1 in [0, 2^41 - 1).
  constexpr uint64_t kDirectLimit = uint64_t{1} << 40;
  return static_cast<uint64_t>(g) + (kDirectLimit - 1) < 2 * kDirectLimit - 1;
}

/// The plane's `direct` flag from its gradients (direct_gradient's test of each).
[[gnu::always_inline]] inline bool direct_gradients(int64_t ddx, int64_t ddy) {
  constexpr uint64_t kDirectLimit = uint64_t{1} << 40;
  auto small = [](int64_t g) {
    return static_cast<uint64_t>(g) + (kDirectLimit - 1) < 2 * kDirectLimit - 1;
  };
  const bool ddx_small = small(ddx);
  const bool ddy_small = small(ddy);
  return ddx_small && ddy_small;
}

/// A gradient and direct_gradient's answer for it.
struct PlaneGradient {
  int64_t value;
  bool direct;
};

/// plane_gradient_in_range with direct_gradient's test of its value (where
/// kPreparedGradients). Where the prepared reciprocal's one step gives it, the quotient's magnitude
/// is below 2^32 < 2^40, so the test is known to pass there and only the other paths make it (on
/// the M4, 10 instructions fewer a plane in the 32-bit profile).
template <int S>
[[gnu::always_inline]] inline PlaneGradient plane_gradient_tested(int64_t num,
                                                                  const AreaDivisor& area) {
  if constexpr (kPreparedGradients<S>) {
    if (abs_u64(num) < area.scaled.limit) {
      return PlaneGradient{div_round_scaled_in_limit(num, area.scaled), true};
    }
  }
  const int64_t g = plane_gradient_in_range<S>(num, area);
  return PlaneGradient{g, direct_gradient(g)};
}

/// `kMaxDiff` > 0: a bound on |a1 - a0| and |a2 - a0| known at compile time (0: none). Where
/// 2 kMaxDiff 2^(12+S) <= 2^(62-S) (D16 depth in Q.16 at S = 8), every gradient numerator is
/// below plane_gradient's fast limit (|e.a|, |e.b| < 2^(12+S)) and its test is left out.
template <int S, int64_t kMaxDiff = 0>
[[gnu::always_inline]] inline AttributePlane make_plane(int64_t a0, int64_t a1, int64_t a2,
                                                        const EdgeFunction& e1,
                                                        const EdgeFunction& e2,
                                                        const AreaDivisor& area) {
  constexpr bool kInRange = kMaxDiff > 0 && kMaxDiff <= (int64_t{1} << (49 - 2 * S));
  AttributePlane p;  // every member is set below
  p.at_v0 = a0;
  p.d1 = a1 - a0;
  p.d2 = a2 - a0;
  // Each product < 2^40 * 2^20; the sums < 2^61 (bounds at the top of the file). A gradient
  // beyond +-2^62 (a sliver of tiny area) is clamped there: such a plane has at most one
  // covered pixel per row, and value + gradient must stay inside int64 for the step past it.
  const int64_t num_x = p.d1 * e1.a + p.d2 * e2.a;
  const int64_t num_y = p.d1 * e1.b + p.d2 * e2.b;
  if constexpr (kInRange && kPreparedGradients<S>) {
    const PlaneGradient gx = plane_gradient_tested<S>(num_x, area);
    const PlaneGradient gy = plane_gradient_tested<S>(num_y, area);
    p.ddx = gx.value;
    p.ddy = gy.value;
    p.direct = gx.direct && gy.direct;
  } else {
    p.ddx = kInRange ? plane_gradient_in_range<S>(num_x, area) : plane_gradient<S>(num_x, area);
    p.ddy = kInRange ? plane_gradient_in_range<S>(num_y, area) : plane_gradient<S>(num_y, area);
    p.direct = direct_gradients(p.ddx, p.ddy);
  }
  return p;
}

/// make_plane for values below 2^24 (a colour channel in Q8.16): the differences fit in 25
/// bits and the edge coefficients in 21 (guard band), so the gradient numerators are two
/// 32x32->64 multiply-accumulates, |num| < 2^46 < 2^(62-S): always in range.
template <int S>
[[gnu::always_inline]] inline AttributePlane make_colour_plane(int32_t a0, int32_t a1, int32_t a2,
                                                               const EdgeFunction& e1,
                                                               const EdgeFunction& e2,
                                                               const AreaDivisor& area) {
  const int32_t d1 = a1 - a0;
  const int32_t d2 = a2 - a0;
  const auto e1a = static_cast<int32_t>(e1.a);
  const auto e1b = static_cast<int32_t>(e1.b);
  const auto e2a = static_cast<int32_t>(e2.a);
  const auto e2b = static_cast<int32_t>(e2.b);
  AttributePlane p;  // every member is set below
  p.at_v0 = a0;
  p.d1 = d1;
  p.d2 = d2;
  if constexpr (kPreparedGradients<S>) {
    const PlaneGradient gx = plane_gradient_tested<S>(int64_t{d1} * e1a + int64_t{d2} * e2a, area);
    const PlaneGradient gy = plane_gradient_tested<S>(int64_t{d1} * e1b + int64_t{d2} * e2b, area);
    p.ddx = gx.value;
    p.ddy = gy.value;
    p.direct = gx.direct && gy.direct;
  } else {
    p.ddx = plane_gradient_in_range<S>(int64_t{d1} * e1a + int64_t{d2} * e2a, area);
    p.ddy = plane_gradient_in_range<S>(int64_t{d1} * e1b + int64_t{d2} * e2b, area);
    p.direct = direct_gradients(p.ddx, p.ddy);
  }
  return p;
}

/// Largest Q.16 value at a vertex for which no pixel of the triangle needs clamping to
/// [0, max]: on the direct path a covered centre's value is within 2^12 + 1 units of the
/// exact plane (gradients rounded to 1/2 unit, |X - x0|, |Y - y0| < 2^12 px; see
/// evaluate_attribute), and the exact plane lies between the vertex values; so values in
/// [0, (max + 1/2) * 2^16 - 2^12 - 2) round without clamping (and 0 - 2^12 - 1 > -2^15).
constexpr int64_t unclamped_vertex_limit(uint32_t max) {
  return ((int64_t{max} << 16) + (int64_t{1} << 15)) - (int64_t{1} << 12) - 2;
}

inline bool plane_unclamped(const AttributePlane& p, uint32_t max) {
  const int64_t a1 = p.at_v0 + p.d1;
  const int64_t a2 = p.at_v0 + p.d2;
  // 0 <= v < limit as one unsigned compare (a negative v wraps above the limit).
  const uint64_t limit = static_cast<uint64_t>(unclamped_vertex_limit(max));
  return p.direct & (static_cast<uint64_t>(p.at_v0) < limit) & (static_cast<uint64_t>(a1) < limit) &
         (static_cast<uint64_t>(a2) < limit);
}

}  // namespace detail

/// True when the snapped vertex v lies in the profile's guard band: -limit <= x, y < limit
/// for limit = Profile<S>::kGuardBandPx 2^S subpixels, as one unsigned compare each (x + limit in
/// [0, 2 limit)). Setup refuses a triangle with a vertex outside it (kOutsideGuardBand: it
/// must be clipped), so a caller that has tested its vertices may skip setup's test
/// (classify_in_guard_band, setup_classified_triangle).
template <int S>
inline bool inside_guard_band(const RasterVertex& v) {
  constexpr uint32_t limit = static_cast<uint32_t>(Profile<S>::kGuardBandPx) << S;
  return static_cast<uint32_t>(v.x) + limit < 2 * limit &&
         static_cast<uint32_t>(v.y) + limit < 2 * limit;
}

/// Value of an attribute at the pixel centre (X, Y) (subpixels), Q.16. `w1`, `w2` are the
/// unbiased edge values edge[1], edge[2] there (the barycentric weights times area2).
/// Error against the exact plane: below 2^-4 LSB (gradients rounded to 2^-17 LSB over at
/// most 2^12 px in each axis), or 1 ulp on the exact path for very steep planes.
template <int S>
inline int64_t evaluate_attribute(const AttributePlane& p, const TriangleSetup& t, int64_t X,
                                  int64_t Y, int64_t w1, int64_t w2) {
  if (p.direct) {
    return p.at_v0 + shift_round(p.ddx * (X - t.x0) + p.ddy * (Y - t.y0), S);
  }
  return p.at_v0 + mul_div_round(p.d1, w1, t.area2) + mul_div_round(p.d2, w2, t.area2);
}

/// The pixel rows and columns a draw may touch (a band's rows, the frame's columns).
struct TargetBounds {
  int32_t col_first;
  int32_t col_last;
  int32_t row_first;
  int32_t row_last;
};

/// classify_triangle for vertices known to lie inside the guard band (the mesh loop checks
/// each vertex once, ShadedVertex::in_guard_band): twice the signed area and the facing.
template <int S>
[[gnu::always_inline]] inline TriangleResult classify_in_guard_band(const RasterVertex& v0,
                                                                    const RasterVertex& v1,
                                                                    const RasterVertex& v2,
                                                                    CullMode cull, int64_t* area2) {
  static_assert(S >= 4 && S <= 8, "subpixel bits must be 4..8");
  // Inside the guard band the differences fit in 21 bits: 32-bit, with 32x32->64 products;
  // in the 32-bit profile in 16 bits, and twice the area in int32.
  int64_t a = 0;
  if constexpr (Profile<S>::kNarrow) {
    a = (v1.x - v0.x) * (v2.y - v0.y) - (v2.x - v0.x) * (v1.y - v0.y);
  } else {
    a = int64_t{v1.x - v0.x} * (v2.y - v0.y) - int64_t{v2.x - v0.x} * (v1.y - v0.y);
  }
  if (a == 0) {
    return TriangleResult::kDegenerate;
  }
  // area2 > 0: clockwise on the screen (y down).
  if ((cull == CullMode::kCw && a > 0) || (cull == CullMode::kCcw && a < 0)) {
    return TriangleResult::kCulled;
  }
  *area2 = a;
  return TriangleResult::kDrawn;
}

/// The first part of setup_triangle: the guard band, twice the signed area and the facing.
/// Returns kDrawn, with the area in *area2, when the triangle goes on to
/// setup_classified_triangle; otherwise the reason it is refused.
template <int S>
[[gnu::always_inline]] inline TriangleResult classify_triangle(const RasterVertex& v0,
                                                               const RasterVertex& v1,
                                                               const RasterVertex& v2,
                                                               CullMode cull, int64_t* area2) {
  if (!inside_guard_band<S>(v0) || !inside_guard_band<S>(v1) || !inside_guard_band<S>(v2)) {
    return TriangleResult::kOutsideGuardBand;
  }
  return classify_in_guard_band<S>(v0, v1, v2, cull, area2);
}

/// The rest of setup_triangle, for vertices classify_triangle passed with this `area2`
/// (a caller that has classified the triangle itself, such as the mesh loop, skips the
/// repeated checks). Returns kDrawn when `out` is ready to scan, else kOutsideTarget.
/// kChannelsInRange: the caller guarantees every channel of the three vertices is at most
/// kChannelFull, as the mesh pipeline's lit colours are; the colour planes' vertex values
/// then lie below the unclamped limit, so only their gradients are tested (the same flag).
template <int S, class Depth, bool kChannelsInRange = false>
[[gnu::always_inline]] inline TriangleResult setup_classified_triangle(
    const RasterVertex& in0, const RasterVertex& in1, const RasterVertex& in2, int64_t area2,
    const TargetBounds& bounds, TriangleSetup* out) {
  static_assert(S >= 4 && S <= 8, "subpixel bits must be 4..8");
  // Order the vertices so area2 > 0; v0 stays first (it is the flat-shading vertex).
  const RasterVertex& v0 = in0;
  const RasterVertex& v1 = area2 > 0 ? in1 : in2;
  const RasterVertex& v2 = area2 > 0 ? in2 : in1;
  TriangleSetup& t = *out;
  t.area2 = area2 > 0 ? area2 : -area2;
  t.swapped = area2 < 0;
  t.x0 = v0.x;
  t.y0 = v0.y;
  // Pixel i's centre is X = i * 2^S + 2^(S-1): columns with a centre in [xmin, xmax].
  const int32_t half = 1 << (S - 1);
  const int32_t xmin = v0.x < v1.x ? (v0.x < v2.x ? v0.x : v2.x) : (v1.x < v2.x ? v1.x : v2.x);
  const int32_t xmax = v0.x > v1.x ? (v0.x > v2.x ? v0.x : v2.x) : (v1.x > v2.x ? v1.x : v2.x);
  const int32_t ymin = v0.y < v1.y ? (v0.y < v2.y ? v0.y : v2.y) : (v1.y < v2.y ? v1.y : v2.y);
  const int32_t ymax = v0.y > v1.y ? (v0.y > v2.y ? v0.y : v2.y) : (v1.y > v2.y ? v1.y : v2.y);
  // floor(n / 2^S) is the arithmetic shift; inside the guard band n < 2^(12+S) fits int32.
  const int32_t one = 1 << S;
  t.ix_min = (xmin - half + one - 1) >> S;
  t.ix_max = (xmax - half) >> S;
  t.iy_min = (ymin - half + one - 1) >> S;
  t.iy_max = (ymax - half) >> S;
  if (t.ix_max < bounds.col_first || t.ix_min > bounds.col_last || t.iy_max < bounds.row_first ||
      t.iy_min > bounds.row_last || t.ix_min > t.ix_max || t.iy_min > t.iy_max) {
    return TriangleResult::kOutsideTarget;
  }
  t.edge[0] = detail::make_profile_edge<S>(v1.x, v1.y, v2.x, v2.y);
  t.edge[1] = detail::make_profile_edge<S>(v2.x, v2.y, v0.x, v0.y);
  t.edge[2] = detail::make_profile_edge<S>(v0.x, v0.y, v1.x, v1.y);

  // Depth in Q.16 of depth LSB: round(z * kMax * 2^16); z_raw <= 2^30, kMax < 2^24.
  auto depth_q16 = [](WindowDepth z) -> int64_t {
    const int64_t raw = z.raw() < 0 ? 0 : z.raw() > (1 << 30) ? (1 << 30) : z.raw();
    return (raw * int64_t{Depth::kMax} + (int64_t{1} << 13)) >> 14;
  };
  const EdgeFunction& e1 = t.edge[1];
  const EdgeFunction& e2 = t.edge[2];
  const detail::AreaDivisor area = detail::prepare_area_divisor<S>(t.area2);
  // depth_q16 lies in [0, kMax 2^16], and so do the differences' magnitudes.
  t.z = detail::make_plane<S, (int64_t{Depth::kMax} << 16)>(depth_q16(v0.z), depth_q16(v1.z),
                                                            depth_q16(v2.z), e1, e2, area);
  // Colour Q8.8 -> Q8.16 (< 2^24).
  t.r = detail::make_colour_plane<S>(int32_t{v0.r} << 8, int32_t{v1.r} << 8, int32_t{v2.r} << 8, e1,
                                     e2, area);
  t.g = detail::make_colour_plane<S>(int32_t{v0.g} << 8, int32_t{v1.g} << 8, int32_t{v2.g} << 8, e1,
                                     e2, area);
  t.b = detail::make_colour_plane<S>(int32_t{v0.b} << 8, int32_t{v1.b} << 8, int32_t{v2.b} << 8, e1,
                                     e2, area);
  // The unclamped loop's test, made here while the planes are at hand (each channel's result
  // in a local, so the three combine without branches).
  t.z_unclamped = detail::plane_unclamped(t.z, Depth::kMax);
  if constexpr (kChannelsInRange) {
    // Each vertex value is in [0, kChannelFull 2^8]: plane_unclamped's range tests hold.
    static_assert((int64_t{kChannelFull} << 8) < detail::unclamped_vertex_limit(255),
                  "a full channel must need no clamping");
    t.colour_unclamped = t.r.direct & t.g.direct & t.b.direct;
  } else {
    const bool r_unclamped = detail::plane_unclamped(t.r, 255);
    const bool g_unclamped = detail::plane_unclamped(t.g, 255);
    const bool b_unclamped = detail::plane_unclamped(t.b, 255);
    t.colour_unclamped = r_unclamped & g_unclamped & b_unclamped;
  }
  return TriangleResult::kDrawn;
}

/// Set up a triangle on snapped vertices. Returns kDrawn when `out` is ready to scan.
/// Culled, degenerate and off-target triangles return early, before the edge functions
/// and attribute planes are built. Cost: a handful of 64-bit multiplies and 8 divides.
template <int S, class Depth>
TriangleResult setup_triangle(const RasterVertex& v0, const RasterVertex& v1,
                              const RasterVertex& v2, CullMode cull, const TargetBounds& bounds,
                              TriangleSetup* out) {
  int64_t area2 = 0;
  const TriangleResult result = classify_triangle<S>(v0, v1, v2, cull, &area2);
  if (result != TriangleResult::kDrawn) {
    return result;
  }
  return setup_classified_triangle<S, Depth>(v0, v1, v2, area2, bounds, out);
}

/// The plane of a further attribute over a set-up triangle, from its values at the caller's
/// vertices 0, 1, 2 (setup's reordering is applied here). Values must satisfy |a| <= 2^40.
template <int S>
inline AttributePlane make_attribute_plane(const TriangleSetup& t, int64_t a0, int64_t a1,
                                           int64_t a2) {
  return detail::make_plane<S>(a0, t.swapped ? a2 : a1, t.swapped ? a1 : a2, t.edge[1], t.edge[2],
                               detail::prepare_area_divisor<S>(t.area2));
}

}  // namespace fxr

#endif  // FXR_TRIANGLE_SETUP_HPP
