// The host frame renderer: known pixel values, band invariance for every format, depth.
#include "render/frame_renderer.hpp"

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

namespace fxr::tools {
namespace {

RasterVertex vtx(double x, double y, double z, int r, int g, int b) {
  // Test data only: these doubles are exact (small multiples of 1/256).
  RasterVertex v{};
  v.x = static_cast<int32_t>(x * 256);
  v.y = static_cast<int32_t>(y * 256);
  v.z = WindowDepth::from_raw(static_cast<int32_t>(z * (1 << 30)));
  v.r = static_cast<ChannelQ8_8>(r << 8);
  v.g = static_cast<ChannelQ8_8>(g << 8);
  v.b = static_cast<ChannelQ8_8>(b << 8);
  return v;
}

/// Two triangles covering the whole w x h frame in one colour at depth z.
std::vector<RasterVertex> full_quad(int w, int h, double z, int r, int g, int b) {
  const RasterVertex tl = vtx(0, 0, z, r, g, b);
  const RasterVertex tr = vtx(w, 0, z, r, g, b);
  const RasterVertex bl = vtx(0, h, z, r, g, b);
  const RasterVertex br = vtx(w, h, z, r, g, b);
  return {tl, tr, br, tl, br, bl};
}

/// Overlapping Gouraud triangles, interpenetrating in depth, some off screen.
std::vector<RasterVertex> busy_scene() {
  return {
      vtx(-5, -3, 0.2, 255, 0, 0),     vtx(30.5, 2.25, 0.8, 0, 255, 0),
      vtx(8, 40, 0.5, 0, 0, 255),      vtx(40, 0, 0.1, 250, 250, 10),
      vtx(3.75, 15, 0.9, 10, 20, 30),  vtx(33, 31, 0.3, 90, 200, 250),
      vtx(10, 10, 0.0, 255, 255, 255), vtx(20, 10, 0.0, 0, 0, 0),
      vtx(15, 12, 1.0, 128, 64, 32),   vtx(1, 1, 0.5, 1, 2, 3),
      vtx(1, 1, 0.5, 1, 2, 3),         vtx(5, 5, 0.5, 1, 2, 3),
  };
}

RenderedFrame render(const std::vector<RasterVertex>& v, int w, int h, FormatId format,
                     bool dither = false, int band = 0, int s = 8) {
  RenderRequest req;
  req.vertices = v.data();
  req.vertex_count = v.size();
  req.width = w;
  req.height = h;
  req.format = format;
  req.dither = dither;
  req.band_height = band;
  req.subpixel_bits = s;
  RenderedFrame frame;
  const Result st = render_frame(req, &frame);
  EXPECT_TRUE(st.ok()) << st.message();
  return frame;
}

void expect_uniform_rgb(const RenderedFrame& f, uint32_t r, uint32_t g, uint32_t b) {
  for (int32_t y = 0; y < f.rgb.height; ++y) {
    for (int32_t x = 0; x < f.rgb.width; ++x) {
      ASSERT_EQ(f.rgb.sample(x, y, 0), r) << x << "," << y;
      ASSERT_EQ(f.rgb.sample(x, y, 1), g) << x << "," << y;
      ASSERT_EQ(f.rgb.sample(x, y, 2), b) << x << "," << y;
    }
  }
}

TEST(FrameRenderer, FullFrameQuadRgb888) {
  const RenderedFrame f = render(full_quad(9, 4, 0.25, 200, 100, 50), 9, 4, FormatId::kRgb888);
  expect_uniform_rgb(f, 200, 100, 50);
  ASSERT_EQ(f.raw.size(), 9u * 4u * 3u);
  EXPECT_EQ(f.raw[0], 200);
  EXPECT_EQ(f.stats.drawn, 2u);
  EXPECT_EQ(f.stats.fragments, 36u);  // the shared diagonal is covered exactly once
}

TEST(FrameRenderer, FullFrameQuadRgb565) {
  // r5 = round(200 * 31 / 255) = 24 -> 197, g6 = 25 -> 101, b5 = 6 -> 49.
  const RenderedFrame f = render(full_quad(5, 3, 0.25, 200, 100, 50), 5, 3, FormatId::kRgb565);
  expect_uniform_rgb(f, 197, 101, 49);
  ASSERT_EQ(f.raw.size(), 30u);
  const uint32_t word = (24u << 11) | (25u << 5) | 6u;  // 0xC326
  EXPECT_EQ(word, 0xC326u);
  const bool little = fxr::detail::kHostLittleEndian;  // rgb565 is in CPU byte order
  EXPECT_EQ(little ? f.raw[0] | (f.raw[1] << 8) : (f.raw[0] << 8) | f.raw[1], 0xC326);
  const RenderedFrame be = render(full_quad(5, 3, 0.25, 200, 100, 50), 5, 3, FormatId::kRgb565Be);
  EXPECT_EQ(be.raw[0], 0xC3);
  EXPECT_EQ(be.raw[1], 0x26);
}

TEST(FrameRenderer, DepthIsD16OfTheNearestSurface) {
  std::vector<RasterVertex> v = full_quad(6, 4, 0.25, 10, 20, 30);
  const std::vector<RasterVertex> behind = full_quad(6, 4, 0.75, 250, 250, 250);
  v.insert(v.end(), behind.begin(), behind.end());  // drawn later, fails LESS everywhere
  const RenderedFrame f = render(v, 6, 4, FormatId::kRgb888);
  expect_uniform_rgb(f, 10, 20, 30);
  ASSERT_EQ(f.depth.bit_depth, 16);
  for (int32_t y = 0; y < 4; ++y) {
    for (int32_t x = 0; x < 6; ++x) {
      ASSERT_EQ(f.depth.sample(x, y, 0), 16384u);  // round(0.25 * 65535) = 16384
    }
  }
  EXPECT_EQ(f.stats.written, 24u);
  EXPECT_EQ(f.stats.fragments, 48u);
}

TEST(FrameRenderer, EmptyListGivesBlackAndFarDepth) {
  const RenderedFrame f = render({}, 3, 2, FormatId::kYcgco444);
  expect_uniform_rgb(f, 0, 0, 0);
  EXPECT_EQ(f.depth.sample(2, 1, 0), 65535u);
}

TEST(FrameRenderer, RawSizes) {
  const std::vector<RasterVertex> none;
  EXPECT_EQ(render(none, 5, 3, FormatId::kGray4).raw.size(), 3u * 3u);  // ceil(5/2) a row
  EXPECT_EQ(render(none, 5, 3, FormatId::kRgb666).raw.size(), 45u);
  EXPECT_EQ(render(none, 5, 3, FormatId::kXrgb8888).raw.size(), 60u);
  EXPECT_EQ(render(none, 5, 3, FormatId::kYcgco444).raw.size(), 45u);
  EXPECT_EQ(render(none, 5, 3, FormatId::kYcgcoRe).raw.size(), 90u);
  EXPECT_EQ(render(none, 5, 3, FormatId::kYcgco420).raw.size(), 15u + 2u * 3u * 2u);
}

TEST(FrameRenderer, Ycgco420ViewUsesNearestChroma) {
  // Left half red, right half blue, on a 4x2 frame: each 2x2 block is uniform.
  std::vector<RasterVertex> v = full_quad(2, 2, 0.5, 255, 0, 0);
  const RasterVertex tl = vtx(2, 0, 0.5, 0, 0, 255);
  const RasterVertex tr = vtx(4, 0, 0.5, 0, 0, 255);
  const RasterVertex bl = vtx(2, 2, 0.5, 0, 0, 255);
  const RasterVertex br = vtx(4, 2, 0.5, 0, 0, 255);
  v.insert(v.end(), {tl, tr, br, tl, br, bl});
  const RenderedFrame f = render(v, 4, 2, FormatId::kYcgco420);
  // Y = round(255/4) = 64, Cg = round(-255/4) + 128 = 64, Co = +-round(255/2) + 128.
  ASSERT_EQ(f.raw.size(), 8u + 2u + 2u);
  EXPECT_EQ(f.raw[0], 64);
  EXPECT_EQ(f.raw[8], 64);    // Cg of the left block
  EXPECT_EQ(f.raw[10], 255);  // Co of the left block: 128 + 128 clipped
  EXPECT_EQ(f.raw[11], 0);    // Co of the right block: 128 - 128
  EXPECT_EQ(f.rgb.sample(0, 0, 0), f.rgb.sample(1, 1, 0));
  EXPECT_EQ(f.rgb.sample(2, 0, 2), f.rgb.sample(3, 1, 2));
}

struct FormatCase {
  FormatId format;
  bool dither;
};

// Keeps the test names CTest sees short and deterministic (no raw bytes of the struct).
void PrintTo(const FormatCase& c, std::ostream* os) {
  *os << format_info(c.format).name << (c.dither ? " dither" : "");
}

class BandInvariance : public ::testing::TestWithParam<FormatCase> {};

TEST_P(BandInvariance, EveryBandHeightGivesTheWholeFrameBytes) {
  const FormatCase c = GetParam();
  const std::vector<RasterVertex> scene = busy_scene();
  for (int s : {8, 5}) {
    std::vector<RasterVertex> v = scene;
    for (RasterVertex& p : v) {  // the scene at S bits: drop the low bits of 8-bit positions
      p.x >>= 8 - s;
      p.y >>= 8 - s;
    }
    const RenderedFrame whole = render(v, 37, 29, c.format, c.dither, 0, s);
    for (int band : {1, 2, 7, 28, 29, 100}) {
      const RenderedFrame banded = render(v, 37, 29, c.format, c.dither, band, s);
      ASSERT_EQ(banded.raw, whole.raw) << "band " << band << " S " << s;
      ASSERT_EQ(banded.rgb.data, whole.rgb.data) << "band " << band;
      ASSERT_EQ(banded.depth.data, whole.depth.data) << "band " << band;
      ASSERT_EQ(banded.stats.drawn, whole.stats.drawn);
      ASSERT_EQ(banded.stats.fragments, whole.stats.fragments);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllFormats, BandInvariance,
    ::testing::Values(FormatCase{FormatId::kRgb565, false}, FormatCase{FormatId::kRgb565, true},
                      FormatCase{FormatId::kRgb565Be, false}, FormatCase{FormatId::kRgb565Be, true},
                      FormatCase{FormatId::kRgb666, false}, FormatCase{FormatId::kRgb666, true},
                      FormatCase{FormatId::kRgb888, false}, FormatCase{FormatId::kXrgb8888, false},
                      FormatCase{FormatId::kGray8, false}, FormatCase{FormatId::kGray4, false},
                      FormatCase{FormatId::kGray4, true}, FormatCase{FormatId::kYcgco444, false},
                      FormatCase{FormatId::kYcgco420, false}, FormatCase{FormatId::kYcgcoRe, false},
                      FormatCase{FormatId::kYcgcoRo, false}),
    [](const auto& param_info) {
      std::string name = format_info(param_info.param.format).name;
      for (char& ch : name) {
        ch = ch == '-' ? '_' : ch;  // test names are identifiers
      }
      return name + (param_info.param.dither ? "_dither" : "");
    });

TEST(FrameRenderer, DitherChangesOnlyLowBitFormats) {
  const std::vector<RasterVertex> v = busy_scene();
  EXPECT_NE(render(v, 37, 29, FormatId::kRgb565, true).raw,
            render(v, 37, 29, FormatId::kRgb565, false).raw);
  EXPECT_EQ(render(v, 37, 29, FormatId::kRgb888, true).raw,
            render(v, 37, 29, FormatId::kRgb888, false).raw);
}

TEST(FrameRenderer, RejectsBadRequests) {
  RenderedFrame f;
  RenderRequest req;
  req.width = 0;
  req.height = 5;
  EXPECT_FALSE(render_frame(req, &f).ok());
  req.width = 2049;
  EXPECT_FALSE(render_frame(req, &f).ok());
  req.width = 5;
  req.subpixel_bits = 9;
  EXPECT_FALSE(render_frame(req, &f).ok());
}

}  // namespace
}  // namespace fxr::tools
