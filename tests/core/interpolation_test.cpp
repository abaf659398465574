// Coverage, colour and depth of random triangles against an exact evaluation written in the
// test (contract rules 3, 4 and 5): each triangle is drawn alone into cleared targets with
// DepthFunc::kAlways; coverage comes from the hit-counting format and is compared with the
// exact integer edge test (top-left rule from the contract's words); colour (RGB888) and depth
// (D16 and D24) at every covered pixel are compared with the affine function through the
// snapped vertices evaluated at the pixel centre from exact barycentric weights.
//
// Contract bounds: |colour - exact| < 1 (exact in 0..255 units before rounding), |D16 - z *
// 65535| <= 1, |D24 - z * (2^24 - 1)| <= 1. The core documents a tighter precision (error
// before rounding below 2^-4 LSB, plus 2^-6 for stepping a span across the guard band); that
// is checked too, as a separate expectation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

using fxr::DepthD16;
using fxr::DepthD24;
using fxr::FormatRgb888;
using fxr::TriangleResult;

constexpr double kDocumentedExcess = 1.0 / 16 + 1.0 / 64;  // above the 0.5 of rounding

double exact_depth(const RasterVertex& v, double max) {
  const int64_t raw = std::clamp<int64_t>(v.z.raw(), 0, int64_t{1} << 30);
  return static_cast<double>(raw) / static_cast<double>(int64_t{1} << 30) * max;
}

struct MaxError {
  double value = 0;
  std::string where;
  /// `label` is called only for a new maximum (building strings per pixel would be slow).
  template <class Label>
  void note(double err, const Label& label, int32_t x, int32_t y, double exact, double stored) {
    if (err > value) {
      value = err;
      std::ostringstream os;
      os.precision(10);
      os << label() << " at pixel (" << x << ", " << y << "): exact " << exact << ", stored "
         << stored;
      where = os.str();
    }
  }
};

struct Tally {
  int64_t triangles = 0;
  int64_t covered = 0;
  int64_t coverage_mismatches = 0;
  int64_t result_mismatches = 0;
  std::string first_coverage;
  std::string first_result;
  MaxError colour;
  MaxError colour_clamped;
  MaxError d16;
  MaxError d24;

  std::string summary() const {
    std::ostringstream os;
    os << triangles << " triangles, " << covered << " covered pixels; " << coverage_mismatches
       << " coverage mismatches"
       << (first_coverage.empty() ? "" : " (first: " + first_coverage + ")") << "; "
       << result_mismatches << " wrong results"
       << (first_result.empty() ? "" : " (first: " + first_result + ")") << "; max colour error "
       << colour.value << " LSB [" << colour.where << "]"
       << "; against the value clamped to 255: " << colour_clamped.value << " ["
       << colour_clamped.where << "]"
       << "; max D16 error " << d16.value << " [" << d16.where << "]"
       << "; max D24 error " << d24.value << " [" << d24.where << "]";
    return os.str();
  }
};

