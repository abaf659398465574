// Exact integer references for the core's fixed-point tests.
//
// The core rounds 128-bit intermediate results; checking that needs wider exact arithmetic
// than int64. `__int128` is not available on every target the suites run on (armhf has
// none), so the tests carry their own small signed 256-bit integer, `Wide`, with only the
// operations a reference needs: +, -, *, comparisons, shifts and decimal printing. No
// division: every rounding reference *verifies* a result instead of computing it (a
// quotient q of num / den is right when 2 * |num - q * den| <= |den|, plus the tie rule),
// so the reference shares no algorithm with the code under test.
#ifndef FXR_TESTS_CORE_EXACT_REFERENCE_HPP
#define FXR_TESTS_CORE_EXACT_REFERENCE_HPP

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <sstream>
#include <string>

namespace fxr_test {

/// Signed 256-bit two's-complement integer (eight 32-bit limbs, least significant first).
/// Every value a test forms stays far below 2^254, so nothing here overflows.
class Wide {
 public:
  static constexpr int kLimbs = 8;

  constexpr Wide() = default;
  // Implicit from int64 on purpose: references read like the formulas they check.
  constexpr Wide(int64_t v) {  // NOLINT(google-explicit-constructor)
    const uint64_t u = static_cast<uint64_t>(v);
    limb_[0] = static_cast<uint32_t>(u);
    limb_[1] = static_cast<uint32_t>(u >> 32);
    const uint32_t ext = v < 0 ? 0xFFFFFFFFu : 0u;
    for (int i = 2; i < kLimbs; ++i) {
      limb_[i] = ext;
    }
  }
  static constexpr Wide from_u64(uint64_t v) {
    Wide w;
    w.limb_[0] = static_cast<uint32_t>(v);
    w.limb_[1] = static_cast<uint32_t>(v >> 32);
    return w;
  }
  /// 2^k for 0 <= k < 255.
  static Wide pow2(int k) {
    Wide w;
    w.limb_[k / 32] = 1u << (k % 32);
    return w;
  }
  /// The value hi * 2^64 + lo (both unsigned).
  static Wide from_u128(uint64_t hi, uint64_t lo) { return from_u64(hi).shl(64) + from_u64(lo); }

  bool negative() const { return (limb_[kLimbs - 1] >> 31) != 0; }
  bool odd() const { return (limb_[0] & 1u) != 0; }
  bool is_zero() const {
    for (uint32_t l : limb_) {
      if (l != 0) {
        return false;
      }
    }
    return true;
  }

  friend Wide operator+(const Wide& a, const Wide& b) {
    Wide r;
    uint64_t carry = 0;
    for (int i = 0; i < kLimbs; ++i) {
      const uint64_t s = uint64_t{a.limb_[i]} + b.limb_[i] + carry;
      r.limb_[i] = static_cast<uint32_t>(s);
      carry = s >> 32;
    }
    return r;
  }
  friend Wide operator-(const Wide& a) {
    Wide r;
    for (int i = 0; i < kLimbs; ++i) {
      r.limb_[i] = ~a.limb_[i];
    }
    return r + Wide(1);
  }
  friend Wide operator-(const Wide& a, const Wide& b) { return a + (-b); }
  /// Product modulo 2^256 (exact for the magnitudes the tests use; two's complement makes
  /// the unsigned schoolbook product right for signed operands).
  friend Wide operator*(const Wide& a, const Wide& b) {
    std::array<uint64_t, kLimbs> acc{};  // column sums of 32-bit halves, no overflow
    for (int i = 0; i < kLimbs; ++i) {
      for (int j = 0; i + j < kLimbs; ++j) {
        const uint64_t p = uint64_t{a.limb_[i]} * b.limb_[j];
        acc[i + j] += p & 0xFFFFFFFFu;
        if (i + j + 1 < kLimbs) {
          acc[i + j + 1] += p >> 32;
        }
      }
    }
    Wide r;
    uint64_t carry = 0;
    for (int i = 0; i < kLimbs; ++i) {
      const uint64_t s = acc[i] + carry;
      r.limb_[i] = static_cast<uint32_t>(s);
      carry = s >> 32;
    }
    return r;
  }
  /// this * 2^k, 0 <= k < 256.
  Wide shl(int k) const {
    Wide r;
    const int limbs = k / 32;
    const int bits = k % 32;
    for (int i = kLimbs - 1; i >= limbs; --i) {
      uint64_t v = uint64_t{limb_[i - limbs]} << bits;
      if (bits != 0 && i - limbs - 1 >= 0) {
        v |= uint64_t{limb_[i - limbs - 1]} >> (32 - bits);
      }
      r.limb_[i] = static_cast<uint32_t>(v);
    }
    return r;
  }

  friend bool operator==(const Wide& a, const Wide& b) { return a.limb_ == b.limb_; }
  friend bool operator!=(const Wide& a, const Wide& b) { return !(a == b); }
  friend bool operator<(const Wide& a, const Wide& b) {
    if (a.negative() != b.negative()) {
      return a.negative();
    }
    for (int i = kLimbs - 1; i >= 0; --i) {
      if (a.limb_[i] != b.limb_[i]) {
        return a.limb_[i] < b.limb_[i];
      }
    }
    return false;
  }
  friend bool operator>(const Wide& a, const Wide& b) { return b < a; }
  friend bool operator<=(const Wide& a, const Wide& b) { return !(b < a); }
  friend bool operator>=(const Wide& a, const Wide& b) { return !(a < b); }

