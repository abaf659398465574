// A small signed 128-bit integer for the reference rasterizer's exact attribute values.
//
// `__int128` does not exist on every host the tools build for (armhf has none), so the
// reference carries the few operations it needs: +, -, a 64 x 64 -> 128 product, a left
// shift, comparisons, conversion to double, and a floor division by a positive 64-bit
// divisor whose quotient fits in 63 bits (estimated in double, then corrected exactly).
#ifndef FXR_REFERENCE_WIDE_INT_HPP
#define FXR_REFERENCE_WIDE_INT_HPP

#include <cmath>
#include <cstdint>

namespace fxr::reference::detail {

struct I128 {
  uint64_t lo = 0;
  uint64_t hi = 0;  ///< two's complement: the value is (int64)hi * 2^64 + lo
};

inline I128 i128(int64_t v) {
  return I128{static_cast<uint64_t>(v), v < 0 ? ~uint64_t{0} : uint64_t{0}};
}

inline bool is_negative(const I128& a) { return (a.hi >> 63) != 0; }

inline I128 operator+(const I128& a, const I128& b) {
  I128 r;
  r.lo = a.lo + b.lo;
  r.hi = a.hi + b.hi + (r.lo < a.lo ? 1u : 0u);
  return r;
}

inline I128 operator-(const I128& a) {
  I128 r;
  r.lo = ~a.lo + 1u;
  r.hi = ~a.hi + (r.lo == 0 ? 1u : 0u);
  return r;
}

inline I128 operator-(const I128& a, const I128& b) { return a + (-b); }

inline bool operator<(const I128& a, const I128& b) {
  const int64_t ah = static_cast<int64_t>(a.hi);
  const int64_t bh = static_cast<int64_t>(b.hi);
  return ah < bh || (ah == bh && a.lo < b.lo);
}

inline bool operator==(const I128& a, const I128& b) { return a.lo == b.lo && a.hi == b.hi; }

/// The exact product of two 64-bit integers.
inline I128 mul(int64_t a, int64_t b) {
  const bool negative = (a < 0) != (b < 0);
  const uint64_t ua = a < 0 ? uint64_t{0} - static_cast<uint64_t>(a) : static_cast<uint64_t>(a);
  const uint64_t ub = b < 0 ? uint64_t{0} - static_cast<uint64_t>(b) : static_cast<uint64_t>(b);
  const uint64_t a0 = ua & 0xFFFFFFFFu;
  const uint64_t a1 = ua >> 32;
  const uint64_t b0 = ub & 0xFFFFFFFFu;
  const uint64_t b1 = ub >> 32;
  const uint64_t p00 = a0 * b0;
  const uint64_t p01 = a0 * b1;
  const uint64_t p10 = a1 * b0;
  const uint64_t p11 = a1 * b1;
  const uint64_t mid = (p00 >> 32) + (p01 & 0xFFFFFFFFu) + (p10 & 0xFFFFFFFFu);
  I128 r;
  r.lo = (mid << 32) | (p00 & 0xFFFFFFFFu);
  r.hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
  return negative ? -r : r;
}

/// a * 2^k for 0 <= k < 64 (the caller keeps the result in range).
inline I128 shl(const I128& a, int k) {
  if (k == 0) {
    return a;
  }
  return I128{a.lo << k, (a.hi << k) | (a.lo >> (64 - k))};
}

inline double to_double(const I128& a) {
  return static_cast<double>(static_cast<int64_t>(a.hi)) * 18446744073709551616.0 +
         static_cast<double>(a.lo);
}

/// floor(n / d) for d > 0 when the quotient fits in 63 bits.
inline int64_t floor_div(const I128& n, int64_t d) {
  const double dd = static_cast<double>(d);
  auto estimate = [dd](const I128& v) {
    const double q = std::floor(to_double(v) / dd);
    constexpr double kLimit = 4611686018427387904.0;  // 2^62
    return static_cast<int64_t>(q > kLimit ? kLimit : q < -kLimit ? -kLimit : q);
  };
  int64_t q = estimate(n);
  I128 r = n - mul(q, d);
  for (int refine = 0; refine < 3; ++refine) {  // each step gains ~50 bits
    const int64_t q2 = estimate(r);
    q += q2;
    r = r - mul(q2, d);
  }
  const I128 dw = i128(d);
  while (is_negative(r)) {
    --q;
    r = r + dw;
  }
  while (!(r < dw)) {
    ++q;
    r = r - dw;
  }
  return q;
}

/// floor(v / 2^k) for 0 <= k < 63.
inline int64_t floor_shift(int64_t v, int k) {
  const int64_t one = int64_t{1} << k;
  return v >= 0 ? v / one : -((-v + one - 1) / one);
}

/// n / (d * 2^k) rounded to nearest, ties toward +infinity, for d > 0, 0 <= k <= 32:
/// floor((2n + d 2^k) / (2 d 2^k)) = floor(floor((2n + d 2^k) / d) / 2^(k+1)).
inline int64_t round_div(const I128& n, int64_t d, int k) {
  const I128 num = shl(n, 1) + shl(i128(d), k);
  return floor_shift(floor_div(num, d), k + 1);
}

}  // namespace fxr::reference::detail

#endif  // FXR_REFERENCE_WIDE_INT_HPP
