#include "options/frame_size.hpp"

#include "fxr/render_target.hpp"

namespace fxr::tools {
namespace {

/// A side: 1..kMaxFrameSide, digits only (no sign, no spaces).
bool parse_side(std::string_view text, int32_t* out) {
  if (text.empty() || text.size() > 4) {
    return false;
  }
  int32_t v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') {
      return false;
    }
    v = v * 10 + (c - '0');
  }
  if (v < 1 || v > kMaxFrameSide) {
    return false;
  }
  *out = v;
  return true;
}

}  // namespace

bool parse_frame_size(std::string_view text, FrameSize* out) {
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string_view::npos) {
    return false;
  }
  FrameSize size;
  if (!parse_side(text.substr(0, x), &size.width) ||
      !parse_side(text.substr(x + 1), &size.height)) {
    return false;
  }
  *out = size;
  return true;
}

}  // namespace fxr::tools
