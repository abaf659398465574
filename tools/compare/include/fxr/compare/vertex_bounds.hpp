// The vertex stage's enforced error bounds against double precision (docs/contract.md rule
// 10, the README's "Proof against the reference" table): the one copy of the numbers. The
// reference tests hold every built-in scene to them, `fxr compare --scene` judges with them
// by default, and tests/reference/vertex_stage_test.cpp checks that both documents' tables
// print these values.
#ifndef FXR_COMPARE_VERTEX_BOUNDS_HPP
#define FXR_COMPARE_VERTEX_BOUNDS_HPP

#include "fxr/profile.hpp"

namespace fxr::compare {

struct VertexStageBounds {
  double position;            ///< screen position before snapping, subpixels of the profile
  double position_on_screen;  ///< the same over vertices inside the frame
  double colour;              ///< lit colour, LSB of 8 bits
  double depth;               ///< window depth, D16 LSB
};

/// The 64-bit profile (S = 8).
inline constexpr VertexStageBounds kVertexBounds64{1.75, 1.5, 0.0175, 0.3};
/// The 32-bit profile (S = 4, one reciprocal of w per vertex).
inline constexpr VertexStageBounds kVertexBounds32{0.6, 0.6, 0.0175, 0.3};

/// The bounds of the profile of `subpixel_bits` (kProfile32: the 32-bit one; else 64-bit).
constexpr const VertexStageBounds& vertex_stage_bounds(int subpixel_bits) {
  return subpixel_bits == kProfile32 ? kVertexBounds32 : kVertexBounds64;
}

}  // namespace fxr::compare

#endif  // FXR_COMPARE_VERTEX_BOUNDS_HPP
