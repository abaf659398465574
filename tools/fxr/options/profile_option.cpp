#include "options/profile_option.hpp"

#include "fxr/profile.hpp"

namespace fxr::tools {

bool parse_profile(const std::string& text, int* subpixel_bits) {
  if (text == "64") {
    *subpixel_bits = kProfile64;
    return true;
  }
  if (text == "32") {
    *subpixel_bits = kProfile32;
    return true;
  }
  return false;
}

host_sim::Result check_frame_fits_profile(const std::string& what, int32_t width, int32_t height,
                                          int subpixel_bits) {
  const int32_t side = max_frame_side(subpixel_bits);
  if (width > side || height > side) {
    return host_sim::Result::error(
        host_sim::echo_path(what) + ": " + std::to_string(width) + "x" + std::to_string(height) +
        " is larger than the " + std::to_string(subpixel_bits == kProfile32 ? 32 : 64) +
        "-bit profile's frames (at most " + std::to_string(side) + " px a side)");
  }
  return host_sim::Result();
}

}  // namespace fxr::tools
