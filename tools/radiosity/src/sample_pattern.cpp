#include "fxr/radiosity/sample_pattern.hpp"

#include <cmath>

namespace fxr::radiosity {

uint64_t SplitMix64::next() {
  state_ += 0x9E3779B97F4A7C15ULL;
  uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double SplitMix64::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

namespace {

Vec3d combine(const std::array<Vec3d, 3>& c, double wa, double wb, double wc) {
  return {wa * c[0][0] + wb * c[1][0] + wc * c[2][0], wa * c[0][1] + wb * c[1][1] + wc * c[2][1],
          wa * c[0][2] + wb * c[1][2] + wc * c[2][2]};
}

}  // namespace

std::vector<Vec3d> triangle_samples(const std::array<Vec3d, 3>& corners, int k, bool jitter,
                                    uint64_t seed, uint64_t stream) {
  SplitMix64 rng(seed ^ (stream * 0xD1B54A32D192ED03ULL));
  std::vector<Vec3d> points;
  points.reserve(static_cast<size_t>(k) * static_cast<size_t>(k));
  const double step = 1.0 / k;
  // Cell corners in (u, v) = the weights of b and c; up cells (i, j), (i+1, j), (i, j+1) and
  // down cells (i+1, j), (i+1, j+1), (i, j+1).
  auto add = [&](double u0, double v0, double u1, double v1, double u2, double v2) {
    double w0 = 1.0 / 3;
    double w1 = 1.0 / 3;
    double w2 = 1.0 / 3;
    if (jitter) {
      // Uniform on a triangle: (1 - sqrt r1, sqrt r1 (1 - r2), sqrt r1 r2).
      const double s = std::sqrt(rng.uniform());
      const double r2 = rng.uniform();
      w0 = 1 - s;
      w1 = s * (1 - r2);
      w2 = s * r2;
    }
    const double u = w0 * u0 + w1 * u1 + w2 * u2;
    const double v = w0 * v0 + w1 * v1 + w2 * v2;
    points.push_back(combine(corners, 1 - u - v, u, v));
  };
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i + j < k; ++i) {
      const double u = i * step;
      const double v = j * step;
      add(u, v, u + step, v, u, v + step);
      if (i + j + 1 < k) {
        add(u + step, v, u + step, v + step, u, v + step);
      }
    }
  }
  return points;
}

}  // namespace fxr::radiosity