/// Draws `t` alone into both targets (cleared first) and compares every pixel of the target.
template <int S>
void check_triangle(const Tri& t, const std::string& label, Surface<FormatRgb888, DepthD16>* rgb,
                    Surface<CountFormat, DepthD24>* hits, const fxr::RasterState& state,
                    Tally* tally) {
  rgb->fill(0);
  hits->fill(0);
  const TriangleResult r1 = fxr::draw_triangle<S>(rgb->target(), state, t.v[0], t.v[1], t.v[2]);
  const TriangleResult r2 = fxr::draw_triangle<S>(hits->target(), state, t.v[0], t.v[1], t.v[2]);
  ++tally->triangles;
  const ReferenceTriangle ref(t, S);
  const bool result_ok = r1 == r2 && (ref.degenerate() ? r1 == TriangleResult::kDegenerate
                                                       : r1 == TriangleResult::kDrawn ||
                                                             r1 == TriangleResult::kOutsideTarget);
  if (!result_ok && tally->result_mismatches++ == 0) {
    std::ostringstream os;
    os << label << ": results " << static_cast<int>(r1) << " / " << static_cast<int>(r2)
       << ", reference area2 " << ref.area2() << " for " << describe(t);
    tally->first_result = os.str();
  }
  const double colour_at[3][3] = {
      {t.v[0].r / 256.0, t.v[1].r / 256.0, t.v[2].r / 256.0},
      {t.v[0].g / 256.0, t.v[1].g / 256.0, t.v[2].g / 256.0},
      {t.v[0].b / 256.0, t.v[1].b / 256.0, t.v[2].b / 256.0},
  };
  const double d16_at[3] = {exact_depth(t.v[0], DepthD16::kMax),
                            exact_depth(t.v[1], DepthD16::kMax),
                            exact_depth(t.v[2], DepthD16::kMax)};
  const double d24_at[3] = {exact_depth(t.v[0], DepthD24::kMax),
                            exact_depth(t.v[1], DepthD24::kMax),
                            exact_depth(t.v[2], DepthD24::kMax)};
  const int32_t w = rgb->width();
  for (int32_t y = hits->band_y0(); y < hits->band_y0() + hits->band_rows(); ++y) {
    const uint8_t* count_row = hits->row(0, y);
    const uint8_t* rgb_row = rgb->row(0, y);
    for (int32_t x = 0; x < w; ++x) {
      const bool expected = ref.covers_pixel(x, y);
      if (count_row[x] != (expected ? 1 : 0)) {
        if (tally->coverage_mismatches++ == 0) {
          std::ostringstream os;
          os << label << ": pixel (" << x << ", " << y << ") hit " << int{count_row[x]}
             << " times, expected " << (expected ? 1 : 0) << "; " << describe(t);
          tally->first_coverage = os.str();
        }
        continue;
      }
      if (!expected) {
        continue;
      }
      ++tally->covered;
      const auto where = [&] { return label + " " + describe(t); };
      for (int c = 0; c < 3; ++c) {
        const double exact = ref.interpolate(x, y, colour_at[c]);
        const double stored = rgb_row[3 * x + c];
        const auto channel = [&] { return label + " channel " + "rgb"[c] + " " + describe(t); };
        tally->colour.note(std::fabs(stored - exact), channel, x, y, exact, stored);
        // Vertex colours above 255.0 (Q8.8 raw > 65280) are accepted and clamp to 255.
        const double clamped = std::min(exact, 255.0);
        tally->colour_clamped.note(std::fabs(stored - clamped), channel, x, y, clamped, stored);
      }
      const double e16 = ref.interpolate(x, y, d16_at);
      const double s16 = rgb->depth_at(x, y);
      tally->d16.note(std::fabs(s16 - e16), where, x, y, e16, s16);
      const double e24 = ref.interpolate(x, y, d24_at);
      const double s24 = hits->depth_at(x, y);
      tally->d24.note(std::fabs(s24 - e24), where, x, y, e24, s24);
    }
  }
}

void expect_contract(const Tally& t, const std::string& tag) {
  EXPECT_EQ(t.coverage_mismatches, 0) << t.summary();
  EXPECT_EQ(t.result_mismatches, 0) << t.summary();
  EXPECT_LT(t.colour.value, 1.0) << "contract: colour within 1 LSB. " << t.summary();
  EXPECT_LE(t.d16.value, 1.0) << "contract: D16 within 1 LSB. " << t.summary();
  EXPECT_LE(t.d24.value, 1.0) << "D24 within 1 LSB. " << t.summary();
  EXPECT_LE(t.colour_clamped.value, 0.5 + kDocumentedExcess)
      << "documented precision. " << t.summary();
  EXPECT_LE(t.d16.value, 0.5 + kDocumentedExcess) << "documented precision. " << t.summary();
  EXPECT_LE(t.d24.value, 0.5 + kDocumentedExcess) << "documented precision. " << t.summary();
  ::testing::Test::RecordProperty(tag + "_max_colour_error", std::to_string(t.colour.value));
  ::testing::Test::RecordProperty(tag + "_max_colour_error_vs_clamped",
                                  std::to_string(t.colour_clamped.value));
  ::testing::Test::RecordProperty(tag + "_max_d16_error", std::to_string(t.d16.value));
  ::testing::Test::RecordProperty(tag + "_max_d24_error", std::to_string(t.d24.value));
}

template <class T>
class Interpolation : public ::testing::Test {};
TYPED_TEST_SUITE(Interpolation, BothSubpixelBits);

