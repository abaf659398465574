// fixed.hpp, wide_math.hpp and snap.hpp against exact references: every rounding result is
// verified with exact 256-bit integers (exact_reference.hpp), on random values of every
// magnitude and on the edge cases (ties, INT_MIN, saturation, the 128-bit slow path).
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "exact_reference.hpp"
#include "fxr/fixed.hpp"
#include "fxr/snap.hpp"
#include "fxr/wide_math.hpp"
#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

using fxr::Fixed;
using fxr::Q16_16;
using fxr::Q1_30;
using fxr::Q2_29;

constexpr int64_t kI64Min = std::numeric_limits<int64_t>::min();
constexpr int64_t kI64Max = std::numeric_limits<int64_t>::max();
constexpr int64_t kI32Min = std::numeric_limits<int32_t>::min();
constexpr int64_t kI32Max = std::numeric_limits<int32_t>::max();

int bit_width_ref(uint64_t v) {
  int n = 0;
  for (; v != 0; v /= 2) {
    ++n;
  }
  return n;
}

/// A random int32 raw value: every magnitude, plus the extremes now and then.
int32_t random_raw32(Rng& rng) {
  switch (rng.uniform(0, 31)) {
    case 0:
      return std::numeric_limits<int32_t>::min();
    case 1:
      return std::numeric_limits<int32_t>::max();
    case 2:
      return static_cast<int32_t>(rng.uniform(-2, 2));
    default:
      return static_cast<int32_t>(rng.log_uniform(31, true));
  }
}

int64_t random_i64(Rng& rng) {
  switch (rng.uniform(0, 31)) {
    case 0:
      return kI64Min;
    case 1:
      return kI64Max;
    default:
      return rng.log_uniform(63, true);
  }
}

// ---------------------------------------------------------------------------------------------
// The reference itself.

TEST(WideReference, KnownProductsPrintExactly) {
  const Wide m = Wide(kI64Max);
  EXPECT_EQ((m * m).to_string(), "85070591730234615847396907784232501249");  // (2^63-1)^2
  EXPECT_EQ((Wide(kI64Min) * Wide(kI64Min)).to_string(),
            "85070591730234615865843651857942052864");  // 2^126
  EXPECT_EQ((Wide(kI64Min) * Wide(kI64Max)).to_string(),
            "-85070591730234615856620279821087277056");  // -2^63 (2^63 - 1)
  EXPECT_EQ(Wide::pow2(128).to_string(), "340282366920938463463374607431768211456");
  EXPECT_EQ((Wide::pow2(64) - Wide(1)).to_string(), "18446744073709551615");
  EXPECT_EQ(Wide(-5).to_string(), "-5");
  EXPECT_EQ(Wide(7).shl(100), Wide(7) * Wide::pow2(100));
  EXPECT_TRUE(Wide(-3) < Wide(2));
  EXPECT_TRUE(Wide::pow2(200) > Wide::pow2(199));
  EXPECT_TRUE(-Wide::pow2(200) < -Wide::pow2(199));
  EXPECT_EQ(Wide::from_u128(1, 2), Wide::pow2(64) + Wide(2));
}

TEST(WideReference, AgreesWithInt128WhereTheCompilerHasIt) {
#if defined(__SIZEOF_INT128__)
  Rng rng(11);
  for (int i = 0; i < 20000; ++i) {
    const int64_t a = random_i64(rng);
    const int64_t b = random_i64(rng);
    const __int128 p = static_cast<__int128>(a) * b;
    const Wide w = Wide(a) * Wide(b);
    const unsigned __int128 up = static_cast<unsigned __int128>(p);
    ASSERT_EQ(w.low64(), static_cast<uint64_t>(up)) << a << " * " << b;
    ASSERT_EQ(w.bits64_127(), static_cast<uint64_t>(up >> 64)) << a << " * " << b;
    ASSERT_EQ(w.negative(), p < 0) << a << " * " << b;
    ASSERT_EQ(Wide(a) < Wide(b), a < b);
    const __int128 s = static_cast<__int128>(a) - b;
    ASSERT_EQ((Wide(a) - Wide(b)).low64(),
              static_cast<uint64_t>(static_cast<unsigned __int128>(s)));
  }
#else
  GTEST_SKIP() << "no __int128 on this target; KnownProductsPrintExactly covers the reference";
#endif
}

