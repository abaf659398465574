// Blending (contract rule 14): the integer blend of every mode against the exact rational
// rounding over all 256^3 (alpha, source, destination); the destination read back through
// every pixel format's decoding and the result stored through its encoding, byte for byte;
// the depth test without depth writes; the alpha test at its threshold; bands equal to the
// whole frame; both profiles (S = 4 and 8).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/blended_triangle.hpp"
#include "fxr/format_mono1.hpp"
#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

using fxr::BlendMode;
using fxr::BlendState;

constexpr BlendMode kReadingModes[] = {BlendMode::kAlpha, BlendMode::kAdd, BlendMode::kMultiply};

/// round(n / 255), half up, by the quotient and remainder: the exact rational rounding the
/// contract states, computed without the core's formula.
uint32_t exact_round_255(uint32_t n) {
  const uint32_t q = n / 255u;
  const uint32_t r = n % 255u;
  return q + (2u * r >= 255u ? 1u : 0u);
}

uint32_t exact_blend(BlendMode mode, uint32_t a, uint32_t s, uint32_t d) {
  switch (mode) {
    case BlendMode::kOpaque:
      return s;
    case BlendMode::kAlpha:
      return exact_round_255(a * s + (255u - a) * d);
    case BlendMode::kAdd:
      return std::min(255u, exact_round_255(a * s + 255u * d));
    case BlendMode::kMultiply:
      return exact_round_255(s * d);
  }
  return 0;
}

TEST(BlendFormula, EveryModeEqualsTheExactRoundingOverAll256Cubed) {
  for (const BlendMode mode : kReadingModes) {
    uint64_t mismatches = 0;
    std::string first;
    for (uint32_t a = 0; a < 256; ++a) {
      for (uint32_t s = 0; s < 256; ++s) {
        for (uint32_t d = 0; d < 256; ++d) {
          const uint32_t got = fxr::blend_channel(mode, a, s, d);
          const uint32_t want = exact_blend(mode, a, s, d);
          if (got != want && mismatches++ == 0) {
            first = "a=" + std::to_string(a) + " s=" + std::to_string(s) +
                    " d=" + std::to_string(d) + ": got " + std::to_string(got) + ", exact " +
                    std::to_string(want);
          }
        }
      }
    }
    EXPECT_EQ(mismatches, 0u) << "mode " << static_cast<int>(mode) << ", first " << first;
  }
}

TEST(BlendFormula, NoValueIsATie) {
  // Every numerator n in 0..65025: n / 255 is never k + 1/2 (2n even, 255 (2k + 1) odd).
  for (uint32_t n = 0; n <= 255u * 255u; ++n) {
    ASSERT_NE(2u * (n % 255u), 255u) << n;
    ASSERT_EQ(fxr::div255_round(n), exact_round_255(n)) << n;
  }
}

TEST(BlendFormula, EndpointsAndKnownValues) {
  for (uint32_t s = 0; s < 256; s += 15) {
    for (uint32_t d = 0; d < 256; d += 17) {
      EXPECT_EQ(fxr::blend_channel(BlendMode::kAlpha, 255, s, d), s);
      EXPECT_EQ(fxr::blend_channel(BlendMode::kAlpha, 0, s, d), d);
      EXPECT_EQ(fxr::blend_channel(BlendMode::kAdd, 0, s, d), d);
      EXPECT_EQ(fxr::blend_channel(BlendMode::kMultiply, 0, s, 255), s);
      EXPECT_EQ(fxr::blend_channel(BlendMode::kOpaque, 7, s, d), s);
    }
  }
  // (128 * 200 + 127 * 100) / 255 = 150.19..: 150. 128 * 200 / 255 + 100 = 200.39..: 200.
  EXPECT_EQ(fxr::blend_channel(BlendMode::kAlpha, 128, 200, 100), 150u);
  EXPECT_EQ(fxr::blend_channel(BlendMode::kAdd, 128, 200, 100), 200u);
  EXPECT_EQ(fxr::blend_channel(BlendMode::kAdd, 255, 200, 100), 255u);    // saturated
  EXPECT_EQ(fxr::blend_channel(BlendMode::kMultiply, 9, 128, 128), 64u);  // 64.25
}

