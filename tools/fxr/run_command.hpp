// `fxr run`: the demo firmware's animation (firmware/app) rendered on the host into PNGs.
#ifndef FXR_TOOLS_RUN_COMMAND_HPP
#define FXR_TOOLS_RUN_COMMAND_HPP

#include <cstdint>
#include <ostream>
#include <string>

#include "format_dispatch.hpp"
#include "frame_size.hpp"

namespace fxr::tools {

struct RunOptions {
  uint32_t frames = 8;
  std::string out_dir = "out";
  FrameSize size{240, 240};
  FormatId format = FormatId::kRgb565;
  bool dither = false;
};

/// Writes <out_dir>/frame_000.png ... (created if missing), then says where on `out`.
/// Returns the process exit status: 0 on success, 1 on any error (reported on `err`).
int run_demo(const RunOptions& options, std::ostream& out, std::ostream& err);

/// "frame_007.png": at least three digits, more when the frame number needs them.
std::string demo_frame_file_name(uint32_t frame);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_RUN_COMMAND_HPP
