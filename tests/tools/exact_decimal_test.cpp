// Exact decimal parsing and round-half-to-even snapping (tools/fxr/render/exact_decimal.hpp).
#include "render/exact_decimal.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "fxr/snap.hpp"

namespace fxr::tools {
namespace {

/// Parse `text` (which must be a number) and round it to `bits` fraction bits.
int64_t fixed(const std::string& text, int bits) {
  ExactDecimal d;
  EXPECT_EQ(parse_exact_decimal(text, &d), DecimalError::kOk) << text;
  EXPECT_FALSE(d.too_large) << text;
  return round_half_even_to_fixed(d, bits);
}

DecimalError parse_error(const std::string& text) {
  ExactDecimal d;
  return parse_exact_decimal(text, &d);
}

TEST(ExactDecimal, HalfSubpixelTiesRoundToEven) {
  EXPECT_EQ(fixed("0.001953125", 8), 0);  // 0.5 subpixel -> 0 (even)
  EXPECT_EQ(fixed("0.005859375", 8), 2);  // 1.5 subpixels -> 2
  EXPECT_EQ(fixed("0.009765625", 8), 2);  // 2.5 subpixels -> 2
  EXPECT_EQ(fixed("0.013671875", 8), 4);  // 3.5 subpixels -> 4
  EXPECT_EQ(fixed("10.001953125", 8), 2560);
  EXPECT_EQ(fixed("10.005859375", 8), 2562);
}

TEST(ExactDecimal, NegativeValuesRoundSymmetrically) {
  EXPECT_EQ(fixed("-0.001953125", 8), 0);
  EXPECT_EQ(fixed("-0.005859375", 8), -2);
  EXPECT_EQ(fixed("-0.0029296875", 8), -1);  // -0.75 subpixel
  EXPECT_EQ(fixed("-0.0009765625", 8), 0);   // -0.25 subpixel
  EXPECT_EQ(fixed("-1.5", 8), -384);
  EXPECT_EQ(fixed("-2048", 8), -524288);
  EXPECT_EQ(fixed("-0", 8), 0);
}

TEST(ExactDecimal, NonTiesRoundToNearest) {
  EXPECT_EQ(fixed("0.0029296875", 8), 1);  // 0.75
  EXPECT_EQ(fixed("0.0009765625", 8), 0);  // 0.25
  EXPECT_EQ(fixed("0.1", 8), 26);          // 25.6
  EXPECT_EQ(fixed("0.1", 4), 2);           // 1.6
  EXPECT_EQ(fixed("12.34", 8), 3159);      // 3159.04
}

TEST(ExactDecimal, DigitsBeyondTheTieDecideIt) {
  // Past the 64 kept digits only the sticky flag remains: it still breaks the tie.
  const std::string tie = "0.001953125";
  EXPECT_EQ(fixed(tie + std::string(80, '0') + "1", 8), 1);
  EXPECT_EQ(fixed(tie + std::string(80, '0'), 8), 0);
  EXPECT_EQ(fixed("0.005859374" + std::string(80, '9'), 8), 1);
  // Just above and just below the 0.5-subpixel tie, far past what a double can hold.
  EXPECT_EQ(fixed("0.00195312500000000000000000000000000000000001", 8), 1);
  EXPECT_EQ(fixed("0.00195312499999999999999999999999999999999999", 8), 0);
  EXPECT_EQ(fixed("0.001953125000000000000000000000000000000000000", 8), 0);  // still the tie
  EXPECT_EQ(fixed("0.005859374999999999999999999999999999999999999", 8), 1);
}

TEST(ExactDecimal, OtherSubpixelBits) {
  EXPECT_EQ(fixed("0.03125", 4), 0);  // 0.5 / 16
  EXPECT_EQ(fixed("0.09375", 4), 2);  // 1.5 / 16
  EXPECT_EQ(fixed("0.015625", 5), 0);
  EXPECT_EQ(fixed("0.046875", 5), 2);
}

TEST(ExactDecimal, Q1_30DepthTies) {
  EXPECT_EQ(fixed("1", 30), int64_t{1} << 30);
  EXPECT_EQ(fixed("0.5", 30), int64_t{1} << 29);
  EXPECT_EQ(fixed("0.0000000004656612873077392578125", 30), 0);  // 2^-31: a tie -> 0
  EXPECT_EQ(fixed("0.0000000013969838619232177734375", 30), 2);  // 3 * 2^-31 -> 2
  EXPECT_EQ(fixed("0.00000000046566128730773925781250001", 30), 1);
}

TEST(ExactDecimal, Q8_8Colour) {
  EXPECT_EQ(fixed("255", 8), 65280);
  EXPECT_EQ(fixed("254.998", 8), 65279);        // 65279.488
  EXPECT_EQ(fixed("0.001953125", 8), 0);        // tie -> even
  EXPECT_EQ(fixed("127.501953125", 8), 32640);  // 32640.5 -> 32640
}

TEST(ExactDecimal, TimesAFactorRoundsTheExactProductHalfToEven) {
  // Every value k / 1000 in [0, 1] (many ties: k / 1000 * 255 = n + 1/2 where 2 * 255 k / 1000
  // is odd) against integer arithmetic: round(255 k / 1000), half to even.
  for (int64_t k = 0; k <= 1000; ++k) {
    const std::string text =
        std::to_string(k / 1000) + "." + std::to_string(1000 + k % 1000).substr(1);
    ExactDecimal d;
    ASSERT_EQ(parse_exact_decimal(text, &d), DecimalError::kOk) << text;
    const int64_t n = 255 * k;
    int64_t want = n / 1000;
    const int64_t r = n % 1000;
    if (r > 500 || (r == 500 && (want & 1) != 0)) {
      ++want;
    }
    EXPECT_EQ(round_half_even_times(d, 255), want) << text;
  }
  ExactDecimal d;
  ASSERT_EQ(parse_exact_decimal("-2.5", &d), DecimalError::kOk);
  EXPECT_EQ(round_half_even_times(d, 3), -8);  // -7.5 -> -8
  ASSERT_EQ(parse_exact_decimal("12.5", &d), DecimalError::kOk);
  EXPECT_EQ(round_half_even_times(d, 1), 12);
}

TEST(ExactDecimal, ExponentsAreAcceptedExactly) {
  EXPECT_EQ(fixed("1e2", 8), 25600);
  EXPECT_EQ(fixed("2.5E-1", 8), 64);
  EXPECT_EQ(fixed("1e+1", 8), 2560);
  EXPECT_EQ(fixed("1953125e-9", 8), 0);  // the 0.5-subpixel tie again
  EXPECT_EQ(fixed("5859375E-9", 8), 2);
  EXPECT_EQ(fixed("0.0001e4", 8), 256);
  EXPECT_EQ(fixed("0e999999999999", 8), 0);
  EXPECT_EQ(fixed("1e-999999999999", 8), 0);
}

TEST(ExactDecimal, AcceptedSpellings) {
  EXPECT_EQ(fixed(".5", 8), 128);
  EXPECT_EQ(fixed("5.", 8), 1280);
  EXPECT_EQ(fixed("+3", 8), 768);
  EXPECT_EQ(fixed("0003.2500", 8), 832);
}

TEST(ExactDecimal, RejectsWhatIsNotADecimal) {
  for (const char* bad : {"", "-", "+", ".", "e5", "1e", "1e+", "1.2.3", "0x10", "1,5", "--1",
                          "+-1", "1 ", " 1", "1f", "abc", "1e5.0", "0x1p3", "½"}) {
    EXPECT_EQ(parse_error(bad), DecimalError::kNotANumber) << "'" << bad << "'";
  }
}

TEST(ExactDecimal, RecognisesNanAndInfinity) {
  for (const char* bad :
       {"nan", "NaN", "-nan", "NAN(123)", "inf", "-Inf", "+INF", "infinity", "Infinity"}) {
    EXPECT_EQ(parse_error(bad), DecimalError::kNanOrInfinity) << bad;
  }
}

TEST(ExactDecimal, HugeValuesAreFlaggedNotWrapped) {
  ExactDecimal d;
  ASSERT_EQ(parse_exact_decimal("1e9", &d), DecimalError::kOk);
  EXPECT_TRUE(d.too_large);
  ASSERT_EQ(parse_exact_decimal("-123456789012345678901234567890", &d), DecimalError::kOk);
  EXPECT_TRUE(d.too_large);
  EXPECT_TRUE(d.negative);
  ASSERT_EQ(parse_exact_decimal("999999999.5", &d), DecimalError::kOk);
  EXPECT_FALSE(d.too_large);
  EXPECT_EQ(d.integer, 999999999u);
  EXPECT_EQ(d.fraction, "5");
  EXPECT_EQ(round_half_even_to_fixed(d, 31), (int64_t{999999999} << 31) + (int64_t{1} << 30));
}

TEST(ExactDecimal, KeepsDigitsAndTheStickyTail) {
  ExactDecimal d;
  ASSERT_EQ(parse_exact_decimal("12e3", &d), DecimalError::kOk);
  EXPECT_EQ(d.integer, 12000u);
  EXPECT_TRUE(d.fraction.empty());
  ASSERT_EQ(parse_exact_decimal("1.2500e-2", &d), DecimalError::kOk);
  EXPECT_EQ(d.integer, 0u);
  EXPECT_EQ(d.fraction, "0125");  // trailing zeros dropped
  EXPECT_FALSE(d.sticky);
  ASSERT_EQ(parse_exact_decimal("1e-70", &d), DecimalError::kOk);
  EXPECT_TRUE(d.fraction.empty());
  EXPECT_TRUE(d.sticky);
  EXPECT_FALSE(d.is_zero());
  ASSERT_EQ(parse_exact_decimal("0.000e-70", &d), DecimalError::kOk);
  EXPECT_TRUE(d.is_zero());
}

TEST(ExactDecimal, CompareWithInteger) {
  auto cmp = [](const char* text, int64_t bound) {
    ExactDecimal d;
    EXPECT_EQ(parse_exact_decimal(text, &d), DecimalError::kOk);
    return compare_with_integer(d, bound);
  };
  EXPECT_EQ(cmp("255", 255), 0);
  EXPECT_EQ(cmp("255.0000000000000000000000000000000000001", 255), 1);
  EXPECT_EQ(cmp("254.9999999999999999999999999999999999999", 255), -1);
  EXPECT_EQ(cmp("-0", 0), 0);
  EXPECT_EQ(cmp("-0.0001", 0), -1);
  EXPECT_EQ(cmp("1e-40", 0), 1);
  EXPECT_EQ(cmp("-3", -2), -1);
  EXPECT_EQ(cmp("-1.5", -2), 1);
  EXPECT_EQ(cmp("-2", -2), 0);
  EXPECT_EQ(cmp("1e30", 1), 1);
  EXPECT_EQ(cmp("-1e30", 0), -1);
}

/// Every multiple of 2^-12 in a range, written out as its exact decimal expansion, must snap
/// exactly as the core's own shift_round_half_even does on the binary value.
TEST(ExactDecimal, AgreesWithCoreSnappingOnExactBinaryValues) {
  for (int64_t n = -20000; n <= 20000; ++n) {
    // n / 4096 = n * 244140625 / 10^12 exactly.
    const uint64_t scaled = static_cast<uint64_t>(n < 0 ? -n : n) * 244140625u;
    std::string frac = std::to_string(scaled % 1000000000000u);
    frac.insert(0, 12 - frac.size(), '0');
    const std::string text =
        (n < 0 ? "-" : "") + std::to_string(scaled / 1000000000000u) + "." + frac;
    for (int s = 4; s <= 8; ++s) {
      ASSERT_EQ(fixed(text, s), shift_round_half_even(n, 12 - s)) << text << " S=" << s;
    }
  }
}

}  // namespace
}  // namespace fxr::tools
