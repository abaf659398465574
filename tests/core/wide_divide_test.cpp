// wide_divide.hpp and the 32-bit-target paths of wide_math.hpp / triangle_setup.hpp, run
// directly on every platform: the 64/32 divide from 32-bit digits, the rounding and floor
// wrappers built on it, and the square root from a 32-bit estimate. The references are the
// compiler's own 64-bit `/` and `%` (one instruction on 64-bit hosts, libgcc on armhf) and
// the bit-by-bit square root, checked itself by r^2 <= n < (r + 1)^2. Edge cases first,
// then pseudo-random values of every bit width with fixed seeds.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "fxr/banded_mesh.hpp"
#include "fxr/triangle_setup.hpp"
#include "fxr/wide_divide.hpp"
#include "fxr/wide_math.hpp"
#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

constexpr uint64_t kU32Max = 0xFFFFFFFFu;
constexpr uint64_t kU64Max = ~uint64_t{0};

/// A value with a random bit width in [0, 64] (every magnitude equally often).
uint64_t random_width_u64(Rng& rng) {
  const int width = static_cast<int>(rng.uniform(0, 64));
  return width == 0 ? 0 : rng.bits() >> (64 - width);
}

/// Checks divide_u64_by_u32_narrow(n, d) against `/` and `%`; false (with a failure naming the
/// operands) on a mismatch. Requires d > 0 and n >> 32 < d.
bool narrow_matches(uint64_t n, uint32_t d) {
  uint32_t rem = 0;
  const uint32_t q = fxr::detail::divide_u64_by_u32_narrow(n, d, &rem);
  if (q == n / d && rem == n % d) {
    return true;
  }
  ADD_FAILURE() << "divide_u64_by_u32_narrow(" << n << ", " << d << ") = " << q << " rem " << rem
                << ", expected " << n / d << " rem " << n % d;
  return false;
}

/// Checks divmod_u64_in_parts and divmod_u64 against `/` and `%`. Requires d > 0.
bool in_parts_matches(uint64_t n, uint64_t d) {
  uint64_t rem = 0;
  const uint64_t q = fxr::detail::divmod_u64_in_parts(n, d, &rem);
  uint64_t rem_selected = 0;
  const uint64_t q_selected = fxr::detail::divmod_u64(n, d, &rem_selected);
  if (q == n / d && rem == n % d && q_selected == q && rem_selected == rem) {
    return true;
  }
  ADD_FAILURE() << "divmod_u64_in_parts(" << n << ", " << d << ") = " << q << " rem " << rem
                << ", divmod_u64 = " << q_selected << " rem " << rem_selected << ", expected "
                << n / d << " rem " << n % d;
  return false;
}

/// How far the first-guess digit top / (dn >> 16) exceeds the true base-2^16 digit of the
/// normalized division of (top, next) by dn: the number of corrections the digit needs.
/// This models the method (not its code) so the tests can show every case is reached.
int digit_excess(uint32_t top, uint32_t next, uint32_t dn) {
  const uint64_t guess = top / (dn >> 16);
  const uint64_t digit = ((uint64_t{top} << 16) | next) / dn;
  return static_cast<int>(guess - digit);
}

/// The larger digit excess of the two digits of n / d (d > 0, n >> 32 < d).
int max_digit_excess(uint64_t n, uint32_t d) {
  const int s = __builtin_clz(d);
  const uint32_t dn = d << s;
  const uint64_t nn = n << s;
  const uint32_t top = static_cast<uint32_t>(nn >> 32);
  const uint32_t lo = static_cast<uint32_t>(nn);
  const int first = digit_excess(top, lo >> 16, dn);
  const uint64_t partial = ((uint64_t{top} << 16) | (lo >> 16)) % dn;
  const int second = digit_excess(static_cast<uint32_t>(partial), lo & 0xFFFFu, dn);
  return first > second ? first : second;
}

// Divisors where the method has its boundaries: 1, powers of two and their neighbours (the
// normalization shift), 2^16 +- 1 (one- versus two-digit divisors) and 2^32 - 1.
std::vector<uint32_t> edge_divisors() {
  std::vector<uint32_t> ds = {1u,          2u,          3u,          0xFFFFu,     0x10000u,
                              0x10001u,    0x7FFFFFFFu, 0x80000000u, 0x80000001u, 0x8000FFFFu,
                              0xFFFF0000u, 0xFFFF8000u, 0xFFFFFFFEu, 0xFFFFFFFFu, 0x12345678u};
  for (int k = 1; k < 32; ++k) {
    ds.push_back(uint32_t{1} << k);
    ds.push_back((uint32_t{1} << k) - 1);
    ds.push_back((uint32_t{1} << k) + 1);
  }
  return ds;
}

