// Fixed-point numbers with the format in the type: Fixed<int32_t, 16> is Q15.16, a signed
// 32-bit integer holding value * 2^16.
//
// Rounding is defined for every operation that loses bits (and is the same on every target):
//   mul    nearest, ties toward +infinity       (one add and an arithmetic shift)
//   div    nearest, ties away from zero
//   recip  nearest, ties away from zero
//   sqrt   nearest (ties cannot occur for an integer radicand)
//   rsqrt  nearest (ties cannot occur)
// Results that do not fit the destination type saturate to its range; the bounds each caller
// relies on are written where it calls.
#ifndef FXR_FIXED_HPP
#define FXR_FIXED_HPP

#include <stdint.h>

#include "fxr/wide_math.hpp"

namespace fxr {

template <typename Int>
struct FixedLimits;
template <>
struct FixedLimits<int32_t> {
  static constexpr int64_t min = INT32_MIN;
  static constexpr int64_t max = INT32_MAX;
};
template <>
struct FixedLimits<int64_t> {
  static constexpr int64_t min = INT64_MIN;
  static constexpr int64_t max = INT64_MAX;
};

/// Clamp a 64-bit value into the range of Int.
template <typename Int>
constexpr Int saturate_to(int64_t v) {
  return static_cast<Int>(v < FixedLimits<Int>::min   ? FixedLimits<Int>::min
                          : v > FixedLimits<Int>::max ? FixedLimits<Int>::max
                                                      : v);
}

/// v / 2^shift rounded to nearest, ties toward +infinity (floor(v / 2^shift + 1/2)).
/// For shift <= 0 (down to -63) this is an exact left shift, saturated to the int64 range
/// when v * 2^-shift does not fit (callers saturate further to their type). Requires
/// |v| < 2^62 for shift > 0.
constexpr int64_t shift_round(int64_t v, int shift) {
  if (shift <= 0) {
    if (v > (INT64_MAX >> -shift)) {
      return INT64_MAX;
    }
    if (v < (INT64_MIN >> -shift)) {
      return INT64_MIN;
    }
    return static_cast<int64_t>(static_cast<uint64_t>(v) << -shift);
  }
  // Arithmetic right shift of (v + half): floor division by 2^shift (GCC/Clang on every
  // target define >> on negative values as arithmetic; C++20 makes it standard).
  return (v + (int64_t{1} << (shift - 1))) >> shift;
}

/// A fixed-point number: raw integer of type Int holding value * 2^F.
template <typename Int, int F>
class Fixed {
  static_assert(F >= 0 && F < static_cast<int>(sizeof(Int) * 8), "fraction bits out of range");

 public:
  using raw_type = Int;
  static constexpr int kFracBits = F;
  static constexpr Int kOneRaw = static_cast<Int>(Int{1} << F);

  constexpr Fixed() = default;
  static constexpr Fixed from_raw(Int raw) {
    Fixed f;
    f.raw_ = raw;
    return f;
  }
  /// Exact conversion of an integer (saturates when it does not fit).
  static constexpr Fixed from_int(int64_t i) {
    return from_raw(saturate_to<Int>(i > (FixedLimits<Int>::max >> F)   ? FixedLimits<Int>::max
                                     : i < (FixedLimits<Int>::min >> F) ? FixedLimits<Int>::min
                                                                        : i * (int64_t{1} << F)));
  }
  /// The exact ratio num / den rounded to this format (ties away from zero); den == 0
  /// saturates toward the sign of num (0 for 0 / 0).
  static constexpr Fixed from_ratio(int64_t num, int64_t den) {
    return from_raw(saturate_to<Int>(mul_div_round(num, int64_t{1} << F, den)));
  }
  constexpr Int raw() const { return raw_; }

  /// Re-express in another number of fraction bits (rounding as mul: ties toward +inf).
  template <typename Int2, int F2>
  constexpr Fixed<Int2, F2> convert() const {
    return Fixed<Int2, F2>::from_raw(saturate_to<Int2>(shift_round(raw_, F - F2)));
  }

  friend constexpr Fixed operator+(Fixed a, Fixed b) {
    return from_raw(static_cast<Int>(a.raw_ + b.raw_));
  }
  friend constexpr Fixed operator-(Fixed a, Fixed b) {
    return from_raw(static_cast<Int>(a.raw_ - b.raw_));
  }
  friend constexpr Fixed operator-(Fixed a) { return from_raw(static_cast<Int>(-a.raw_)); }
  friend constexpr bool operator==(Fixed a, Fixed b) { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Fixed a, Fixed b) { return a.raw_ != b.raw_; }
  friend constexpr bool operator<(Fixed a, Fixed b) { return a.raw_ < b.raw_; }
  friend constexpr bool operator<=(Fixed a, Fixed b) { return a.raw_ <= b.raw_; }
  friend constexpr bool operator>(Fixed a, Fixed b) { return a.raw_ > b.raw_; }
  friend constexpr bool operator>=(Fixed a, Fixed b) { return a.raw_ >= b.raw_; }

