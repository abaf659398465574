// 64-bit division built from 32/32 divides, for 32-bit targets.
//
// Cortex-M3/M4/M7 divide 32 by 32 bits in one UDIV instruction but have no 64-bit divide: a
// plain `uint64_t / uint64_t` there is an out-of-line libgcc call (__aeabi_uldivmod, then the
// generic __udivmoddi4), plus the signed wrapper for int64. Most of the core's 64-bit
// divisions have a divisor below 2^32 (triangle areas of small triangles, vector lengths,
// clip w), and then the quotient follows from inlined 32-bit steps: "long division" in base
// 2^16 with the divisor normalized so that its top bit is set, where each quotient digit is
// estimated from the leading divisor digit and corrected at most twice. A divisor used
// several times (a triangle's area for its eight gradients) is prepared once with its
// reciprocal, after which a division needs only multiplies. Every result is the exact
// quotient and remainder, the same integers `/` and `%` give; only the instruction count
// differs.
//
// The functions exist on every platform (host tests run the 32-bit algorithm directly);
// kDivideInParts says where the core selects them instead of the plain 64-bit operators.
#ifndef FXR_WIDE_DIVIDE_HPP
#define FXR_WIDE_DIVIDE_HPP

#include <stdint.h>

namespace fxr {
namespace detail {

/// True where a 32/32 divide is cheap and a 64-bit divide is a library call: 32-bit targets,
/// except ARMv6-M (Cortex-M0+), which has no divide instruction at all (its 32-bit divides
/// are library calls too), so it keeps the plain operators and its small flash. On 64-bit
/// hosts a 64-bit divide is one instruction.
#if UINTPTR_MAX > 0xFFFFFFFFu || defined(__ARM_ARCH_6M__)
constexpr bool kDivideInParts = false;
#else
constexpr bool kDivideInParts = true;
#endif

/// True where the core forms 64-bit quotients and square roots from 32-bit steps although a
/// 32/32 divide is a library call too: ARMv6-M built for speed. There a 64-bit divide
/// (__aeabi_ldivmod) costs some 400 instructions and the 64-bit bit-by-bit square root some
/// 1,000, against a few 32/32 library divides and 16 x 16-bit products; at -Os
/// (__OPTIMIZE_SIZE__) the plain operators keep the flash small. The integers are the same.
#if defined(__ARM_ARCH_6M__) && !defined(__OPTIMIZE_SIZE__)
constexpr bool kStepsOnArmV6M = true;
#else
constexpr bool kStepsOnArmV6M = false;
#endif

/// a * b for uint32 a and b from four 16 x 16 -> 32-bit products: with a = ah 2^16 + al and
/// b alike, a b = ah bh 2^32 + (ah bl + al bh) 2^16 + al bl, each product below 2^32 and
/// the middle sum below 2^33. Exact for every a, b.
constexpr uint64_t mul_u32_in_parts(uint32_t a, uint32_t b) {
  const uint32_t al = a & 0xFFFFu;
  const uint32_t ah = a >> 16;
  const uint32_t bl = b & 0xFFFFu;
  const uint32_t bh = b >> 16;
  const uint64_t mid = uint64_t{ah * bl} + al * bh;
  return (uint64_t{ah * bh} << 32) + (mid << 16) + al * bl;
}

/// mul_u32_in_parts out of line (as mul_i32_call, wide_math.hpp: the micro:bit's stack).
[[gnu::noinline]] inline uint64_t mul_u32_call(uint32_t a, uint32_t b) {
  return mul_u32_in_parts(a, b);
}

/// a * b, exact in uint64, for uint32 a and b: one UMULL, or on ARMv6-M (no 32 x 32 -> 64
/// multiply, where GCC calls the 64 x 64 library routine) four 16 x 16 products.
[[gnu::always_inline]] constexpr uint64_t mul_u32(uint32_t a, uint32_t b) {
#if defined(__ARM_ARCH_6M__)
  return __builtin_is_constant_evaluated() ? mul_u32_in_parts(a, b) : mul_u32_call(a, b);
#else
  return uint64_t{a} * b;
#endif
}

/// One base-2^16 digit of a normalized long division (dn >= 2^31): the digit q of
/// (partial * 2^16 + next) / dn, where partial < dn and next < 2^16; partial becomes the
/// remainder. The guess from dn's leading digit is never below q and at most 2 above it
/// (dn_hi >= 2^15); the test q * dn_lo > (rhat, next) catches each excess. While rhat < 2^16,
/// both sides of that test fit in 32 bits (q < 2^16 is checked first).
[[gnu::always_inline]] constexpr uint32_t quotient_digit(uint32_t* partial, uint32_t next,
                                                         uint32_t dn) {
  constexpr uint32_t kDigit = uint32_t{1} << 16;
  const uint32_t dn_hi = dn >> 16;
  const uint32_t dn_lo = dn & 0xFFFFu;
  const uint32_t top = *partial;
  uint32_t q = top / dn_hi;
  uint32_t rhat = top - q * dn_hi;
  while (q >= kDigit || q * dn_lo > ((rhat << 16) | next)) {
    --q;
    rhat += dn_hi;
    if (rhat >= kDigit) {
      break;
    }
  }
  // The new partial remainder is < dn, so it fits in 32 bits: the products wrap modulo 2^32
  // but their difference is exact.
  *partial = ((top << 16) | next) - q * dn;
  return q;
}

/// Quotient of the 64-bit n by the 32-bit d, for d > 0 and n >> 32 < d (then the quotient
/// fits in 32 bits); *rem receives n mod d. Two 32/32 divides plus corrections, inlined
/// (about 30 instructions on Cortex-M4).
[[gnu::always_inline]] constexpr uint32_t divide_u64_by_u32_narrow(uint64_t n, uint32_t d,
                                                                   uint32_t* rem) {
  // Normalize: shift d until its top bit is set, n by the same amount. n < d * 2^32, so
  // n << s < (d << s) * 2^32: no bit of n is lost and the top word stays below dn.
  const int s = __builtin_clz(d);
  const uint32_t dn = d << s;
  const uint32_t n_hi = static_cast<uint32_t>(n >> 32);
  const uint32_t n_lo = static_cast<uint32_t>(n);
  // (n_lo >> 1) >> (31 - s) is n_lo >> (32 - s) without a shift by 32 when s = 0.
  uint32_t partial = (n_hi << s) | ((n_lo >> 1) >> (31 - s));
  const uint32_t low = n_lo << s;
  const uint32_t q1 = quotient_digit(&partial, low >> 16, dn);
  const uint32_t q0 = quotient_digit(&partial, low & 0xFFFFu, dn);
  *rem = partial >> s;  // undo the normalization
  return (q1 << 16) | q0;
}

/// n / d and n % d for d > 0, exact for every 64-bit n and d. A divisor below 2^32 takes 32-bit
/// steps (one more 32/32 divide first when the quotient needs more than 32 bits); a wider
/// divisor falls back to the plain 64-bit operators.
[[gnu::always_inline]] constexpr uint64_t divmod_u64_in_parts(uint64_t n, uint64_t d,
                                                              uint64_t* rem) {
  if ((d >> 32) != 0) {
    *rem = n % d;
    return n / d;
  }
  const uint32_t d32 = static_cast<uint32_t>(d);
  const uint32_t n_hi = static_cast<uint32_t>(n >> 32);
  uint64_t q_hi = 0;
  uint64_t low_part = n;
  if (n_hi >= d32) {
    // n = (n_hi * 2^32 + n_lo): divide the high word first; its remainder < d32 then leads
    // the narrow divide of the rest.
    q_hi = n_hi / d32;
    low_part = (static_cast<uint64_t>(n_hi - static_cast<uint32_t>(q_hi) * d32) << 32) |
               static_cast<uint32_t>(n);
  }
  uint32_t r = 0;
  const uint32_t q_lo = divide_u64_by_u32_narrow(low_part, d32, &r);
  *rem = r;
  return (q_hi << 32) | q_lo;
}

/// n / d and n % d for d > 0: divmod_u64_in_parts where kDivideInParts, else `/` and `%`.
[[gnu::always_inline]] constexpr uint64_t divmod_u64(uint64_t n, uint64_t d, uint64_t* rem) {
  if (kDivideInParts) {
    return divmod_u64_in_parts(n, d, rem);
  }
  *rem = n % d;
  return n / d;
}

/// A divisor 0 < d < 2^32 prepared for several divisions by it (division by an invariant
/// integer, Moeller and Granlund 2011): the normalized divisor dn = d << shift (top bit set)
/// and its reciprocal v = floor((2^64 - 1) / dn) - 2^32. Preparing costs one narrow divide;
/// each division then needs one 32x32->64 multiply and two corrections, no divide.
struct InvariantDivisor {
  uint32_t d;
  uint32_t dn;
  uint32_t v;
  int shift;
};

constexpr InvariantDivisor prepare_divisor(uint32_t d) {
  const int shift = __builtin_clz(d);
  const uint32_t dn = d << shift;
  // 2^64 - 1 - 2^32 dn = (2^32 - 1 - dn) 2^32 + (2^32 - 1), and 2^32 - 1 - dn = ~dn < dn.
  uint32_t rest = 0;
  const uint32_t v =
      divide_u64_by_u32_narrow((static_cast<uint64_t>(~dn) << 32) | 0xFFFFFFFFu, dn, &rest);
  return InvariantDivisor{d, dn, v, shift};
}

/// prepare_divisor(1), for callers that need an InvariantDivisor value they will not use.
constexpr InvariantDivisor kInvariantDivisorOne{1, 0x80000000u, 0xFFFFFFFFu, 31};

/// A divisor 0 < d < 2^32 prepared for round(num 2^k / d) with a fixed k in [1, 31] (the
/// gradients' divide: k = S, triangle_setup.hpp). Rounding half up adds h = floor(d / 2) to
/// |num| 2^k (see half_up_numerator), and the normalized numerator (|num| 2^k + h) << shift is
/// |num| << t plus `half_shifted`, t = k + shift: one 64-bit shift by t < 32 instead of the
/// scaling and normalizing shifts. The quotient fits in 32 bits exactly when |num| < `limit`
/// (0 when t >= 32, d < 2^(32-k), so no numerator takes the one-step path then).
struct ScaledInvariantDivisor {
  InvariantDivisor inv;
  uint64_t half_shifted;  ///< floor(d / 2) << shift, < 2^63
  uint64_t limit;         ///< floor((d 2^32 - h - 1) / 2^k) + 1, or 0
  int t;                  ///< k + shift when below 32
};

template <int K>
constexpr ScaledInvariantDivisor prepare_scaled_divisor(uint32_t d) {
  static_assert(K >= 1 && K <= 31, "the scale 2^K must be in [2, 2^31]");
  const InvariantDivisor inv = prepare_divisor(d);
  const uint64_t h = d >> 1;
  const int t = K + inv.shift;
  // |num| 2^K + h < d 2^32 <=> |num| 2^K <= d 2^32 - h - 1 (>= 2^32 - 1 > 0).
  const uint64_t limit = t < 32 ? (((uint64_t{d} << 32) - h - 1) >> K) + 1 : 0;
  return ScaledInvariantDivisor{inv, h << inv.shift, limit, t < 32 ? t : 31};
}

/// (u1 2^32 + u0) / dn for u1 < dn (a 32-bit quotient); *rem receives the remainder. The
/// reciprocal's product gives a candidate quotient that is exact or one too large or small.
[[gnu::always_inline]] constexpr uint32_t divide_by_invariant_narrow(uint32_t u1, uint32_t u0,
                                                                     const InvariantDivisor& inv,
                                                                     uint32_t* rem) {
  // (q1, q0) = v u1 + (u1, u0), taken modulo 2^64 as the method prescribes. v u1 + u0
  // <= (2^32 - 1)^2 + 2^32 - 1 < 2^64 is one multiply-accumulate (UMLAL); u1 then joins the
  // high word, where the sum wraps modulo 2^32.
  const uint64_t p = mul_u32(inv.v, u1) + u0;
  uint32_t q = static_cast<uint32_t>(p >> 32) + u1 + 1u;
  const uint32_t q_low = static_cast<uint32_t>(p);
  uint32_t r = u0 - q * inv.dn;  // modulo 2^32
  if (r > q_low) {
    q -= 1u;
    r += inv.dn;
  }
  if (r >= inv.dn) {  // rare
    q += 1u;
    r -= inv.dn;
  }
  *rem = r;
  return q;
}

/// n / inv.d and n % inv.d for every 64-bit n: the normalized n has up to three words, so
/// one or two reciprocal steps.
[[gnu::always_inline]] constexpr uint64_t divmod_u64_invariant(uint64_t n,
                                                               const InvariantDivisor& inv,
                                                               uint64_t* rem) {
  const int s = inv.shift;
  const uint32_t n_hi = static_cast<uint32_t>(n >> 32);
  const uint32_t n_lo = static_cast<uint32_t>(n);
  // n << s as three words w2 w1 w0 ((x >> 1) >> (31 - s) is x >> (32 - s), also for s = 0);
  // w2 < 2^s <= dn.
  const uint32_t w2 = (n_hi >> 1) >> (31 - s);
  uint32_t w1 = (n_hi << s) | ((n_lo >> 1) >> (31 - s));
  const uint32_t w0 = n_lo << s;
  uint32_t q_hi = 0;
  if (w2 != 0 || w1 >= inv.dn) {
    q_hi = divide_by_invariant_narrow(w2, w1, inv, &w1);
  }
  uint32_t r = 0;
  const uint32_t q_lo = divide_by_invariant_narrow(w1, w0, inv, &r);
  *rem = r >> s;
  return (static_cast<uint64_t>(q_hi) << 32) | q_lo;
}

/// The wide case of quotient_by_invariant (a quotient of 2^32 or more, e.g. a sliver's
/// gradient): rare, so kept out of line.
[[gnu::noinline]] constexpr uint64_t quotient_by_invariant_wide(uint64_t n,
                                                                const InvariantDivisor& inv) {
  uint64_t rem = 0;
  return divmod_u64_invariant(n, inv, &rem);
}

/// n / inv.d for every 64-bit n, without the remainder. When the quotient fits in 32 bits
/// (n >> 32 < d, the common case), n << shift has two words and one reciprocal step gives it
/// (about 20 instructions on Cortex-M4); else quotient_by_invariant_wide.
[[gnu::always_inline]] constexpr uint64_t quotient_by_invariant(uint64_t n,
                                                                const InvariantDivisor& inv) {
  const uint32_t n_hi = static_cast<uint32_t>(n >> 32);
  if (n_hi >= inv.d) {
    return quotient_by_invariant_wide(n, inv);
  }
  const int s = inv.shift;
  const uint32_t n_lo = static_cast<uint32_t>(n);
  // n < d 2^32, so n << s < dn 2^32: its top word u1 < dn, as the step requires.
  // (x >> 1) >> (31 - s) is x >> (32 - s), also for s = 0.
  const uint32_t u1 = (n_hi << s) | ((n_lo >> 1) >> (31 - s));
  uint32_t rem = 0;
  return divide_by_invariant_narrow(u1, n_lo << s, inv, &rem);
}

}  // namespace detail
}  // namespace fxr

#endif  // FXR_WIDE_DIVIDE_HPP
