// Every output format byte by byte (contract rule 6) and the ordered dither (rule 7): the
// exact bytes for known colours and positions, the quantization formulas over every channel
// value, the Bayer pattern keyed to window coordinates, and div255 over its whole range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fxr/dither.hpp"
#include "fxr/pixel_formats.hpp"
#include "fxr/render_target.hpp"
#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

using fxr::ByteOrder;
using fxr::PlaneRows;
using fxr::Rgb8;

bool host_is_little_endian() {
  const uint16_t one = 1;
  uint8_t b[2] = {};
  std::memcpy(b, &one, 2);
  return b[0] == 1;
}

/// The bytes a native-endian 16- or 32-bit word occupies in memory on this host.
std::vector<uint8_t> native_bytes_u16(uint16_t v) {
  std::vector<uint8_t> b(2);
  std::memcpy(b.data(), &v, 2);
  return b;
}
std::vector<uint8_t> native_bytes_u32(uint32_t v) {
  std::vector<uint8_t> b(4);
  std::memcpy(b.data(), &v, 4);
  return b;
}

/// round(c * max / 255), written from the definition (ties cannot occur: 255 is odd).
uint32_t round_channel(uint32_t c, uint32_t max) {
  return static_cast<uint32_t>(std::floor(c * static_cast<double>(max) / 255.0 + 0.5));
}

/// The 8x8 Bayer index matrix from its recursive definition
/// M(2n) = [[4 M, 4 M + 2], [4 M + 3, 4 M + 1]] (each quadrant n x n), M(1) = [0].
std::vector<std::vector<uint32_t>> bayer(int n) {
  if (n == 1) {
    return {{0}};
  }
  const auto m = bayer(n / 2);
  std::vector<std::vector<uint32_t>> r(static_cast<size_t>(n),
                                       std::vector<uint32_t>(static_cast<size_t>(n)));
  const uint32_t add[2][2] = {{0, 2}, {3, 1}};
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      r[static_cast<size_t>(y)][static_cast<size_t>(x)] =
          4 * m[static_cast<size_t>(y % (n / 2))][static_cast<size_t>(x % (n / 2))] +
          add[y / (n / 2)][x / (n / 2)];
    }
  }
  return r;
}

/// Dithered quantization from the contract's description: floor((c * max + t) / 255) with the
/// threshold t = 4 * bayer(x mod 8, y mod 8) + 2 (mean 128, as rounding adds 127.5).
uint32_t dithered_channel(uint32_t c, uint32_t max, int32_t x, int32_t y) {
  static const auto m = bayer(8);
  const uint32_t t = 4 * m[static_cast<size_t>(y & 7)][static_cast<size_t>(x & 7)] + 2;
  return (c * max + t) / 255;
}

/// One row of `width` pixels of a one-plane format, bytes preset to `fill`.
template <class Format>
struct Row {
  explicit Row(int32_t width, uint8_t fill = 0)
      : bytes(Format::row_bytes(width, 0), fill), rows{{bytes.data(), nullptr, nullptr}} {}
  std::vector<uint8_t> bytes;
  PlaneRows rows;
  void store(int32_t x, int32_t wy, Rgb8 c) { Format::store(rows, x, wy, c.r, c.g, c.b); }
  std::vector<uint8_t> at(size_t offset, size_t n) const {
    return std::vector<uint8_t>(bytes.begin() + static_cast<std::ptrdiff_t>(offset),
                                bytes.begin() + static_cast<std::ptrdiff_t>(offset + n));
  }
};

struct Known565 {
  Rgb8 c;
  uint16_t word;
};
const Known565 kKnown565[] = {
    {{0, 0, 0}, 0x0000},       {{255, 255, 255}, 0xFFFF}, {{255, 0, 0}, 0xF800},
    {{0, 255, 0}, 0x07E0},     {{0, 0, 255}, 0x001F},     {{200, 100, 50}, 0xC326},
    {{128, 128, 128}, 0x8410}, {{4, 2, 4}, 0x0000},       {{5, 3, 5}, 0x0821},
};

TEST(PixelFormats, HostIsLittleEndianAsTheExpectationsBelowAssume) {
  // x86-64, armhf and aarch64 Linux, Cortex-M: all little-endian. The native-order tests
  // take their expectation from memcpy, so they hold either way; this records the host.
  EXPECT_TRUE(host_is_little_endian());
  EXPECT_EQ(fxr::detail::kHostLittleEndian, host_is_little_endian());
}

