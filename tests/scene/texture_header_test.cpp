// Textures for flash (fxr/scene/texture_header.hpp): every texel format's encoding read back
// through the core's fetch_texel, the palette quantiser's exact and quantised cases, and the
// header text.
#include "fxr/scene/texture_header.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <sstream>

#include "fxr/scene/palette_quantizer.hpp"
#include "test_mesh_definitions.hpp"

namespace fxr::scene {
namespace {

/// round(q_n(c) * 255 / (2^n - 1)): a channel after encoding to n bits and decoding.
uint32_t through_bits(uint32_t c, int bits) {
  const uint32_t max = (1u << bits) - 1;
  const uint32_t q = (c * max + 127) / 255;
  return (q * 255 + max / 2) / max;
}

TextureSource random_source(uint32_t seed, int32_t w, int32_t h, int channels) {
  std::mt19937 rng(seed);
  TextureSource s;
  s.width = w;
  s.height = h;
  s.channels = channels;
  for (int32_t i = 0; i < w * h * channels; ++i) {
    s.samples.push_back(static_cast<uint8_t>(rng()));
  }
  return s;
}

TEST(TextureEncoding, EveryDirectFormatReadsBackAsItsChannelsThroughItsBits) {
  const TextureSource s = random_source(1, 37, 5, 3);
  struct Case {
    TexelFormat format;
    int bits[3];
    uint32_t alpha;
  };
  const Case cases[] = {{TexelFormat::kRgb565, {5, 6, 5}, 255},
                        {TexelFormat::kArgb1555, {5, 5, 5}, 255},
                        {TexelFormat::kArgb4444, {4, 4, 4}, 255},
                        {TexelFormat::kRgb888, {8, 8, 8}, 255},
                        {TexelFormat::kRgba8888, {8, 8, 8}, 255}};
  for (const Case& c : cases) {
    EncodedTexture t;
    std::string error;
    ASSERT_TRUE(encode_texture(s, c.format, &t, &error)) << error;
    const Texture view = t.view();
    ASSERT_TRUE(view.valid());
    for (uint32_t j = 0; j < 5; ++j) {
      for (uint32_t i = 0; i < 37; ++i) {
        const Texel got = fetch_texel(view, i, j);
        const uint8_t* p = &s.samples[3 * (j * 37 + i)];
        ASSERT_EQ(got.r, through_bits(p[0], c.bits[0])) << texel_format_name(c.format) << i;
        ASSERT_EQ(got.g, through_bits(p[1], c.bits[1])) << texel_format_name(c.format) << i;
        ASSERT_EQ(got.b, through_bits(p[2], c.bits[2])) << texel_format_name(c.format) << i;
        ASSERT_EQ(got.a, c.alpha);
      }
    }
  }
}

TEST(TextureEncoding, Gray8IsTheSampleOrTheYOfRgb) {
  EncodedTexture t;
  std::string error;
  const TextureSource grey = random_source(2, 9, 4, 1);
  ASSERT_TRUE(encode_texture(grey, TexelFormat::kGray8, &t, &error)) << error;
  EXPECT_EQ(t.texels, grey.samples);
  const TextureSource rgb = random_source(3, 9, 4, 3);
  ASSERT_TRUE(encode_texture(rgb, TexelFormat::kGray8, &t, &error)) << error;
  for (size_t k = 0; k < t.texels.size(); ++k) {
    const uint8_t* p = &rgb.samples[3 * k];
    EXPECT_EQ(t.texels[k], (p[0] + 2 * p[1] + p[2] + 2) / 4) << k;
  }
}

TEST(TextureEncoding, PaletteFormatsKeepFewColoursExactly) {
  // 16 distinct colours in a 13 x 3 image: index4 holds each exactly.
  TextureSource s;
  s.width = 13;
  s.height = 3;
  for (int32_t k = 0; k < 39; ++k) {
    const int c = k % 16;
    s.samples.insert(s.samples.end(), {static_cast<uint8_t>(c * 16), static_cast<uint8_t>(255 - c),
                                       static_cast<uint8_t>(c * 7)});
  }
  for (TexelFormat f : {TexelFormat::kIndex4, TexelFormat::kIndex8}) {
    EncodedTexture t;
    std::string error;
    ASSERT_TRUE(encode_texture(s, f, &t, &error)) << error;
    EXPECT_EQ(t.palette.size(), 4 * palette_entries(f));
    const Texture view = t.view();
    for (uint32_t k = 0; k < 39; ++k) {
      const Texel got = fetch_texel(view, k % 13, k / 13);
      const uint8_t* p = &s.samples[3 * k];
      ASSERT_EQ(got.r, p[0]) << texel_format_name(f) << " texel " << k;
      ASSERT_EQ(got.g, p[1]) << texel_format_name(f) << " texel " << k;
      ASSERT_EQ(got.b, p[2]) << texel_format_name(f) << " texel " << k;
      ASSERT_EQ(got.a, 255u);
    }
  }
}

TEST(PaletteQuantizer, ManyColoursGiveAFullDeterministicPaletteOfNearestEntries) {
  const TextureSource s = random_source(4, 64, 64, 3);
  std::vector<Rgb> texels;
  for (size_t k = 0; k < s.samples.size(); k += 3) {
    texels.push_back({s.samples[k], s.samples[k + 1], s.samples[k + 2]});
  }
  for (uint32_t size : {16u, 256u}) {
    const Palette a = quantize_palette(texels, size);
    const Palette b = quantize_palette(texels, size);
    EXPECT_EQ(a.entries, b.entries);
    EXPECT_EQ(a.indices, b.indices);
    ASSERT_EQ(a.entries.size(), size) << "4096 random colours fill the palette";
    ASSERT_EQ(a.indices.size(), texels.size());
    double total = 0;
    for (size_t k = 0; k < texels.size(); ++k) {
      const auto d2 = [&](const Rgb& e) {
        int d = 0;
        for (size_t c = 0; c < 3; ++c) {
          d += (int{texels[k][c]} - e[c]) * (int{texels[k][c]} - e[c]);
        }
        return d;
      };
      const int chosen = d2(a.entries[a.indices[k]]);
      for (const Rgb& e : a.entries) {
        ASSERT_LE(chosen, d2(e)) << "texel " << k << " did not take its nearest entry";
      }
      total += chosen;
    }
    // Median cut of uniform noise: the mean squared error falls with the palette's size.
    const double rms = std::sqrt(total / static_cast<double>(texels.size()) / 3);
    EXPECT_LT(rms, size == 16 ? 40.0 : 16.0) << size << " entries";
    std::cout << size << " entries: rms channel error " << rms << "\n";
  }
}

TEST(TextureHeader, TextNamesTheFormatAndRefusesBadNames) {
  EncodedTexture t;
  std::string error;
  ASSERT_TRUE(encode_texture(test::texture_source(), TexelFormat::kIndex4, &t, &error));
  std::ostringstream out;
  MeshHeaderOptions options;
  options.name_space = "app::tex";
  ASSERT_TRUE(write_texture_header(t, "wall", out, &error, options)) << error;
  const std::string text = out.str();
  EXPECT_NE(text.find("alignas(4) inline constexpr uint8_t wall_texels[49] = {"), std::string::npos)
      << text;
  EXPECT_NE(text.find("inline constexpr uint8_t wall_palette[64] = {"), std::string::npos);
  EXPECT_NE(text.find("inline constexpr fxr::Texture wall_texture{wall_texels, wall_palette, 7, "
                      "13, 7, fxr::TexelFormat::kIndex4};"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("#ifndef FXR_TEXTURE_APP__TEX_WALL_HPP"), std::string::npos);
  std::ostringstream bad;
  EXPECT_FALSE(write_texture_header(t, "class", bad, &error));
  EXPECT_TRUE(bad.str().empty());
  TextureSource big;
  big.width = 1025;
  big.height = 1;
  big.samples.assign(3 * 1025, 0);
  EXPECT_FALSE(encode_texture(big, TexelFormat::kRgb565, &t, &error));
  EXPECT_NE(error.find("1025x1"), std::string::npos) << error;
}

}  // namespace
}  // namespace fxr::scene
