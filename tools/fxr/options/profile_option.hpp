// The numeric profile on the command line: --profile 64 (the default) or --profile 32
// (docs/contract.md rule 12), carried as the subpixel bits the core renders with.
#ifndef FXR_TOOLS_PROFILE_OPTION_HPP
#define FXR_TOOLS_PROFILE_OPTION_HPP

#include <cstdint>
#include <string>

#include "fxr/host_sim/result.hpp"

namespace fxr::tools {

/// The subpixel bits of a profile named on the command line: "64" -> 8, "32" -> 4; false
/// for any other text.
bool parse_profile(const std::string& text, int* subpixel_bits);

/// Ok when a width x height frame fits the profile of `subpixel_bits`; else an error that
/// names the limit (the 32-bit profile takes frames up to 1016 px a side). `what` names the
/// frame's source in the message.
host_sim::Result check_frame_fits_profile(const std::string& what, int32_t width, int32_t height,
                                          int subpixel_bits);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_PROFILE_OPTION_HPP
