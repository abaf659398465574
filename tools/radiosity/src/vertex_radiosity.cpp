#include "fxr/radiosity/vertex_radiosity.hpp"

#include <algorithm>
#include <cmath>

namespace fxr::radiosity {

std::vector<Rgbd> vertex_radiosity(const PatchMesh& mesh, const std::vector<Rgbd>& radiosity) {
  std::vector<Rgbd> sum(mesh.positions.size(), Rgbd{0, 0, 0});
  std::vector<double> area(mesh.positions.size(), 0.0);
  for (size_t p = 0; p < mesh.patches.size(); ++p) {
    const Patch& patch = mesh.patches[p];
    for (uint32_t v : patch.vertices) {
      area[v] += patch.area;
      for (int c = 0; c < 3; ++c) {
        sum[v][c] += patch.area * radiosity[p][c];
      }
    }
  }
  for (size_t v = 0; v < sum.size(); ++v) {
    if (area[v] > 0) {
      for (int c = 0; c < 3; ++c) {
        sum[v][c] /= area[v];
      }
    }
  }
  return sum;
}

std::vector<Rgb8> vertex_colours(const std::vector<Rgbd>& vertex_radiosity, double exposure) {
  std::vector<Rgb8> colours;
  colours.reserve(vertex_radiosity.size());
  for (const Rgbd& b : vertex_radiosity) {
    Rgb8 c{};
    for (int k = 0; k < 3; ++k) {
      const double v = std::clamp(exposure * b[k], 0.0, 1.0);  // NaN-free: inputs are finite
      c[k] = static_cast<uint8_t>(std::floor(255 * v + 0.5));  // in 0..255
    }
    colours.push_back(c);
  }
  return colours;
}

}  // namespace fxr::radiosity