TEST(WideDivide, NarrowDivideEdgeCases) {
  int excess_seen[3] = {0, 0, 0};
  for (const uint32_t d : edge_divisors()) {
    const uint64_t n_max = (uint64_t{d} << 32) - 1;  // the largest n with n >> 32 < d
    const uint64_t high_words[] = {0, 1, d / 2, uint64_t{d} - 1};
    const uint64_t low_words[] = {0,           1,           0xFFFFu, 0x10000u, 0x7FFFFFFFu,
                                  0x80000000u, 0xFFFF0000u, kU32Max, d,        uint64_t{d} - 1};
    for (const uint64_t hi : high_words) {
      for (const uint64_t lo : low_words) {
        const uint64_t n = (hi << 32) | (lo & kU32Max);
        if ((n >> 32) >= d) {
          continue;
        }
        ASSERT_TRUE(narrow_matches(n, d));
        ++excess_seen[max_digit_excess(n, d)];
      }
    }
    ASSERT_TRUE(narrow_matches(n_max, d));
    ASSERT_TRUE(narrow_matches(n_max - (n_max % d), d));  // remainder 0, largest quotient
  }
  // The textbook worst case: the normalized divisor 0x8000FFFF and a partial remainder just
  // below it make the first guess 0x10001, two above the digit 0xFFFF.
  ASSERT_TRUE(narrow_matches(uint64_t{0x8000FFFEu} << 32, 0x8000FFFFu));
  EXPECT_EQ(max_digit_excess(uint64_t{0x8000FFFEu} << 32, 0x8000FFFFu), 2);
  ++excess_seen[2];
  EXPECT_GT(excess_seen[0], 0);
  EXPECT_GT(excess_seen[1], 0) << "no edge case needed one correction";
}

TEST(WideDivide, NarrowDivideRandom) {
  Rng rng(91);
  int excess_seen[3] = {0, 0, 0};
  for (int i = 0; i < 500000; ++i) {
    // Divisor of random width >= 1; the high word below it; the low word random.
    const int width = static_cast<int>(rng.uniform(1, 32));
    const uint32_t d =
        static_cast<uint32_t>((rng.bits() >> (64 - width)) | (uint64_t{1} << (width - 1)));
    // A divisor whose second digit is large makes corrections likely: force it now and then.
    const uint32_t dd = rng.percent(25) ? (d | 0xFFFFu) : d;
    const uint64_t hi = rng.bits() % dd;
    const uint64_t n = (hi << 32) | (rng.bits() & kU32Max);
    ASSERT_TRUE(narrow_matches(n, dd));
    ++excess_seen[max_digit_excess(n, dd)];
  }
  // Each digit estimate can be exact, one above or two above; random inputs reach all three.
  EXPECT_GT(excess_seen[0], 1000) << excess_seen[0];
  EXPECT_GT(excess_seen[1], 1000) << excess_seen[1];
  EXPECT_GT(excess_seen[2], 0) << excess_seen[2];
}

TEST(WideDivide, InPartsEdgeCases) {
  const uint64_t numerators[] = {0,
                                 1,
                                 kU32Max,
                                 kU32Max + 1,
                                 uint64_t{1} << 62,
                                 (uint64_t{1} << 63) - 1,
                                 uint64_t{1} << 63,
                                 kU64Max - 1,
                                 kU64Max,
                                 0x123456789ABCDEF0u};
  for (const uint64_t n : numerators) {
    for (const uint32_t d : edge_divisors()) {
      ASSERT_GT(d, 0u);
      ASSERT_TRUE(in_parts_matches(n, d));  // covers n >> 32 >= d: the quotient's high word
    }
    // Wide divisors take the plain 64-bit operators.
    const uint64_t wide[] = {kU32Max + 1, kU32Max + 2, uint64_t{1} << 63, kU64Max, n | 1u};
    for (const uint64_t d : wide) {
      ASSERT_TRUE(in_parts_matches(n, d));
    }
  }
}

TEST(WideDivide, InPartsRandom) {
  Rng rng(92);
  for (int i = 0; i < 800000; ++i) {
    const uint64_t n = rng.coin() ? rng.bits() : random_width_u64(rng);
    const uint64_t d = random_width_u64(rng) | 1u;  // > 0; a third of them wider than 32 bits
    ASSERT_TRUE(in_parts_matches(n, d));
  }
}

// ---------------------------------------------------------------------------------------------
// Division by a prepared (invariant) divisor.

int64_t reference_div_round_pos(int64_t n, int64_t d);

/// Checks divmod_u64_invariant(n, prepare_divisor(d)) against `/` and `%`. Requires d > 0.
bool invariant_matches(uint64_t n, const fxr::detail::InvariantDivisor& inv) {
  uint64_t rem = 0;
  const uint64_t q = fxr::detail::divmod_u64_invariant(n, inv, &rem);
  if (q == n / inv.d && rem == n % inv.d) {
    return true;
  }
  ADD_FAILURE() << "divmod_u64_invariant(" << n << ", " << inv.d << ") = " << q << " rem " << rem
                << ", expected " << n / inv.d << " rem " << n % inv.d << " (reciprocal " << inv.v
                << ")";
  return false;
}

