// A one-line progress bar for long renders (only drawn when stderr is a terminal).
#ifndef FXR_TOOLS_PROGRESS_BAR_HPP
#define FXR_TOOLS_PROGRESS_BAR_HPP

#include <cstdint>
#include <ostream>
#include <string>

namespace fxr::tools {

inline void print_progress(std::ostream& err, const char* what, uint32_t done, uint32_t total) {
  constexpr int kWidth = 30;
  const int filled = total == 0 ? kWidth : static_cast<int>(uint64_t{done} * kWidth / total);
  err << "\r" << what << " [" << std::string(static_cast<size_t>(filled), '#')
      << std::string(static_cast<size_t>(kWidth - filled), ' ') << "] " << done << "/" << total
      << (done == total ? "\n" : "") << std::flush;
}

}  // namespace fxr::tools

#endif  // FXR_TOOLS_PROGRESS_BAR_HPP
