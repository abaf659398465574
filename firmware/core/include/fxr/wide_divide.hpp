// 64-bit division built from 32/32 divides, for 32-bit targets.
//
// Cortex-M3/M4/M7 divide 32 by 32 bits in one UDIV instruction but have no 64-bit divide: a
// plain `uint64_t / uint64_t` there is a libgcc call that loops over the quotient bits. Most
// of the core's 64-bit divisions have a divisor below 2^32 (triangle areas of small
// triangles, vector lengths, clip w), and then the quotient follows from 32-bit steps:
// "long division" in base 2^16 with the divisor normalized so that its top bit is set, where
// each quotient digit is estimated from the leading divisor digit and corrected at most
// twice. Every result is the exact quotient and remainder, the same integers `/` and `%`
// give; only the instruction count differs.
//
// The functions exist on every platform (host tests run the 32-bit algorithm directly);
// kDivideInParts says where the core selects them instead of the plain 64-bit operators.
#ifndef FXR_WIDE_DIVIDE_HPP
#define FXR_WIDE_DIVIDE_HPP

#include <stdint.h>

namespace fxr {
namespace detail {

/// True where a 32/32 divide is cheap and a 64-bit divide is a library loop: 32-bit targets,
/// except ARMv6-M (Cortex-M0+), which has no divide instruction at all, so the two 32-bit
/// library divides of one step would not beat the single 64-bit library call. On 64-bit
/// hosts a 64-bit divide is one instruction.
#if UINTPTR_MAX > 0xFFFFFFFFu || defined(__ARM_ARCH_6M__)
constexpr bool kDivideInParts = false;
#else
constexpr bool kDivideInParts = true;
#endif

/// Quotient of the 64-bit n by the 32-bit d, for d > 0 and n >> 32 < d (then the quotient
/// fits in 32 bits); *rem receives n mod d. Two 32/32 divides plus corrections.
constexpr uint32_t divide_u64_by_u32_narrow(uint64_t n, uint32_t d, uint32_t* rem) {
  constexpr uint32_t kDigit = uint32_t{1} << 16;  // the base of the quotient digits
  // Normalize: shift d until its top bit is set, n by the same amount. n < d * 2^32, so
  // n << s < (d << s) * 2^32 <= 2^64: no bit of n is lost.
  const int s = __builtin_clz(d);
  const uint32_t dn = d << s;
  const uint64_t nn = n << s;
  const uint32_t dn_hi = dn >> 16;  // >= 2^15 after normalization
  const uint32_t dn_lo = dn & 0xFFFFu;
  const uint32_t n_hi = static_cast<uint32_t>(nn >> 32);  // < dn
  const uint32_t n_lo = static_cast<uint32_t>(nn);
  const uint32_t n_lo_hi = n_lo >> 16;
  const uint32_t n_lo_lo = n_lo & 0xFFFFu;

  // Each digit: estimate q from the top 32 bits of the partial remainder and dn's leading
  // digit. The estimate is never below the true digit and exceeds it by at most 2 (dn_hi >=
  // 2^15); the test q * dn_lo > (rhat, next digit) catches each excess. While rhat < 2^16,
  // both sides of that test fit in 32 bits (q < 2^16 is checked first).
  auto digit = [dn, dn_hi, dn_lo](uint32_t top, uint32_t next) {
    uint32_t q = top / dn_hi;
    uint32_t rhat = top - q * dn_hi;
    while (q >= kDigit || q * dn_lo > ((rhat << 16) | next)) {
      --q;
      rhat += dn_hi;
      if (rhat >= kDigit) {
        break;
      }
    }
    // The partial remainder (top, next) - q * dn is < dn, so it fits in 32 bits; the
    // products wrap modulo 2^32 but their difference is exact.
    const uint32_t r = ((top << 16) | next) - q * dn;
    return (static_cast<uint64_t>(q) << 32) | r;
  };
  const uint64_t first = digit(n_hi, n_lo_hi);
  const uint32_t q1 = static_cast<uint32_t>(first >> 32);
  const uint64_t second = digit(static_cast<uint32_t>(first), n_lo_lo);
  const uint32_t q0 = static_cast<uint32_t>(second >> 32);
  *rem = static_cast<uint32_t>(second) >> s;  // undo the normalization
  return (q1 << 16) | q0;
}

/// n / d and n % d for d > 0, exact for every 64-bit n and d. A divisor below 2^32 takes 32-bit
/// steps (one more 32/32 divide first when the quotient needs more than 32 bits); a wider
/// divisor falls back to the plain 64-bit operators.
constexpr uint64_t divmod_u64_in_parts(uint64_t n, uint64_t d, uint64_t* rem) {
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
constexpr uint64_t divmod_u64(uint64_t n, uint64_t d, uint64_t* rem) {
  if (kDivideInParts) {
    return divmod_u64_in_parts(n, d, rem);
  }
  *rem = n % d;
  return n / d;
}

}  // namespace detail
}  // namespace fxr

#endif  // FXR_WIDE_DIVIDE_HPP