TEST(WideDivide, InvariantDivisorEdgeCases) {
  for (const uint32_t d : edge_divisors()) {
    const fxr::detail::InvariantDivisor inv = fxr::detail::prepare_divisor(d);
    // The reciprocal's definition: v = floor((2^64 - 1) / dn) - 2^32, checked by
    // (v + 2^32) dn <= 2^64 - 1 < (v + 2^32 + 1) dn in 64-bit pieces.
    const uint64_t dn = inv.dn;
    EXPECT_EQ(dn, uint64_t{d} << inv.shift);
    EXPECT_GE(dn, uint64_t{1} << 31);
    const uint64_t low = dn * inv.v;  // < 2^64; (v + 2^32) dn = low + dn 2^32
    const uint64_t want = ~uint64_t{0} - (dn << 32);
    EXPECT_TRUE(low <= want && want - low < dn) << "d = " << d << ", v = " << inv.v;
    const std::vector<uint64_t> numerators = {0,
                                              1,
                                              uint64_t{d} - 1,
                                              d,
                                              (uint64_t{d} << 32) - 1,
                                              uint64_t{d} << 32,
                                              kU32Max,
                                              kU32Max + 1,
                                              uint64_t{0x8000FFFEu} << 32,
                                              (uint64_t{1} << 62) - 1,
                                              uint64_t{1} << 63,
                                              kU64Max - 1,
                                              kU64Max};
    for (const uint64_t n : numerators) {
      ASSERT_TRUE(invariant_matches(n, inv));
      ASSERT_TRUE(invariant_matches(n - n % d, inv));  // remainder 0
    }
  }
}

TEST(WideDivide, InvariantDivisorOneIsPrepared) {
  const fxr::detail::InvariantDivisor one = fxr::detail::prepare_divisor(1);
  const fxr::detail::InvariantDivisor& constant = fxr::detail::kInvariantDivisorOne;
  EXPECT_EQ(one.d, constant.d);
  EXPECT_EQ(one.dn, constant.dn);
  EXPECT_EQ(one.v, constant.v);
  EXPECT_EQ(one.shift, constant.shift);
}

TEST(WideDivide, InvariantDivisorRandom) {
  Rng rng(96);
  for (int i = 0; i < 8000; ++i) {
    const int width = static_cast<int>(rng.uniform(1, 32));  // d > 0, every bit width
    const uint32_t d =
        static_cast<uint32_t>((rng.bits() >> (64 - width)) | (uint64_t{1} << (width - 1)));
    const fxr::detail::InvariantDivisor inv = fxr::detail::prepare_divisor(d);
    for (int k = 0; k < 50; ++k) {
      const uint64_t n = rng.coin() ? rng.bits() : random_width_u64(rng);
      ASSERT_TRUE(invariant_matches(n, inv));
      // div_round_pos's value through the prepared divisor, |n| < 2^62, both signs.
      const int64_t sn = static_cast<int64_t>(n >> 2) * (rng.coin() ? -1 : 1);
      const int64_t got = fxr::detail::div_round_pos_invariant(sn, inv);
      ASSERT_EQ(got, reference_div_round_pos(sn, d)) << "n = " << sn << ", d = " << d;
      // An exact tie for even d: n = m d + d / 2, both signs.
      if (d % 2 == 0) {
        const int64_t m = static_cast<int64_t>(rng.bits() >> 34);  // m d + d / 2 < 2^62
        const int64_t tie = (m * int64_t{d} + int64_t{d} / 2) * (rng.coin() ? -1 : 1);
        ASSERT_EQ(fxr::detail::div_round_pos_invariant(tie, inv), reference_div_round_pos(tie, d))
            << "n = " << tie << ", d = " << d;
      }
    }
  }
}

/// How far the reciprocal step's first candidate for (u1 2^32 + u0) / dn (u1 < dn) is above
/// the true quotient: +1 when the first correction applies, -1 when the rare second one does,
/// 0 when neither. Models the method from its definition (not the header's code).
int invariant_step_excess(uint32_t u1, uint32_t u0, const fxr::detail::InvariantDivisor& inv) {
  const uint64_t p = uint64_t{inv.v} * u1 + u0;  // < 2^64
  const uint32_t candidate = static_cast<uint32_t>(p >> 32) + u1 + 1u;
  const uint64_t want = ((uint64_t{u1} << 32) | u0) / inv.dn;  // < 2^32 since u1 < dn
  return static_cast<int32_t>(candidate - static_cast<uint32_t>(want));
}