TEST(WideReference, RoundingVerifierKnowsTheTieRules) {
  // 5 / 2 = 2.5, -5 / 2 = -2.5, 7 / 2 = 3.5
  EXPECT_TRUE(IsRoundedQuotient(5, 2, 3, Tie::kTowardPositive, kI64Min, kI64Max));
  EXPECT_TRUE(IsRoundedQuotient(-5, 2, -2, Tie::kTowardPositive, kI64Min, kI64Max));
  EXPECT_TRUE(IsRoundedQuotient(5, 2, 3, Tie::kAwayFromZero, kI64Min, kI64Max));
  EXPECT_TRUE(IsRoundedQuotient(-5, 2, -3, Tie::kAwayFromZero, kI64Min, kI64Max));
  EXPECT_TRUE(IsRoundedQuotient(5, -2, -3, Tie::kAwayFromZero, kI64Min, kI64Max));
  EXPECT_TRUE(IsRoundedQuotient(5, 2, 2, Tie::kToEven, kI64Min, kI64Max));
  EXPECT_TRUE(IsRoundedQuotient(7, 2, 4, Tie::kToEven, kI64Min, kI64Max));
  EXPECT_TRUE(IsRoundedQuotient(-5, 2, -2, Tie::kToEven, kI64Min, kI64Max));
  EXPECT_FALSE(IsRoundedQuotient(5, 2, 2, Tie::kAwayFromZero, kI64Min, kI64Max));
  EXPECT_FALSE(IsRoundedQuotient(-5, 2, -3, Tie::kTowardPositive, kI64Min, kI64Max));
  EXPECT_FALSE(IsRoundedQuotient(10, 3, 4, Tie::kTowardPositive, kI64Min, kI64Max));
  EXPECT_TRUE(IsRoundedQuotient(1000, 1, 100, Tie::kTowardPositive, -100, 100));  // saturates
  EXPECT_FALSE(IsRoundedQuotient(1000, 1, 99, Tie::kTowardPositive, -100, 100));
  EXPECT_TRUE(IsRoundedQuotient(-201, 2, -100, Tie::kAwayFromZero, -100, 100));    // -100.5
  EXPECT_TRUE(IsRoundedQuotient(-201, 2, -100, Tie::kTowardPositive, -100, 100));  // tie up
}

// ---------------------------------------------------------------------------------------------
// wide_math.hpp

TEST(WideMath, AbsAndBitWidth) {
  EXPECT_EQ(fxr::abs_u64(kI64Min), uint64_t{1} << 63);
  EXPECT_EQ(fxr::abs_u64(kI64Max), static_cast<uint64_t>(kI64Max));
  EXPECT_EQ(fxr::abs_u64(-1), 1u);
  EXPECT_EQ(fxr::abs_u64(0), 0u);
  EXPECT_EQ(fxr::bit_width_u64(0), 0);
  EXPECT_EQ(fxr::bit_width_u64(~uint64_t{0}), 64);
  for (int k = 0; k < 64; ++k) {
    const uint64_t p = uint64_t{1} << k;
    EXPECT_EQ(fxr::bit_width_u64(p), k + 1) << "2^" << k;
    EXPECT_EQ(fxr::bit_width_u64(p | (p - 1)), k + 1) << "2^(" << k << "+1)-1";
  }
}

TEST(WideMath, MulU64WideIsTheExactProduct) {
  Rng rng(21);
  const uint64_t edges[] = {
      0, 1, 2, 0xFFFFFFFFu, uint64_t{1} << 32, uint64_t{1} << 63, ~uint64_t{0}, ~uint64_t{0} - 1};
  auto check = [](uint64_t a, uint64_t b) {
    const fxr::U128 p = fxr::mul_u64_wide(a, b);
    const Wide w = Wide::from_u64(a) * Wide::from_u64(b);
    return p.lo == w.low64() && p.hi == w.bits64_127();
  };
  for (uint64_t a : edges) {
    for (uint64_t b : edges) {
      EXPECT_TRUE(check(a, b)) << a << " * " << b;
    }
  }
  for (int i = 0; i < 50000; ++i) {
    const uint64_t a =
        static_cast<uint64_t>(rng.log_uniform(64, false)) | (rng.coin() ? 0 : rng.bits());
    const uint64_t b = rng.bits() >> rng.uniform(0, 63);
    ASSERT_TRUE(check(a, b)) << a << " * " << b;
  }
}

TEST(WideMath, DivmodU128U64GivesTheFullQuotientAndRemainder) {
  Rng rng(22);
  int wide_quotients = 0;
  for (int i = 0; i < 20000; ++i) {
    const uint64_t hi = rng.percent(20) ? 0 : rng.bits() >> rng.uniform(0, 63);
    const uint64_t lo = rng.bits();
    uint64_t d = rng.bits() >> rng.uniform(0, 63);
    d = d == 0 ? 1 : d;
    uint64_t rem = 0;
    const fxr::U128 q = fxr::divmod_u128_u64(fxr::U128{hi, lo}, d, &rem);
    const Wide n = Wide::from_u128(hi, lo);
    const Wide back = Wide::from_u128(q.hi, q.lo) * Wide::from_u64(d) + Wide::from_u64(rem);
    ASSERT_EQ(back, n) << "n = " << n << ", d = " << d << ": q = " << Wide::from_u128(q.hi, q.lo)
                       << ", r = " << rem;
    ASSERT_LT(rem, d) << "n = " << n << ", d = " << d;
    wide_quotients += q.hi != 0 ? 1 : 0;
  }
  EXPECT_GT(wide_quotients, 1000) << "the generator should reach quotients beyond 64 bits";
}

