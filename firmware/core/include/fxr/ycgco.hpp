// YCgCo colour transforms (contract rule 6; ITU-T H.273 MatrixCoefficients 8, 16 and 17).
//
// MatrixCoefficients 8 (YCgCo), full range (VideoFullRangeFlag = 1), 8 bits:
//   E'Y = 1/4 R + 1/2 G + 1/4 B,  E'Cg = -1/4 R + 1/2 G - 1/4 B,  E'Co = 1/2 R - 1/2 B
//   Y  = Clip(Round(E'Y)),  Cg = Clip(Round(E'Cg) + 128),  Co = Clip(Round(E'Co) + 128)
// with H.273's Round(x) = Sign(x) * Floor(Abs(x) + 0.5) and Clip to [0, 255], on R, G, B in
// 0..255. Grey in every grey format is this Y.
//
// MatrixCoefficients 16 (YCgCo-Re) and 17 (YCgCo-Ro): the lossless lifting transform
//   Co = R - B,  t = B + (Co >> 1),  Cg = G - t,  Y = t + (Cg >> 1)
// (>> is an arithmetic shift). For 8-bit RGB the YCgCo-Re samples are 10 bits and the
// YCgCo-Ro samples 9 bits (RGB bit depth + 2 and + 1); the chroma samples carry the offset
// 2^(bit depth - 1). Both are exactly reversible.
#ifndef FXR_YCGCO_HPP
#define FXR_YCGCO_HPP

#include <stdint.h>

namespace fxr {

struct Ycgco8 {
  uint8_t y;
  uint8_t cg;
  uint8_t co;
};

struct YcgcoR {
  uint16_t y;
  uint16_t cg;
  uint16_t co;
};

/// H.273 Round(n / 2^k): Sign * Floor(Abs + 0.5).
constexpr int32_t round_sym_shift(int32_t n, int k) {
  const int32_t half = 1 << (k - 1);
  return n < 0 ? -((-n + half) >> k) : (n + half) >> k;
}

constexpr uint8_t clip_u8(int32_t v) { return static_cast<uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v); }

/// Y of YCgCo (MatrixCoefficients 8) for 8-bit R, G, B: round((R + 2G + B) / 4).
constexpr uint8_t ycgco_luma(uint32_t r, uint32_t g, uint32_t b) {
  return static_cast<uint8_t>((r + 2u * g + b + 2u) >> 2);
}

/// YCgCo, MatrixCoefficients 8, full range, 8 bits.
constexpr Ycgco8 rgb_to_ycgco(uint8_t r, uint8_t g, uint8_t b) {
  const int32_t ri = r;
  const int32_t gi = g;
  const int32_t bi = b;
  return Ycgco8{ycgco_luma(r, g, b), clip_u8(round_sym_shift(2 * gi - ri - bi, 2) + 128),
                clip_u8(round_sym_shift(ri - bi, 1) + 128)};
}

/// Lossless lifting YCgCo-R; kExtraBits = 2 gives YCgCo-Re (MatrixCoefficients 16, 10-bit
/// samples for 8-bit RGB), kExtraBits = 1 gives YCgCo-Ro (17, 9-bit samples).
template <int kExtraBits>
constexpr YcgcoR rgb_to_ycgco_r(uint8_t r, uint8_t g, uint8_t b) {
  static_assert(kExtraBits == 1 || kExtraBits == 2, "YCgCo-Re adds 2 bits, YCgCo-Ro 1");
  constexpr int32_t kOffset = 1 << (8 + kExtraBits - 1);
  const int32_t co = int32_t{r} - int32_t{b};
  const int32_t t = int32_t{b} + (co >> 1);
  const int32_t cg = int32_t{g} - t;
  const int32_t y = t + (cg >> 1);
  return YcgcoR{static_cast<uint16_t>(y), static_cast<uint16_t>(cg + kOffset),
                static_cast<uint16_t>(co + kOffset)};
}

struct Rgb8 {
  uint8_t r;
  uint8_t g;
  uint8_t b;
};

/// Inverse lifting (exact inverse of rgb_to_ycgco_r for the same kExtraBits).
template <int kExtraBits>
constexpr Rgb8 ycgco_r_to_rgb(YcgcoR s) {
  constexpr int32_t kOffset = 1 << (8 + kExtraBits - 1);
  const int32_t cg = int32_t{s.cg} - kOffset;
  const int32_t co = int32_t{s.co} - kOffset;
  const int32_t t = int32_t{s.y} - (cg >> 1);
  const int32_t g = cg + t;
  const int32_t b = t - (co >> 1);
  const int32_t r = b + co;
  return Rgb8{clip_u8(r), clip_u8(g), clip_u8(b)};
}

/// Inverse of YCgCo 8 (for viewing): R = Y - Cg + Co, G = Y + Cg, B = Y - Cg - Co.
constexpr Rgb8 ycgco_to_rgb(Ycgco8 s) {
  const int32_t cg = int32_t{s.cg} - 128;
  const int32_t co = int32_t{s.co} - 128;
  const int32_t y = s.y;
  return Rgb8{clip_u8(y - cg + co), clip_u8(y + cg), clip_u8(y - cg - co)};
}

}  // namespace fxr

#endif  // FXR_YCGCO_HPP
