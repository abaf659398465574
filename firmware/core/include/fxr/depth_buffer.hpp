// Depth formats and the depth test of the z-buffer (contract rule 5).
#ifndef FXR_DEPTH_BUFFER_HPP
#define FXR_DEPTH_BUFFER_HPP

#include <stdint.h>

#include "fxr/raster_types.hpp"

namespace fxr {

/// D16: round(z * 65535) in a 16-bit word.
struct DepthD16 {
  using value_type = uint16_t;
  static constexpr bool kEnabled = true;
  static constexpr uint32_t kMax = 0xFFFFu;
};

/// D24: round(z * (2^24 - 1)) in the low 24 bits of a 32-bit word (high byte zero).
struct DepthD24 {
  using value_type = uint32_t;
  static constexpr bool kEnabled = true;
  static constexpr uint32_t kMax = 0xFFFFFFu;
};

/// No depth buffer: every fragment passes, nothing is stored.
struct DepthNone {
  using value_type = uint8_t;
  static constexpr bool kEnabled = false;
  static constexpr uint32_t kMax = 0;
};

/// The depth test: true when `incoming` passes against `stored` under `func`.
/// Branch-free: bit (incoming < stored ? 0 : incoming == stored ? 1 : 2) of the mask.
constexpr bool depth_test_passes(DepthFunc func, uint32_t incoming, uint32_t stored) {
  const uint32_t outcome = incoming < stored ? 0u : incoming == stored ? 1u : 2u;
  return ((static_cast<uint32_t>(func) >> outcome) & 1u) != 0;
}

/// Window depth (Q1.30, clamped to [0, 1]) to the stored value round(z * kMax).
template <class Depth>
constexpr uint32_t depth_from_window(WindowDepth z) {
  const int64_t raw = z.raw() < 0 ? 0 : z.raw() > (1 << 30) ? (1 << 30) : z.raw();
  // raw <= 2^30 and kMax < 2^24, so the product < 2^54.
  return static_cast<uint32_t>((raw * Depth::kMax + (int64_t{1} << 29)) >> 30);
}

}  // namespace fxr

#endif  // FXR_DEPTH_BUFFER_HPP
