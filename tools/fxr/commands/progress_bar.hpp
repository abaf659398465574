// A one-line progress bar for long renders and bakes (only drawn when stderr is a terminal).
#ifndef FXR_TOOLS_PROGRESS_BAR_HPP
#define FXR_TOOLS_PROGRESS_BAR_HPP

#include <cstdint>
#include <ostream>
#include <string>

namespace fxr::tools {

constexpr int kProgressCells = 30;

/// "[#####     ]": the bar's cells, `filled` of them full (clamped to 0..kProgressCells).
inline std::string progress_cells(int filled) {
  filled = filled < 0 ? 0 : filled > kProgressCells ? kProgressCells : filled;
  return "[" + std::string(static_cast<size_t>(filled), '#') +
         std::string(static_cast<size_t>(kProgressCells - filled), ' ') + "]";
}

inline void print_progress(std::ostream& err, const char* what, uint32_t done, uint32_t total) {
  const int filled =
      total == 0 ? kProgressCells : static_cast<int>(uint64_t{done} * kProgressCells / total);
  err << "\r" << what << " " << progress_cells(filled) << " " << done << "/" << total
      << (done == total ? "\n" : "") << std::flush;
}

}  // namespace fxr::tools

#endif  // FXR_TOOLS_PROGRESS_BAR_HPP
