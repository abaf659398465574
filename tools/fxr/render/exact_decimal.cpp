#include "render/exact_decimal.hpp"

#include <string>

namespace fxr::tools {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

/// "nan", "inf" or "infinity" in any case (what strtod would read as non-finite), so the
/// error can say what is wrong instead of "not a number".
bool is_nan_or_inf_word(std::string_view s) {
  std::string w;
  for (const char c : s) {
    w.push_back(lower(c));
  }
  return w == "nan" || w == "inf" || w == "infinity" || w.rfind("nan(", 0) == 0;
}

/// The mantissa's digits and where the decimal point falls among them (point = number of
/// digits before it), with the exponent already applied.
struct DigitString {
  std::string digits;
  int64_t point = 0;
};

/// Parses the exponent after 'e' or 'E'; saturates at +-10^6 (far beyond any value we keep,
/// and small enough that point + exponent cannot overflow).
bool parse_exponent(std::string_view text, std::size_t* i, int64_t* exponent) {
  bool negative = false;
  if (*i < text.size() && (text[*i] == '+' || text[*i] == '-')) {
    negative = text[*i] == '-';
    ++*i;
  }
  const std::size_t start = *i;
  int64_t e = 0;
  for (; *i < text.size() && is_digit(text[*i]); ++*i) {
    e = e >= 1000000 ? e : e * 10 + (text[*i] - '0');
  }
  *exponent = negative ? -e : e;
  return *i > start;
}

bool parse_digit_string(std::string_view text, DigitString* out) {
  std::size_t i = 0;
  bool seen_point = false;
  for (; i < text.size(); ++i) {
    if (is_digit(text[i])) {
      out->digits.push_back(text[i]);
    } else if (text[i] == '.' && !seen_point) {
      seen_point = true;
      out->point = static_cast<int64_t>(out->digits.size());
    } else {
      break;
    }
  }
  if (out->digits.empty()) {
    return false;
  }
  if (!seen_point) {
    out->point = static_cast<int64_t>(out->digits.size());
  }
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    int64_t exponent = 0;
    if (!parse_exponent(text, &i, &exponent)) {
      return false;
    }
    out->point += exponent;
  }
  return i == text.size();
}

/// Fill integer / fraction / sticky from the digits: digit k has weight 10^(point - 1 - k).
void accumulate(const DigitString& d, ExactDecimal* out) {
  const std::size_t first = d.digits.find_first_not_of('0');
  if (first == std::string::npos) {
    return;  // zero
  }
  const int64_t point = d.point - static_cast<int64_t>(first);
  // The leading digit is nonzero, so point > 9 means |value| >= 10^9.
  if (point > ExactDecimal::kMaxIntegerDigits) {
    out->too_large = true;
    return;
  }
  for (std::size_t k = first; k < d.digits.size(); ++k) {
    const char digit = d.digits[k];
    const int64_t place = static_cast<int64_t>(k - first) - point;  // < 0: integer digit
    if (place < 0) {
      out->integer = out->integer * 10u + static_cast<uint32_t>(digit - '0');
    } else if (place < ExactDecimal::kFractionDigits) {
      // Leading zeros of the fraction (a negative point) come first.
      out->fraction.resize(static_cast<std::size_t>(place), '0');
      out->fraction.push_back(digit);
    } else {
      out->sticky = out->sticky || digit != '0';
    }
  }
  // Integer digits the exponent moved past the mantissa's end: "12e3" is 12000.
  for (int64_t k = static_cast<int64_t>(d.digits.size() - first); k < point; ++k) {
    out->integer *= 10u;
  }
  const std::size_t last = out->fraction.find_last_not_of('0');
  out->fraction.resize(last == std::string::npos ? 0 : last + 1);
}

