// Contract rules 6 and 7: the core's output formats against the reference's formulas, on
// identical RGB888 input, bit for bit (exhaustive where the formula's input space is small).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "corpus.hpp"
#include "fxr/core.hpp"
#include "fxr/reference/formats.hpp"

namespace {

using fxr::reference::OutputFormat;
using fxr::reference::RgbImage;

/// The core's store() over every pixel of `img`, planes concatenated.
template <class Format>
std::vector<uint8_t> core_encode(const RgbImage& img) {
  size_t offsets[3] = {0, 0, 0};
  size_t total = 0;
  for (int p = 0; p < Format::kPlanes; ++p) {
    offsets[p] = total;
    total += size_t{Format::row_bytes(img.width, p)} * static_cast<size_t>(img.height);
  }
  std::vector<uint8_t> out(total, 0);
  for (int32_t y = 0; y < img.height; ++y) {
    fxr::PlaneRows rows{};
    for (int p = 0; p < Format::kPlanes; ++p) {
      rows.row[p] = out.data() + offsets[p] +
                    size_t{Format::row_bytes(img.width, p)} * static_cast<size_t>(y);
    }
    for (int32_t x = 0; x < img.width; ++x) {
      const size_t i =
          3 * (static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x));
      Format::store(rows, x, y, img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]);
    }
  }
  return out;
}

std::vector<RgbImage> test_images() {
  std::vector<RgbImage> images;
  // Every (R, G) pair with four blue patterns, and random colours at an odd size.
  for (int pattern = 0; pattern < 4; ++pattern) {
    RgbImage img = RgbImage::make(256, 256);
    for (int y = 0; y < 256; ++y) {
      for (int x = 0; x < 256; ++x) {
        const size_t i = 3 * static_cast<size_t>(y * 256 + x);
        img.rgb[i] = static_cast<uint8_t>(x);
        img.rgb[i + 1] = static_cast<uint8_t>(y);
        const int b = pattern == 0   ? 0
                      : pattern == 1 ? 255
                      : pattern == 2 ? x ^ y
                                     : (x * 7 + y * 13);
        img.rgb[i + 2] = static_cast<uint8_t>(b);
      }
    }
    images.push_back(img);
  }
  fxr_test::Rng rng(5);
  RgbImage odd = RgbImage::make(77, 33);
  for (auto& v : odd.rgb) {
    v = static_cast<uint8_t>(rng.range(0, 255));
  }
  images.push_back(odd);
  return images;
}

struct FormatCase {
  OutputFormat format;
  bool dither;
  std::vector<uint8_t> (*core)(const RgbImage&);
};

std::vector<FormatCase> format_cases() {
  using fxr::ByteOrder;
  return {
      {OutputFormat::kRgb565, false, &core_encode<fxr::FormatRgb565<ByteOrder::kNative, false>>},
      {OutputFormat::kRgb565, true, &core_encode<fxr::FormatRgb565<ByteOrder::kNative, true>>},
      {OutputFormat::kRgb565BigEndian, false,
       &core_encode<fxr::FormatRgb565<ByteOrder::kBigEndian, false>>},
      {OutputFormat::kRgb565BigEndian, true,
       &core_encode<fxr::FormatRgb565<ByteOrder::kBigEndian, true>>},
      {OutputFormat::kRgb666, false, &core_encode<fxr::FormatRgb666<false>>},
      {OutputFormat::kRgb666, true, &core_encode<fxr::FormatRgb666<true>>},
      {OutputFormat::kRgb888, false, &core_encode<fxr::FormatRgb888>},
      {OutputFormat::kXrgb8888, false, &core_encode<fxr::FormatXrgb8888>},
      {OutputFormat::kGray8, false, &core_encode<fxr::FormatGray8>},
      {OutputFormat::kGray4, false, &core_encode<fxr::FormatGray4<false>>},
      {OutputFormat::kGray4, true, &core_encode<fxr::FormatGray4<true>>},
      {OutputFormat::kYcgco444, false, &core_encode<fxr::FormatYcgco444>},
  };
}