// ---------------------------------------------------------------------------------------------
// The draw.

constexpr int32_t kW = 37;  // odd: Gray4's and Mono1's last byte holds padding pixels
constexpr int32_t kH = 29;

RasterVertex coloured(int32_t x, int32_t y, int32_t z_raw, uint32_t r, uint32_t g, uint32_t b) {
  return vtx(x, y, z_raw, static_cast<uint16_t>(r << 8), static_cast<uint16_t>(g << 8),
             static_cast<uint16_t>(b << 8));
}

/// Background: a clear colour and one opaque Gouraud triangle over part of the frame.
template <int S, class Format, class Depth>
void draw_background(const Surface<Format, Depth>& s) {
  fxr::clear_target(s.target(), fxr::Rgb8{40, 90, 200});
  const fxr::RasterState state;
  fxr::draw_triangle<S>(s.target(), state, coloured(sub<S>(1), sub<S>(2), 1 << 29, 250, 20, 10),
                        coloured(sub<S>(35), sub<S>(5), 1 << 29, 10, 240, 30),
                        coloured(sub<S>(12), sub<S>(27), 1 << 29, 200, 200, 0));
}

/// A flat translucent triangle (colour and alpha constant, so the source is exact).
struct FlatLayer {
  std::array<RasterVertex, 3> v;
  uint8_t alpha;
  uint32_t rgb[3];
};

template <int S>
FlatLayer flat_layer() {
  const uint32_t rgb[3] = {30, 160, 240};
  FlatLayer l{{coloured(sub<S>(-3), sub<S>(20), 1 << 28, rgb[0], rgb[1], rgb[2]),
               coloured(sub<S>(20), sub<S>(-4), 1 << 28, 0, 0, 0),
               coloured(sub<S>(40), sub<S>(31), 1 << 28, 0, 0, 0)},
              97,
              {rgb[0], rgb[1], rgb[2]}};
  return l;
}

/// Which pixels the triangle covers, by the core's coverage (tested against the reference in
/// fill_rule_test): a count render.
template <int S>
std::vector<uint8_t> covered(const std::array<RasterVertex, 3>& v) {
  CountSurface counts(kW, kH);
  fxr::RasterState state;
  state.depth_func = fxr::DepthFunc::kAlways;
  fxr::draw_triangle<S>(counts.target(), state, v[0], v[1], v[2]);
  return counts.plane(0);
}

/// For every pixel format: the blended frame's bytes equal, pixel by pixel, the background's
/// pixel decoded by load, blended with the layer's colour, and encoded by store; uncovered
/// pixels keep their bytes. Depth is unchanged.
template <int S, class Format>
void check_format_read_back(const char* name) {
  const FlatLayer layer = flat_layer<S>();
  const std::vector<uint8_t> cover = covered<S>(layer.v);
  for (const BlendMode mode : kReadingModes) {
    Surface<Format, fxr::DepthD16> before(kW, kH);
    Surface<Format, fxr::DepthD16> expected(kW, kH);
    Surface<Format, fxr::DepthD16> got(kW, kH);
    draw_background<S>(before);
    draw_background<S>(expected);
    draw_background<S>(got);
    fxr::RasterState state;
    state.shade = fxr::ShadeModel::kFlat;
    const uint8_t alpha[3] = {layer.alpha, 0, 0};
    fxr::RasterStats stats;
    fxr::draw_triangle_blended<S>(got.target(), state, layer.v[0], layer.v[1], layer.v[2], alpha,
                                  BlendState{mode, 0}, &stats);
    uint32_t covered_pixels = 0;
    for (int32_t y = 0; y < kH; ++y) {
      for (int32_t x = 0; x < kW; ++x) {
        if (cover[static_cast<size_t>(y) * kW + static_cast<size_t>(x)] == 0) {
          continue;
        }
        ++covered_pixels;
        const fxr::Rgb8 d = before.load(x, y);
        Format::store(expected.target().rows_at(y), x, y,
                      fxr::blend_channel(mode, layer.alpha, layer.rgb[0], d.r),
                      fxr::blend_channel(mode, layer.alpha, layer.rgb[1], d.g),
                      fxr::blend_channel(mode, layer.alpha, layer.rgb[2], d.b));
      }
    }
    ASSERT_GT(covered_pixels, 200u);
    EXPECT_EQ(stats.written, covered_pixels) << name;
    for (int p = 0; p < Format::kPlanes; ++p) {
      const std::vector<uint8_t>& g = got.plane(p);
      const std::vector<uint8_t>& e = expected.plane(p);
      const auto diff = std::mismatch(g.begin(), g.end(), e.begin());
      EXPECT_TRUE(diff.first == g.end()) << name << " mode " << static_cast<int>(mode) << " plane "
                                         << p << ": byte " << (diff.first - g.begin()) << " is "
                                         << int{*diff.first} << ", expected " << int{*diff.second};
    }
    EXPECT_EQ(got.depth(), before.depth()) << name << ": a blend wrote depth";
  }
}

