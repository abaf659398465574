// Integer helpers the fixed-point core needs beyond plain 32/64-bit arithmetic.
//
// Everything here is exact or rounds to nearest with the tie rule stated at each function.
// No floating point, no libc. On 64-bit hosts `__int128` carries the wide products; on
// 32-bit targets a portable 64x64->128 multiply and a shift-subtract divide stand in, so the
// result is the same bit pattern everywhere (contract rule 9, determinism). The 64-bit
// divides go through detail::divmod_u64 (wide_divide.hpp): 32/32 hardware steps on
// Cortex-M3/M4/M7 and other 32-bit targets, the plain operators elsewhere.
#ifndef FXR_WIDE_MATH_HPP
#define FXR_WIDE_MATH_HPP

#include <stdint.h>

#include "fxr/wide_divide.hpp"

namespace fxr {

/// Absolute value of a 64-bit integer as unsigned (defined for INT64_MIN too).
constexpr uint64_t abs_u64(int64_t v) {
  return v < 0 ? uint64_t{0} - static_cast<uint64_t>(v) : static_cast<uint64_t>(v);
}

/// Number of significant bits of v (0 for 0). One CLZ instruction on M3 and later.
constexpr int bit_width_u64(uint64_t v) { return v == 0 ? 0 : 64 - __builtin_clzll(v); }

namespace detail {

/// a * b for int32 a and b from four 16 x 16 -> 32-bit products: with a = ah 2^16 + al
/// (ah = a >> 16, arithmetic, in [-2^15, 2^15); al = a & 0xFFFF) and b alike,
/// a b = ah bh 2^32 + (ah bl + al bh) 2^16 + al bl, where |ah bh| <= 2^30, |ah bl| and
/// |al bh| < 2^31 and al bl < 2^32 each fit their 32-bit type. Exact for every a, b.
constexpr int64_t mul_i32_in_parts(int32_t a, int32_t b) {
  const int32_t ah = a >> 16;
  const int32_t bh = b >> 16;
  const uint32_t al = static_cast<uint32_t>(a) & 0xFFFFu;
  const uint32_t bl = static_cast<uint32_t>(b) & 0xFFFFu;
  const int64_t high = ah * bh;
  const int64_t mid = int64_t{ah * static_cast<int32_t>(bl)} + static_cast<int32_t>(al) * bh;
  return high * (int64_t{1} << 32) + mid * (int64_t{1} << 16) + int64_t{al * bl};
}

/// mul_i32_in_parts out of line: inlined at every product it would grow the vertex stage's
/// stack frames past the micro:bit's 6 KB stack (measured), and a call of its own still
/// costs a third of the library routine's.
[[gnu::noinline]] inline int64_t mul_i32_call(int32_t a, int32_t b) {
  return mul_i32_in_parts(a, b);
}

}  // namespace detail

/// a * b, exact in int64, for int32 a and b. ARMv6-M (Cortex-M0/M0+) has no 32 x 32 -> 64
/// multiply: there GCC calls the 64 x 64 library routine (__aeabi_lmul, about 45
/// instructions with its call), and four 16 x 16 products (detail::mul_i32_call) are
/// cheaper; elsewhere it is the plain product (one SMULL, one IMUL).
[[gnu::always_inline]] constexpr int64_t mul_i32(int32_t a, int32_t b) {
#if defined(__ARM_ARCH_6M__)
  return __builtin_is_constant_evaluated() ? detail::mul_i32_in_parts(a, b)
                                           : detail::mul_i32_call(a, b);
#else
  return int64_t{a} * b;
#endif
}
/// No wider operand: a call with an int64_t argument is ambiguous or this one, an error.
int64_t mul_i32(int64_t a, int64_t b) = delete;

/// Unsigned 128-bit value as two 64-bit halves (portable: no __int128 needed).
struct U128 {
  uint64_t hi;
  uint64_t lo;
};

/// Full 64x64 -> 128-bit unsigned product.
constexpr U128 mul_u64_wide(uint64_t a, uint64_t b) {
  const uint64_t a_lo = a & 0xFFFFFFFFu;
  const uint64_t a_hi = a >> 32;
  const uint64_t b_lo = b & 0xFFFFFFFFu;
  const uint64_t b_hi = b >> 32;
  const uint64_t p0 = a_lo * b_lo;
  const uint64_t p1 = a_lo * b_hi;
  const uint64_t p2 = a_hi * b_lo;
  const uint64_t p3 = a_hi * b_hi;
  // Middle column: each term < 2^32, so the sum < 3 * 2^32 and cannot overflow.
  const uint64_t mid = (p0 >> 32) + (p1 & 0xFFFFFFFFu) + (p2 & 0xFFFFFFFFu);
  U128 r{};
  r.lo = (mid << 32) | (p0 & 0xFFFFFFFFu);
  r.hi = p3 + (p1 >> 32) + (p2 >> 32) + (mid >> 32);
  return r;
}

/// Quotient (all 128 bits) and remainder of a 128-bit value by a 64-bit divisor d > 0.
/// Shift-subtract, 128 steps at most; only reached when the operands do not fit the 64-bit
/// fast path. Callers saturate when the quotient's high half is not zero.
constexpr U128 divmod_u128_u64(U128 n, uint64_t d, uint64_t* rem) {
  if (n.hi == 0) {
    *rem = n.lo % d;
    return U128{0, n.lo / d};
  }
  uint64_t q_hi = 0;
  uint64_t q_lo = 0;
  uint64_t r = 0;
  for (int i = 127; i >= 0; --i) {
    const uint64_t bit = i >= 64 ? (n.hi >> (i - 64)) & 1u : (n.lo >> i) & 1u;
    const bool carry = (r >> 63) != 0;
    r = (r << 1) | bit;
    if (carry || r >= d) {
      r -= d;
      if (i >= 64) {
        q_hi |= uint64_t{1} << (i - 64);
      } else {
        q_lo |= uint64_t{1} << i;
      }
    }
  }
  *rem = r;
  return U128{q_hi, q_lo};
}

/// Saturating conversion of a magnitude and sign to int64.
constexpr int64_t saturate_signed(uint64_t magnitude, bool negative) {
  constexpr uint64_t kMax = static_cast<uint64_t>(INT64_MAX);
  if (negative) {
    return magnitude > kMax ? INT64_MIN : -static_cast<int64_t>(magnitude);
  }
  return magnitude > kMax ? INT64_MAX : static_cast<int64_t>(magnitude);
}

/// round(ua * ub / ud) with the given sign, ties away from zero, saturated to int64; ud > 0.
constexpr int64_t mul_div_round_magnitude(uint64_t ua, uint64_t ub, uint64_t ud, bool negative) {
  // Fast path: the product and the rounding addend fit in 63 bits.
  if (bit_width_u64(ua) + bit_width_u64(ub) <= 62) {
    const uint64_t p = ua * ub;
    uint64_t r = 0;
    const uint64_t q = detail::divmod_u64(p, ud, &r);
    // Round half away from zero: up when 2r >= d, compared as r >= d - r (no overflow).
    const uint64_t mag = q + (r >= ud - r ? 1u : 0u);
    return saturate_signed(mag, negative);
  }
  const U128 p = mul_u64_wide(ua, ub);
  uint64_t r = 0;
  const U128 q = divmod_u128_u64(p, ud, &r);
  if (q.hi != 0) {
    return saturate_signed(UINT64_MAX, negative);
  }
  uint64_t mag = q.lo;
  if (r >= ud - r) {
    mag = mag == UINT64_MAX ? mag : mag + 1u;
  }
  return saturate_signed(mag, negative);
}

namespace detail {

/// |n| + floor(d / 2) for d > 0: its floor quotient by d is |n| / d rounded half up, since
/// the remainder r of |n| carries over exactly when r >= d - floor(d / 2) = ceil(d / 2), i.e.
/// 2r >= d. Rounding this way needs no remainder. |n| < 2^62 and d < 2^63: no overflow.
constexpr uint64_t half_up_numerator(int64_t n, uint64_t d) { return abs_u64(n) + (d >> 1); }

/// The magnitude q <= 2^63 with the sign of a negative or non-negative numerator.
constexpr int64_t with_sign_of(uint64_t q, bool negative) {
  return negative ? static_cast<int64_t>(uint64_t{0} - q) : static_cast<int64_t>(q);
}

/// div_round_pos's value (d > 0, |n| < 2^62) from the magnitudes: |n| / d rounded half up,
/// then the sign of n. One divmod_u64_in_parts.
constexpr int64_t div_round_pos_in_parts(int64_t n, int64_t d) {
  const uint64_t ud = static_cast<uint64_t>(d);
  uint64_t r = 0;
  return with_sign_of(divmod_u64_in_parts(half_up_numerator(n, ud), ud, &r), n < 0);
}

/// div_round_half_even's value (d > 0, |n| < 2^63) from the magnitudes: ties to even is
/// symmetric, round(-x) = -round(x), so |n| / d is rounded and the sign of n applied.
constexpr int64_t div_round_half_even_in_parts(int64_t n, int64_t d) {
  const uint64_t ud = static_cast<uint64_t>(d);
  uint64_t r = 0;
  uint64_t q = divmod_u64_in_parts(abs_u64(n), ud, &r);
  if (r > ud - r || (r == ud - r && (q & 1u) != 0)) {
    q += 1;  // r > 0 needs d >= 2, so q <= |n| / 2 < 2^62
  }
  return with_sign_of(q, n < 0);
}

/// div_round_pos_in_parts's value (|n| < 2^62) for the prepared divisor inv.d: one
/// reciprocal step when the quotient fits in 32 bits (quotient_by_invariant).
[[gnu::always_inline]] constexpr int64_t div_round_pos_invariant(int64_t n,
                                                                 const InvariantDivisor& inv) {
  return with_sign_of(quotient_by_invariant(half_up_numerator(n, inv.d), inv), n < 0);
}

/// div_round_pos(num 2^K, sd.inv.d) for |num| < sd.limit (then the rounded quotient is below
/// 2^32): one shift, one add and one reciprocal step, no normalization (ScaledInvariantDivisor).
[[gnu::always_inline]] constexpr int64_t div_round_scaled_in_limit(
    int64_t num, const ScaledInvariantDivisor& sd) {
  const uint64_t mag = abs_u64(num);
  const int t = sd.t;  // 1 <= t <= 31: neither shift below is by 32
  const uint32_t mag_lo = static_cast<uint32_t>(mag);
  const uint32_t mag_hi = static_cast<uint32_t>(mag >> 32);
  // (|num| 2^K + h) << shift < dn 2^32 < 2^64, since |num| < limit.
  const uint64_t u =
      ((uint64_t{(mag_hi << t) | (mag_lo >> (32 - t))} << 32) | (mag_lo << t)) + sd.half_shifted;
  uint32_t rem = 0;
  const uint32_t q = divide_by_invariant_narrow(static_cast<uint32_t>(u >> 32),
                                                static_cast<uint32_t>(u), sd.inv, &rem);
  return with_sign_of(q, num < 0);
}

}  // namespace detail

/// round(a * b / d), ties away from zero, saturated to the int64 range. Exact for every
/// int64 input (the product is formed in 128 bits when it does not fit in 63); d == 0 gives
/// 0 when a * b == 0 and the int64 limit of the product's sign otherwise. Cost: one 64-bit
/// divide on the fast path.
constexpr int64_t mul_div_round(int64_t a, int64_t b, int64_t d) {
  const bool negative = ((a < 0) != (b < 0)) != (d < 0);
  if (d == 0) {
    return a == 0 || b == 0 ? 0 : saturate_signed(UINT64_MAX, (a < 0) != (b < 0));
  }
  return mul_div_round_magnitude(abs_u64(a), abs_u64(b), abs_u64(d), negative);
}

/// round(n / d) for d > 0 and |n| < 2^62, ties away from zero: mul_div_round(n, 1, d) with
/// one divide and no wide product (the hot paths: gradients, normalization).
constexpr int64_t div_round_pos(int64_t n, int64_t d) {
  if (detail::kDivideInParts) {
    return detail::div_round_pos_in_parts(n, d);
  }
  // Half away from zero is floor((|n| + floor(d / 2)) / d), negated for n < 0: with |n| =
  // q d + r, the quotient steps to q + 1 exactly when r + floor(d / 2) >= d, i.e. r >= d / 2
  // for even d and r >= (d + 1) / 2 for odd d. So one truncating divide of n + h (the sign of
  // n on h = floor(d / 2)) and no fix-up; |n + h| < 2^62 + 2^62 does not overflow.
  const int64_t h = d >> 1;
  return (n < 0 ? n - h : n + h) / d;
}

/// round(n / d), ties away from zero, saturated; d == 0 as in mul_div_round.
constexpr int64_t div_round(int64_t n, int64_t d) { return mul_div_round(n, 1, d); }

/// round(n / d) for d > 0, ties to even (the snapping rule). Requires |n| < 2^63.
constexpr int64_t div_round_half_even(int64_t n, int64_t d) {
  if (detail::kDivideInParts) {
    return detail::div_round_half_even_in_parts(n, d);
  }
  int64_t q = n / d;
  int64_t r = n % d;
  if (r < 0) {  // floor division
    q -= 1;
    r += d;
  }
  // Compare r with d - r instead of 2r with d: no overflow.
  if (r > d - r || (r == d - r && (q & 1) != 0)) {
    q += 1;
  }
  return q;
}

namespace detail {

/// floor(sqrt(n)) for a 32-bit n by Newton's iteration in 32-bit arithmetic: from the
/// overestimate x0 = 2^ceil(bits / 2), x_{k+1} = (x_k + n / x_k) / 2 decreases while above
/// the root and stops there (about 5 divides).
constexpr uint32_t isqrt_floor_u32(uint32_t n) {
  if (n < 2) {
    return n;
  }
  uint32_t x = uint32_t{1} << ((32 - __builtin_clz(n) + 1) / 2);  // <= 2^16
  for (;;) {
    // x >= r = floor(sqrt(n)) throughout, so n / x < (r + 1)^2 / r <= r + 3: sum < 2^18.
    const uint32_t y = (x + n / x) / 2;
    if (y >= x) {
      return x;
    }
    x = y;
  }
}

/// floor(sqrt(n)) for every 64-bit n from 32-bit steps: the 32-bit root of the top bits gives
/// an overestimate with relative error below 2^-15, one Newton step with the 64/32 divide
/// brings it to the root or one above, and a 32x32-bit square decides which.
constexpr uint64_t isqrt_floor_in_parts(uint64_t n) {
  if ((n >> 32) == 0) {
    return isqrt_floor_u32(static_cast<uint32_t>(n));
  }
  constexpr uint64_t kMaxRoot = 0xFFFFFFFFu;
  if (n >= kMaxRoot * kMaxRoot) {
    return kMaxRoot;  // then sqrt(n) < 2^32 - 1 below, so the estimate fits in 32 bits
  }
  // top = n >> 2e has 31 or 32 bits, so y = isqrt(top) is in [2^15, 2^16) and
  // y 2^e <= sqrt(n) < (y + 1) 2^e.
  const int e = (bit_width_u64(n) - 31) / 2;  // 1 <= e <= 16
  const uint32_t y = isqrt_floor_u32(static_cast<uint32_t>(n >> (2 * e)));
  uint64_t x0 = (uint64_t{y} + 1) << e;
  x0 = x0 > kMaxRoot ? kMaxRoot : x0;  // still >= sqrt(n)
  // x0 >= sqrt(n) and x0 < 2^32 give n <= x0^2 < x0 2^32: the narrow divide applies.
  uint32_t rest = 0;
  const uint32_t q = divide_u64_by_u32_narrow(n, static_cast<uint32_t>(x0), &rest);
  // Newton from above: x1 >= floor(sqrt(n)), and x1 - sqrt(n) <= (x0 - sqrt(n))^2 / (2 x0)
  // <= 2^(2e) / (2 (y + 1) 2^e) < 1, so x1 is the root or one above; x1 <= x0 < 2^32.
  const uint64_t x1 = (x0 + q) / 2;
  return x1 * x1 > n ? x1 - 1 : x1;
}

}  // namespace detail

/// floor(sqrt(n)), exact for every 64-bit n. Where a 64-bit divide is one instruction
/// (64-bit hosts), Newton's iteration from an overestimate (at most 6 divides, each step
/// decreasing while above the root); where a 32/32 divide is cheap (detail::kDivideInParts),
/// detail::isqrt_floor_in_parts; elsewhere (Cortex-M0+) the bit-by-bit method (32
/// iterations, no divide). All return the same integer.
constexpr uint64_t isqrt_floor_bitwise(uint64_t n);
constexpr uint64_t isqrt_floor(uint64_t n) {
#if UINTPTR_MAX > 0xFFFFFFFFu
  if (n < 2) {
    return n;
  }
  // x0 = 2^s >= sqrt(n), s = ceil(bits / 2); then x_{k+1} = (x_k + n / x_k) / 2 while it
  // shrinks. The first step divides by a power of two, a shift, and always shrinks (n / 2^s
  // < 2^s), so it is taken before the loop.
  const int s = (bit_width_u64(n) + 1) / 2;
  uint64_t x = ((uint64_t{1} << s) + (n >> s)) / 2;
  for (;;) {
    const uint64_t y = (x + n / x) / 2;  // x <= 2^32, so x + n / x < 2^34: no overflow
    if (y >= x) {
      return x;
    }
    x = y;
  }
#else
  return detail::kDivideInParts || detail::kStepsOnArmV6M ? detail::isqrt_floor_in_parts(n)
                                                          : isqrt_floor_bitwise(n);
#endif
}

/// floor(sqrt(n)) bit by bit (the reference method; no divide).
constexpr uint64_t isqrt_floor_bitwise(uint64_t n) {
  uint64_t result = 0;
  uint64_t bit = uint64_t{1} << 62;
  while (bit > n) {
    bit >>= 2;
  }
  while (bit != 0) {
    if (n >= result + bit) {
      n -= result + bit;
      result = (result >> 1) + bit;
    } else {
      result >>= 1;
    }
    bit >>= 2;
  }
  return result;
}

/// round(sqrt(n)), nearest. Ties cannot occur: (k + 1/2)^2 is never an integer.
constexpr uint64_t isqrt_round(uint64_t n) {
  const uint64_t r = isqrt_floor(n);
  // sqrt(n) > r + 1/2  <=>  n > r^2 + r (both sides integers, r^2 + r + 1/4 in between).
  return n - r * r > r ? r + 1 : r;
}

}  // namespace fxr

#endif  // FXR_WIDE_MATH_HPP