TEST(PixelFormats, Rgb565NativeIsTheCpuWordAndBigEndianIsHighByteFirst) {
  for (const Known565& k : kKnown565) {
    Row<fxr::FormatRgb565<ByteOrder::kNative>> native(3, 0xEE);
    Row<fxr::FormatRgb565<ByteOrder::kBigEndian>> wire(3, 0xEE);
    native.store(1, 0, k.c);
    wire.store(1, 0, k.c);
    const std::vector<uint8_t> be = {static_cast<uint8_t>(k.word >> 8),
                                     static_cast<uint8_t>(k.word & 0xFF)};
    EXPECT_EQ(native.at(2, 2), native_bytes_u16(k.word))
        << "RGB565 native for " << int{k.c.r} << "," << int{k.c.g} << "," << int{k.c.b};
    EXPECT_EQ(wire.at(2, 2), be) << "RGB565 big-endian for " << int{k.c.r} << "," << int{k.c.g}
                                 << "," << int{k.c.b};
    if (host_is_little_endian()) {
      const std::vector<uint8_t> le = {be[1], be[0]};
      EXPECT_EQ(native.at(2, 2), le) << "little-endian host: low byte first";
    }
    // Neighbours untouched.
    EXPECT_EQ(native.at(0, 2), (std::vector<uint8_t>{0xEE, 0xEE}));
    EXPECT_EQ(native.at(4, 2), (std::vector<uint8_t>{0xEE, 0xEE}));
    EXPECT_EQ(wire.at(0, 2), (std::vector<uint8_t>{0xEE, 0xEE}));
  }
}

TEST(PixelFormats, Rgb565QuantizesEveryChannelValueToNearest) {
  for (uint32_t c = 0; c < 256; ++c) {
    Row<fxr::FormatRgb565<ByteOrder::kBigEndian>> row(3);
    const uint8_t v = static_cast<uint8_t>(c);
    row.store(0, 0, Rgb8{v, 0, 0});
    row.store(1, 0, Rgb8{0, v, 0});
    row.store(2, 0, Rgb8{0, 0, v});
    const uint32_t r = (uint32_t{row.bytes[0]} << 8 | row.bytes[1]) >> 11;
    const uint32_t g = ((uint32_t{row.bytes[2]} << 8 | row.bytes[3]) >> 5) & 63u;
    const uint32_t b = (uint32_t{row.bytes[4]} << 8 | row.bytes[5]) & 31u;
    EXPECT_EQ(r, round_channel(c, 31)) << "red " << c;
    EXPECT_EQ(g, round_channel(c, 63)) << "green " << c;
    EXPECT_EQ(b, round_channel(c, 31)) << "blue " << c;
    EXPECT_EQ(fxr::quantize_channel<4>(c, fxr::kRoundThreshold), round_channel(c, 15)) << c;
    EXPECT_EQ(fxr::quantize_channel<5>(c, fxr::kRoundThreshold), round_channel(c, 31)) << c;
    EXPECT_EQ(fxr::quantize_channel<6>(c, fxr::kRoundThreshold), round_channel(c, 63)) << c;
  }
}

TEST(PixelFormats, Rgb565LoadExpandsToNearest8Bit) {
  Row<fxr::FormatRgb565<ByteOrder::kBigEndian>> row(1);
  for (uint32_t word = 0; word < 65536; word += 7) {
    row.bytes[0] = static_cast<uint8_t>(word >> 8);
    row.bytes[1] = static_cast<uint8_t>(word);
    const Rgb8 c = fxr::FormatRgb565<ByteOrder::kBigEndian>::load(row.rows, 0);
    ASSERT_EQ(c.r, static_cast<uint8_t>(std::floor((word >> 11) * 255.0 / 31.0 + 0.5)))
        << "word " << word;
    ASSERT_EQ(c.g, static_cast<uint8_t>(std::floor(((word >> 5) & 63u) * 255.0 / 63.0 + 0.5)))
        << "word " << word;
    ASSERT_EQ(c.b, static_cast<uint8_t>(std::floor((word & 31u) * 255.0 / 31.0 + 0.5)))
        << "word " << word;
  }
  for (const Known565& k : kKnown565) {  // native decodes what native stored
    Row<fxr::FormatRgb565<ByteOrder::kNative>> n(1);
    n.store(0, 0, k.c);
    const Rgb8 c = fxr::FormatRgb565<ByteOrder::kNative>::load(n.rows, 0);
    EXPECT_EQ(uint32_t{c.r} >> 3, uint32_t{k.word} >> 11);
  }
}