TEST(WideMath, MulDivRoundIsExactOnBothPathsAndSaturates) {
  Rng rng(23);
  int fast = 0;
  int slow = 0;
  int saturated = 0;
  for (int i = 0; i < 30000; ++i) {
    const int64_t a = random_i64(rng);
    const int64_t b = random_i64(rng);
    int64_t d = rng.log_uniform(63, false);
    d = d == 0 ? 1 : d;
    const int64_t got = fxr::mul_div_round(a, b, d);
    ASSERT_TRUE(
        IsRoundedQuotient(Wide(a) * Wide(b), Wide(d), got, Tie::kAwayFromZero, kI64Min, kI64Max))
        << "mul_div_round(" << a << ", " << b << ", " << d << ")";
    const bool is_fast = bit_width_ref(fxr::abs_u64(a)) + bit_width_ref(fxr::abs_u64(b)) <= 62;
    fast += is_fast ? 1 : 0;
    slow += is_fast ? 0 : 1;
    saturated += got == kI64Max || got == kI64Min ? 1 : 0;
  }
  EXPECT_GT(fast, 5000) << "fast-path cases";
  EXPECT_GT(slow, 5000) << "128-bit slow-path cases";
  EXPECT_GT(saturated, 500) << "saturating cases";
}

TEST(WideMath, MulDivRoundTiesGoAwayFromZero) {
  Rng rng(24);
  for (int i = 0; i < 20000; ++i) {
    // a * b = (2k + 1) * m and d = 2m: the quotient is exactly k + 1/2.
    const int64_t m = rng.uniform(1, rng.coin() ? 1000 : (int64_t{1} << 40));
    const int64_t k = rng.uniform(0, rng.coin() ? 1000 : (int64_t{1} << 20));
    const int64_t a = (2 * k + 1) * (rng.coin() ? 1 : -1);
    const int64_t b = m * (rng.coin() ? 1 : -1);
    const int64_t expected = (a < 0) != (b < 0) ? -(k + 1) : k + 1;
    ASSERT_EQ(fxr::mul_div_round(a, b, 2 * m), expected) << a << " * " << b << " / " << 2 * m;
    // The same tie through the slow path: scale a and d by 2^30 (product > 2^62).
    const int64_t big = int64_t{1} << 30;
    if (bit_width_ref(fxr::abs_u64(a)) + 30 + bit_width_ref(fxr::abs_u64(b)) > 62 &&
        bit_width_ref(static_cast<uint64_t>(m)) + 31 < 63) {
      ASSERT_EQ(fxr::mul_div_round(a * big, b, 2 * m * big), expected)
          << a * big << " * " << b << " / " << 2 * m * big;
    }
  }
  EXPECT_EQ(fxr::mul_div_round(1, 1, 2), 1);
  EXPECT_EQ(fxr::mul_div_round(-1, 1, 2), -1);
  EXPECT_EQ(fxr::mul_div_round(3, -1, 2), -2);
  EXPECT_EQ(fxr::mul_div_round(1, 1, 3), 0);
  EXPECT_EQ(fxr::mul_div_round(2, 1, 3), 1);
  EXPECT_EQ(fxr::mul_div_round(-2, 1, 3), -1);
}

TEST(WideMath, MulDivRoundSaturatesAtTheInt64Range) {
  EXPECT_EQ(fxr::mul_div_round(kI64Max, kI64Max, 1), kI64Max);
  EXPECT_EQ(fxr::mul_div_round(kI64Max, kI64Min, 1), kI64Min);
  EXPECT_EQ(fxr::mul_div_round(kI64Min, -1, 1), kI64Max);  // 2^63 does not fit
  EXPECT_EQ(fxr::mul_div_round(kI64Min, 1, 1), kI64Min);   // -2^63 does
  EXPECT_EQ(fxr::mul_div_round(kI64Min, 3, 3), kI64Min);
  EXPECT_EQ(fxr::mul_div_round(kI64Max, 2, 2), kI64Max);
  EXPECT_EQ(fxr::mul_div_round(kI64Max, -3, 3), -kI64Max);
  EXPECT_EQ(fxr::mul_div_round(kI64Min, kI64Min, kI64Max), kI64Max);
  // (2^63 - 1) * 2^62 / (2^62 - 1) = 2^63 + 1.000.. -> saturates
  EXPECT_EQ(fxr::mul_div_round(kI64Max, int64_t{1} << 62, (int64_t{1} << 62) - 1), kI64Max);
  // (2^63 - 1) * (2^62 - 1) / 2^62 = 2^63 - 3 + 2^-62: just inside the range
  EXPECT_TRUE(
      IsRoundedQuotient(Wide(kI64Max) * Wide((int64_t{1} << 62) - 1), Wide(int64_t{1} << 62),
                        fxr::mul_div_round(kI64Max, (int64_t{1} << 62) - 1, int64_t{1} << 62),
                        Tie::kAwayFromZero, kI64Min, kI64Max));
  EXPECT_EQ(fxr::mul_div_round(0, kI64Min, 7), 0);
  EXPECT_EQ(fxr::mul_div_round(kI64Min, 0, 7), 0);
}

TEST(WideMath, DivRoundTiesAwayFromZero) {
  Rng rng(25);
  for (int i = 0; i < 30000; ++i) {
    int64_t n = rng.log_uniform(62, true);
    int64_t d = rng.log_uniform(rng.coin() ? 8 : 62, true);
    d = d == 0 ? 3 : d;
    const int64_t got = fxr::div_round(n, d);
    ASSERT_TRUE(IsRoundedQuotient(n, d, got, Tie::kAwayFromZero, kI64Min, kI64Max))
        << "div_round(" << n << ", " << d << ")";
    n = 2 * n + 1;                                       // an odd numerator over 2: a tie
    const int64_t away = n > 0 ? n / 2 + 1 : n / 2 - 1;  // n odd: n / 2 truncates toward 0
    ASSERT_EQ(fxr::div_round(n, 2), away) << n << " / 2";
    ASSERT_EQ(fxr::div_round(n, -2), -away) << n << " / -2";
  }
  EXPECT_EQ(fxr::div_round(kI64Max, 1), kI64Max);
  EXPECT_EQ(fxr::div_round(kI64Min, 1), kI64Min);
  EXPECT_EQ(fxr::div_round(kI64Max, -1), -kI64Max);
}

