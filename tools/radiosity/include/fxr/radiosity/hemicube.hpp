// Form factors by the hemicube, drawn with the fixed-point core's own z-buffer.
//
// The hemicube of patch i is the half cube around its centroid, its top face parallel to the
// patch and four half faces standing on it. Each face is a 90-degree perspective view from
// the centroid, and every other patch that has a corner in front of i's plane is drawn into
// it by the core (fxr::draw_shaded_mesh at S = 8: clipping, exact coverage, the incremental
// D24 z-buffer), flat-shaded in a colour that is its number. A pixel that shows the front of
// patch j adds its delta form factor to F_ij; one that shows j's back occludes and adds
// nothing (light leaves a patch from its front only).
//
// Delta form factors are exact for each pixel's square: the form factor from the centroid
// (a differential area with i's normal) to the square, Lambert's contour formula over its
// two triangles (point_to_triangle_form_factor), so the weights of the five faces sum to 1
// to rounding and the method's only errors are the pixel sampling (aliasing, O(1/N) of a
// patch's outline) and the centroid standing for the whole of patch i.
//
// A side face shows the hemisphere's lower rim in its upper half only: it is drawn as the
// band of its top N/2 rows, the core's band target, so the other half is never scanned.
#ifndef FXR_RADIOSITY_HEMICUBE_HPP
#define FXR_RADIOSITY_HEMICUBE_HPP

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/radiosity/form_factor_rows.hpp"
#include "fxr/radiosity/patches.hpp"

namespace fxr::radiosity {

struct HemicubeOptions {
  /// Pixels on a side of the top face (a side face is N wide, N/2 high): even, 8..2048.
  int resolution = 256;
  /// Worker threads for a row's five faces (1..5; 0: the hardware's count, at most 5). The
  /// faces are independent, so the numbers do not depend on it.
  int threads = 0;
};

/// One hemicube face's delta form factors, row by row (rows() x resolution values), in the
/// frame of a patch with normal +z: the top face (face 0) or a side face (1..4).
std::vector<double> hemicube_face_weights(int face, int resolution);

class HemicubeRenderer final : public FormFactorRows {
 public:
  /// `mesh` must outlive the renderer. The resolution is rounded up to even and clamped to
  /// 8..2048, the threads to 1..5.
  HemicubeRenderer(const PatchMesh& mesh, const HemicubeOptions& options);

  std::vector<double> row(uint32_t i, const std::vector<bool>& skip = {}) override;
  bool pairs_cost_apart() const override { return false; }
  std::string work() const override;

  int resolution() const { return resolution_; }
  uint64_t hemicubes() const { return hemicubes_; }
  uint64_t triangles_drawn() const { return triangles_; }

 private:
  const PatchMesh& mesh_;
  int resolution_;
  int threads_;
  double scale_ = 1;  ///< world to the drawn coordinates: the scene's extent becomes 16 units
  std::array<std::vector<double>, 5> weights_;
  uint64_t hemicubes_ = 0;
  uint64_t triangles_ = 0;
};

}  // namespace fxr::radiosity

#endif  // FXR_RADIOSITY_HEMICUBE_HPP