TEST(PixelFormats, Rgb666IsThreeBytesWithTheChannelInTheHighSixBits) {
  Row<fxr::FormatRgb666<>> row(3, 0xEE);
  row.store(1, 0, Rgb8{200, 100, 50});  // 49, 25, 12 in six bits
  EXPECT_EQ(row.at(3, 3), (std::vector<uint8_t>{49 << 2, 25 << 2, 12 << 2}));
  EXPECT_EQ(row.at(0, 3), (std::vector<uint8_t>{0xEE, 0xEE, 0xEE}));
  EXPECT_EQ(row.at(6, 3), (std::vector<uint8_t>{0xEE, 0xEE, 0xEE}));
  for (uint32_t c = 0; c < 256; ++c) {
    const uint8_t v = static_cast<uint8_t>(c);
    row.store(0, 0, Rgb8{v, static_cast<uint8_t>(255 - c), v});
    EXPECT_EQ(row.bytes[0], round_channel(c, 63) << 2) << c;
    EXPECT_EQ(row.bytes[1], round_channel(255 - c, 63) << 2) << 255 - c;
    EXPECT_EQ(row.bytes[0] & 3u, 0u);
    const Rgb8 back = fxr::FormatRgb666<>::load(row.rows, 0);
    EXPECT_EQ(back.r, static_cast<uint8_t>(std::floor(round_channel(c, 63) * 255.0 / 63.0 + 0.5)));
  }
}

TEST(PixelFormats, Rgb888IsBytesRgb) {
  Row<fxr::FormatRgb888> row(2, 0xEE);
  row.store(1, 0, Rgb8{1, 2, 3});
  EXPECT_EQ(row.bytes, (std::vector<uint8_t>{0xEE, 0xEE, 0xEE, 1, 2, 3}));
  const Rgb8 c = fxr::FormatRgb888::load(row.rows, 1);
  EXPECT_EQ((std::vector<int>{c.r, c.g, c.b}), (std::vector<int>{1, 2, 3}));
}

TEST(PixelFormats, Xrgb8888IsTheNativeWord0xFFRRGGBB) {
  Row<fxr::FormatXrgb8888> row(2, 0xEE);
  row.store(1, 0, Rgb8{0x12, 0x34, 0x56});
  EXPECT_EQ(row.at(4, 4), native_bytes_u32(0xFF123456u));
  if (host_is_little_endian()) {
    EXPECT_EQ(row.at(4, 4), (std::vector<uint8_t>{0x56, 0x34, 0x12, 0xFF})) << "B, G, R, X";
  }
  EXPECT_EQ(row.at(0, 4), (std::vector<uint8_t>{0xEE, 0xEE, 0xEE, 0xEE}));
  const Rgb8 c = fxr::FormatXrgb8888::load(row.rows, 1);
  EXPECT_EQ((std::vector<int>{c.r, c.g, c.b}), (std::vector<int>{0x12, 0x34, 0x56}));
}

/// H.273 MatrixCoefficients 8 luma: Clip(Round(0.25 R + 0.5 G + 0.25 B)), Round(x) =
/// Sign(x) * Floor(Abs(x) + 0.5).
uint32_t h273_luma(uint32_t r, uint32_t g, uint32_t b) {
  const double e = 0.25 * r + 0.5 * g + 0.25 * b;
  return static_cast<uint32_t>(std::floor(e + 0.5));
}