TEST(WideMath, DivRoundHalfEvenTiesToEven) {
  Rng rng(26);
  for (int i = 0; i < 30000; ++i) {
    const int64_t n = rng.log_uniform(62, true);
    int64_t d = rng.log_uniform(rng.coin() ? 6 : 62, false);
    d = d == 0 ? 2 : d;
    const int64_t got = fxr::div_round_half_even(n, d);
    ASSERT_TRUE(IsRoundedQuotient(n, d, got, Tie::kToEven, kI64Min, kI64Max))
        << "div_round_half_even(" << n << ", " << d << ")";
  }
  const int64_t cases[][3] = {{1, 2, 0},
                              {3, 2, 2},
                              {5, 2, 2},
                              {7, 2, 4},
                              {-1, 2, 0},
                              {-3, 2, -2},
                              {-5, 2, -2},
                              {-7, 2, -4},
                              {5, 10, 0},
                              {15, 10, 2},
                              {kI64Max, 1, kI64Max},
                              {-kI64Max, 2, -(int64_t{1} << 62)}};
  for (const auto& c : cases) {
    EXPECT_EQ(fxr::div_round_half_even(c[0], c[1]), c[2]) << c[0] << " / " << c[1];
  }
}

TEST(WideMath, IntegerSquareRootsFloorAndNearest) {
  Rng rng(27);
  auto check = [](uint64_t n) -> ::testing::AssertionResult {
    const uint64_t f = fxr::isqrt_floor(n);
    const Wide wn = Wide::from_u64(n);
    if (!(Wide::from_u64(f) * Wide::from_u64(f) <= wn &&
          wn < Wide::from_u64(f + 1) * Wide::from_u64(f + 1))) {
      return ::testing::AssertionFailure() << "isqrt_floor(" << n << ") = " << f;
    }
    const uint64_t r = fxr::isqrt_round(n);
    // r = round(sqrt(n)) <=> (2r - 1)^2 <= 4n < (2r + 1)^2 (r = 0 only for n = 0).
    const Wide lo = Wide::from_u64(2 * r) - Wide(1);
    const Wide hi = Wide::from_u64(2 * r) + Wide(1);
    const bool ok = r == 0 ? n == 0 : lo * lo <= wn.shl(2) && wn.shl(2) < hi * hi;
    if (!ok) {
      return ::testing::AssertionFailure() << "isqrt_round(" << n << ") = " << r;
    }
    return ::testing::AssertionSuccess();
  };
  EXPECT_EQ(fxr::isqrt_floor(~uint64_t{0}), 0xFFFFFFFFu);
  EXPECT_EQ(fxr::isqrt_round(~uint64_t{0}), uint64_t{1} << 32);
  for (uint64_t k : {uint64_t{0}, uint64_t{1}, uint64_t{2}, uint64_t{3}, uint64_t{1000},
                     uint64_t{0xFFFFFFFFu}, uint64_t{0xFFFFFFFEu}, uint64_t{1} << 31}) {
    for (uint64_t n : {k * k, k * k + k, k * k + k + 1, k * k + 1, k * k - 1}) {
      EXPECT_TRUE(check(n));
    }
  }
  for (int i = 0; i < 50000; ++i) {
    ASSERT_TRUE(check(rng.bits() >> rng.uniform(0, 63)));
  }
}

// ---------------------------------------------------------------------------------------------
// fixed.hpp

TEST(FixedPoint, ShiftRoundTiesTowardPlusInfinity) {
  Rng rng(31);
  for (int i = 0; i < 30000; ++i) {
    const int64_t v = rng.log_uniform(61, true);
    const int shift = static_cast<int>(rng.uniform(1, 40));
    ASSERT_TRUE(IsRoundedQuotient(v, Wide::pow2(shift), fxr::shift_round(v, shift),
                                  Tie::kTowardPositive, kI64Min, kI64Max))
        << "shift_round(" << v << ", " << shift << ")";
  }
  EXPECT_EQ(fxr::shift_round(1, 1), 1);    // 0.5
  EXPECT_EQ(fxr::shift_round(-1, 1), 0);   // -0.5
  EXPECT_EQ(fxr::shift_round(-3, 1), -1);  // -1.5
  EXPECT_EQ(fxr::shift_round(3, 1), 2);    // 1.5
  EXPECT_EQ(fxr::shift_round(-5, 2), -1);  // -1.25
}

