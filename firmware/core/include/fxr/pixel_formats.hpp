// Output pixel formats (contract rule 6). Each format is one exact integer formula, written
// here once, from an internal 8-bit-per-channel colour to the bytes in the target buffer.
//
// A format is a type with:
//   kPlanes                      number of planes (1, or 3 for planar YCgCo)
//   row_bytes(width, plane)      bytes one row of `width` pixels takes in a plane
//   store(rows, x, wy, r, g, b)  write pixel x of the row whose plane starts are `rows`;
//                                wy is the window row (for dithering), r, g, b are 0..255
//   load(rows, x)                decode pixel x back to RGB888 (for viewing and tests)
// Formats below 8 bits per channel take a kDither flag: ordered dithering keyed to window
// coordinates (see dither.hpp), chosen at compile time so it costs nothing when off.
#ifndef FXR_PIXEL_FORMATS_HPP
#define FXR_PIXEL_FORMATS_HPP

#include <stdint.h>

#include "fxr/dither.hpp"
#include "fxr/ycgco.hpp"

namespace fxr {

/// Start of the current row in each plane of a colour buffer.
struct PlaneRows {
  uint8_t* row[3];
};

enum class ByteOrder : uint8_t { kNative, kBigEndian };

namespace detail {

constexpr bool kHostLittleEndian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

inline void put_u16(uint8_t* p, uint32_t v, bool big_endian) {
  // One 16-bit store (a byte pair where the target cannot store unaligned halfwords).
  const uint16_t native = static_cast<uint16_t>(v);
  const uint16_t word = big_endian == kHostLittleEndian ? __builtin_bswap16(native) : native;
  __builtin_memcpy(p, &word, sizeof word);
}

inline uint32_t get_u16(const uint8_t* p, bool big_endian) {
  return big_endian ? (uint32_t{p[0]} << 8) | p[1] : (uint32_t{p[1]} << 8) | p[0];
}

/// The first byte of pixel x in a row of kBytes-byte pixels. The offset is taken in pointer
/// width: an int product is sign-extended at every pixel on a 64-bit host, and the span
/// loop's store address then cannot be stepped with the depth row's index (3 instructions
/// of about 25 a pixel on x86-64).
template <int kBytes>
[[gnu::always_inline]] inline uint8_t* pixel_at(uint8_t* row, int32_t x) {
  return row + kBytes * static_cast<intptr_t>(x);
}

/// Expand an n-bit channel back to 8 bits: round(v * 255 / max).
template <int kBits>
constexpr uint8_t expand_channel(uint32_t v) {
  constexpr uint32_t kMax = (1u << kBits) - 1u;
  return static_cast<uint8_t>((v * 255u + kMax / 2u) / kMax);
}

template <bool kDither>
constexpr uint32_t threshold_at(int32_t x, int32_t wy) {
  return kDither ? dither_threshold(x, wy) : kRoundThreshold;
}

/// RGB565's undithered fields of every 8-bit channel value, already shifted into place
/// (v[0] red, v[1] green, v[2] blue): a pixel is three loads and two ORs (1.5 KB of
/// flash), all from one base address.
struct Rgb565FieldTable {
  uint16_t v[3][256];
  constexpr Rgb565FieldTable() : v{} {
    for (uint32_t c = 0; c < 256; ++c) {
      v[0][c] = static_cast<uint16_t>(quantize_channel<5>(c, kRoundThreshold) << 11);
      v[1][c] = static_cast<uint16_t>(quantize_channel<6>(c, kRoundThreshold) << 5);
      v[2][c] = static_cast<uint16_t>(quantize_channel<5>(c, kRoundThreshold));
    }
  }
};
inline constexpr Rgb565FieldTable kRgb565Field{};

}  // namespace detail

/// RGB565: r5 g6 b5 in one 16-bit word (red in the high bits). kNative stores the word in
/// the CPU's byte order (for a framebuffer in memory); kBigEndian stores the high byte
/// first, as MIPI-DBI panels take it on the wire.
template <ByteOrder kOrder = ByteOrder::kNative, bool kDither = false>
struct FormatRgb565 {
  static constexpr int kPlanes = 1;
  static constexpr bool kRowInvariant = !kDither;  ///< a row's bytes do not depend on wy
  static constexpr bool kBigEndian = kOrder == ByteOrder::kBigEndian || !detail::kHostLittleEndian;
  static constexpr uint32_t row_bytes(int32_t width, int /*plane*/) {
    return 2u * static_cast<uint32_t>(width);
  }
  static constexpr uint32_t pack(uint32_t r, uint32_t g, uint32_t b, uint32_t threshold) {
    return (quantize_channel<5>(r, threshold) << 11) | (quantize_channel<6>(g, threshold) << 5) |
           quantize_channel<5>(b, threshold);
  }
  static void store(const PlaneRows& rows, int32_t x, int32_t wy, uint32_t r, uint32_t g,
                    uint32_t b) {
    uint32_t v = 0;
    if constexpr (kDither) {
      v = pack(r, g, b, dither_threshold(x, wy));
    } else {
      // Three loads of pre-shifted fields (1.5 KB of tables): pack(r, g, b, 127) exactly.
      v = detail::kRgb565Field.v[0][r & 255u] | detail::kRgb565Field.v[1][g & 255u] |
          detail::kRgb565Field.v[2][b & 255u];
    }
    detail::put_u16(detail::pixel_at<2>(rows.row[0], x), v, kBigEndian);
  }
  static Rgb8 load(const PlaneRows& rows, int32_t x) {
    const uint32_t v = detail::get_u16(rows.row[0] + 2 * x, kBigEndian);
    return Rgb8{detail::expand_channel<5>(v >> 11), detail::expand_channel<6>((v >> 5) & 63u),
                detail::expand_channel<5>(v & 31u)};
  }
};

/// RGB666 in three bytes R, G, B, each channel in the six high bits (ILI9488 over SPI).
template <bool kDither = false>
struct FormatRgb666 {
  static constexpr int kPlanes = 1;
  static constexpr uint32_t row_bytes(int32_t width, int /*plane*/) {
    return 3u * static_cast<uint32_t>(width);
  }
  static void store(const PlaneRows& rows, int32_t x, int32_t wy, uint32_t r, uint32_t g,
                    uint32_t b) {
    const uint32_t t = detail::threshold_at<kDither>(x, wy);
    uint8_t* p = detail::pixel_at<3>(rows.row[0], x);
    p[0] = static_cast<uint8_t>(quantize_channel<6>(r, t) << 2);
    p[1] = static_cast<uint8_t>(quantize_channel<6>(g, t) << 2);
    p[2] = static_cast<uint8_t>(quantize_channel<6>(b, t) << 2);
  }
  static Rgb8 load(const PlaneRows& rows, int32_t x) {
    const uint8_t* p = rows.row[0] + 3 * x;
    return Rgb8{detail::expand_channel<6>(p[0] >> 2u), detail::expand_channel<6>(p[1] >> 2u),
                detail::expand_channel<6>(p[2] >> 2u)};
  }
};

/// RGB888: bytes R, G, B.
struct FormatRgb888 {
  static constexpr int kPlanes = 1;
  static constexpr bool kRowInvariant = true;
  static constexpr uint32_t row_bytes(int32_t width, int /*plane*/) {
    return 3u * static_cast<uint32_t>(width);
  }
  static void store(const PlaneRows& rows, int32_t x, int32_t /*wy*/, uint32_t r, uint32_t g,
                    uint32_t b) {
    uint8_t* p = detail::pixel_at<3>(rows.row[0], x);
    p[0] = static_cast<uint8_t>(r);
    p[1] = static_cast<uint8_t>(g);
    p[2] = static_cast<uint8_t>(b);
  }
  static Rgb8 load(const PlaneRows& rows, int32_t x) {
    const uint8_t* p = rows.row[0] + 3 * x;
    return Rgb8{p[0], p[1], p[2]};
  }
};

/// XRGB8888: one native-endian 32-bit word 0xXXRRGGBB with X = 0xFF (DRM's XRGB8888 on a
/// little-endian CPU: bytes B, G, R, X).
struct FormatXrgb8888 {
  static constexpr int kPlanes = 1;
  static constexpr uint32_t row_bytes(int32_t width, int /*plane*/) {
    return 4u * static_cast<uint32_t>(width);
  }
  static void store(const PlaneRows& rows, int32_t x, int32_t /*wy*/, uint32_t r, uint32_t g,
                    uint32_t b) {
    const uint32_t v = 0xFF000000u | (r << 16) | (g << 8) | b;
    uint8_t* p = detail::pixel_at<4>(rows.row[0], x);
    for (int i = 0; i < 4; ++i) {
      const int shift = detail::kHostLittleEndian ? 8 * i : 8 * (3 - i);
      p[i] = static_cast<uint8_t>(v >> shift);
    }
  }
  static Rgb8 load(const PlaneRows& rows, int32_t x) {
    const uint8_t* p = rows.row[0] + 4 * x;
    return detail::kHostLittleEndian ? Rgb8{p[2], p[1], p[0]} : Rgb8{p[1], p[2], p[3]};
  }
};

/// Gray8: the Y of YCgCo, round((R + 2G + B) / 4).
struct FormatGray8 {
  static constexpr int kPlanes = 1;
  static constexpr uint32_t row_bytes(int32_t width, int /*plane*/) {
    return static_cast<uint32_t>(width);
  }
  static void store(const PlaneRows& rows, int32_t x, int32_t /*wy*/, uint32_t r, uint32_t g,
                    uint32_t b) {
    rows.row[0][x] = ycgco_luma(r, g, b);
  }
  static Rgb8 load(const PlaneRows& rows, int32_t x) {
    const uint8_t v = rows.row[0][x];
    return Rgb8{v, v, v};
  }
};

/// Gray4: the Y of YCgCo quantized to 4 bits, two pixels per byte, the left (even x) pixel
/// in the high nibble, as the SSD0323 takes them.
template <bool kDither = false>
struct FormatGray4 {
  static constexpr int kPlanes = 1;
  static constexpr uint32_t row_bytes(int32_t width, int /*plane*/) {
    return (static_cast<uint32_t>(width) + 1u) / 2u;
  }
  static void store(const PlaneRows& rows, int32_t x, int32_t wy, uint32_t r, uint32_t g,
                    uint32_t b) {
    const uint32_t level =
        quantize_channel<4>(ycgco_luma(r, g, b), detail::threshold_at<kDither>(x, wy));
    uint8_t* p = rows.row[0] + (x >> 1);
    *p = (x & 1) != 0 ? static_cast<uint8_t>((*p & 0xF0u) | level)
                      : static_cast<uint8_t>((*p & 0x0Fu) | (level << 4));
  }
  static Rgb8 load(const PlaneRows& rows, int32_t x) {
    const uint8_t byte = rows.row[0][x >> 1];
    const uint32_t level = (x & 1) != 0 ? byte & 0x0Fu : byte >> 4u;
    const uint8_t v = static_cast<uint8_t>(level * 17u);  // (i << 4) | i
    return Rgb8{v, v, v};
  }
};

/// YCgCo (H.273 MatrixCoefficients 8, full range), planar 4:4:4: planes Y, Cg, Co, one
/// byte per sample.
struct FormatYcgco444 {
  static constexpr int kPlanes = 3;
  static constexpr uint32_t row_bytes(int32_t width, int /*plane*/) {
    return static_cast<uint32_t>(width);
  }
  static void store(const PlaneRows& rows, int32_t x, int32_t /*wy*/, uint32_t r, uint32_t g,
                    uint32_t b) {
    const Ycgco8 s =
        rgb_to_ycgco(static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b));
    rows.row[0][x] = s.y;
    rows.row[1][x] = s.cg;
    rows.row[2][x] = s.co;
  }
  static Rgb8 load(const PlaneRows& rows, int32_t x) {
    return ycgco_to_rgb(Ycgco8{rows.row[0][x], rows.row[1][x], rows.row[2][x]});
  }
};

