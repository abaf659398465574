// Deterministic sample points on a triangle: it is cut into k x k congruent cells (the
// lattice of patches.hpp) and each cell gets one point, its centroid or, with jitter, a
// uniformly distributed point of the cell drawn from splitmix64 seeded by (seed, stream).
// Equal-area cells make the points an equal-weight quadrature of the triangle. The numbers
// come from integer arithmetic and IEEE sqrt only, so they are the same on every host.
#ifndef FXR_RADIOSITY_SAMPLE_PATTERN_HPP
#define FXR_RADIOSITY_SAMPLE_PATTERN_HPP

#include <array>
#include <cstdint>
#include <vector>

#include "fxr/radiosity/patches.hpp"

namespace fxr::radiosity {

/// splitmix64 (Steele, Lea and Flood, "Fast Splittable Pseudorandom Number Generators").
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next();
  /// In [0, 1): the top 53 bits.
  double uniform();

 private:
  uint64_t state_;
};

/// k * k points on triangle (a, b, c); k in 1..64. `stream` separates the patterns of
/// different patches and roles under one seed.
std::vector<Vec3d> triangle_samples(const std::array<Vec3d, 3>& corners, int k, bool jitter,
                                    uint64_t seed, uint64_t stream);

}  // namespace fxr::radiosity

#endif  // FXR_RADIOSITY_SAMPLE_PATTERN_HPP