template <class T>
class BlendedDraw : public ::testing::Test {};
TYPED_TEST_SUITE(BlendedDraw, BothSubpixelBits);

TYPED_TEST(BlendedDraw, EveryFormatReadsBackDecodesBlendsAndEncodes) {
  constexpr int S = TypeParam::value;
  using fxr::ByteOrder;
  check_format_read_back<S, fxr::FormatRgb565<>>("rgb565");
  check_format_read_back<S, fxr::FormatRgb565<ByteOrder::kBigEndian>>("rgb565be");
  check_format_read_back<S, fxr::FormatRgb565<ByteOrder::kNative, true>>("rgb565 dithered");
  check_format_read_back<S, fxr::FormatRgb666<>>("rgb666");
  check_format_read_back<S, fxr::FormatRgb666<true>>("rgb666 dithered");
  check_format_read_back<S, fxr::FormatRgb888>("rgb888");
  check_format_read_back<S, fxr::FormatXrgb8888>("xrgb8888");
  check_format_read_back<S, fxr::FormatGray8>("gray8");
  check_format_read_back<S, fxr::FormatGray4<>>("gray4");
  check_format_read_back<S, fxr::FormatGray4<true>>("gray4 dithered");
  check_format_read_back<S, fxr::FormatMono1<>>("mono1");
  check_format_read_back<S, fxr::FormatMono1<false>>("mono1 undithered");
  check_format_read_back<S, fxr::FormatYcgco444>("ycgco444");
  check_format_read_back<S, fxr::FormatYcgcoRe444>("ycgco-re");
  check_format_read_back<S, fxr::FormatYcgcoRo444>("ycgco-ro");
}

TYPED_TEST(BlendedDraw, DepthIsTestedButNeverWritten) {
  constexpr int S = TypeParam::value;
  using Target = Surface<fxr::FormatRgb888, fxr::DepthD16>;
  // An opaque red square at depth 0.5 over the left half; the translucent layer at 0.25
  // (in front) over the whole frame, then the same layer at 0.75 (behind the square).
  const auto square = [](const Target& t) {
    fxr::clear_target(t.target(), fxr::Rgb8{0, 0, 0});
    const fxr::RasterState state;
    const RasterVertex a = coloured(0, 0, 1 << 29, 255, 0, 0);
    const RasterVertex b = coloured(sub<S>(18), 0, 1 << 29, 255, 0, 0);
    const RasterVertex c = coloured(0, sub<S>(kH), 1 << 29, 255, 0, 0);
    const RasterVertex d = coloured(sub<S>(18), sub<S>(kH), 1 << 29, 255, 0, 0);
    fxr::draw_triangle<S>(t.target(), state, a, b, c);
    fxr::draw_triangle<S>(t.target(), state, b, d, c);
  };
  for (const int32_t z : {1 << 28, 3 << 28}) {
    Target t(kW, kH);
    square(t);
    // A copy: the draws below change the buffer t.depth() refers to.
    const std::vector<uint16_t> depth_before =
        t.depth();  // NOLINT(performance-unnecessary-copy-initialization)
    const RasterVertex a = coloured(0, 0, z, 0, 0, 255);
    const RasterVertex b = coloured(sub<S>(kW), 0, z, 0, 0, 255);
    const RasterVertex c = coloured(0, sub<S>(kH), z, 0, 0, 255);
    const RasterVertex d = coloured(sub<S>(kW), sub<S>(kH), z, 0, 0, 255);
    const uint8_t alpha[3] = {128, 128, 128};
    fxr::RasterState state;  // depth_write on: the blend modes ignore it
    fxr::draw_triangle_blended<S>(t.target(), state, a, b, c, alpha, BlendState{});
    fxr::draw_triangle_blended<S>(t.target(), state, b, d, c, alpha, BlendState{});
    EXPECT_EQ(t.depth(), depth_before) << "z " << z;
    const fxr::Rgb8 in_square = t.load(5, 10);
    const fxr::Rgb8 outside = t.load(30, 10);
    // Outside the square: blue at 128/255 over black, round(128 * 255 / 255) = 128.
    EXPECT_EQ(outside.r, 0);
    EXPECT_EQ(outside.b, 128);
    if (z == (1 << 28)) {  // in front: red and blue mixed, round(127 * 255 / 255) = 127 red
      EXPECT_EQ(in_square.r, 127);
      EXPECT_EQ(in_square.b, 128);
    } else {  // behind the square: hidden
      EXPECT_EQ(in_square.r, 255);
      EXPECT_EQ(in_square.b, 0);
    }
  }
}