/// Checks quotient_by_invariant(n) against `/`, and the two-word step divide_by_invariant_narrow
/// on n << shift against `/` and `%` when the quotient fits in 32 bits.
bool quotient_matches(uint64_t n, const fxr::detail::InvariantDivisor& inv) {
  const uint64_t q = fxr::detail::quotient_by_invariant(n, inv);
  bool ok = q == n / inv.d;
  uint32_t step_q = 0;
  uint32_t step_r = 0;
  if ((n >> 32) < inv.d) {
    const uint64_t nn = n << inv.shift;  // no bit lost: n < d 2^32
    step_q = fxr::detail::divide_by_invariant_narrow(static_cast<uint32_t>(nn >> 32),
                                                     static_cast<uint32_t>(nn), inv, &step_r);
    ok = ok && step_q == nn / inv.dn && step_r == nn % inv.dn;
  }
  if (ok) {
    return true;
  }
  ADD_FAILURE() << "quotient_by_invariant(" << n << ", " << inv.d << ") = " << q << ", step "
                << step_q << " rem " << step_r << ", expected " << n / inv.d << " rem " << n % inv.d
                << " (reciprocal " << inv.v << ")";
  return false;
}

TEST(WideDivide, QuotientByInvariantAtTheOneStepBoundary) {
  for (const uint32_t d : edge_divisors()) {
    const fxr::detail::InvariantDivisor inv = fxr::detail::prepare_divisor(d);
    const uint64_t dd = d;
    // Quotients 2^32 - 1 (the last one-step value) and 2^32 (the first wide one) with
    // remainders 0, 1 and d - 1, and their neighbours; then small and the largest numerators.
    std::vector<uint64_t> numerators = {0, 1, dd - 1, dd, kU64Max};
    for (const uint64_t q : {kU32Max - 1, kU32Max, kU32Max + 1}) {
      if (q > kU64Max / dd || q * dd > kU64Max - (dd - 1)) {
        continue;  // q d + d - 1 would not fit in 64 bits
      }
      for (const uint64_t r : {uint64_t{0}, uint64_t{1}, dd / 2, dd - 1}) {
        if (r < dd) {
          numerators.push_back(q * dd + r);
        }
      }
    }
    for (const uint64_t n : numerators) {
      ASSERT_TRUE(quotient_matches(n, inv));
    }
  }
}

TEST(WideDivide, QuotientByInvariantRandomReachesBothCorrections) {
  Rng rng(97);
  int excess_seen[3] = {0, 0, 0};  // candidates 1 below, equal to, 1 above the quotient
  for (int i = 0; i < 20000; ++i) {
    const int width = static_cast<int>(rng.uniform(1, 32));
    const uint32_t d =
        static_cast<uint32_t>((rng.bits() >> (64 - width)) | (uint64_t{1} << (width - 1)));
    const fxr::detail::InvariantDivisor inv = fxr::detail::prepare_divisor(d);
    for (int k = 0; k < 25; ++k) {
      // Mostly one-step numerators (n < d 2^32), some wide ones.
      const uint64_t n = k % 5 == 0 ? random_width_u64(rng) : rng.bits() % (uint64_t{d} << 32);
      ASSERT_TRUE(quotient_matches(n, inv));
      if ((n >> 32) < d) {
        const uint64_t nn = n << inv.shift;
        const int excess =
            invariant_step_excess(static_cast<uint32_t>(nn >> 32), static_cast<uint32_t>(nn), inv);
        ASSERT_TRUE(excess >= -1 && excess <= 1) << "n = " << n << ", d = " << d;
        ++excess_seen[excess + 1];
      }
    }
  }
  EXPECT_GT(excess_seen[0], 0) << "the second correction was never needed";
  EXPECT_GT(excess_seen[1], 0);
  EXPECT_GT(excess_seen[2], 0) << "the first correction was never needed";
}

TEST(WideDivide, DivRoundPosInvariantAroundThe32BitQuotient) {
  // Rounded quotients 2^32 - 1 and 2^32 sit on both sides of the one-step test, which looks at
  // |n| + floor(d / 2): remainders just below, at and above the tie move the result across it.
  for (const uint32_t d : edge_divisors()) {
    if (d > (uint32_t{1} << 29)) {
      continue;  // keeps |n| < 2^62
    }
    const fxr::detail::InvariantDivisor inv = fxr::detail::prepare_divisor(d);
    const int64_t dd = d;
    for (const int64_t q : {int64_t{kU32Max} - 1, int64_t{kU32Max}, int64_t{kU32Max} + 1}) {
      for (const int64_t r : {int64_t{0}, (dd - 1) / 2, dd / 2, (dd + 1) / 2, dd - 1}) {
        for (const int64_t sign : {int64_t{1}, int64_t{-1}}) {
          const int64_t n = sign * (q * dd + r);
          ASSERT_EQ(fxr::detail::div_round_pos_invariant(n, inv), reference_div_round_pos(n, dd))
              << "n = " << n << ", d = " << d;
        }
      }
    }
  }
}