TEST(FormatsContract, CoreFormatsMatchTheReferenceFormulasByteForByte) {
  const auto images = test_images();
  for (const FormatCase& c : format_cases()) {
    for (const RgbImage& img : images) {
      const auto core = c.core(img);
      const auto ref = fxr::reference::encode(img, c.format, c.dither);
      ASSERT_EQ(core.size(), ref.size()) << fxr::reference::format_info(c.format).name;
      size_t first = core.size();
      size_t differing = 0;
      for (size_t i = 0; i < core.size(); ++i) {
        if (core[i] != ref[i]) {
          first = std::min(first, i);
          ++differing;
        }
      }
      EXPECT_EQ(differing, 0u) << fxr::reference::format_info(c.format).name
                               << (c.dither ? " dithered" : "") << " on a " << img.width << "x"
                               << img.height << " image: first difference at byte " << first
                               << " (core " << int{core[first < core.size() ? first : 0]}
                               << ", reference " << int{ref[first < ref.size() ? first : 0]} << ")";
    }
  }
}

TEST(FormatsContract, QuantizationAndDitherThresholdsExhaustive) {
  for (int32_t y = 0; y < 8; ++y) {
    for (int32_t x = 0; x < 8; ++x) {
      ASSERT_EQ(fxr::dither_threshold(x, y), fxr::reference::dither_threshold(x, y));
      ASSERT_EQ(fxr::kBayer8[y][x], fxr::reference::bayer_index(x, y));
      const uint32_t t = fxr::dither_threshold(x, y);
      for (uint32_t c = 0; c < 256; ++c) {
        ASSERT_EQ(fxr::quantize_channel<4>(c, t), fxr::reference::quantize(c, 4, true, x, y));
        ASSERT_EQ(fxr::quantize_channel<5>(c, t), fxr::reference::quantize(c, 5, true, x, y));
        ASSERT_EQ(fxr::quantize_channel<6>(c, t), fxr::reference::quantize(c, 6, true, x, y));
      }
    }
  }
  for (uint32_t c = 0; c < 256; ++c) {
    for (int bits = 4; bits <= 6; ++bits) {
      const uint32_t core = bits == 4   ? fxr::quantize_channel<4>(c, fxr::kRoundThreshold)
                            : bits == 5 ? fxr::quantize_channel<5>(c, fxr::kRoundThreshold)
                                        : fxr::quantize_channel<6>(c, fxr::kRoundThreshold);
      ASSERT_EQ(core, fxr::reference::quantize(c, bits, false, 0, 0)) << c << " " << bits;
    }
  }
}

TEST(FormatsContract, YcgcoExhaustiveOverEveryRgb888Colour) {
  for (uint32_t r = 0; r < 256; ++r) {
    for (uint32_t g = 0; g < 256; ++g) {
      for (uint32_t b = 0; b < 256; ++b) {
        const auto ru = static_cast<uint8_t>(r);
        const auto gu = static_cast<uint8_t>(g);
        const auto bu = static_cast<uint8_t>(b);
        const fxr::Ycgco8 core = fxr::rgb_to_ycgco(ru, gu, bu);
        const bool same = core.y == fxr::reference::ycgco_y(ru, gu, bu) &&
                          core.cg == fxr::reference::ycgco_cg(ru, gu, bu) &&
                          core.co == fxr::reference::ycgco_co(ru, gu, bu) &&
                          fxr::ycgco_luma(r, g, b) == core.y;
        if (!same) {
          FAIL() << "YCgCo of (" << r << ", " << g << ", " << b << "): core " << int{core.y} << ","
                 << int{core.cg} << "," << int{core.co} << ", reference "
                 << int{fxr::reference::ycgco_y(ru, gu, bu)} << ","
                 << int{fxr::reference::ycgco_cg(ru, gu, bu)} << ","
                 << int{fxr::reference::ycgco_co(ru, gu, bu)};
        }
      }
    }
  }
}

}  // namespace