TEST(FixedPoint, ShiftRoundLeftShiftsAreExactAndSaturate) {
  EXPECT_EQ(fxr::shift_round(3, 0), 3);
  EXPECT_EQ(fxr::shift_round(3, -4), 48);
  EXPECT_EQ(fxr::shift_round(-3, -4), -48);
  EXPECT_EQ(fxr::shift_round(-(int64_t{1} << 61), -2), kI64Min);  // exactly -2^63: fits
  EXPECT_EQ(fxr::shift_round(int64_t{1} << 61, -2), kI64Max);     // 2^63: saturates
  EXPECT_EQ(fxr::shift_round(-(int64_t{1} << 61) - 1, -2), kI64Min);
  EXPECT_EQ(fxr::shift_round((int64_t{1} << 62) - 1, -8), kI64Max);
  EXPECT_EQ(fxr::shift_round(-1, -63), kI64Min);
  EXPECT_EQ(fxr::shift_round(1, -63), kI64Max);
}

TEST(FixedPoint, FromIntFromRatioAndConvert) {
  EXPECT_EQ(Q16_16::from_int(32767).raw(), 32767 * 65536);
  EXPECT_EQ(Q16_16::from_int(-32768).raw(), kI32Min);
  EXPECT_EQ(Q16_16::from_int(32768).raw(), kI32Max);
  EXPECT_EQ(Q16_16::from_int(-32769).raw(), kI32Min);
  EXPECT_EQ((Fixed<int64_t, 16>::from_int(kI64Max).raw()), kI64Max);
  EXPECT_EQ((Fixed<int64_t, 16>::from_int(kI64Min).raw()), kI64Min);
  EXPECT_EQ(Q1_30::from_int(1).raw(), 1 << 30);
  EXPECT_EQ(Q1_30::from_int(2).raw(), kI32Max);

  EXPECT_EQ(Q16_16::from_ratio(1, 3).raw(), 21845);  // 21845.33
  EXPECT_EQ(Q16_16::from_ratio(2, 3).raw(), 43691);  // 43690.67
  EXPECT_EQ(Q16_16::from_ratio(-2, 3).raw(), -43691);
  EXPECT_EQ(Q16_16::from_ratio(2, -3).raw(), -43691);
  EXPECT_EQ(Q16_16::from_ratio(-2, -3).raw(), 43691);
  EXPECT_EQ(Q16_16::from_ratio(1, 1 << 17).raw(), 1);  // 0.5 raw: away from zero
  EXPECT_EQ(Q16_16::from_ratio(-1, 1 << 17).raw(), -1);
  EXPECT_EQ(Q16_16::from_ratio(1, -(1 << 17)).raw(), -1);
  EXPECT_EQ(Q16_16::from_ratio(1 << 20, 1).raw(), kI32Max);
  EXPECT_EQ(Q16_16::from_ratio(-(1 << 20), 1).raw(), kI32Min);

  // Narrowing: nearest, ties toward +inf (as mul).
  EXPECT_EQ((Q16_16::from_raw(128).convert<int32_t, 8>().raw()), 1);
  EXPECT_EQ((Q16_16::from_raw(-128).convert<int32_t, 8>().raw()), 0);
  EXPECT_EQ((Q16_16::from_raw(-129).convert<int32_t, 8>().raw()), -1);
  EXPECT_EQ((Q16_16::from_raw(383).convert<int32_t, 8>().raw()), 1);
  // Widening: exact, or saturated when the value does not fit.
  EXPECT_EQ((Q16_16::from_raw(3).convert<int32_t, 30>().raw()), 3 << 14);
  EXPECT_EQ((Q16_16::from_int(3).convert<int32_t, 30>().raw()), kI32Max);
  EXPECT_EQ((Q16_16::from_int(-3).convert<int32_t, 30>().raw()), kI32Min);
  EXPECT_EQ((Fixed<int64_t, 8>::from_raw(int64_t{1} << 40).convert<int64_t, 16>().raw()),
            int64_t{1} << 48);
  EXPECT_EQ((Fixed<int64_t, 8>::from_raw(int64_t{1} << 60).convert<int64_t, 16>().raw()), kI64Max)
      << "2^68 does not fit int64: saturate, do not wrap";
  EXPECT_EQ((Fixed<int64_t, 8>::from_raw(-(int64_t{1} << 60)).convert<int64_t, 16>().raw()),
            kI64Min);
  EXPECT_EQ((Fixed<int64_t, 0>::from_raw(kI64Max).convert<int32_t, 16>().raw()), kI32Max);

  EXPECT_EQ(fxr::saturate_to<int32_t>(kI64Min), kI32Min);
  EXPECT_EQ(fxr::saturate_to<int32_t>(kI64Max), kI32Max);
  EXPECT_EQ(fxr::saturate_to<int32_t>(-5), -5);
}

template <class Out, class A, class B>
void check_mul(Rng& rng, int count) {
  using OutRaw = typename Out::raw_type;
  const int shift = A::kFracBits + B::kFracBits - Out::kFracBits;
  const int64_t lo = fxr::FixedLimits<OutRaw>::min;
  const int64_t hi = fxr::FixedLimits<OutRaw>::max;
  for (int i = 0; i < count; ++i) {
    const A a = A::from_raw(random_raw32(rng));
    const B b = B::from_raw(random_raw32(rng));
    const int64_t got = fxr::fixed_mul<Out>(a, b).raw();
    Wide num = Wide(a.raw()) * Wide(b.raw());
    Wide den(1);
    if (shift >= 0) {
      den = Wide::pow2(shift);
    } else {
      num = num.shl(-shift);
    }
    ASSERT_TRUE(IsRoundedQuotient(num, den, got, Tie::kTowardPositive, lo, hi))
        << "fixed_mul Q." << A::kFracBits << " raw " << a.raw() << " * Q." << B::kFracBits
        << " raw " << b.raw() << " -> Q." << Out::kFracBits;
  }
}

