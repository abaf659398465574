// Seeded, deterministic sample points on the unit disc, for the ray tracer's area lights
// (raytrace.hpp: a point or spot light with a radius is a disc facing the shaded point, and
// its shadow term is the fraction of these points the shadow rays reach).
//
// The points are a Vogel (golden-angle) spiral, which covers the disc evenly for any count:
//   r_i = sqrt((i + u) / N),  phi_i = i * golden_angle + 2 pi v,  i = 0 .. N-1,
// turned by v and pushed outwards by u, two numbers in [0, 1) drawn from the seed with
// SplitMix64 (Steele, Lea, Flood 2014). A different seed per pixel turns the pattern, so
// neighbouring pixels do not repeat the same N shadows (banding) but the result is a pure
// function of the seed: the same on every run and with any number of threads.
#ifndef FXR_REFERENCE_LIGHT_SAMPLES_HPP
#define FXR_REFERENCE_LIGHT_SAMPLES_HPP

#include <array>
#include <cstdint>
#include <vector>

namespace fxr::reference {

/// SplitMix64's output for state `x` (one step): a well-mixed 64-bit function of x.
uint64_t mix_seed(uint64_t x);

/// `count` points (x, y) with x^2 + y^2 <= 1, as above; `out` is resized to `count`.
void disc_samples(uint64_t seed, int count, std::vector<std::array<double, 2>>* out);

}  // namespace fxr::reference

#endif  // FXR_REFERENCE_LIGHT_SAMPLES_HPP
