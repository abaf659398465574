#include "fxr/reference/light_samples.hpp"

#include <cmath>

namespace fxr::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// pi (3 - sqrt 5): consecutive points turn by it, so no two line up.
constexpr double kGoldenAngle = 2.39996322972865332;

/// The top 53 bits of x as a double in [0, 1).
double unit_interval(uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }

}  // namespace

uint64_t mix_seed(uint64_t x) {
  uint64_t z = x + 0x9E3779B97F4A7C15ULL;  // wraps: unsigned arithmetic is modulo 2^64
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

void disc_samples(uint64_t seed, int count, std::vector<std::array<double, 2>>* out) {
  const size_t n = count > 0 ? static_cast<size_t>(count) : 0;
  out->resize(n);
  const uint64_t first = mix_seed(seed);
  const double u = unit_interval(first);
  const double v = unit_interval(mix_seed(first));
  for (size_t i = 0; i < n; ++i) {
    const double r = std::sqrt((static_cast<double>(i) + u) / static_cast<double>(n));
    const double phi = static_cast<double>(i) * kGoldenAngle + 2 * kPi * v;
    (*out)[i] = {r * std::cos(phi), r * std::sin(phi)};
  }
}

}  // namespace fxr::reference