/// A shader that shows the interpolated alpha as grey (to map the alpha each pixel gets).
struct AlphaAsGrey {
  uint32_t operator()(const int64_t (&v)[4], uint32_t rgb[3]) const {
    const uint32_t a = fxr::scan::q8_8_to_u8(v[3]);
    rgb[0] = rgb[1] = rgb[2] = a;
    return a;
  }
};

TYPED_TEST(BlendedDraw, AlphaTestKeepsExactlyTheFragmentsAtOrAboveTheThreshold) {
  constexpr int S = TypeParam::value;
  using Target = Surface<fxr::FormatGray8, fxr::DepthD16>;
  // Alpha runs 0 .. 255 across the frame (Gouraud); colour white.
  const RasterVertex v[3] = {coloured(sub<S>(-1), sub<S>(-1), 1 << 29, 255, 255, 255),
                             coloured(sub<S>(kW + 2), sub<S>(3), 1 << 29, 255, 255, 255),
                             coloured(sub<S>(4), sub<S>(kH + 2), 1 << 29, 255, 255, 255)};
  const uint8_t alpha[3] = {0, 255, 140};
  fxr::VertexVaryings<4> vv[3];
  for (int i = 0; i < 3; ++i) {
    vv[i] = fxr::VertexVaryings<4>{{v[i].r, v[i].g, v[i].b, int32_t{alpha[i]} << 8}};
  }
  Target map(kW, kH);
  fxr::clear_target(map.target(), fxr::Rgb8{0, 0, 0});
  fxr::draw_triangle_varying_blended<S>(map.target(), fxr::RasterState{}, v[0], v[1], v[2], vv[0],
                                        vv[1], vv[2], AlphaAsGrey{},
                                        BlendState{BlendMode::kOpaque, 0});
  for (const uint8_t threshold : {0, 1, 64, 128, 200, 255}) {
    for (const BlendMode mode : {BlendMode::kOpaque, BlendMode::kAlpha}) {
      Target t(kW, kH);
      fxr::clear_target(t.target(), fxr::Rgb8{0, 0, 0});
      fxr::RasterStats stats;
      fxr::draw_triangle_blended<S>(t.target(), fxr::RasterState{}, v[0], v[1], v[2], alpha,
                                    BlendState{mode, threshold}, &stats);
      uint32_t kept = 0;
      for (int32_t y = 0; y < kH; ++y) {
        for (int32_t x = 0; x < kW; ++x) {
          const uint32_t a = map.load(x, y).r;
          const bool keep = a >= threshold && map.depth_at(x, y) != 0xFFFF;
          kept += keep ? 1u : 0u;
          const uint32_t want = !keep ? 0u : mode == BlendMode::kOpaque ? 255u : a;
          ASSERT_EQ(t.load(x, y).r, want)
              << "pixel (" << x << ", " << y << ") alpha " << a << " threshold " << int{threshold};
          // kOpaque writes depth where it keeps the fragment (the cut-out); kAlpha never.
          const bool depth_written = t.depth_at(x, y) != 0xFFFF;
          ASSERT_EQ(depth_written, keep && mode == BlendMode::kOpaque)
              << "pixel (" << x << ", " << y << ") threshold " << int{threshold};
        }
      }
      EXPECT_EQ(stats.written, kept) << "threshold " << int{threshold};
    }
  }
}

