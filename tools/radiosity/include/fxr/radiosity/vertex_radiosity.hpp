// Patch radiosities carried to the vertices for Gouraud shading: each vertex gets the
// area-weighted mean of the radiosities of the patches that use it,
//   B_v = sum_p A_p B_p / sum_p A_p,
// and 8-bit colours from them: round(255 * min(1, exposure * B)), halves up.
#ifndef FXR_RADIOSITY_VERTEX_RADIOSITY_HPP
#define FXR_RADIOSITY_VERTEX_RADIOSITY_HPP

#include <array>
#include <cstdint>
#include <vector>

#include "fxr/radiosity/patches.hpp"

namespace fxr::radiosity {

/// One value per mesh position; a position no patch uses gets 0.
std::vector<Rgbd> vertex_radiosity(const PatchMesh& mesh, const std::vector<Rgbd>& radiosity);

using Rgb8 = std::array<uint8_t, 3>;

/// `exposure` >= 0 scales the radiosity before it is clamped to [0, 1].
std::vector<Rgb8> vertex_colours(const std::vector<Rgbd>& vertex_radiosity, double exposure);

}  // namespace fxr::radiosity

#endif  // FXR_RADIOSITY_VERTEX_RADIOSITY_HPP
