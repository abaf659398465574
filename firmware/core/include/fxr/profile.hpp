// The numeric profiles of the contract (docs/contract.md rule 12), named by their subpixel
// bits S, the template parameter every draw call and mesh function takes.
//
// - The 64-bit profile, S = 5..8 (8 by default, kProfile64): the guard band [-2048, 2048)
//   px and frames up to 2048 px a side; edge functions reach 2^42 and are exact in int64.
// - The 32-bit profile, S = 4 (kProfile32): the guard band [-1024, 1024) px and frames up
//   to 1016 px a side, so that every edge function, twice every area and every edge value
//   at a pixel centre of the frame is exact in int32 (bounds at the top of
//   triangle_setup.hpp). It is the profile for 32-bit cores: its coverage, attribute
//   planes and rounding are those of the 64-bit rules at S = 4, on its own guard band, so
//   it gives the same bytes on every target, hosts included.
//
// S = 4 is the one grid with an int32 profile: one more subpixel bit doubles the
// coordinates, and the edge values (products of two coordinate differences) would need
// the guard band halved again, to +-512 px, barely beyond a 480-px panel.
#ifndef FXR_PROFILE_HPP
#define FXR_PROFILE_HPP

#include <stdint.h>

namespace fxr {

constexpr int kProfile32 = 4;  ///< S of the 32-bit profile
constexpr int kProfile64 = 8;  ///< the 64-bit profile's default S (kDefaultSubpixelBits)

/// The limits of the profile of S subpixel bits.
template <int S>
struct Profile {
  static_assert(S >= 4 && S <= 8, "subpixel bits must be 4..8");
  /// Every edge function of a triangle in the guard band is exact in int32.
  static constexpr bool kNarrow = S == kProfile32;
  /// Snapped vertices must lie in [-kGuardBandPx, kGuardBandPx) pixels on both axes.
  static constexpr int32_t kGuardBandPx = kNarrow ? 1024 : 2048;
  /// The clipper's guard-band planes lie this far from the frame's origin and far corner:
  /// 8 px inside the guard band, a margin for the rounding of intersections.
  static constexpr int32_t kClipEdgePx = kGuardBandPx - 8;
  /// Largest frame side: the frame must lie inside the clipper's planes.
  static constexpr int32_t kMaxFrameSide = kNarrow ? kClipEdgePx : 2048;
};

/// Profile<S>::kGuardBandPx for subpixel bits known only at run time (4..8).
constexpr int32_t guard_band_px(int subpixel_bits) {
  return subpixel_bits == kProfile32 ? Profile<kProfile32>::kGuardBandPx
                                     : Profile<kProfile64>::kGuardBandPx;
}

/// Profile<S>::kMaxFrameSide for subpixel bits known only at run time (4..8).
constexpr int32_t max_frame_side(int subpixel_bits) {
  return subpixel_bits == kProfile32 ? Profile<kProfile32>::kMaxFrameSide
                                     : Profile<kProfile64>::kMaxFrameSide;
}

/// The name of the profile of S subpixel bits, as the tools take it (--profile 32 or 64).
template <int S>
constexpr int profile_bits() {
  return Profile<S>::kNarrow ? 32 : 64;
}

}  // namespace fxr

#endif  // FXR_PROFILE_HPP