/// Lossless YCgCo-R, planar 4:4:4, 16-bit native-endian samples: kExtraBits = 2 is
/// YCgCo-Re (MatrixCoefficients 16, 10-bit samples), 1 is YCgCo-Ro (17, 9-bit samples).
template <int kExtraBits>
struct FormatYcgcoR444 {
  static constexpr int kPlanes = 3;
  static constexpr uint32_t row_bytes(int32_t width, int /*plane*/) {
    return 2u * static_cast<uint32_t>(width);
  }
  static void store(const PlaneRows& rows, int32_t x, int32_t /*wy*/, uint32_t r, uint32_t g,
                    uint32_t b) {
    const YcgcoR s = rgb_to_ycgco_r<kExtraBits>(static_cast<uint8_t>(r), static_cast<uint8_t>(g),
                                                static_cast<uint8_t>(b));
    const bool big = !detail::kHostLittleEndian;
    detail::put_u16(detail::pixel_at<2>(rows.row[0], x), s.y, big);
    detail::put_u16(detail::pixel_at<2>(rows.row[1], x), s.cg, big);
    detail::put_u16(detail::pixel_at<2>(rows.row[2], x), s.co, big);
  }
  static Rgb8 load(const PlaneRows& rows, int32_t x) {
    const bool big = !detail::kHostLittleEndian;
    return ycgco_r_to_rgb<kExtraBits>(
        YcgcoR{static_cast<uint16_t>(detail::get_u16(rows.row[0] + 2 * x, big)),
               static_cast<uint16_t>(detail::get_u16(rows.row[1] + 2 * x, big)),
               static_cast<uint16_t>(detail::get_u16(rows.row[2] + 2 * x, big))});
  }
};

using FormatYcgcoRe444 = FormatYcgcoR444<2>;
using FormatYcgcoRo444 = FormatYcgcoR444<1>;

namespace detail {
template <class...>
struct make_void {
  using type = void;
};
}  // namespace detail

/// True when the format declares kRowInvariant: its store ignores the row (no dither), so
/// every row of one colour holds the same bytes. False for formats that do not declare it.
template <class Format, class = void>
struct row_invariant {
  static constexpr bool value = false;
};
template <class Format>
struct row_invariant<Format, typename detail::make_void<decltype(Format::kRowInvariant)>::type> {
  static constexpr bool value = Format::kRowInvariant;
};

}  // namespace fxr

#endif  // FXR_PIXEL_FORMATS_HPP
