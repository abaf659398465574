// Progressive refinement radiosity (Cohen, Chen, Wallace and Greenberg, 1988): every step
// shoots the patch with the most unshot power, A_i * (sum over channels of its unshot
// radiosity), ties to the lower index, to all others:
//   dB_j += rho_j * unshot_i * F_ij * A_i / A_j   (reciprocity: F_ji = F_ij A_i / A_j)
// and its unshot radiosity becomes 0. Only the shooters' rows of form factors are computed,
// and a pair whose other row is known is taken from it by reciprocity (no rays), where the
// method's pairs cost apart (FormFactorRows::pairs_cost_apart: the rays, not the hemicube).
//
// Bookkeeping, per channel, as powers (radiosity times area): the power a shot sends that no
// patch receives (1 - sum_j F_ij of it) has escaped the scene; what a patch receives it
// absorbs in the fraction 1 - rho. So at every step
//   emitted = absorbed + escaped + unshot
// up to rounding, and B_i = E_i + rho_i H_i with H_i the irradiance received.
//
// Convergence: the residual is the unshot power over the emitted power (channels summed);
// the solver stops when it is below `tolerance`, or after `max_iterations` shots.
#ifndef FXR_RADIOSITY_PROGRESSIVE_SOLVER_HPP
#define FXR_RADIOSITY_PROGRESSIVE_SOLVER_HPP

#include <cstdint>
#include <functional>
#include <vector>

#include "fxr/radiosity/form_factors.hpp"
#include "fxr/radiosity/patches.hpp"

namespace fxr::radiosity {

struct SolverOptions {
  double tolerance = 1e-3;           ///< stop when unshot power < tolerance * emitted power
  uint32_t max_iterations = 100000;  ///< shots at most (cheap once the rows are cast)
};

struct IterationReport {
  uint32_t iteration = 0;  ///< 1 for the first shot
  uint32_t shooter = 0;    ///< the patch shot
  double residual = 0;     ///< unshot / emitted power after the shot
};

struct Solution {
  std::vector<Rgbd> radiosity;    ///< B per patch (exitance per unit area)
  std::vector<Rgbd> irradiance;   ///< H per patch (received per unit area)
  std::vector<double> residuals;  ///< after each shot
  uint32_t iterations = 0;
  bool converged = false;  ///< the residual reached the tolerance (or nothing emits)
  Rgbd emitted_power{0, 0, 0};
  Rgbd absorbed_power{0, 0, 0};
  Rgbd escaped_power{0, 0, 0};
  Rgbd unshot_power{0, 0, 0};
  uint32_t rows_computed = 0;  ///< distinct shooters (rows of form factors cast)
};

/// Solve; `progress`, when given, is called after every shot.
Solution solve_progressive(const PatchMesh& mesh, FormFactorRows* caster,
                           const SolverOptions& options,
                           const std::function<void(const IterationReport&)>& progress = {});

}  // namespace fxr::radiosity

#endif  // FXR_RADIOSITY_PROGRESSIVE_SOLVER_HPP
