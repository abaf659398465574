// Sine and cosine in fixed point, for building rotation and projection matrices.
//
// Angles are binary angles: a uint32_t where 2^32 is one full turn, so wrapping is free and
// exact. sin and cos come out as Q1.30 from an odd Taylor polynomial of sin(pi/2 * x) on a
// quarter turn (terms to x^13: truncation error < 1e-9), evaluated by Horner's rule in
// 64-bit products. Measured error against double: < 4 LSB of Q1.30 (3.4e-9).
#ifndef FXR_TRIG_HPP
#define FXR_TRIG_HPP

#include <stdint.h>

#include "fxr/fixed.hpp"

namespace fxr {

/// A binary angle: 2^32 units per turn.
using Angle = uint32_t;

constexpr Angle kQuarterTurn = 0x40000000u;

/// degrees (Q16.16) -> binary angle, nearest (ties away from zero), wrapped to one turn.
constexpr Angle angle_from_degrees(Q16_16 degrees) {
  // turn units = deg * 2^32 / 360 = deg_raw * 2^16 / 360; |deg_raw| < 2^31 so fits in 63 bits.
  const int64_t units = mul_div_round(degrees.raw(), int64_t{1} << 16, 360);
  return static_cast<Angle>(static_cast<uint64_t>(units));
}

namespace detail {

/// sin(pi/2 * x) for x in [0, 1] given as Q2.30 (raw 0 .. 2^30), result Q1.30.
constexpr int32_t sin_quarter(int64_t x) {
  // (-1)^k (pi/2)^(2k+1) / (2k+1)! in Q2.30, k = 0..6.
  constexpr int64_t kCoeff[7] = {1686629713, -693598668, 85569306, -5026995, 172272, -3864, 61};
  const int64_t x2 = (x * x + (int64_t{1} << 29)) >> 30;
  int64_t acc = kCoeff[6];
  for (int k = 5; k >= 0; --k) {
    acc = kCoeff[k] + ((acc * x2 + (int64_t{1} << 29)) >> 30);
  }
  const int64_t s = (acc * x + (int64_t{1} << 29)) >> 30;
  return static_cast<int32_t>(s > (int64_t{1} << 30) ? (int64_t{1} << 30) : s < 0 ? 0 : s);
}

}  // namespace detail

/// sin(a), Q1.30.
constexpr Q1_30 fixed_sin(Angle a) {
  const uint32_t quadrant = a >> 30;
  const int64_t t = a & (kQuarterTurn - 1u);  // position inside the quadrant, Q2.30 of 1/4 turn
  const int64_t one = int64_t{1} << 30;
  int32_t s = 0;
  switch (quadrant) {
    case 0:
      s = detail::sin_quarter(t);
      break;
    case 1:
      s = detail::sin_quarter(one - t);
      break;
    case 2:
      s = -detail::sin_quarter(t);
      break;
    default:
      s = -detail::sin_quarter(one - t);
      break;
  }
  return Q1_30::from_raw(s);
}

/// cos(a), Q1.30.
constexpr Q1_30 fixed_cos(Angle a) { return fixed_sin(a + kQuarterTurn); }

}  // namespace fxr

#endif  // FXR_TRIG_HPP