  /// Bits 0..63 and 64..127 (for comparing with the core's U128).
  uint64_t low64() const { return uint64_t{limb_[0]} | (uint64_t{limb_[1]} << 32); }
  uint64_t bits64_127() const { return uint64_t{limb_[2]} | (uint64_t{limb_[3]} << 32); }

  std::string to_string() const {
    if (is_zero()) {
      return "0";
    }
    Wide m = negative() ? -*this : *this;
    std::string digits;
    while (!m.is_zero()) {
      uint64_t rem = 0;
      for (int i = kLimbs - 1; i >= 0; --i) {
        const uint64_t cur = (rem << 32) | m.limb_[i];
        m.limb_[i] = static_cast<uint32_t>(cur / 10u);
        rem = cur % 10u;
      }
      digits.insert(digits.begin(), static_cast<char>('0' + rem));
    }
    return negative() ? "-" + digits : digits;
  }

 private:
  std::array<uint32_t, kLimbs> limb_{};
};

inline std::ostream& operator<<(std::ostream& os, const Wide& w) { return os << w.to_string(); }

/// Tie rules the core uses.
enum class Tie { kTowardPositive, kAwayFromZero, kToEven };

inline const char* tie_name(Tie t) {
  return t == Tie::kTowardPositive ? "ties toward +inf"
         : t == Tie::kAwayFromZero ? "ties away from zero"
                                   : "ties to even";
}

/// True when q is num / den rounded to nearest under `tie` (den != 0).
inline bool is_nearest(const Wide& num_in, const Wide& den_in, const Wide& q, Tie tie) {
  const bool flip = den_in.negative();
  const Wide num = flip ? -num_in : num_in;
  const Wide den = flip ? -den_in : den_in;
  // e = 2 * (num - q * den) = 2 * den * (x - q) with x = num / den.
  const Wide e = (num - q * den).shl(1);
  if (-den < e && e < den) {
    return true;
  }
  const bool q_odd = q.odd();
  if (e == -den) {  // x = q - 1/2: q is the upper neighbour
    return tie == Tie::kTowardPositive || (tie == Tie::kAwayFromZero && !num.negative()) ||
           (tie == Tie::kToEven && !q_odd);
  }
  if (e == den) {  // x = q + 1/2: q is the lower neighbour
    return (tie == Tie::kAwayFromZero && num.negative()) || (tie == Tie::kToEven && !q_odd);
  }
  return false;
}

/// True when the correctly rounded num / den is greater than h.
inline bool rounds_above(const Wide& num_in, const Wide& den_in, const Wide& h, Tie tie) {
  const bool flip = den_in.negative();
  const Wide num = flip ? -num_in : num_in;
  const Wide den = flip ? -den_in : den_in;
  const Wide e = (num - h * den).shl(1);  // > den: x > h + 1/2
  if (e > den) {
    return true;
  }
  if (e == den) {  // x = h + 1/2 rounds up to h + 1?
    const bool h_odd = h.odd();
    return tie == Tie::kTowardPositive || (tie == Tie::kAwayFromZero && !num.negative()) ||
           (tie == Tie::kToEven && h_odd);
  }
  return false;
}

/// True when the correctly rounded num / den is less than l.
inline bool rounds_below(const Wide& num_in, const Wide& den_in, const Wide& l, Tie tie) {
  const bool flip = den_in.negative();
  const Wide num = flip ? -num_in : num_in;
  const Wide den = flip ? -den_in : den_in;
  const Wide e = (num - l * den).shl(1);  // < -den: x < l - 1/2
  if (e < -den) {
    return true;
  }
  if (e == -den) {  // x = l - 1/2 rounds down to l - 1?
    const bool l_odd = l.odd();
    return (tie == Tie::kAwayFromZero && num.negative()) || (tie == Tie::kToEven && l_odd);
  }
  return false;
}

/// Checks that `got` is num / den rounded to nearest under `tie`, saturated to [lo, hi].
inline ::testing::AssertionResult IsRoundedQuotient(const Wide& num, const Wide& den, int64_t got,
                                                    Tie tie, int64_t lo, int64_t hi) {
  std::ostringstream why;
  if (den.is_zero()) {
    return ::testing::AssertionFailure() << "reference called with den = 0";
  }
  if (rounds_above(num, den, Wide(hi), tie)) {
    if (got == hi) {
      return ::testing::AssertionSuccess();
    }
    why << "round(" << num << " / " << den << ") exceeds " << hi << ": expected saturation to "
        << hi << ", got " << got;
    return ::testing::AssertionFailure() << why.str();
  }
  if (rounds_below(num, den, Wide(lo), tie)) {
    if (got == lo) {
      return ::testing::AssertionSuccess();
    }
    why << "round(" << num << " / " << den << ") is below " << lo << ": expected saturation to "
        << lo << ", got " << got;
    return ::testing::AssertionFailure() << why.str();
  }
  if (is_nearest(num, den, Wide(got), tie)) {
    return ::testing::AssertionSuccess();
  }
  why << "got " << got << " for " << num << " / " << den << " (" << tie_name(tie)
      << "), which is not the nearest value; residual 2*(num - got*den) = "
      << ((num - Wide(got) * den).shl(1));
  return ::testing::AssertionFailure() << why.str();
}

}  // namespace fxr_test

#endif  // FXR_TESTS_CORE_EXACT_REFERENCE_HPP
