// Output pixel formats of the reference, written from docs/contract.md rules 6 and 7 (and ITU-T
// H.273 for YCgCo), independently of the core's pixel_formats.hpp:
//
//   quantize c (0..255) to n bits, max = 2^n - 1:
//     no dithering    round(c * max / 255)           (never a tie: 255 is odd, 2 c max even)
//     dithering       floor((c * max + t(x, y)) / 255), t = 4 * B(x & 7, y & 7) + 2 in
//                     [2, 254], B the classic recursive 8x8 Bayer index matrix 0..63 indexed
//                     by window column x and row y (the threshold dither.hpp defines)
//   RGB565      (r5 << 11) | (g6 << 5) | b5 in a 16-bit word, native or big-endian bytes
//   RGB666      three bytes q6(c) << 2
//   RGB888      three bytes R, G, B
//   XRGB8888    the native-endian word 0xFF << 24 | R << 16 | G << 8 | B
//   Gray8       Y of YCgCo: Clip(Round(R / 4 + G / 2 + B / 4)), H.273 Round(x) =
//               Sign(x) * Floor(|x| + 1/2)
//   Gray4       Y quantized to 4 bits; two pixels per byte, even x in the high nibble
//               (an odd width leaves the last low nibble 0)
//   YCgCo 4:4:4 H.273 MatrixCoefficients 8, full range: Y as above,
//               Cg = Clip(Round(-R / 4 + G / 2 - B / 4) + 128), Co = Clip(Round(R / 2 - B / 2) +
//               128), planes Y, Cg, Co one after the other
// Every encoder's output is the format's buffer for the frame: rows top to bottom, no row
// padding beyond the format's own (Gray4's half byte), planes concatenated.
#ifndef FXR_REFERENCE_FORMATS_HPP
#define FXR_REFERENCE_FORMATS_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/reference/raster.hpp"

namespace fxr::reference {

enum class OutputFormat : uint8_t {
  kRgb565,           ///< native byte order
  kRgb565BigEndian,  ///< high byte first (the wire order of MIPI-DBI panels)
  kRgb666,
  kRgb888,
  kXrgb8888,
  kGray8,
  kGray4,
  kYcgco444,
};

struct OutputFormatInfo {
  const char* name;
  bool ditherable;  ///< below 8 bits per channel
};

OutputFormatInfo format_info(OutputFormat f);
std::vector<OutputFormat> all_output_formats();

/// B(x & 7, y & 7): the 8x8 Bayer index matrix built by bit interleaving: the bits of
/// x ^ y and of y interleaved (x ^ y in the even positions), the 6-bit result reversed.
uint32_t bayer_index(int32_t x, int32_t y);
/// 4 * B + 2.
uint32_t dither_threshold(int32_t x, int32_t y);
/// round(c * max / 255) (dither false) or floor((c * max + t) / 255) (dither true).
uint32_t quantize(uint32_t c, int bits, bool dither, int32_t x, int32_t y);
/// Y of YCgCo (MatrixCoefficients 8), full range.
uint8_t ycgco_y(uint8_t r, uint8_t g, uint8_t b);
uint8_t ycgco_cg(uint8_t r, uint8_t g, uint8_t b);
uint8_t ycgco_co(uint8_t r, uint8_t g, uint8_t b);

/// Bytes of the whole frame in `format` (dithering ignored by formats of 8 bits or more).
std::vector<uint8_t> encode(const RgbImage& image, OutputFormat format, bool dither);

/// Size of encode()'s output.
size_t encoded_size(int32_t width, int32_t height, OutputFormat format);

/// For viewing: decode a frame back to RGB888 (n-bit channels expanded by
/// round(v * 255 / max), grey replicated, YCgCo by R = Y - Cg + Co, G = Y + Cg,
/// B = Y - Cg - Co with Cg, Co less 128, clipped).
RgbImage decode(const std::vector<uint8_t>& bytes, int32_t width, int32_t height,
                OutputFormat format);

}  // namespace fxr::reference

#endif  // FXR_REFERENCE_FORMATS_HPP
