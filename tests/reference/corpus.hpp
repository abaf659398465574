// The triangle-list corpus of the reference suite: deterministic (own PRNG, no std
// distributions, so every platform draws the same lists), snapped core vertices.
#ifndef FXR_TESTS_REFERENCE_CORPUS_HPP
#define FXR_TESTS_REFERENCE_CORPUS_HPP

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "fxr/raster_types.hpp"

namespace fxr_test {

/// splitmix64.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi] (inclusive; the modulo bias is irrelevant here).
  int64_t range(int64_t lo, int64_t hi) {
    return lo + static_cast<int64_t>(next() % static_cast<uint64_t>(hi - lo + 1));
  }
  bool chance(int percent) { return range(0, 99) < percent; }

 private:
  uint64_t state_;
};

struct TriangleList {
  std::string name;
  int32_t width = 0;
  int32_t height = 0;
  int subpixel_bits = 8;
  fxr::CullMode cull = fxr::CullMode::kNone;
  fxr::ShadeModel shade = fxr::ShadeModel::kGouraud;
  std::vector<fxr::RasterVertex> vertices;  ///< triples
};

/// gtest prints parameters into test names: keep it to the list's name.
inline void PrintTo(const TriangleList& list, std::ostream* os) { *os << list.name; }

/// Every list of the corpus: random, slivers, big (to the guard band), tiny, on-grid ties,
/// axis-aligned edges, shared-edge meshes and fans, degenerate, outside the guard band,
/// steep attribute gradients, flat shading and both cull modes, at S = 4..8.
std::vector<TriangleList> triangle_corpus();

}  // namespace fxr_test

#endif  // FXR_TESTS_REFERENCE_CORPUS_HPP
