// `fxr render`: a 3D scene (built-in or a JSON scene file) through the fixed-point pipeline
// into image files or a Y4M video.
#ifndef FXR_TOOLS_RENDER_COMMAND_HPP
#define FXR_TOOLS_RENDER_COMMAND_HPP

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "fxr/host_sim/y4m.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/reference/raytrace.hpp"
#include "options/frame_size.hpp"
#include "render/format_dispatch.hpp"

namespace fxr::tools {

struct RenderOptions {
  std::string scene;   ///< a built-in scene's name or a scene file (.json)
  std::string output;  ///< .png / .ppm (frame k of N > 1 goes to name_<k>.ext) or .y4m
  uint32_t frames = 1;
  uint32_t first_frame = 0;
  std::optional<FrameSize> size;      ///< overrides the scene's
  std::optional<ShadeModel> shading;  ///< overrides the scene's
  std::optional<FormatId> format;     ///< default rgb565 (.y4m: rgb888, or ycgco420 for YCgCo)
  /// .y4m only: the video's planes. Default: ycgco when --format is ycgco420 or ycgco444 (the
  /// format's own bytes), else bt601 (YCbCr 4:2:0 of the frame's RGB).
  std::optional<host_sim::VideoMatrix> video_matrix;
  bool dither = false;
  bool perspective_correct = false;
  int band_height = 0;
  bool reference = false;  ///< draw with the double-precision reference (reference_frames.hpp)
  /// Ray trace instead (reference/raytrace.hpp: shadows, reflection, refraction; scenes, not
  /// the pinwheel), with these bounces and shadow rays per area light.
  bool raytrace = false;
  int max_depth = reference::RaytraceOptions{}.max_depth;
  int shadow_samples = reference::RaytraceOptions{}.shadow_samples;
  int subpixel_bits = 8;  ///< the numeric profile (--profile): 8 (64-bit) or 4 (32-bit)
  bool verbose = false;
};

/// Returns the process exit status: 0 on success, 1 on any error (one line on `err`), 128 +
/// the signal's number after SIGINT or SIGTERM (several frames: the frames done are kept as
/// a whole set, frame_set.hpp; a video holds them). Frames are written as they are rendered.
/// Progress goes to `err` when it is a terminal and more than one frame is rendered.
int run_render(const RenderOptions& options, std::ostream& out, std::ostream& err, bool progress);

/// "name.png" -> "name_manifest.txt": the manifest of the frame set name_000.png ...
/// (frame_set.hpp), written last, listing how many frames the set holds.
std::string frame_set_manifest_path(const std::string& path);

/// "name.png" -> "name_007.png" for frame 7 (at least three digits).
std::string numbered_file_name(const std::string& path, uint32_t frame);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_RENDER_COMMAND_HPP
