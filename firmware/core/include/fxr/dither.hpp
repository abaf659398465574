// Ordered dithering (contract rule 7): a fixed 8x8 Bayer matrix indexed by window
// coordinates, so a pixel's value never depends on the band or tile that rendered it.
#ifndef FXR_DITHER_HPP
#define FXR_DITHER_HPP

#include <stdint.h>

namespace fxr {

/// The classic recursive 8x8 Bayer index matrix, values 0..63.
inline constexpr uint8_t kBayer8[8][8] = {
    {0, 32, 8, 40, 2, 34, 10, 42},  {48, 16, 56, 24, 50, 18, 58, 26},
    {12, 44, 4, 36, 14, 46, 6, 38}, {60, 28, 52, 20, 62, 30, 54, 22},
    {3, 35, 11, 43, 1, 33, 9, 41},  {51, 19, 59, 27, 49, 17, 57, 25},
    {15, 47, 7, 39, 13, 45, 5, 37}, {63, 31, 55, 23, 61, 29, 53, 21},
};

/// Threshold added before the divide by 255 when quantizing an 8-bit channel:
/// 4 * bayer + 2, in [2, 254], mean 128 (the undithered rounding adds 127).
constexpr uint32_t dither_threshold(int32_t window_x, int32_t window_y) {
  return 4u * kBayer8[window_y & 7][window_x & 7] + 2u;
}

/// x / 255 for 0 <= x < 65535 without a divide (M0+ has none): exact on that range,
/// checked exhaustively by the tests.
constexpr uint32_t div255(uint32_t x) { return (x + 1u + (x >> 8)) >> 8; }

/// Quantize an 8-bit channel c to `bits` bits: round(c * max / 255) without dithering,
/// floor((c * max + threshold) / 255) with it. max = 2^bits - 1.
template <int kBits>
constexpr uint32_t quantize_channel(uint32_t c, uint32_t threshold) {
  constexpr uint32_t kMax = (1u << kBits) - 1u;
  return div255(c * kMax + threshold);
}

constexpr uint32_t kRoundThreshold = 127u;

}  // namespace fxr

#endif  // FXR_DITHER_HPP