TEST(PixelFormats, Gray8IsTheYOfYcgco) {
  Row<fxr::FormatGray8> row(3, 0xEE);
  row.store(1, 0, Rgb8{255, 0, 0});
  EXPECT_EQ(row.bytes, (std::vector<uint8_t>{0xEE, 64, 0xEE}));  // 63.75 -> 64
  row.store(1, 0, Rgb8{0, 255, 0});
  EXPECT_EQ(row.bytes[1], 128);  // 127.5 -> 128
  row.store(1, 0, Rgb8{2, 0, 0});
  EXPECT_EQ(row.bytes[1], 1);  // 0.5 -> 1
  row.store(1, 0, Rgb8{1, 0, 0});
  EXPECT_EQ(row.bytes[1], 0);  // 0.25 -> 0
  Rng rng(71);
  for (int i = 0; i < 100000; ++i) {
    const uint8_t r = static_cast<uint8_t>(rng.uniform(0, 255));
    const uint8_t g = static_cast<uint8_t>(rng.uniform(0, 255));
    const uint8_t b = static_cast<uint8_t>(rng.uniform(0, 255));
    row.store(0, 0, Rgb8{r, g, b});
    ASSERT_EQ(row.bytes[0], h273_luma(r, g, b)) << int{r} << "," << int{g} << "," << int{b};
    ASSERT_EQ(row.bytes[0], fxr::rgb_to_ycgco(r, g, b).y);
  }
}

TEST(PixelFormats, Gray4PacksTwoPixelsPerByteHighNibbleFirst) {
  // Width 5: three bytes, the last low nibble is padding.
  Row<fxr::FormatGray4<>> row(5, 0xA5);
  ASSERT_EQ(row.bytes.size(), 3u);
  const uint8_t greys[5] = {255, 0, 128, 17, 255};  // levels 15, 0, 8, 1, 15
  row.store(0, 0, Rgb8{greys[0], greys[0], greys[0]});
  EXPECT_EQ(row.bytes, (std::vector<uint8_t>{0xF5, 0xA5, 0xA5})) << "x = 0: high nibble";
  row.store(1, 0, Rgb8{greys[1], greys[1], greys[1]});
  EXPECT_EQ(row.bytes, (std::vector<uint8_t>{0xF0, 0xA5, 0xA5})) << "x = 1: low nibble";
  row.store(2, 0, Rgb8{greys[2], greys[2], greys[2]});
  row.store(3, 0, Rgb8{greys[3], greys[3], greys[3]});
  row.store(4, 0, Rgb8{greys[4], greys[4], greys[4]});
  EXPECT_EQ(row.bytes, (std::vector<uint8_t>{0xF0, 0x81, 0xF5}));
  for (int x = 0; x < 5; ++x) {
    const Rgb8 c = fxr::FormatGray4<>::load(row.rows, x);
    const uint32_t level = round_channel(greys[x], 15);
    EXPECT_EQ(c.r, level * 17) << "x = " << x;
    EXPECT_EQ(c.g, c.r);
  }
  // The level is round(Y * 15 / 255) of the YCgCo luma.
  for (uint32_t y = 0; y < 256; ++y) {
    Row<fxr::FormatGray4<>> one(2);
    const uint8_t v = static_cast<uint8_t>(y);
    one.store(0, 0, Rgb8{v, v, v});
    one.store(1, 0, Rgb8{0, v, 0});
    EXPECT_EQ(one.bytes[0] >> 4, round_channel(y, 15)) << "grey " << y;
    EXPECT_EQ(one.bytes[0] & 15u, round_channel(h273_luma(0, y, 0), 15)) << "green " << y;
  }
}

TEST(PixelFormats, Ycgco444PlanesHoldYCgCo) {
  struct Case {
    Rgb8 c;
    uint8_t y, cg, co;
  };
  const Case cases[] = {
      {{255, 0, 0}, 64, 64, 255},    // Co = Round(127.5) + 128 = 256, clipped
      {{0, 255, 0}, 128, 255, 128},  // Cg = Round(127.5) + 128 = 256, clipped
      {{0, 0, 255}, 64, 64, 0},      // Co = Round(-127.5) + 128 = 0
      {{255, 255, 255}, 255, 128, 128}, {{10, 20, 30}, 20, 128, 118},
      {{1, 0, 0}, 0, 128, 129},  // Cg = Round(-0.25) = 0; Co = Round(0.5) = 1
      {{0, 0, 1}, 0, 128, 127},  // Co = Round(-0.5) = -1 (away from zero)
      {{1, 0, 1}, 1, 127, 128},  // Y = Round(0.5) = 1, Cg = Round(-0.5) = -1
  };
  std::vector<uint8_t> y(2, 0xEE);
  std::vector<uint8_t> cg(2, 0xEE);
  std::vector<uint8_t> co(2, 0xEE);
  const PlaneRows rows{{y.data(), cg.data(), co.data()}};
  for (const Case& k : cases) {
    fxr::FormatYcgco444::store(rows, 1, 0, k.c.r, k.c.g, k.c.b);
    EXPECT_EQ((std::vector<int>{y[1], cg[1], co[1]}), (std::vector<int>{k.y, k.cg, k.co}))
        << "RGB " << int{k.c.r} << "," << int{k.c.g} << "," << int{k.c.b};
    EXPECT_EQ((std::vector<int>{y[0], cg[0], co[0]}), (std::vector<int>{0xEE, 0xEE, 0xEE}));
  }
}