TYPED_TEST(Interpolation, RandomTrianglesMatchTheExactPlanes) {
  constexpr int S = TypeParam::value;
  const int32_t w = 96;
  const int32_t h = 64;
  Surface<FormatRgb888, DepthD16> rgb(w, h);
  Surface<CountFormat, DepthD24> hits(w, h);
  fxr::RasterState state;
  state.depth_func = fxr::DepthFunc::kAlways;
  Rng rng(301 + S);
  for (const Shape shape : kAllShapes) {
    Tally tally;
    const int count =
        shape == Shape::kHuge || shape == Shape::kLarge                                   ? 60
        : shape == Shape::kTiny || shape == Shape::kSliver || shape == Shape::kLongSliver ? 1000
                                                                                          : 250;
    for (int i = 0; i < count; ++i) {
      const Tri t = random_triangle<S>(rng, shape, w, h);
      check_triangle<S>(t, std::string(shape_name(shape)) + " #" + std::to_string(i), &rgb, &hits,
                        state, &tally);
    }
    SCOPED_TRACE(shape_name(shape));
    std::string tag = shape_name(shape);
    std::replace(tag.begin(), tag.end(), ' ', '_');
    expect_contract(tally, tag);
    EXPECT_GT(tally.covered, 400) << shape_name(shape) << " triangles should cover pixels";
  }
}

TYPED_TEST(Interpolation, LongSpansAcrossTheLargestFrameDoNotDrift) {
  constexpr int S = TypeParam::value;
  // Bands of two rows of the profile's largest frame (2048 x 2048, 1016 x 1016 in the 32-bit
  // profile): spans across it stepped incrementally from a start evaluated from the plane;
  // vertices anywhere in the guard band.
  const int32_t side = kFrameSide<S>;
  fxr::RasterState state;
  state.depth_func = fxr::DepthFunc::kAlways;
  Rng rng(311 + S);
  Tally tally;
  for (const int32_t y0 : {0, side / 2 - 1, side - 2}) {
    Surface<FormatRgb888, DepthD16> rgb(side, side, y0, 2);
    Surface<CountFormat, DepthD24> hits(side, side, y0, 2);
    for (int i = 0; i < 30; ++i) {
      Tri t = random_triangle<S>(rng, Shape::kHuge, side, side);
      check_triangle<S>(t, "huge #" + std::to_string(i) + " band " + std::to_string(y0), &rgb,
                        &hits, state, &tally);
    }
    // The whole frame under one triangle, full colour and depth ranges across it.
    Tri full =
        make_tri(kGuardMin<S>, kGuardMin<S>, kGuardMax<S>, y0 << S, kGuardMin<S>, kGuardMax<S>);
    full.v[0].r = 0;
    full.v[1].r = 65535;
    full.v[2].r = 30000;
    full.v[0].g = 65535;
    full.v[1].g = 0;
    full.v[2].g = 65535;
    full.v[0].b = 12345;
    full.v[1].b = 54321;
    full.v[2].b = 0;
    full.v[0].z = fxr::WindowDepth::from_raw(0);
    full.v[1].z = fxr::WindowDepth::from_raw(1 << 30);
    full.v[2].z = fxr::WindowDepth::from_raw(1 << 29);
    check_triangle<S>(full, "full-frame band " + std::to_string(y0), &rgb, &hits, state, &tally);
  }
  expect_contract(tally, "long_spans");
  EXPECT_GT(tally.covered, 9 * side);  // three bands of two rows, each covered many times
}