 private:
  Int raw_ = 0;
};

using Q16_16 = Fixed<int32_t, 16>;
using Q1_30 = Fixed<int32_t, 30>;
using Q2_29 = Fixed<int32_t, 29>;

/// a * b in the format of Out. Nearest, ties toward +infinity; saturates.
/// 32-bit operands: the 64-bit product is exact (|a*b| < 2^62).
template <typename Out, typename IA, int FA, typename IB, int FB>
constexpr Out fixed_mul(Fixed<IA, FA> a, Fixed<IB, FB> b) {
  static_assert(sizeof(IA) == 4 && sizeof(IB) == 4, "fixed_mul takes 32-bit operands");
  const int64_t p = int64_t{a.raw()} * int64_t{b.raw()};
  return Out::from_raw(
      saturate_to<typename Out::raw_type>(shift_round(p, FA + FB - Out::kFracBits)));
}

/// a / b in the format of Out. Nearest, ties away from zero; b == 0 saturates toward the
/// sign of a (and gives 0 for 0 / 0), so no input is undefined.
template <typename Out, typename IA, int FA, typename IB, int FB>
constexpr Out fixed_div(Fixed<IA, FA> a, Fixed<IB, FB> b) {
  using R = typename Out::raw_type;
  if (b.raw() == 0) {
    return Out::from_raw(a.raw() == 0  ? R{0}
                         : a.raw() > 0 ? static_cast<R>(FixedLimits<R>::max)
                                       : static_cast<R>(FixedLimits<R>::min));
  }
  // value = (a_raw / 2^FA) / (b_raw / 2^FB) * 2^FO = a_raw * 2^(FO - FA + FB) / b_raw.
  constexpr int shift = Out::kFracBits - FA + FB;
  static_assert(Out::kFracBits - FA + FB >= 0 && Out::kFracBits - FA + FB < 63,
                "fixed_div: output format too coarse for these operands");
  return Out::from_raw(
      saturate_to<R>(mul_div_round(int64_t{a.raw()}, int64_t{1} << shift, int64_t{b.raw()})));
}

/// 1 / a in the format of Out. Nearest, ties away from zero; 1 / 0 saturates to max.
template <typename Out, typename IA, int FA>
constexpr Out fixed_recip(Fixed<IA, FA> a) {
  return fixed_div<Out>(Fixed<int32_t, 0>::from_raw(1), a);
}

/// sqrt(a) in the same format, nearest. Negative input gives 0 (documented clamp).
template <int F>
constexpr Fixed<int32_t, F> fixed_sqrt(Fixed<int32_t, F> a) {
  if (a.raw() <= 0) {
    return Fixed<int32_t, F>::from_raw(0);
  }
  // value^(1/2) * 2^F = sqrt(a_raw * 2^F); a_raw < 2^31 and F < 32 so the radicand < 2^63.
  return Fixed<int32_t, F>::from_raw(
      static_cast<int32_t>(isqrt_round(static_cast<uint64_t>(a.raw()) << F)));
}

/// 1 / sqrt(a) in the format of Out, nearest; a <= 0 saturates to Out's maximum.
/// Exact rounding: r = round(sqrt(N / a_raw)) with N = 2^(2*FO + FA), decided with an exact
/// 128-bit comparison. Requires 2*FO + FA <= 62.
template <typename Out, int FA>
constexpr Out fixed_rsqrt(Fixed<int32_t, FA> a) {
  using R = typename Out::raw_type;
  constexpr int kLogN = 2 * Out::kFracBits + FA;
  static_assert(kLogN <= 62, "fixed_rsqrt: formats too fine");
  if (a.raw() <= 0) {
    return Out::from_raw(static_cast<R>(FixedLimits<R>::max));
  }
  const uint64_t x = static_cast<uint64_t>(a.raw());
  const uint64_t n = uint64_t{1} << kLogN;
  // floor(sqrt(floor(n / x))) == floor(sqrt(n / x)) for real n / x >= 0.
  const uint64_t r = isqrt_floor(n / x);
  // Round up iff n / x > (r + 1/2)^2  <=>  4n > (2r + 1)^2 * x (exact in 128 bits).
  const uint64_t odd = 2 * r + 1;
  const U128 sq = mul_u64_wide(odd, odd);
  const U128 rhs_lo = mul_u64_wide(sq.lo, x);
  const uint64_t rhs_hi = sq.hi * x + rhs_lo.hi;  // sq.hi is tiny: odd < 2^33
  const uint64_t four_n_hi = n >> 62;
  const uint64_t four_n_lo = n << 2;
  const bool round_up = four_n_hi > rhs_hi || (four_n_hi == rhs_hi && four_n_lo > rhs_lo.lo);
  return Out::from_raw(saturate_to<R>(static_cast<int64_t>(round_up ? r + 1 : r)));
}

}  // namespace fxr

#endif  // FXR_FIXED_HPP
