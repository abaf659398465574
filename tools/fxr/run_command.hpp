// `fxr run`: the main job. Renders a scene (default: the built-in demo, an animated lit mesh)
// frame after frame to a display: by default the simulated ST7789 240x240 — the real panel
// driver talking over a simulated SPI link to an emulation of the controller — or `file`,
// which renders straight into images. Writes what the glass shows as PNG frames and a Y4M
// video into the output folder and prints the frame rates and link figures.
#ifndef FXR_TOOLS_RUN_COMMAND_HPP
#define FXR_TOOLS_RUN_COMMAND_HPP

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "format_dispatch.hpp"
#include "frame_size.hpp"

namespace fxr::tools {

struct RunOptions {
  std::string display = "st7789-240x240";  ///< a simulated panel's name, or "file"
  std::string scene = "demo";              ///< built-in name, .json file, or "pinwheel"
  uint32_t frames = 8;
  std::string out_dir = "fxr-out";
  int rotate = 0;                  ///< 0, 90, 180, 270 (simulated panels)
  uint64_t speed_hz = 62'500'000;  ///< SPI clock (simulated panels)
  bool full_frames = false;        ///< no damage tracking: every frame sent whole
  int band_height = 0;             ///< render and send in bands of N rows (0: whole)
  std::optional<FrameSize> size;   ///< `file` display only (default 240x240)
  std::optional<FormatId> format;  ///< `file` display only (default rgb565)
  bool dither = false;
  bool video = true;  ///< also write video.y4m
};

/// Returns the process exit status: 0 on success, 1 on any error (reported on `err`).
int run_main_job(const RunOptions& options, std::ostream& out, std::ostream& err, bool progress);

/// "frame_007.png": at least three digits, more when the frame number needs them.
std::string demo_frame_file_name(uint32_t frame);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_RUN_COMMAND_HPP
