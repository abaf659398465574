// `fxr bake SCENE -o OUT.ply`: the scene's light transport solved once on the host
// (tools/radiosity: patches, form factors by ray casting or by the hemicube drawn with the
// fixed-point core, progressive refinement) and written as
// the subdivided mesh with one colour per vertex, for Gouraud shading without lights.
#ifndef FXR_TOOLS_BAKE_COMMAND_HPP
#define FXR_TOOLS_BAKE_COMMAND_HPP

#include <cstdint>
#include <ostream>
#include <string>

namespace fxr::tools {

struct BakeOptions {
  std::string scene;   ///< a scene file (.json) whose materials have an emission
  std::string output;  ///< the .ply to write
  double max_edge = 0.25;
  uint32_t max_patches = 20000;
  int source_samples = 3;  ///< per edge: source_samples^2 points on a shooting patch
  int target_samples = 2;  ///< per edge: target_samples^2 visibility rays per point
  uint64_t seed = 1;
  bool hemicube = false;          ///< form factors by the hemicube instead of ray casting
  int hemicube_resolution = 256;  ///< pixels on a side of the hemicube's top face
  double tolerance = 1e-3;
  uint32_t max_iterations = 100000;
  double exposure = 1;
  bool ascii = false;
  uint32_t progress_every = 1000;  ///< a residual line on `err` every this many shots (0: none)
  /// Instead of the residual lines, a progress bar redrawn on one line (stderr a terminal).
  bool progress_bar = false;
};

/// How far the solve is, 0..1, from its residual (unshot / emitted power, 1 at the start):
/// progressive refinement lowers it about geometrically, so log(residual) / log(tolerance).
double bake_progress(double residual, double tolerance);

/// Returns the process exit status: 0 on success, 1 on any error (one line on `err`, and no
/// output file). Progress, residuals and a summary go to `err`.
int run_bake(const BakeOptions& options, std::ostream& err);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_BAKE_COMMAND_HPP