/// Double the decimal fraction 0.d1d2d3... in place; returns the bit carried out (0 or 1).
unsigned double_fraction(std::string* digits) {
  unsigned carry = 0;
  for (std::size_t i = digits->size(); i-- > 0;) {
    const unsigned v = 2u * static_cast<unsigned>((*digits)[i] - '0') + carry;
    (*digits)[i] = static_cast<char>('0' + v % 10u);
    carry = v / 10u;
  }
  return carry;
}

/// Compare the fraction 0.d1d2... (+ sticky) with 1/2: -1, 0 or +1.
int compare_with_half(const std::string& digits, bool sticky) {
  if (digits.empty() || digits[0] < '5') {
    return -1;
  }
  if (digits[0] > '5') {
    return 1;
  }
  const bool more = sticky || digits.find_first_not_of('0', 1) != std::string::npos;
  return more ? 1 : 0;
}

int compare_magnitude(const ExactDecimal& v, uint64_t bound) {
  if (v.integer != bound) {
    return v.integer < bound ? -1 : 1;
  }
  return !v.fraction.empty() || v.sticky ? 1 : 0;
}

}  // namespace

DecimalError parse_exact_decimal(std::string_view text, ExactDecimal* out) {
  *out = ExactDecimal{};
  std::string_view body = text;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) {
    out->negative = body[0] == '-';
    body.remove_prefix(1);
  }
  if (is_nan_or_inf_word(body)) {
    return DecimalError::kNanOrInfinity;
  }
  DigitString digits;
  if (!parse_digit_string(body, &digits)) {
    return DecimalError::kNotANumber;
  }
  accumulate(digits, out);
  return DecimalError::kOk;
}

int64_t round_half_even_to_fixed(const ExactDecimal& value, int frac_bits) {
  // |value| * 2^F = integer * 2^F + (fraction * 2^F): doubling the fraction F times moves
  // its bits, one per doubling, into q; what is left is the part below one unit.
  std::string rest = value.fraction;
  int64_t q = 0;
  for (int i = 0; i < frac_bits; ++i) {
    q = 2 * q + double_fraction(&rest);
  }
  int64_t magnitude = int64_t{value.integer} * (int64_t{1} << frac_bits) + q;
  const int half = compare_with_half(rest, value.sticky);
  if (half > 0 || (half == 0 && (magnitude & 1) != 0)) {
    ++magnitude;  // above half, or an exact tie with an odd neighbour below: to even
  }
  return value.negative ? -magnitude : magnitude;
}

int64_t round_half_even_times(const ExactDecimal& value, uint32_t factor) {
  // fraction * factor digit by digit from the last: each step < 10 * 10^6 + carry < 2^24.
  std::string rest = value.fraction;
  uint64_t carry = 0;
  for (std::size_t i = rest.size(); i-- > 0;) {
    const uint64_t v = uint64_t{factor} * static_cast<uint64_t>(rest[i] - '0') + carry;
    rest[i] = static_cast<char>('0' + v % 10u);
    carry = v / 10u;
  }
  int64_t magnitude = int64_t{value.integer} * int64_t{factor} + static_cast<int64_t>(carry);
  const int half = compare_with_half(rest, false);
  if (half > 0 || (half == 0 && (magnitude & 1) != 0)) {
    ++magnitude;  // above half, or an exact tie with an odd neighbour below: to even
  }
  return value.negative ? -magnitude : magnitude;
}

int compare_with_integer(const ExactDecimal& value, int64_t bound) {
  if (value.is_zero()) {
    return bound > 0 ? -1 : bound < 0 ? 1 : 0;
  }
  if (value.too_large) {
    return value.negative ? -1 : 1;
  }
  if (!value.negative) {
    return bound < 0 ? 1 : compare_magnitude(value, static_cast<uint64_t>(bound));
  }
  // value = -magnitude < 0: below any bound >= 0; otherwise the larger magnitude is smaller.
  return bound >= 0 ? -1 : -compare_magnitude(value, uint64_t{0} - static_cast<uint64_t>(bound));
}

}  // namespace fxr::tools