TEST(FixedPoint, MulRoundsToNearestTiesUpAndSaturates) {
  Rng rng(32);
  check_mul<Q16_16, Q16_16, Q16_16>(rng, 8000);
  check_mul<Q1_30, Q1_30, Q1_30>(rng, 8000);
  check_mul<Q16_16, Q1_30, Q16_16>(rng, 8000);
  check_mul<Q2_29, Q2_29, Q1_30>(rng, 8000);
  check_mul<Fixed<int64_t, 32>, Q16_16, Q16_16>(rng, 8000);            // widening: exact
  check_mul<Fixed<int32_t, 0>, Q1_30, Q1_30>(rng, 8000);               // shift 60
  check_mul<Q16_16, Fixed<int32_t, 4>, Fixed<int32_t, 4>>(rng, 8000);  // left shift by 8
  check_mul<Fixed<int64_t, 40>, Fixed<int32_t, 4>, Fixed<int32_t, 4>>(rng, 8000);  // by 32
}

TEST(FixedPoint, MulTieAndSaturationCases) {
  const Q16_16 half = Q16_16::from_raw(1 << 15);
  EXPECT_EQ(fxr::fixed_mul<Q16_16>(half, Q16_16::from_raw(1)).raw(), 1);    // 0.5 raw -> 1
  EXPECT_EQ(fxr::fixed_mul<Q16_16>(half, Q16_16::from_raw(-1)).raw(), 0);   // -0.5 -> 0
  EXPECT_EQ(fxr::fixed_mul<Q16_16>(half, Q16_16::from_raw(-3)).raw(), -1);  // -1.5 -> -1
  EXPECT_EQ(fxr::fixed_mul<Q16_16>(half, Q16_16::from_raw(3)).raw(), 2);    // 1.5 -> 2
  EXPECT_EQ(fxr::fixed_mul<Q16_16>(Q16_16::from_int(200), Q16_16::from_int(200)).raw(), kI32Max);
  EXPECT_EQ(fxr::fixed_mul<Q16_16>(Q16_16::from_int(-200), Q16_16::from_int(200)).raw(), kI32Min);
  // (2^31 - 1)^2 / 2^8 in Q.16 needs 2^70: must saturate, not wrap (the product shifted left
  // by 8 overflows 64 bits).
  const auto big = Fixed<int32_t, 4>::from_raw(std::numeric_limits<int32_t>::max());
  const auto neg = Fixed<int32_t, 4>::from_raw(std::numeric_limits<int32_t>::min());
  EXPECT_EQ(fxr::fixed_mul<Q16_16>(big, big).raw(), kI32Max);
  EXPECT_EQ(fxr::fixed_mul<Q16_16>(big, neg).raw(), kI32Min);
  EXPECT_EQ((fxr::fixed_mul<Fixed<int64_t, 40>>(big, big).raw()), kI64Max);
}

template <class Out, class A, class B>
void check_div(Rng& rng, int count) {
  using OutRaw = typename Out::raw_type;
  const int shift = Out::kFracBits - A::kFracBits + B::kFracBits;
  const int64_t lo = fxr::FixedLimits<OutRaw>::min;
  const int64_t hi = fxr::FixedLimits<OutRaw>::max;
  for (int i = 0; i < count; ++i) {
    const A a = A::from_raw(random_raw32(rng));
    const B b = B::from_raw(random_raw32(rng));
    const int64_t got = fxr::fixed_div<Out>(a, b).raw();
    if (b.raw() == 0) {
      ASSERT_EQ(got, a.raw() == 0 ? 0 : a.raw() > 0 ? hi : lo) << "division by zero of " << a.raw();
      continue;
    }
    ASSERT_TRUE(
        IsRoundedQuotient(Wide(a.raw()).shl(shift), Wide(b.raw()), got, Tie::kAwayFromZero, lo, hi))
        << "fixed_div Q." << A::kFracBits << " raw " << a.raw() << " / Q." << B::kFracBits
        << " raw " << b.raw() << " -> Q." << Out::kFracBits;
  }
}

TEST(FixedPoint, DivRoundsToNearestTiesAwayAndSaturates) {
  Rng rng(33);
  check_div<Q16_16, Q16_16, Q16_16>(rng, 8000);
  check_div<Q1_30, Q1_30, Q1_30>(rng, 8000);
  check_div<Q1_30, Q16_16, Q16_16>(rng, 8000);
  check_div<Fixed<int64_t, 32>, Q16_16, Q16_16>(rng, 8000);
  check_div<Fixed<int32_t, 0>, Fixed<int32_t, 0>, Fixed<int32_t, 0>>(rng, 8000);
  using I = Fixed<int32_t, 0>;
  EXPECT_EQ(fxr::fixed_div<I>(I::from_raw(3), I::from_raw(2)).raw(), 2);
  EXPECT_EQ(fxr::fixed_div<I>(I::from_raw(-3), I::from_raw(2)).raw(), -2);
  EXPECT_EQ(fxr::fixed_div<I>(I::from_raw(5), I::from_raw(-2)).raw(), -3);
  EXPECT_EQ(fxr::fixed_div<I>(I::from_raw(-5), I::from_raw(-2)).raw(), 3);
  EXPECT_EQ(fxr::fixed_div<I>(I::from_raw(0), I::from_raw(0)).raw(), 0);
  EXPECT_EQ(fxr::fixed_div<I>(I::from_raw(7), I::from_raw(0)).raw(), kI32Max);
  EXPECT_EQ(fxr::fixed_div<I>(I::from_raw(-7), I::from_raw(0)).raw(), kI32Min);
  EXPECT_EQ(
      fxr::fixed_div<I>(I::from_raw(std::numeric_limits<int32_t>::min()), I::from_raw(-1)).raw(),
      kI32Max);
}

