#include "options/numeric_checks.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "fxr/host_sim/result.hpp"

namespace fxr::tools {
namespace {

/// The whole of `text` as a double (strtod's syntax); false if anything is left over.
bool parse_number(std::string_view text, double* value) {
  const std::string copy(text);  // strtod needs a terminated string
  if (copy.empty() || copy.find('\0') != std::string::npos) {
    return false;
  }
  char* end = nullptr;
  *value = std::strtod(copy.c_str(), &end);
  return end == copy.c_str() + copy.size();
}

std::string quoted(std::string_view text) { return "'" + host_sim::echo_input(text) + "'"; }

}  // namespace

std::string threshold_error(std::string_view text) {
  double v = 0;
  if (!parse_number(text, &v) || !std::isfinite(v) || v < 0) {
    return "expected a finite number >= 0, got " + quoted(text);
  }
  return std::string();
}

std::string number_range_error(std::string_view text, double lo, double hi) {
  double v = 0;
  if (!parse_number(text, &v) || !std::isfinite(v) || !(v >= lo && v <= hi)) {
    std::ostringstream range;
    range << lo << ".." << hi;
    return "expected a number in " + range.str() + ", got " + quoted(text);
  }
  return std::string();
}

std::string frame_range_error(uint64_t first, uint64_t count) {
  if (count == 0 || first > kLastFrameNumber || count - 1 > kLastFrameNumber - first) {
    return "--first-frame " + std::to_string(first) + " with --frames " + std::to_string(count) +
           " runs past the last frame number, " + std::to_string(kLastFrameNumber) +
           " (frames are numbered 0.." + std::to_string(kLastFrameNumber) + ")";
  }
  return std::string();
}

}  // namespace fxr::tools
