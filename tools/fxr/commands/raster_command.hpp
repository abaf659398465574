// `fxr raster`: render a screen-space triangle list (triangle_list.hpp) into image files.
#ifndef FXR_TOOLS_RASTER_COMMAND_HPP
#define FXR_TOOLS_RASTER_COMMAND_HPP

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "fxr/blend.hpp"
#include "fxr/texture.hpp"

#include "options/frame_size.hpp"
#include "render/format_dispatch.hpp"

namespace fxr::tools {

struct RasterOptions {
  std::string input;         ///< the triangle list
  FrameSize size;            ///< 1..2048 each side
  std::string output;        ///< .ppm or .png: the frame decoded to RGB888
  std::string depth_output;  ///< optional .pgm or .png: D16 as 16-bit grey
  std::string raw_output;    ///< optional: the format's bytes, planes concatenated
  FormatId format = FormatId::kRgb565;
  bool dither = false;       ///< no effect on formats with 8 or more bits per channel
  int band_height = 0;       ///< rows per band; 0 (or >= height) renders the frame whole
  int subpixel_bits = 8;     ///< 4..8
  bool reference = false;    ///< draw with the double-precision reference (reference_frames.hpp)
  bool verbose = false;      ///< one-line summary on `err`
  std::string texture;       ///< optional image file: the lines' u, v sample it
  TextureSampler sampler;    ///< --filter, --wrap, --combine
  bool perspective = false;  ///< interpolate colour and u, v perspective-correctly with w
  bool mipmap = false;       ///< mipmap levels of the texture, one a triangle
  /// --blend (or a list of the 21-number form, which blends with kAlpha by default): draw
  /// every triangle with draw_triangle_blended, in file order.
  bool blend_set = false;
  BlendMode blend = BlendMode::kAlpha;
  std::string alpha_test;  ///< --alpha-test T, T in [0, 1] (text: converted exactly)
  std::vector<int> background = {0, 0, 0};  ///< --background R,G,B: the clear colour
};

/// The blend modes by their command-line names (--blend).
const std::map<std::string, BlendMode>& blend_mode_names();

/// Run the command; errors go to `err` as one line naming the file (and line) at fault.
/// Nothing is written unless the input parses and every output name is acceptable.
/// Returns the process exit status: 0 on success, 1 on any error.
int run_raster(const RasterOptions& options, std::ostream& err);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_RASTER_COMMAND_HPP
