// Form factors between patches by ray casting on the reference's BVH (fxr/reference/bvh.hpp).
//
// F_ij, the fraction of the power leaving patch i (uniformly, diffusely) that arrives at
// patch j, is the area-to-area integral
//   F_ij = 1/A_i  int_Ai int_Aj  cos(theta_i) cos(theta_j) / (pi r^2)  V(x, y)  dy dx.
// It is evaluated with the deterministic points of sample_pattern.hpp: S = k_s^2 points x_s
// on patch i and T = k_t^2 points y_t on patch j (each set an equal-weight quadrature). Two
// kernels:
//   kPointToPatch (the default): the inner integral over j for an unoccluded j is the
//     differential-area-to-polygon form factor (Lambert's contour formula, j clipped to the
//     hemisphere above x_s), scaled by the fraction of the T visibility rays x_s -> y_t that
//     nothing blocks: F_ij = 1/S sum_s F(dA_s -> A_j) * visible_s / T. The analytic inner
//     integral stays bounded where patches touch (a shared edge), so few points suffice.
//   kPointToPoint: the plain double sum F_ij = A_j / (S T) sum_s sum_t
//     cos cos / (pi r^2) V_st, whose kernel is unbounded at a shared edge (for comparison).
// A visibility ray runs from x_s to y_t, both lifted off their patch by `surface_offset`
// along its normal; any triangle hit between them blocks it (front or back).
#ifndef FXR_RADIOSITY_FORM_FACTORS_HPP
#define FXR_RADIOSITY_FORM_FACTORS_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/radiosity/form_factor_rows.hpp"
#include "fxr/radiosity/patches.hpp"
#include "fxr/reference/bvh.hpp"

namespace fxr::radiosity {

enum class FormFactorKernel : uint8_t { kPointToPatch, kPointToPoint };

struct FormFactorOptions {
  int source_samples = 3;  ///< k_s: k_s^2 points on the shooting patch, 1..64
  int target_samples = 2;  ///< k_t: k_t^2 points (visibility rays per source point), 1..64
  bool jitter = true;      ///< a seeded point per cell instead of the cell's centroid
  uint64_t seed = 1;
  FormFactorKernel kernel = FormFactorKernel::kPointToPatch;
  bool visibility = true;  ///< false: every pair is unoccluded (no rays)
  /// Worker threads for a row (1..64; 0: the hardware's count, at most 8). Every F_ij is
  /// computed alone, so the numbers do not depend on it.
  int threads = 0;
};

/// The differential-area-to-polygon form factor from point x with unit normal n to the
/// triangle, clipped to the half-space in front of x (0 when nothing of it is in front).
double point_to_triangle_form_factor(const Vec3d& x, const Vec3d& n,
                                     const std::array<Vec3d, 3>& triangle);

class FormFactorCaster final : public FormFactorRows {
 public:
  /// `mesh` must outlive the caster. Options out of range are clamped to 1..64.
  FormFactorCaster(const PatchMesh& mesh, const FormFactorOptions& options);

  /// F_ij (0 for i == j and for patches that face away from each other).
  double pair(uint32_t i, uint32_t j);
  /// F_ij for every j; where `skip` (empty, or one flag per patch) is set, 0 and no rays.
  std::vector<double> row(uint32_t i, const std::vector<bool>& skip = {}) override;
  bool pairs_cost_apart() const override { return true; }
  std::string work() const override { return std::to_string(rays_) + " rays"; }

  uint64_t rays_cast() const { return rays_; }
  const reference::ray::Bvh& bvh() const { return bvh_; }

 private:
  std::array<Vec3d, 3> corners(uint32_t p) const;
  bool visible(const Vec3d& from, const Vec3d& to, uint64_t* rays) const;
  double pair_counted(uint32_t i, uint32_t j, uint64_t* rays) const;

  const PatchMesh& mesh_;
  FormFactorOptions options_;
  reference::ray::Bvh bvh_;
  double surface_offset_ = 0;
  std::vector<std::vector<Vec3d>> source_points_;  ///< per patch, lifted
  std::vector<std::vector<Vec3d>> target_points_;  ///< per patch, lifted
  uint64_t rays_ = 0;
};

}  // namespace fxr::radiosity

#endif  // FXR_RADIOSITY_FORM_FACTORS_HPP