TYPED_TEST(BlendedDraw, BandsGiveTheWholeFramesBytes) {
  constexpr int S = TypeParam::value;
  constexpr int32_t kBandW = 53;
  constexpr int32_t kBandH = 47;
  Rng rng(1400 + S);
  std::vector<Tri> tris;
  std::vector<std::array<uint8_t, 3>> alphas;
  for (int n = 0; n < 60; ++n) {
    tris.push_back(
        random_triangle<S>(rng, n % 3 == 0 ? Shape::kLarge : Shape::kMedium, kBandW, kBandH));
    alphas.push_back({static_cast<uint8_t>(rng.uniform(0, 255)),
                      static_cast<uint8_t>(rng.uniform(0, 255)),
                      static_cast<uint8_t>(rng.uniform(0, 255))});
  }
  const auto render = [&](auto format_tag, int32_t band_rows) {
    using Format = decltype(format_tag);
    std::vector<uint8_t> colour;
    std::vector<uint16_t> depth;
    for (int32_t y0 = 0; y0 < kBandH; y0 += band_rows) {
      Surface<Format, fxr::DepthD16> band(kBandW, kBandH, y0, std::min(band_rows, kBandH - y0));
      fxr::clear_target(band.target(), fxr::Rgb8{10, 60, 110});
      for (size_t i = 0; i < tris.size(); ++i) {
        fxr::RasterState state;
        state.shade = i % 5 == 0 ? fxr::ShadeModel::kFlat : fxr::ShadeModel::kGouraud;
        state.depth_func = i % 4 == 0 ? fxr::DepthFunc::kAlways : fxr::DepthFunc::kLess;
        const uint8_t alpha[3] = {alphas[i][0], alphas[i][1], alphas[i][2]};
        const BlendState blend{static_cast<BlendMode>(i % 4), static_cast<uint8_t>(i % 3 * 60)};
        fxr::draw_triangle_blended<S>(band.target(), state, tris[i].v[0], tris[i].v[1],
                                      tris[i].v[2], alpha, blend);
      }
      colour.insert(colour.end(), band.plane(0).begin(), band.plane(0).end());
      depth.insert(depth.end(), band.depth().begin(), band.depth().end());
    }
    return std::make_pair(colour, depth);
  };
  const auto whole565 = render(fxr::FormatRgb565<fxr::ByteOrder::kNative, true>{}, kBandH);
  const auto whole4 = render(fxr::FormatGray4<true>{}, kBandH);
  for (const int32_t rows : {1, 2, 3, 7, 16}) {
    EXPECT_EQ(render(fxr::FormatRgb565<fxr::ByteOrder::kNative, true>{}, rows), whole565)
        << rows << "-row bands, rgb565 dithered";
    EXPECT_EQ(render(fxr::FormatGray4<true>{}, rows), whole4) << rows << "-row bands, gray4";
  }
}

TEST(BlendedDraw, RefusesWhatDrawTriangleRefuses) {
  Surface<fxr::FormatRgb888, fxr::DepthD16> t(8, 8);
  const uint8_t alpha[3] = {255, 255, 255};
  const RasterVertex a = coloured(0, 0, 0, 1, 2, 3);
  EXPECT_EQ(
      fxr::draw_triangle_blended(t.target(), fxr::RasterState{}, a, a, a, alpha, BlendState{}),
      fxr::TriangleResult::kDegenerate);
  fxr::RenderTarget<fxr::FormatRgb888, fxr::DepthD16> invalid{};
  EXPECT_EQ(fxr::draw_triangle_blended(invalid, fxr::RasterState{}, a, coloured(256, 0, 0, 0, 0, 0),
                                       coloured(0, 256, 0, 0, 0, 0), alpha, BlendState{}),
            fxr::TriangleResult::kOutsideTarget);
}

}  // namespace
}  // namespace fxr_test