TEST(PixelFormats, YcgcoR444PlanesAreNativeEndian16BitSamples) {
  std::vector<uint8_t> y(4, 0xEE);
  std::vector<uint8_t> cg(4, 0xEE);
  std::vector<uint8_t> co(4, 0xEE);
  const PlaneRows rows{{y.data(), cg.data(), co.data()}};
  // (255, 0, 0): Co = 255, t = 0 + 127 = 127, Cg = -127, Y = 127 + (-127 >> 1) = 63.
  fxr::FormatYcgcoRe444::store(rows, 1, 0, 255, 0, 0);
  EXPECT_EQ(std::vector<uint8_t>(y.begin() + 2, y.end()), native_bytes_u16(63));
  EXPECT_EQ(std::vector<uint8_t>(cg.begin() + 2, cg.end()), native_bytes_u16(512 - 127));
  EXPECT_EQ(std::vector<uint8_t>(co.begin() + 2, co.end()), native_bytes_u16(512 + 255));
  EXPECT_EQ(std::vector<uint8_t>(y.begin(), y.begin() + 2), (std::vector<uint8_t>{0xEE, 0xEE}));
  fxr::FormatYcgcoRo444::store(rows, 1, 0, 255, 0, 0);
  EXPECT_EQ(std::vector<uint8_t>(y.begin() + 2, y.end()), native_bytes_u16(63));
  EXPECT_EQ(std::vector<uint8_t>(cg.begin() + 2, cg.end()), native_bytes_u16(256 - 127));
  EXPECT_EQ(std::vector<uint8_t>(co.begin() + 2, co.end()), native_bytes_u16(256 + 255));
  const Rgb8 back = fxr::FormatYcgcoRo444::load(rows, 1);
  EXPECT_EQ((std::vector<int>{back.r, back.g, back.b}), (std::vector<int>{255, 0, 0}));
}

// ---------------------------------------------------------------------------------------------
// Dithering.

TEST(Dither, BayerMatrixIsTheRecursiveOrderedDitherMatrix) {
  const auto m = bayer(8);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      EXPECT_EQ(fxr::kBayer8[y][x], m[static_cast<size_t>(y)][static_cast<size_t>(x)])
          << "at (" << x << ", " << y << ")";
      EXPECT_EQ(fxr::dither_threshold(x, y),
                4 * m[static_cast<size_t>(y)][static_cast<size_t>(x)] + 2);
      // Keyed to window coordinates with period 8 on both axes.
      EXPECT_EQ(fxr::dither_threshold(x + 8 * 37, y + 8 * 11), fxr::dither_threshold(x, y));
    }
  }
}

TEST(Dither, QuantizationAddsTheThresholdBeforeDividingBy255) {
  for (uint32_t c = 0; c < 256; ++c) {
    double sums[3] = {0, 0, 0};
    for (int32_t y = 0; y < 8; ++y) {
      for (int32_t x = 0; x < 8; ++x) {
        const uint32_t t = fxr::dither_threshold(x, y);
        ASSERT_EQ(fxr::quantize_channel<4>(c, t), dithered_channel(c, 15, x, y)) << c;
        ASSERT_EQ(fxr::quantize_channel<5>(c, t), dithered_channel(c, 31, x, y)) << c;
        ASSERT_EQ(fxr::quantize_channel<6>(c, t), dithered_channel(c, 63, x, y)) << c;
        sums[0] += dithered_channel(c, 15, x, y);
        sums[1] += dithered_channel(c, 31, x, y);
        sums[2] += dithered_channel(c, 63, x, y);
      }
    }
    // Over one 8x8 tile a flat colour averages to its exact level within 1/64 of a level.
    const double maxes[3] = {15, 31, 63};
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(std::fabs(sums[k] / 64.0 - c * maxes[k] / 255.0), 1.0 / 64.0)
          << "channel value " << c << " at max " << maxes[k];
    }
    // 0 and 255 stay exact.
    EXPECT_EQ(dithered_channel(0, 31, 7, 7), 0u);
    EXPECT_EQ(dithered_channel(255, 31, 7, 7), 31u);
  }
}

