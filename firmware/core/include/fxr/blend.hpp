// Blending (contract rule 14): how a translucent fragment's colour meets the colour already
// in the target, in 8-bit integers, exactly.
//
// With a the fragment's alpha, s its colour and d the target's (each 0..255, a channel at a
// time), the exact values are
//   alpha     (a s + (255 - a) d) / 255      (a/255 of the source over (1 - a/255) of dst)
//   additive  min(255, a s / 255 + d)
//   multiply  s d / 255
// and each is rounded to the nearest integer. A tie cannot occur: every value is n / 255 for
// an integer n, and n / 255 = k + 1/2 would need 2n = 255 (2k + 1), an even number equal to
// an odd one. So round half up, round half down and round half to even all agree, and
// round(n / 255) = floor((n + 127) / 255) = div255(n + 127) (div255, dither.hpp: exact below
// 65535; here n + 127 <= 255 * 255 + 127 = 65152). Additive saturates after rounding, which
// equals rounding the saturated value (255 and d are integers).
//
// The alpha test (cut-out) keeps a fragment when its alpha >= the threshold (0 keeps all),
// before it blends, and discards it otherwise: nothing is stored for it, colour or depth.
#ifndef FXR_BLEND_HPP
#define FXR_BLEND_HPP

#include <stdint.h>

#include "fxr/dither.hpp"

namespace fxr {

/// kOpaque stores the fragment's colour (no blend; depth written as RasterState says, so
/// with an alpha test it is the cut-out of an opaque surface). The other three read the
/// target's colour back; they never write depth.
enum class BlendMode : uint8_t { kOpaque, kAlpha, kAdd, kMultiply };

/// Per-draw blending: the mode and the alpha test's threshold.
struct BlendState {
  BlendMode mode = BlendMode::kAlpha;
  uint8_t alpha_test = 0;  ///< a fragment is kept when its alpha >= alpha_test
};

/// True when the alpha test keeps a fragment of alpha `a`.
constexpr bool alpha_test_passes(const BlendState& blend, uint32_t a) {
  return a >= blend.alpha_test;
}

/// True when the mode reads the target's colour (and so never writes depth).
constexpr bool blend_reads_target(BlendMode mode) { return mode != BlendMode::kOpaque; }

/// round(n / 255) for 0 <= n <= 65025 (no ties, see above).
constexpr uint32_t div255_round(uint32_t n) { return div255(n + 127u); }

/// One channel blended: a, s, d in 0..255, result in 0..255.
constexpr uint32_t blend_channel(BlendMode mode, uint32_t a, uint32_t s, uint32_t d) {
  switch (mode) {
    case BlendMode::kOpaque:
      return s;
    case BlendMode::kAlpha:
      // a s + (255 - a) d <= 255 * 255.
      return div255_round(a * s + (255u - a) * d);
    case BlendMode::kAdd: {
      const uint32_t sum = div255_round(a * s) + d;  // <= 510
      return sum > 255u ? 255u : sum;
    }
    case BlendMode::kMultiply:
      return div255_round(s * d);
  }
  return s;
}

}  // namespace fxr

#endif  // FXR_BLEND_HPP