/// Checks div_round_scaled_in_limit(num, prepare_scaled_divisor<K>(d)) against
/// reference_div_round_pos(num 2^K, d) for |num| 2^K < 2^62 below the limit, and that the limit
/// is exact: the rounded quotient of |num| = limit - 1 fits in 32 bits, that of limit does not.
template <int K>
bool scaled_matches(int64_t num, uint32_t d) {
  const fxr::detail::ScaledInvariantDivisor sd = fxr::detail::prepare_scaled_divisor<K>(d);
  const uint64_t mag = fxr::abs_u64(num);
  if (mag >= sd.limit) {
    ADD_FAILURE() << "num = " << num << " is not below the limit " << sd.limit << ", d = " << d;
    return false;
  }
  const int64_t got = fxr::detail::div_round_scaled_in_limit(num, sd);
  const int64_t want = reference_div_round_pos(num * (int64_t{1} << K), d);
  if (got == want) {
    return true;
  }
  ADD_FAILURE() << "div_round_scaled_in_limit<" << K << ">(" << num << ", " << d << ") = " << got
                << ", expected " << want << " (limit " << sd.limit << ", t " << sd.t << ")";
  return false;
}

/// The largest |num| below the limit whose num 2^K stays under 2^62 (div_round_pos's range).
template <int K>
uint64_t largest_scaled_numerator(const fxr::detail::ScaledInvariantDivisor& sd) {
  const uint64_t range = (uint64_t{1} << (62 - K)) - 1;
  return sd.limit - 1 < range ? sd.limit - 1 : range;
}

template <int K>
void check_scaled_edges() {
  for (const uint32_t d : edge_divisors()) {
    const fxr::detail::ScaledInvariantDivisor sd = fxr::detail::prepare_scaled_divisor<K>(d);
    if (K + __builtin_clz(d) >= 32) {
      EXPECT_EQ(sd.limit, 0u) << "d = " << d << ": t >= 32 must leave the one-step path unused";
      continue;
    }
    // The limit is exact: (limit - 1) 2^K + floor(d / 2) < d 2^32 <= limit 2^K + floor(d / 2).
    const uint64_t h = d / 2;
    EXPECT_LT((sd.limit - 1) * (uint64_t{1} << K) + h, uint64_t{d} << 32) << "d = " << d;
    EXPECT_GE(sd.limit * (uint64_t{1} << K) + h, uint64_t{d} << 32) << "d = " << d;
    const uint64_t top = largest_scaled_numerator<K>(sd);
    for (const uint64_t m :
         {uint64_t{0}, uint64_t{1}, uint64_t{d} / 2, uint64_t{d} - 1, uint64_t{d}, top - 1, top}) {
      if (m > top) {
        continue;
      }
      ASSERT_TRUE(scaled_matches<K>(static_cast<int64_t>(m), d));
      ASSERT_TRUE(scaled_matches<K>(-static_cast<int64_t>(m), d));
    }
  }
}

TEST(WideDivide, ScaledDivisorEdgeCases) {
  check_scaled_edges<4>();
  check_scaled_edges<8>();
}