TEST(Dither, DitheredFormatsUseTheWindowPosition) {
  const Rgb8 colours[] = {{100, 150, 200}, {1, 254, 128}, {33, 66, 99}};
  for (const Rgb8 c : colours) {
    for (int32_t wy = 0; wy < 16; ++wy) {
      Row<fxr::FormatRgb565<ByteOrder::kBigEndian, true>> r565(16);
      Row<fxr::FormatRgb666<true>> r666(16);
      Row<fxr::FormatGray4<true>> g4(16);
      for (int32_t x = 0; x < 16; ++x) {
        r565.store(x, wy, c);
        r666.store(x, wy, c);
        g4.store(x, wy, c);
      }
      for (int32_t x = 0; x < 16; ++x) {
        const uint32_t word = uint32_t{r565.bytes[2 * x]} << 8 | r565.bytes[2 * x + 1];
        const uint32_t expected565 = dithered_channel(c.r, 31, x, wy) << 11 |
                                     dithered_channel(c.g, 63, x, wy) << 5 |
                                     dithered_channel(c.b, 31, x, wy);
        ASSERT_EQ(word, expected565) << "RGB565 dither at window (" << x << ", " << wy << ")";
        ASSERT_EQ(r666.bytes[3 * x + 1], dithered_channel(c.g, 63, x, wy) << 2)
            << "RGB666 dither at (" << x << ", " << wy << ")";
        const uint32_t nibble = (x & 1) != 0 ? g4.bytes[x / 2] & 15u : g4.bytes[x / 2] >> 4;
        ASSERT_EQ(nibble, dithered_channel(h273_luma(c.r, c.g, c.b), 15, x, wy))
            << "Gray4 dither at (" << x << ", " << wy << ")";
      }
    }
  }
}

TEST(Dither, TheSamePixelGetsTheSameValueInEveryBand) {
  // Clear a 21 x 24 frame whole, then as bands starting at rows 0, 5, 13 and 19: every row
  // matches the whole frame's row at the same window y.
  using F = fxr::FormatRgb565<ByteOrder::kNative, true>;
  const int32_t w = 21;
  const int32_t h = 24;
  const Rgb8 colour{101, 77, 203};
  Surface<F, fxr::DepthNone> frame(w, h);
  fxr::clear_target(frame.target(), colour);
  for (int32_t y0 : {0, 5, 13, 19}) {
    for (int32_t rows : {1, 3, 5}) {
      if (y0 + rows > h) {
        continue;
      }
      Surface<F, fxr::DepthNone> band(w, h, y0, rows);
      fxr::clear_target(band.target(), colour);
      for (int32_t wy = y0; wy < y0 + rows; ++wy) {
        ASSERT_EQ(0, std::memcmp(band.row(0, wy), frame.row(0, wy), F::row_bytes(w, 0)))
            << "band at " << y0 << " (" << rows << " rows), window row " << wy;
      }
    }
  }
  // And the pattern really varies within the frame (a constant would pass trivially).
  EXPECT_NE(0, std::memcmp(frame.row(0, 0), frame.row(0, 1), F::row_bytes(w, 0)));
}

TEST(Dither, Div255IsExactOnItsWholeRange) {
  uint32_t wrong = 0;
  uint32_t first = 0;
  for (uint32_t x = 0; x <= 65534; ++x) {
    if (fxr::div255(x) != x / 255) {
      first = wrong == 0 ? x : first;
      ++wrong;
    }
  }
  EXPECT_EQ(wrong, 0u) << "div255 wrong for " << wrong << " values, first x = " << first << ": got "
                       << fxr::div255(first) << ", expected " << first / 255;
  // Largest argument a quantizer forms: 255 * 63 + 254.
  EXPECT_LT(255u * 63u + 254u, 65535u);
}

}  // namespace
}  // namespace fxr_test
