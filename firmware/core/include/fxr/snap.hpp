// Snapping of screen positions to the subpixel grid (contract rule 2).
#ifndef FXR_SNAP_HPP
#define FXR_SNAP_HPP

#include <stdint.h>

#include "fxr/fixed.hpp"

namespace fxr {

/// v / 2^shift rounded to nearest, ties to even (the contract's snapping rule).
constexpr int64_t shift_round_half_even(int64_t v, int shift) {
  if (shift <= 0) {
    return static_cast<int64_t>(static_cast<uint64_t>(v) << -shift);
  }
  const int64_t floor_q = v >> shift;  // arithmetic shift: floor division
  const int64_t rem = v - floor_q * (int64_t{1} << shift);
  const int64_t half = int64_t{1} << (shift - 1);
  if (rem > half || (rem == half && (floor_q & 1) != 0)) {
    return floor_q + 1;
  }
  return floor_q;
}

/// Snap a screen coordinate in pixels (any fixed format with F >= S fraction bits) to S
/// subpixel bits, round half to even. The result is in units of 1 / 2^S pixel.
template <int S, typename Int, int F>
constexpr int32_t snap_to_subpixel(Fixed<Int, F> pixels) {
  static_assert(F >= S, "snapping never adds fraction bits");
  return saturate_to<int32_t>(shift_round_half_even(pixels.raw(), F - S));
}

}  // namespace fxr

#endif  // FXR_SNAP_HPP
