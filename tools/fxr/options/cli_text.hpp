// Small text helpers of the command line: the nearest known name to a misspelt one (for
// "did you mean" hints) and frequencies with units.
#ifndef FXR_TOOLS_CLI_TEXT_HPP
#define FXR_TOOLS_CLI_TEXT_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fxr::tools {

/// Edit distance: insertions, deletions, substitutions and swaps of neighbours, one each.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The candidate nearest to `word` when it is close enough to be a typo (at most 2 edits, and
/// fewer than half of the word's length), else "". Ties go to the first candidate.
std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates);

/// A frequency in whole Hz: "62500000", "62500000Hz", "62.5MHz", "62.5 MHz", "500kHz" (units
/// Hz, kHz, MHz in any case; decimals exact, and the value must come to a whole number of Hz).
/// False on anything else or on overflow.
bool parse_hertz(const std::string& text, uint64_t* hz);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_CLI_TEXT_HPP