TEST(FixedPoint, RecipRoundsToNearestTiesAway) {
  Rng rng(34);
  for (int i = 0; i < 30000; ++i) {
    const Q16_16 a = Q16_16::from_raw(random_raw32(rng));
    const int64_t got = fxr::fixed_recip<Q16_16>(a).raw();
    if (a.raw() == 0) {
      ASSERT_EQ(got, kI32Max);
      continue;
    }
    ASSERT_TRUE(
        IsRoundedQuotient(Wide::pow2(32), Wide(a.raw()), got, Tie::kAwayFromZero, kI32Min, kI32Max))
        << "1 / raw " << a.raw();
    const Q1_30 b = Q1_30::from_raw(random_raw32(rng));
    if (b.raw() != 0) {
      ASSERT_TRUE(IsRoundedQuotient(Wide::pow2(46), Wide(b.raw()),
                                    fxr::fixed_recip<Q16_16>(b).raw(), Tie::kAwayFromZero, kI32Min,
                                    kI32Max))
          << "1 / Q1.30 raw " << b.raw();
    }
  }
  EXPECT_EQ(fxr::fixed_recip<Q16_16>(Q16_16::from_int(2)).raw(), 1 << 15);
  EXPECT_EQ(fxr::fixed_recip<Q16_16>(Q16_16::from_int(-4)).raw(), -(1 << 14));
  EXPECT_EQ(fxr::fixed_recip<Q16_16>(Q16_16::from_raw(1 << 17)).raw(), 1 << 15);
  EXPECT_EQ(fxr::fixed_recip<Q16_16>(Q16_16::from_raw(0)).raw(), kI32Max);
  EXPECT_EQ(fxr::fixed_recip<Q16_16>(Q16_16::from_raw(1)).raw(), kI32Max);  // 2^32 saturates
  // 2^32 / 3 = 1431655765.33 -> 1431655765
  EXPECT_EQ(fxr::fixed_recip<Q16_16>(Q16_16::from_raw(3)).raw(), 1431655765);
}

template <int F>
void check_sqrt(Rng& rng, int count) {
  using T = Fixed<int32_t, F>;
  for (int i = 0; i < count; ++i) {
    const int32_t raw = random_raw32(rng);
    const int64_t got = fxr::fixed_sqrt(T::from_raw(raw)).raw();
    if (raw <= 0) {
      ASSERT_EQ(got, 0) << "sqrt of raw " << raw << " clamps to 0";
      continue;
    }
    // got = round(sqrt(raw * 2^F)) <=> (2 got - 1)^2 <= 4 n < (2 got + 1)^2.
    const Wide n4 = Wide(raw).shl(F + 2);
    const Wide lo = Wide(2 * got - 1);
    const Wide hi = Wide(2 * got + 1);
    ASSERT_TRUE(lo * lo <= n4 && n4 < hi * hi)
        << "fixed_sqrt Q." << F << " raw " << raw << " gave raw " << got;
  }
}

TEST(FixedPoint, SqrtRoundsToNearest) {
  Rng rng(35);
  check_sqrt<0>(rng, 8000);
  check_sqrt<8>(rng, 8000);
  check_sqrt<16>(rng, 8000);
  check_sqrt<30>(rng, 8000);
  check_sqrt<31>(rng, 8000);
  EXPECT_EQ(fxr::fixed_sqrt(Q16_16::from_int(4)).raw(), 2 << 16);
  EXPECT_EQ(fxr::fixed_sqrt(Q16_16::from_int(2)).raw(), 92682);  // 1.41421356 * 65536 = 92681.9
  EXPECT_EQ(fxr::fixed_sqrt(Q1_30::from_raw(1 << 28)).raw(), 1 << 29);  // sqrt(0.25) = 0.5
  EXPECT_EQ(fxr::fixed_sqrt(Q16_16::from_raw(-1)).raw(), 0);
  EXPECT_EQ(fxr::fixed_sqrt(Q16_16::from_raw(0)).raw(), 0);
}