TEST(WideDivide, ScaledDivisorRandom) {
  Rng rng(98);
  for (int i = 0; i < 4000; ++i) {
    const int width = static_cast<int>(rng.uniform(24, 32));  // t = 8 + clz(d) < 32
    const uint32_t d =
        static_cast<uint32_t>((rng.bits() >> (64 - width)) | (uint64_t{1} << (width - 1)));
    const fxr::detail::ScaledInvariantDivisor sd = fxr::detail::prepare_scaled_divisor<8>(d);
    const uint64_t top = largest_scaled_numerator<8>(sd);
    for (int k = 0; k < 25; ++k) {
      const uint64_t mag = (k % 2 == 0 ? rng.bits() : random_width_u64(rng)) % (top + 1);
      const int64_t num = rng.coin() ? -static_cast<int64_t>(mag) : static_cast<int64_t>(mag);
      ASSERT_TRUE(scaled_matches<8>(num, d));
      // An exact tie, num 2^8 = q dt + dt / 2, needs dt / 2 to be a multiple of 2^8.
      const uint32_t dt = (d & ~uint32_t{511}) | 512u;
      const uint64_t q = (mag << 8) / dt;  // mag 2^8 < 2^62
      const uint64_t tie = (q * dt + dt / 2) / 256;
      if (tie <= largest_scaled_numerator<8>(fxr::detail::prepare_scaled_divisor<8>(dt))) {
        ASSERT_TRUE(scaled_matches<8>(static_cast<int64_t>(tie), dt));
        ASSERT_TRUE(scaled_matches<8>(-static_cast<int64_t>(tie), dt));
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The signed wrappers, against the int64 formulas the core uses where a 64-bit divide is
// cheap (64-bit hosts): truncating `/` and `%` and a fix-up.

int64_t reference_div_round_pos(int64_t n, int64_t d) {
  const int64_t q = n / d;
  const int64_t r = n % d;
  const int64_t mag = r < 0 ? -r : r;
  return mag >= d - mag ? (n < 0 ? q - 1 : q + 1) : q;
}

int64_t reference_div_round_half_even(int64_t n, int64_t d) {
  int64_t q = n / d;
  int64_t r = n % d;
  if (r < 0) {
    q -= 1;
    r += d;
  }
  if (r > d - r || (r == d - r && (q & 1) != 0)) {
    q += 1;
  }
  return q;
}

int64_t reference_floor_div_pos(int64_t n, int64_t d) {
  const int64_t q = n / d;
  return q * d > n ? q - 1 : q;
}

/// Checks the three signed wrappers for one (n, d): |n| < 2^62 and d > 0.
bool wrappers_match(int64_t n, int64_t d) {
  const int64_t round = fxr::detail::div_round_pos_in_parts(n, d);
  const int64_t even = fxr::detail::div_round_half_even_in_parts(n, d);
  const int64_t floor = fxr::detail::floor_div_pos_in_parts(n, d);
  int64_t q = 0;
  int64_t r = 0;
  fxr::floor_divmod_pos(n, d, &q, &r);
  const int64_t want_floor = reference_floor_div_pos(n, d);
  if (round == reference_div_round_pos(n, d) && round == fxr::div_round_pos(n, d) &&
      even == reference_div_round_half_even(n, d) && even == fxr::div_round_half_even(n, d) &&
      floor == want_floor && fxr::floor_div_pos(n, d) == want_floor && q == want_floor &&
      r == n - want_floor * d) {
    return true;
  }
  ADD_FAILURE() << "n = " << n << ", d = " << d << ": div_round_pos_in_parts " << round
                << ", div_round_pos " << fxr::div_round_pos(n, d) << " (want "
                << reference_div_round_pos(n, d) << "), div_round_half_even_in_parts " << even
                << " (want " << reference_div_round_half_even(n, d) << "), floor_div_pos_in_parts "
                << floor << " (want " << want_floor << "), floor_divmod_pos " << q << " rem " << r;
  return false;
}

TEST(WideDivide, SignedWrappersEdgeCases) {
  constexpr int64_t kLimit = (int64_t{1} << 62) - 1;
  const int64_t numerators[] = {0,
                                1,
                                -1,
                                2,
                                -2,
                                3,
                                -3,
                                INT32_MAX,
                                -INT32_MAX,
                                int64_t{INT32_MAX} + 1,
                                INT32_MIN,
                                -(int64_t{1} << 32),
                                int64_t{1} << 40,
                                kLimit,
                                -kLimit};
  const int64_t divisors[] = {1,
                              2,
                              3,
                              4,
                              5,
                              7,
                              0xFFFF,
                              0x10000,
                              INT32_MAX,
                              int64_t{1} << 31,
                              int64_t{kU32Max},
                              int64_t{kU32Max} + 1,
                              int64_t{1} << 40,
                              kLimit};
  for (const int64_t n : numerators) {
    for (const int64_t d : divisors) {
      ASSERT_TRUE(wrappers_match(n, d));
      // Ties: n = k d + d / 2 for even d, both signs (away from zero versus to even).
      if (d % 2 == 0 && d <= (int64_t{1} << 31)) {
        for (const int64_t k : {int64_t{0}, int64_t{1}, int64_t{2}, int64_t{12345}}) {
          ASSERT_TRUE(wrappers_match(k * d + d / 2, d));
          ASSERT_TRUE(wrappers_match(-(k * d + d / 2), d));
        }
      }
      // Odd d has no tie: the remainders either side of d / 2, both signs (the step at
      // r = (d + 1) / 2 of div_round_pos's added floor(d / 2)).
      if (d % 2 == 1 && d > 1 && d <= (int64_t{1} << 31)) {
        for (const int64_t k : {int64_t{0}, int64_t{1}, int64_t{12345}}) {
          for (const int64_t r : {d / 2, d / 2 + 1}) {
            ASSERT_TRUE(wrappers_match(k * d + r, d));
            ASSERT_TRUE(wrappers_match(-(k * d + r), d));
          }
        }
      }
    }
  }
}

TEST(WideDivide, SignedWrappersRandom) {
  Rng rng(93);
  for (int i = 0; i < 150000; ++i) {
    const int64_t n = rng.log_uniform(62, true);
    const int64_t d = rng.log_uniform(62, false) | 1;
    ASSERT_TRUE(wrappers_match(n, d));
    // An exact tie now and then: n = q d + d / 2 with d even and q d below 2^61.
    const int64_t de = (d & ~int64_t{1}) == 0 ? 2 : d & ~int64_t{1};
    const int room = 61 - fxr::bit_width_u64(static_cast<uint64_t>(de));
    const int64_t q = rng.log_uniform(room < 0 ? 0 : room, true);
    ASSERT_TRUE(wrappers_match(q * de + (q < 0 ? -(de / 2) : de / 2), de));
  }
}

// ---------------------------------------------------------------------------------------------
// Square roots.

/// True when r = floor(sqrt(n)): r^2 <= n < (r + 1)^2, without 128-bit arithmetic.
bool is_floor_root(uint64_t n, uint64_t r) {
  if (r > kU32Max || r * r > n) {
    return false;
  }
  return r == kU32Max || (r + 1) * (r + 1) > n;  // (2^32)^2 exceeds every 64-bit n
}

/// Checks isqrt_floor_in_parts, isqrt_floor and isqrt_floor_bitwise for one n.
bool roots_match(uint64_t n) {
  const uint64_t parts = fxr::detail::isqrt_floor_in_parts(n);
  const uint64_t bitwise = fxr::isqrt_floor_bitwise(n);
  const uint64_t selected = fxr::isqrt_floor(n);
  if (parts == bitwise && selected == bitwise && is_floor_root(n, bitwise)) {
    return true;
  }
  ADD_FAILURE() << "n = " << n << ": isqrt_floor_in_parts " << parts << ", isqrt_floor " << selected
                << ", isqrt_floor_bitwise " << bitwise;
  return false;
}

TEST(WideSqrt, Isqrt32EveryValueBelow2To20AndEdges) {
  for (uint32_t n = 0; n < (uint32_t{1} << 20); ++n) {
    const uint32_t r = fxr::detail::isqrt_floor_u32(n);
    ASSERT_TRUE(is_floor_root(n, r)) << "isqrt_floor_u32(" << n << ") = " << r;
  }
  for (uint64_t k = 1; k <= 0xFFFFu; k += (k < 1024 ? 1 : 97)) {
    for (const uint64_t n : {k * k - 1, k * k, k * k + 1}) {
      const uint32_t r = fxr::detail::isqrt_floor_u32(static_cast<uint32_t>(n));
      ASSERT_TRUE(is_floor_root(n, r)) << "isqrt_floor_u32(" << n << ") = " << r;
    }
  }
  const uint32_t top = fxr::detail::isqrt_floor_u32(0xFFFFFFFFu);
  EXPECT_EQ(top, 0xFFFFu);
  EXPECT_EQ(fxr::detail::isqrt_floor_u32(0xFFFE0001u), 0xFFFFu);  // 0xFFFF^2
  EXPECT_EQ(fxr::detail::isqrt_floor_u32(0xFFFE0000u), 0xFFFEu);
}

TEST(WideSqrt, EveryValueBelow2To20) {
  for (uint64_t n = 0; n < (uint64_t{1} << 20); ++n) {
    ASSERT_TRUE(roots_match(n));
  }
}

TEST(WideSqrt, SquaresAndNeighbours) {
  std::vector<uint64_t> roots = {1,           2,           3,           0xFFFFu,     0x10000u,
                                 0x10001u,    0xB504u,     0xB505u,     0x7FFFFFFFu, 0x80000000u,
                                 0x80000001u, 0xB504F333u, 0xB504F334u, 0xFFFFFFFEu, kU32Max};
  for (int k = 1; k < 32; ++k) {
    roots.push_back(uint64_t{1} << k);
    roots.push_back((uint64_t{1} << k) - 1);
    roots.push_back((uint64_t{1} << k) + 1);
  }
  Rng rng(94);
  for (int i = 0; i < 100000; ++i) {
    roots.push_back(random_width_u64(rng) & kU32Max);
  }
  for (const uint64_t r : roots) {
    const uint64_t sq = r * r;  // r < 2^32: no overflow
    ASSERT_TRUE(roots_match(sq));
    ASSERT_TRUE(roots_match(sq - 1));
    if (r < kU32Max) {
      ASSERT_TRUE(roots_match(sq + 1));
      ASSERT_TRUE(roots_match(sq + 2 * r));  // (r + 1)^2 - 1: the largest n with root r
    }
  }
  ASSERT_TRUE(roots_match(kU64Max));
  ASSERT_TRUE(roots_match(kU64Max - 1));
  ASSERT_TRUE(roots_match(kU32Max * kU32Max - 1));
  ASSERT_TRUE(roots_match(uint64_t{1} << 63));
  EXPECT_EQ(fxr::detail::isqrt_floor_in_parts(kU64Max), kU32Max);
  EXPECT_EQ(fxr::detail::isqrt_floor_in_parts(kU32Max * kU32Max - 1), kU32Max - 1);
}

TEST(WideSqrt, RandomEveryWidth) {
  Rng rng(95);
  for (int i = 0; i < 300000; ++i) {
    ASSERT_TRUE(roots_match(random_width_u64(rng)));
  }
  // The normalization's range (vec_math.hpp): sums of three squares below 2^62.
  for (int i = 0; i < 100000; ++i) {
    ASSERT_TRUE(roots_match((rng.bits() >> 2) | (uint64_t{1} << 58)));
  }
}

}  // namespace
}  // namespace fxr_test

namespace fxr_test {
namespace {

// ---------------------------------------------------------------------------------------------
// The 32 x 32 -> 64 multiply of ARMv6-M, from four 16 x 16 products (mul_i32_in_parts).

TEST(WideMultiply, InPartsEqualsTheProductAtTheExtremesAndAtRandom) {
  const int32_t edges[] = {0,
                           1,
                           -1,
                           2,
                           -2,
                           0x7FFF,
                           0x8000,
                           -32768,
                           -32769,
                           0xFFFF,
                           0x10000,
                           -0x10000,
                           -0xFFFF,
                           0x12345678,
                           INT32_MAX,
                           INT32_MIN,
                           INT32_MAX - 1,
                           INT32_MIN + 1};
  uint64_t wrong = 0;
  for (const int32_t a : edges) {
    for (const int32_t b : edges) {
      if (fxr::detail::mul_i32_in_parts(a, b) != int64_t{a} * b) {
        ++wrong;
        ADD_FAILURE() << a << " * " << b << " = " << fxr::detail::mul_i32_in_parts(a, b);
      }
    }
  }
  Rng rng(1618);
  for (int i = 0; i < 1000000; ++i) {
    const auto a = static_cast<int32_t>(static_cast<uint32_t>(rng.bits()));
    const auto b = static_cast<int32_t>(static_cast<uint32_t>(rng.bits() >> 7));
    wrong += fxr::detail::mul_i32_in_parts(a, b) != int64_t{a} * b ? 1u : 0u;
  }
  EXPECT_EQ(wrong, 0u) << "of " << 18 * 18 + 1000000 << " products";
  static_assert(fxr::detail::mul_i32_in_parts(INT32_MIN, INT32_MIN) == int64_t{1} << 62, "");
  static_assert(fxr::mul_i32(-3, 7) == -21, "");
}

}  // namespace
}  // namespace fxr_test

namespace fxr_test {
namespace {

TEST(WideMultiply, UnsignedInPartsEqualsTheProduct) {
  const uint32_t edges[] = {0,       1,          2,           0xFFFF,      0x10000,
                            0x10001, 0x12345678, 0x80000000u, 0xFFFFFFFFu, 0xFFFFFFFEu};
  uint64_t wrong = 0;
  for (const uint32_t a : edges) {
    for (const uint32_t b : edges) {
      if (fxr::detail::mul_u32_in_parts(a, b) != uint64_t{a} * b) {
        ++wrong;
        ADD_FAILURE() << a << " * " << b << " = " << fxr::detail::mul_u32_in_parts(a, b);
      }
    }
  }
  Rng rng(2719);
  for (int i = 0; i < 1000000; ++i) {
    const auto a = static_cast<uint32_t>(rng.bits());
    const auto b = static_cast<uint32_t>(rng.bits() >> 5);
    wrong += fxr::detail::mul_u32_in_parts(a, b) != uint64_t{a} * b ? 1u : 0u;
  }
  EXPECT_EQ(wrong, 0u) << "of " << 10 * 10 + 1000000 << " products";
  static_assert(fxr::detail::mul_u32(0xFFFFFFFFu, 0xFFFFFFFFu) == 0xFFFFFFFE00000001u, "");
}

// The vertex cache's slot on ARMv6-M: id mod k from one 32-bit multiply by a reciprocal,
// where the compile-time search finds one exact for every 16-bit id (banded_mesh.hpp).
TEST(VertexCacheSlot, EveryReciprocalFoundIsExactForSixteenBitIds) {
  uint32_t found = 0;
  uint64_t checked = 0;
  for (uint32_t k : {1u, 2u, 3u, 7u, 48u, 64u, 96u, 100u, 127u, 128u, 255u, 1000u, 4095u, 65535u}) {
    const int shift = fxr::detail::id_division_shift(k);
    if (shift < 0) {
      continue;  // id_mod keeps the operator
    }
    ++found;
    const auto m = static_cast<uint32_t>(((uint64_t{1} << shift) + k - 1) / k);
    for (uint32_t id = 0; id <= 0xFFFFu; ++id) {
      ASSERT_EQ(id - k * ((id * m) >> shift), id % k) << "k " << k << " id " << id;
      ++checked;
    }
  }
  EXPECT_GE(found, 8u);
  EXPECT_EQ(checked, uint64_t{found} * 65536u);
  EXPECT_EQ(fxr::detail::id_division_shift(96), 22) << "m = 43691 for the boards' cache";
  EXPECT_EQ(fxr::detail::id_division_shift(64), 6);
  // A reciprocal too short is refused: 2^16 / 96 rounded up is off near 2^16.
  EXPECT_FALSE(fxr::detail::divides_every_id(96, 683, 16));
  for (uint32_t id : {0u, 95u, 96u, 65534u, 65535u}) {
    EXPECT_EQ(fxr::detail::id_mod<96>(id), id % 96u);
  }
}

}  // namespace
}  // namespace fxr_test