TYPED_TEST(Interpolation, FlatShadingUsesTheFirstVertexColourInEitherWinding) {
  constexpr int S = TypeParam::value;
  const int32_t w = 64;
  const int32_t h = 48;
  Surface<FormatRgb888, DepthD16> rgb(w, h);
  fxr::RasterState state;
  state.shade = fxr::ShadeModel::kFlat;
  state.depth_func = fxr::DepthFunc::kAlways;
  Rng rng(321 + S);
  int64_t checked = 0;
  for (int i = 0; i < 200; ++i) {
    const Tri t = random_triangle<S>(rng, rng.coin() ? Shape::kMedium : Shape::kLarge, w, h);
    for (const bool swap : {false, true}) {
      Tri o = t;
      if (swap) {
        std::swap(o.v[1], o.v[2]);  // the other winding, same provoking vertex
      }
      rgb.fill(0);
      fxr::draw_triangle<S>(rgb.target(), state, o.v[0], o.v[1], o.v[2]);
      const ReferenceTriangle ref(o, S);
      // Q8.8 to 8 bits: round half up, clamp at 255.
      const uint32_t expected[3] = {std::min(255u, (uint32_t{o.v[0].r} + 128u) >> 8),
                                    std::min(255u, (uint32_t{o.v[0].g} + 128u) >> 8),
                                    std::min(255u, (uint32_t{o.v[0].b} + 128u) >> 8)};
      for (int32_t y = 0; y < h; ++y) {
        for (int32_t x = 0; x < w; ++x) {
          if (!ref.covers_pixel(x, y)) {
            continue;
          }
          const uint8_t* p = rgb.row(0, y) + 3 * x;
          ASSERT_EQ((std::vector<uint32_t>{p[0], p[1], p[2]}),
                    (std::vector<uint32_t>{expected[0], expected[1], expected[2]}))
              << "flat colour at (" << x << ", " << y << ") of " << describe(o);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

TYPED_TEST(Interpolation, PhongStateDrawsLikeGouraudInDrawTriangle) {
  // raster_types.hpp: Phong is the mesh pipeline's; draw_triangle treats it as Gouraud.
  constexpr int S = TypeParam::value;
  const int32_t w = 48;
  const int32_t h = 40;
  Rng rng(341 + S);
  fxr::RasterState gouraud;
  fxr::RasterState phong;
  phong.shade = fxr::ShadeModel::kPhong;
  Surface<FormatRgb888, DepthD16> a(w, h);
  Surface<FormatRgb888, DepthD16> b(w, h);
  std::vector<Tri> tris;
  for (int i = 0; i < 40; ++i) {
    tris.push_back(random_triangle<S>(rng, Shape::kMedium, w, h));
  }
  draw_all<S>(a, tris, gouraud);
  draw_all<S>(b, tris, phong);
  EXPECT_TRUE(a.plane(0) == b.plane(0)) << "colour planes differ";
  EXPECT_TRUE(a.depth() == b.depth()) << "depth buffers differ";
}

// ---------------------------------------------------------------------------------------------
// The steepest planes: a sliver of half a subpixel squared whose one covered pixel centre is a
// vertex, with a D24 depth range of half the format across it. The depth gradient per pixel is
// far beyond the int64 range; the core must still store the exact depth at the vertex and
// must not overflow when it steps past the span's only pixel (UndefinedBehaviorSanitizer
// builds catch that).

TEST(SteepPlanes, D24SliverThroughAPixelCentreIsExactAndDefined) {
  const int S = 8;
  const int32_t cx = 128;  // pixel (0, 0)'s centre
  const int32_t cy = 128;
  // area2 = 1; the edges at (cx, cy) are both left edges, so the centre is covered.
  RasterVertex v0 = vtx(cx, cy, 1 << 29);
  RasterVertex v1 = vtx(cx, cy - 1, 1 << 30);
  RasterVertex v2 = vtx(cx + 1, cy + (1 << 18), 1 << 29);
  ASSERT_TRUE(ReferenceTriangle(v0, v1, v2, S).covers_pixel(0, 0));
  Surface<CountFormat, DepthD24> hits(4, 4);
  hits.fill(0);
  fxr::RasterState state;
  state.depth_func = fxr::DepthFunc::kAlways;
  fxr::RasterStats stats;
  ASSERT_EQ(fxr::draw_triangle<S>(hits.target(), state, v0, v1, v2, &stats),
            TriangleResult::kDrawn);
  EXPECT_EQ(stats.written, 1u);
  EXPECT_EQ(hits.row(0, 0)[0], 1);
  // z = 0.5 at the vertex: 0.5 * (2^24 - 1) = 8388607.5, stored within 1 LSB.
  EXPECT_NEAR(static_cast<double>(hits.depth_at(0, 0)), 8388607.5, 1.0);
}

TEST(SteepPlanes, GradientsLeaveHeadroomForOneStepPastASpan) {
  // Any covered value is below 2^41 in Q.16 (D24 range 2^40), so z + dz/dx cannot overflow
  // when |dz/dx| <= INT64_MAX - 2^41 (the core's scan steps once past a span's last pixel).
  const int S = 8;
  Rng rng(331);
  const fxr::TargetBounds bounds{0, 15, 0, 15};
  int steep = 0;
  for (int i = 0; i < 4000; ++i) {
    // Slivers of tiny area with long edges, through pixel centres.
    const int32_t cx = static_cast<int32_t>(rng.uniform(0, 15)) * 256 + 128;
    const int32_t cy = static_cast<int32_t>(rng.uniform(0, 15)) * 256 + 128;
    const int32_t len = static_cast<int32_t>(rng.uniform(1, 1 << 18));
    RasterVertex v0 = vtx(cx, cy, static_cast<int32_t>(rng.uniform(0, 1 << 30)));
    RasterVertex v1 = vtx(cx, cy - 1, static_cast<int32_t>(rng.uniform(0, 1 << 30)));
    RasterVertex v2 = vtx(cx + 1, cy + len, static_cast<int32_t>(rng.uniform(0, 1 << 30)));
    Tri t{{v0, v1, v2}};
    randomize_order(t, rng);
    fxr::TriangleSetup setup{};
    if (fxr::setup_triangle<S, DepthD24>(t.v[0], t.v[1], t.v[2], fxr::CullMode::kNone, bounds,
                                         &setup) != TriangleResult::kDrawn) {
      continue;
    }
    const int64_t limit = std::numeric_limits<int64_t>::max() - (int64_t{1} << 41);
    ASSERT_LE(setup.z.ddx, limit) << describe(t);
    ASSERT_GE(setup.z.ddx, -limit) << describe(t);
    steep += setup.z.ddx > (int64_t{1} << 60) || setup.z.ddx < -(int64_t{1} << 60) ? 1 : 0;
  }
  EXPECT_GT(steep, 100) << "the generator should produce gradients beyond 2^60";
}

/// Vertex colours in [255.0, 255.996] (Q8.8 65280..65535) round to 255 or 256 across the
/// triangle, so every pixel clamps to 255: the unclamped loop (depth LESS with writes, the
/// mesh pipeline's state) must refuse such triangles. Drawn over grey with D16 (the packed
/// span fill on 64-bit hosts) and D24 (one ramp a channel), with depth values from near to
/// the far plane (the depth plane's own clamp).
template <class Depth>
void expect_colours_above_255_clamp(uint32_t seed) {
  constexpr int S = 8;
  const int32_t w = 96;
  const int32_t h = 64;
  Surface<FormatRgb888, Depth> rgb(w, h, 0, h, 0x80);
  const fxr::RasterState state;  // LESS with writes
  Rng rng(seed);
  fxr::RasterStats stats;
  for (const Shape shape : kAllShapes) {
    for (int i = 0; i < 200; ++i) {
      Tri t = random_triangle<S>(rng, shape, w, h);
      for (RasterVertex& v : t.v) {
        v.r = static_cast<uint16_t>(rng.uniform(65280, 65535));
        v.g = static_cast<uint16_t>(rng.uniform(65280, 65535));
        v.b = static_cast<uint16_t>(rng.uniform(65280, 65535));
        if (rng.percent(20)) {
          v.z = fxr::WindowDepth::from_raw(static_cast<int32_t>(rng.uniform(0, 1 << 30)));
        }
      }
      fxr::draw_triangle<S>(rgb.target(), state, t.v[0], t.v[1], t.v[2], &stats);
    }
  }
  uint32_t white = 0;
  uint32_t wrong = 0;
  std::string first;
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      const fxr::Rgb8 c = rgb.load(x, y);
      const bool is_white = c.r == 255 && c.g == 255 && c.b == 255;
      const bool untouched = c.r == 0x80 && c.g == 0x80 && c.b == 0x80;
      white += is_white ? 1u : 0u;
      if (!is_white && !untouched && wrong++ == 0) {
        first = "(" + std::to_string(x) + ", " + std::to_string(y) + ") = " + std::to_string(c.r) +
                "," + std::to_string(c.g) + "," + std::to_string(c.b);
      }
    }
  }
  EXPECT_EQ(wrong, 0u) << wrong << " pixels neither white nor untouched, first " << first;
  EXPECT_GT(white, 2000u) << "written " << stats.written;
}

TEST(UnclampedLoop, ColoursAbove255ClampToWhiteWithD16) {
  expect_colours_above_255_clamp<DepthD16>(331);
}

TEST(UnclampedLoop, ColoursAbove255ClampToWhiteWithD24) {
  expect_colours_above_255_clamp<DepthD24>(337);
}

TEST(UnclampedLoop, LitChannelsNeedOnlyTheGradientTest) {
  // The mesh loops' setup (kChannelsInRange: every channel at most kChannelFull, as lit
  // colours are) tests only the colour planes' gradients. Its colour_unclamped must be the
  // full test's for such channels: on ordinary triangles, and on slivers whose colour
  // gradients leave the direct range, with some channels constant (a flat channel's plane
  // stays direct while another's does not).
  constexpr int S = 8;
  Rng rng(353);
  const fxr::TargetBounds bounds{0, 95, 0, 63};
  int accepted = 0;
  int refused = 0;
  for (int i = 0; i < 20000; ++i) {
    Tri t;
    if (rng.coin()) {
      t = random_triangle<S>(rng, kAllShapes[static_cast<size_t>(i) % std::size(kAllShapes)], 96,
                             64);
    } else {
      const int32_t cx = static_cast<int32_t>(rng.uniform(0, 95)) * 256 + 128;
      const int32_t cy = static_cast<int32_t>(rng.uniform(0, 63)) * 256 + 128;
      const int32_t len = static_cast<int32_t>(rng.uniform(1, 1 << 18));
      t = Tri{{vtx(cx, cy, 0), vtx(cx, cy - 1, 0), vtx(cx + 1, cy + len, 0)}};
      randomize_order(t, rng);
    }
    for (int c = 0; c < 3; ++c) {
      const bool flat = rng.percent(30);
      const auto shared = static_cast<uint16_t>(rng.uniform(0, fxr::kChannelFull));
      for (RasterVertex& v : t.v) {
        const auto value = rng.percent(10)
                               ? fxr::kChannelFull
                               : static_cast<uint16_t>(rng.uniform(0, fxr::kChannelFull));
        (c == 0 ? v.r : c == 1 ? v.g : v.b) = flat ? shared : value;
      }
    }
    int64_t area2 = 0;
    if (fxr::classify_triangle<S>(t.v[0], t.v[1], t.v[2], fxr::CullMode::kNone, &area2) !=
        TriangleResult::kDrawn) {
      continue;
    }
    fxr::TriangleSetup full{};
    fxr::TriangleSetup lit{};
    const TriangleResult a =
        fxr::setup_classified_triangle<S, DepthD16>(t.v[0], t.v[1], t.v[2], area2, bounds, &full);
    const TriangleResult b = fxr::setup_classified_triangle<S, DepthD16, true>(
        t.v[0], t.v[1], t.v[2], area2, bounds, &lit);
    ASSERT_EQ(a, b) << describe(t);
    if (a != TriangleResult::kDrawn) {
      continue;
    }
    ASSERT_EQ(lit.colour_unclamped, full.colour_unclamped) << describe(t);
    ++(full.colour_unclamped ? accepted : refused);
  }
  EXPECT_GT(accepted, 3000) << "refused " << refused;
  EXPECT_GT(refused, 1000) << "accepted " << accepted << ": slivers must leave the direct range";
}

TEST(SpanStarts, TheLow32BitConstantEqualsThe64BitOneModulo2To32) {
  // ChannelSpans keeps a colour start as c 2^8 mod 2^32; span_start_scaled_low computes it
  // from 32-bit products. Against SpanStartRamp's 64-bit c for gradients up to 2^40 (the
  // direct path's bound), vertex values of any sign and every guard-band position.
  Rng rng(2024);
  uint32_t wrong = 0;
  std::ostringstream first;
  for (int trial = 0; trial < 200000; ++trial) {
    fxr::AttributePlane p{};
    p.at_v0 = rng.log_uniform(40, true);
    p.ddx = rng.log_uniform(40, true);
    p.ddy = rng.log_uniform(40, true);
    const int32_t x0 = static_cast<int32_t>(rng.uniform(-(2048 << 8), (2048 << 8) - 1));
    const int32_t y0 = static_cast<int32_t>(rng.uniform(-(2048 << 8), (2048 << 8) - 1));
    fxr::scan::SpanStartRamp ramp;
    ramp.begin<8>(p, x0, y0);
    const uint32_t expected = static_cast<uint32_t>(ramp.c) << 8;
    const uint32_t got = fxr::scan::span_start_scaled_low<8>(p, x0, y0);
    const uint32_t got4 = fxr::scan::span_start_scaled_low<4>(p, x0 >> 4, y0 >> 4);
    fxr::scan::SpanStartRamp ramp4;
    ramp4.begin<4>(p, x0 >> 4, y0 >> 4);
    if ((got != expected || got4 != static_cast<uint32_t>(ramp4.c) << 8) && wrong++ == 0) {
      first << "at_v0 " << p.at_v0 << " ddx " << p.ddx << " ddy " << p.ddy << " x0 " << x0 << " y0 "
            << y0 << ": " << got << " instead of " << expected;
    }
  }
  EXPECT_EQ(wrong, 0u) << first.str();
}

}  // namespace
}  // namespace fxr_test
