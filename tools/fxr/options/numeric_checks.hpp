// The checks every numeric limit of the command line goes through (main.cpp wraps them in
// CLI11 validators), so that no spelling of a number switches a check off by accident: a
// threshold is a finite number >= 0 ("nan", "inf" and negative values are errors), and a
// range check refuses NaN (CLI11's Range lets it through: NaN compares false both ways).
#ifndef FXR_TOOLS_NUMERIC_CHECKS_HPP
#define FXR_TOOLS_NUMERIC_CHECKS_HPP

#include <cstdint>
#include <string>
#include <string_view>

namespace fxr::tools {

/// "" when `text` is a whole finite decimal number >= 0; else the problem, quoting `text`.
std::string threshold_error(std::string_view text);

/// "" when `text` is a whole finite number in [lo, hi]; else the problem, quoting `text`.
std::string number_range_error(std::string_view text, double lo, double hi);

/// Animation frames are numbered 0..kLastFrameNumber (the scenes take the number as uint32):
/// a run of `count` frames from `first` must end there, not wrap to frame 0.
inline constexpr uint64_t kLastFrameNumber = UINT32_MAX;

/// "" when frames first .. first + count - 1 are all numbers; else the problem.
std::string frame_range_error(uint64_t first, uint64_t count);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_NUMERIC_CHECKS_HPP