template <class Out, int FA>
void check_rsqrt(Rng& rng, int count) {
  using OutRaw = typename Out::raw_type;
  const int64_t hi = fxr::FixedLimits<OutRaw>::max;
  const int log_n = 2 * Out::kFracBits + FA;
  for (int i = 0; i < count; ++i) {
    const int32_t raw = random_raw32(rng);
    const int64_t got = fxr::fixed_rsqrt<Out>(Fixed<int32_t, FA>::from_raw(raw)).raw();
    if (raw <= 0) {
      ASSERT_EQ(got, hi) << "rsqrt of raw " << raw << " saturates";
      continue;
    }
    // r = round(sqrt(N / a)), N = 2^log_n: (2r - 1)^2 a <= 4N < (2r + 1)^2 a, unless the
    // rounded value exceeds the maximum: 4N >= (2 max + 1)^2 a.
    const Wide a(raw);
    const Wide n4 = Wide::pow2(log_n + 2);
    const Wide top = Wide(hi).shl(1) + Wide(1);
    if (n4 >= top * top * a) {
      ASSERT_EQ(got, hi) << "rsqrt Q." << FA << " raw " << raw << " must saturate";
      continue;
    }
    const Wide lo = Wide(got).shl(1) - Wide(1);
    const Wide up = Wide(got).shl(1) + Wide(1);
    ASSERT_TRUE(lo * lo * a <= n4 && n4 < up * up * a)
        << "fixed_rsqrt Q." << FA << " raw " << raw << " -> Q." << Out::kFracBits << " gave "
        << got;
  }
}

TEST(FixedPoint, RsqrtRoundsToNearestAndSaturates) {
  Rng rng(36);
  check_rsqrt<Q16_16, 16>(rng, 8000);
  check_rsqrt<Q1_30, 0>(rng, 8000);
  check_rsqrt<Q2_29, 4>(rng, 8000);
  check_rsqrt<Q16_16, 30>(rng, 8000);
  check_rsqrt<Fixed<int64_t, 24>, 14>(rng, 8000);
  EXPECT_EQ(fxr::fixed_rsqrt<Q16_16>(Q16_16::from_int(4)).raw(), 1 << 15);
  EXPECT_EQ(fxr::fixed_rsqrt<Q16_16>(Q16_16::from_raw(1 << 14)).raw(), 2 << 16);  // 1/sqrt(1/4)
  EXPECT_EQ(fxr::fixed_rsqrt<Q16_16>(Q16_16::from_raw(0)).raw(), kI32Max);
  EXPECT_EQ(fxr::fixed_rsqrt<Q16_16>(Q16_16::from_raw(-5)).raw(), kI32Max);
  EXPECT_EQ(fxr::fixed_rsqrt<Q16_16>(Q16_16::from_raw(1)).raw(), 1 << 24);  // sqrt(2^16) * 2^16
}

// ---------------------------------------------------------------------------------------------
// snap.hpp: round half to even.

TEST(Snap, ShiftRoundHalfEvenMatchesTheExactRule) {
  Rng rng(41);
  for (int i = 0; i < 30000; ++i) {
    const int64_t v = rng.log_uniform(62, true);
    const int shift = static_cast<int>(rng.uniform(1, 30));
    ASSERT_TRUE(IsRoundedQuotient(v, Wide::pow2(shift), fxr::shift_round_half_even(v, shift),
                                  Tie::kToEven, kI64Min, kI64Max))
        << "shift_round_half_even(" << v << ", " << shift << ")";
  }
}

TEST(Snap, HalfSubpixelsRoundToEven) {
  // Q16.16 pixels to S = 8: one subpixel is 256 raw units, half a subpixel 128.
  struct Case {
    int32_t raw;
    int32_t subpixels;
  };
  const Case cases[] = {
      {128, 0},    // 0.5 -> 0
      {384, 2},    // 1.5 -> 2
      {640, 2},    // 2.5 -> 2
      {896, 4},    // 3.5 -> 4
      {-128, 0},   // -0.5 -> 0
      {-384, -2},  // -1.5 -> -2
      {-640, -2},  // -2.5 -> -2
      {-896, -4},  // -3.5 -> -4
      {129, 1},    // just above 0.5
      {639, 2},    // just below 2.5
      {641, 3},    // just above 2.5
      {-641, -3},  // just below -2.5
      {-639, -2},  // just above -2.5
      {256 * 1000 + 128, 1000},
      {256 * 1001 + 128, 1002},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(fxr::snap_to_subpixel<8>(Q16_16::from_raw(c.raw)), c.subpixels)
        << "Q16.16 raw " << c.raw << " (" << c.raw / 256.0 << " subpixels at S = 8)";
    // The same positions at S = 4: scale the raw value by 16 (a subpixel is 4096 raw units).
    EXPECT_EQ(fxr::snap_to_subpixel<4>(Q16_16::from_raw(c.raw * 16)), c.subpixels)
        << "Q16.16 raw " << c.raw * 16 << " at S = 4";
  }
  // Whole pixels and exact subpixels are unchanged; the same format is the identity.
  EXPECT_EQ(fxr::snap_to_subpixel<8>(Q16_16::from_raw(3 << 15)), 384);  // 1.5 px
  EXPECT_EQ(fxr::snap_to_subpixel<4>(Q16_16::from_int(-7)), -7 * 16);
  EXPECT_EQ((fxr::snap_to_subpixel<8>(Fixed<int32_t, 8>::from_raw(-12345))), -12345);
  // Far outside the int32 range: saturates (the guard band check then rejects it).
  EXPECT_EQ((fxr::snap_to_subpixel<8>(Fixed<int64_t, 16>::from_raw(kI64Max))), kI32Max);
  EXPECT_EQ((fxr::snap_to_subpixel<8>(Fixed<int64_t, 16>::from_raw(kI64Min))), kI32Min);
}

}  // namespace
}  // namespace fxr_test
