#include "options/cli_text.hpp"

#include <algorithm>
#include <cctype>

namespace fxr::tools {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // Three rows of the optimal string alignment distance: d[i][j] over a[0..i), b[0..j).
  const std::size_t w = b.size() + 1;
  std::vector<std::size_t> before(w);
  std::vector<std::size_t> last(w);
  std::vector<std::size_t> row(w);
  for (std::size_t j = 0; j < w; ++j) {
    last[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j < w; ++j) {
      row[j] =
          std::min({last[j] + 1, row[j - 1] + 1, last[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        row[j] = std::min(row[j], before[j - 2] + 1);  // two neighbours swapped
      }
    }
    before.swap(last);
    last.swap(row);
  }
  return last[b.size()];
}

std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 3;  // at most 2 edits
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance && 2 * d < std::max(word.size(), c.size())) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

bool parse_hertz(const std::string& text, uint64_t* hz) {
  std::size_t i = 0;
  uint64_t whole = 0;
  uint64_t fraction = 0;  // the fraction's digits as an integer
  uint64_t fraction_scale = 1;
  bool digits = false;
  constexpr uint64_t kLimit = uint64_t{1} << 40;  // far above any SPI clock, far below overflow
  for (; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) != 0; ++i) {
    whole = whole * 10 + static_cast<uint64_t>(text[i] - '0');
    digits = true;
    if (whole > kLimit) {
      return false;
    }
  }
  if (i < text.size() && text[i] == '.') {
    for (++i; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) != 0; ++i) {
      if (fraction_scale >= 1'000'000'000'000) {
        return false;  // more fraction digits than any unit can make whole
      }
      fraction = fraction * 10 + static_cast<uint64_t>(text[i] - '0');
      fraction_scale *= 10;
      digits = true;
    }
  }
  if (!digits) {
    return false;
  }
  std::string unit = text.substr(i < text.size() && text[i] == ' ' ? i + 1 : i);  // "62.5 MHz"
  std::transform(unit.begin(), unit.end(), unit.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const uint64_t multiplier = unit.empty() || unit == "hz" ? 1
                              : unit == "khz"              ? 1'000
                              : unit == "mhz"              ? 1'000'000
                                                           : 0;
  if (multiplier == 0 || (fraction * multiplier) % fraction_scale != 0) {
    return false;
  }
  *hz = whole * multiplier + fraction * multiplier / fraction_scale;
  return true;
}

}  // namespace fxr::tools
