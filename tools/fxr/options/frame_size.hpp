// "WxH" frame sizes on the command line.
#ifndef FXR_TOOLS_FRAME_SIZE_HPP
#define FXR_TOOLS_FRAME_SIZE_HPP

#include <cstdint>
#include <string_view>

namespace fxr::tools {

struct FrameSize {
  int32_t width = 0;
  int32_t height = 0;
};

/// Parse "WxH" (decimal digits only, 'x' or 'X') with both sides in 1..2048.
bool parse_frame_size(std::string_view text, FrameSize* out);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_FRAME_SIZE_HPP
