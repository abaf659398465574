// Exact decimal numbers and their rounding to binary fixed point.
//
// A triangle file gives positions like "12.3" that must snap to the subpixel grid exactly as
// the numeric contract says (round half to even of the decimal value), so numbers are never
// read through double: "0.1" is not a double, and a double rounding step could move a value
// that lies exactly on a half-subpixel tie. Instead the text is kept as its digits, and
// value * 2^F is formed by doubling the fraction's decimal digits F times (each doubling
// carries one bit into the integer part), which is exact and needs no wide integers (the
// tool also runs on 32-bit armhf, which has no __int128).
//
// Only the first kFractionDigits = 64 fractional digits are kept, plus a "sticky" flag for
// any nonzero digit after them. That is exact for every F <= 63: a grid point k / 2^F has at
// most F decimal digits and a tie (2k + 1) / 2^(F+1) at most F + 1, so both lie on the
// 10^-64 lattice; the true value lies strictly between the kept value and the next lattice
// point when the sticky flag is set, and no grid or tie point can lie in that gap.
#ifndef FXR_TOOLS_EXACT_DECIMAL_HPP
#define FXR_TOOLS_EXACT_DECIMAL_HPP

#include <cstdint>
#include <string>
#include <string_view>

namespace fxr::tools {

struct ExactDecimal {
  static constexpr int kFractionDigits = 64;
  /// Integer parts of this many digits or more (|value| >= 10^9) are "too large": no field
  /// accepts them, and the limit keeps integer * 2^31 inside int64_t.
  static constexpr int kMaxIntegerDigits = 9;

  bool negative = false;
  uint32_t integer = 0;    ///< the integer part of |value| (< 10^9)
  std::string fraction;    ///< fractional digits '0'..'9', at most 64, no trailing zeros
  bool sticky = false;     ///< a nonzero digit follows the 64th fractional digit
  bool too_large = false;  ///< |value| >= 10^9: integer and fraction are not meaningful

  bool is_zero() const { return !too_large && integer == 0 && fraction.empty() && !sticky; }
};

enum class DecimalError { kOk, kNotANumber, kNanOrInfinity };

/// Parse [+-]digits[.digits][(e|E)[+-]digits] (".5" and "5." are accepted) exactly.
/// Hexadecimal, "nan", "inf" and anything else strtod would also take are rejected.
DecimalError parse_exact_decimal(std::string_view text, ExactDecimal* out);

/// |value| * 2^frac_bits rounded to nearest, ties to even, with the sign applied (round half
/// to even is symmetric). Requires !too_large and 0 <= frac_bits <= 31, so |result| < 2^61.
int64_t round_half_even_to_fixed(const ExactDecimal& value, int frac_bits);

/// |value| * factor rounded to nearest, ties to even, with the sign applied, for a value
/// with no digit beyond the 64 kept (!sticky: the product of the kept digits is then the
/// exact product) and !too_large, 1 <= factor <= 10^6 (so |result| < 2^50).
int64_t round_half_even_times(const ExactDecimal& value, uint32_t factor);

/// Compare the exact value with the integer `bound` (|bound| < 10^9): -1, 0 or +1.
/// too_large values compare by their sign.
int compare_with_integer(const ExactDecimal& value, int64_t bound);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_EXACT_DECIMAL_HPP
