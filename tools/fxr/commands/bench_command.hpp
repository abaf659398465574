// `fxr bench`: a scene rendered N times into memory only (no file output), so that running
// it under callgrind or QEMU's instruction counter measures the renderer alone.
#ifndef FXR_TOOLS_BENCH_COMMAND_HPP
#define FXR_TOOLS_BENCH_COMMAND_HPP

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "fxr/raster_types.hpp"
#include "options/frame_size.hpp"
#include "render/format_dispatch.hpp"

namespace fxr::tools {

struct BenchOptions {
  std::string scene;  ///< a built-in scene's name or a scene file (.json)
  uint32_t frames = 1;
  uint32_t first_frame = 0;
  std::optional<FrameSize> size;      ///< overrides the scene's
  std::optional<ShadeModel> shading;  ///< overrides the scene's
  FormatId format = FormatId::kRgb565;
  bool dither = false;
  bool perspective_correct = false;
  int band_height = 0;    ///< rows per band; 0: the whole frame in one band
  bool compact = false;   ///< the compact banded renderer (banded_mesh.hpp); bands of 8 by default
  bool hash = false;      ///< also hash every band (costs instructions: off when measuring)
  int subpixel_bits = 8;  ///< the numeric profile (--profile): 8 (64-bit) or 4 (32-bit)
};

/// Returns the process exit status: 0 on success, 1 on an error (one line on `err`).
/// Prints `key value` lines on `out` (see bench_command.cpp for the keys).
int run_bench(const BenchOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_BENCH_COMMAND_HPP
