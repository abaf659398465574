// Coverage rule cases (contract rule 3): pixel centres exactly on top, left, right and bottom
// edges and on vertices, rectangles split in two, shared corners, mirrored windings, the
// guard band limits, degenerate triangles and culling by the winding of raster_types.hpp.
// Every case runs at S = 4 and S = 8 with the hit-counting format.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <vector>

#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

using fxr::CullMode;

constexpr double kPi = 3.14159265358979323846;
using fxr::TriangleResult;

std::vector<uint8_t> region(int32_t w, int32_t h, const std::function<bool(int32_t, int32_t)>& in) {
  std::vector<uint8_t> v(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      v[static_cast<size_t>(y * w + x)] = in(x, y) ? 1 : 0;
    }
  }
  return v;
}

uint8_t at(const std::vector<uint8_t>& counts, int32_t w, int32_t x, int32_t y) {
  return counts[static_cast<size_t>(y * w + x)];
}

/// A triangle from pixel coordinates (exact on the grid: halves and quarters).
template <int S>
Tri tri_px(double ax, double ay, double bx, double by, double cx, double cy) {
  return make_tri(sub<S>(ax), sub<S>(ay), sub<S>(bx), sub<S>(by), sub<S>(cx), sub<S>(cy));
}

/// All six vertex orders of a triangle (three rotations, both windings).
std::vector<Tri> orders(const Tri& t) {
  std::vector<Tri> out;
  for (int rot = 0; rot < 3; ++rot) {
    Tri r = t;
    std::rotate(r.v, r.v + rot, r.v + 3);
    out.push_back(r);
    std::swap(r.v[1], r.v[2]);
    out.push_back(r);
  }
  return out;
}

template <class T>
class FillRule : public ::testing::Test {};
TYPED_TEST_SUITE(FillRule, BothSubpixelBits);

TYPED_TEST(FillRule, RectangleSplitInTwoCoversExactlyItsPixels) {
  constexpr int S = TypeParam::value;
  const int32_t w = 10;
  const int32_t h = 8;
  const auto expected =
      region(w, h, [](int32_t x, int32_t y) { return x >= 2 && x <= 5 && y >= 2 && y <= 4; });
  // Corners on pixel corners (no centre on an edge) and on pixel centres (the left and top
  // sides pass through centres of columns 2 / row 2, the right and bottom sides through
  // column 6 / row 5): both cover x 2..5, y 2..4.
  for (const double o : {0.0, 0.5}) {
    const double x0 = 2 + o;
    const double y0 = 2 + o;
    const double x1 = 6 + o;
    const double y1 = 5 + o;
    const Tri splits[2][2] = {
        {tri_px<S>(x0, y0, x1, y0, x1, y1), tri_px<S>(x0, y0, x1, y1, x0, y1)},
        {tri_px<S>(x0, y0, x1, y0, x0, y1), tri_px<S>(x1, y0, x1, y1, x0, y1)}};
    for (const auto& split : splits) {
      for (const Tri& a : orders(split[0])) {
        for (const Tri& b : orders(split[1])) {
          const std::vector<Tri> pair = {a, b};
          ASSERT_TRUE(CountsMatch(render_counts<S>(w, h, pair), expected, w, h))
              << "offset " << o << ": " << describe(a) << " + " << describe(b);
        }
      }
    }
  }
}

TYPED_TEST(FillRule, CentresOnATopEdgeAreCoveredOnABottomEdgeNot) {
  constexpr int S = TypeParam::value;
  const int32_t w = 12;
  const int32_t h = 10;
  // Horizontal top edge y = 2.5 from x = 1.5 to 8.5, triangle below: centres (1.5 .. 7.5, 2.5)
  // are covered; (8.5, 2.5) is also on the right edge, which excludes it.
  for (const Tri& t : orders(tri_px<S>(1.5, 2.5, 8.5, 2.5, 5, 7))) {
    const auto c = render_counts<S>(w, h, {t});
    for (int32_t x = 0; x < w; ++x) {
      EXPECT_EQ(at(c, w, x, 2), x >= 1 && x <= 7 ? 1 : 0)
          << "row 2, x = " << x << ": " << describe(t);
    }
    EXPECT_TRUE(CountsMatch(c, reference_counts<S>(w, h, {t}), w, h)) << describe(t);
  }
  // Horizontal bottom edge y = 4.5, triangle above: no centre of row 4 is covered.
  for (const Tri& t : orders(tri_px<S>(5, 0, 8.5, 4.5, 1.5, 4.5))) {
    const auto c = render_counts<S>(w, h, {t});
    for (int32_t x = 0; x < w; ++x) {
      EXPECT_EQ(at(c, w, x, 4), 0) << "row 4, x = " << x << ": " << describe(t);
    }
    EXPECT_EQ(at(c, w, 4, 3), 1) << "row 3 is inside";
    EXPECT_TRUE(CountsMatch(c, reference_counts<S>(w, h, {t}), w, h)) << describe(t);
  }
}

TYPED_TEST(FillRule, CentresOnALeftEdgeAreCoveredOnARightEdgeNot) {
  constexpr int S = TypeParam::value;
  const int32_t w = 14;
  const int32_t h = 10;
  // Vertical left edge x = 2.5 from y = 1.5 to 8.5: column 2 rows 2..7 (the end points are
  // vertices shared with edges that are neither top nor left).
  for (const Tri& t : orders(tri_px<S>(2.5, 1.5, 2.5, 8.5, 7, 5))) {
    const auto c = render_counts<S>(w, h, {t});
    for (int32_t y = 0; y < h; ++y) {
      EXPECT_EQ(at(c, w, 2, y), y >= 2 && y <= 7 ? 1 : 0)
          << "column 2, y = " << y << ": " << describe(t);
    }
    EXPECT_TRUE(CountsMatch(c, reference_counts<S>(w, h, {t}), w, h)) << describe(t);
  }
  // Vertical right edge x = 6.5: column 6 is never covered.
  for (const Tri& t : orders(tri_px<S>(6.5, 1.5, 6.5, 8.5, 2, 5))) {
    const auto c = render_counts<S>(w, h, {t});
    for (int32_t y = 0; y < h; ++y) {
      EXPECT_EQ(at(c, w, 6, y), 0) << "column 6, y = " << y << ": " << describe(t);
    }
    EXPECT_EQ(at(c, w, 5, 5), 1);
    EXPECT_TRUE(CountsMatch(c, reference_counts<S>(w, h, {t}), w, h)) << describe(t);
  }
  // Sloped edges through centres: (4.5, 0.5) -> (1.5, 6.5) passes through the centres of
  // pixels (3, 2) and (2, 4). As a left edge they are covered ...
  for (const Tri& t : orders(tri_px<S>(4.5, 0.5, 1.5, 6.5, 9, 4))) {
    const auto c = render_counts<S>(w, h, {t});
    EXPECT_EQ(at(c, w, 3, 2), 1) << describe(t);
    EXPECT_EQ(at(c, w, 2, 4), 1) << describe(t);
    EXPECT_TRUE(CountsMatch(c, reference_counts<S>(w, h, {t}), w, h)) << describe(t);
  }
  // ... and mirrored as a right edge, (7.5, 0.5) -> (10.5, 6.5) through (8, 2) and (9, 4),
  // they are not.
  for (const Tri& t : orders(tri_px<S>(7.5, 0.5, 10.5, 6.5, 3, 4))) {
    const auto c = render_counts<S>(w, h, {t});
    EXPECT_EQ(at(c, w, 8, 2), 0) << describe(t);
    EXPECT_EQ(at(c, w, 9, 4), 0) << describe(t);
    EXPECT_EQ(at(c, w, 7, 2), 1) << describe(t);
    EXPECT_TRUE(CountsMatch(c, reference_counts<S>(w, h, {t}), w, h)) << describe(t);
  }
}

TYPED_TEST(FillRule, VerticesOnCentres) {
  constexpr int S = TypeParam::value;
  const int32_t w = 6;
  const int32_t h = 6;
  const auto only_2_2 = region(w, h, [](int32_t x, int32_t y) { return x == 2 && y == 2; });
  const auto nothing = region(w, h, [](int32_t, int32_t) { return false; });
  // Legs on the top and left: only the top-left vertex's centre is covered.
  const Tri upper = tri_px<S>(2.5, 2.5, 3.5, 2.5, 2.5, 3.5);
  // Legs on the bottom and right: none of its three vertex centres is covered.
  const Tri lower = tri_px<S>(3.5, 3.5, 2.5, 3.5, 3.5, 2.5);
  for (const Tri& t : orders(upper)) {
    EXPECT_TRUE(CountsMatch(render_counts<S>(w, h, {t}), only_2_2, w, h)) << describe(t);
  }
  for (const Tri& t : orders(lower)) {
    EXPECT_TRUE(CountsMatch(render_counts<S>(w, h, {t}), nothing, w, h)) << describe(t);
  }
  EXPECT_TRUE(CountsMatch(render_counts<S>(w, h, {upper, lower}), only_2_2, w, h));
}

TYPED_TEST(FillRule, FourQuadrantsMeetingAtACentreCoverItOnce) {
  constexpr int S = TypeParam::value;
  const int32_t w = 21;
  const int32_t h = 21;
  const double c = 10.5;  // the centre of pixel (10, 10)
  const Tri quadrants[4] = {
      tri_px<S>(c, c, c + 5, c, c, c + 5),  // bottom-right: its top and left edges hold the centre
      tri_px<S>(c, c, c, c + 5, c - 5, c),  // bottom-left
      tri_px<S>(c, c, c - 5, c, c, c - 5),  // top-left
      tri_px<S>(c, c, c, c - 5, c + 5, c),  // top-right
  };
  for (int k = 0; k < 4; ++k) {
    for (const Tri& t : orders(quadrants[k])) {
      EXPECT_EQ(at(render_counts<S>(w, h, {t}), w, 10, 10), k == 0 ? 1 : 0)
          << "quadrant " << k << ": " << describe(t);
    }
  }
  const std::vector<Tri> all(quadrants, quadrants + 4);
  const auto diamond = render_counts<S>(w, h, all);
  EXPECT_TRUE(CountsMatch(diamond, reference_counts<S>(w, h, all), w, h));
  EXPECT_EQ(*std::max_element(diamond.begin(), diamond.end()), 1);
  EXPECT_EQ(at(diamond, w, 10, 10), 1);
}

TYPED_TEST(FillRule, FansAroundAVertexOnACentreCoverItOnce) {
  constexpr int S = TypeParam::value;
  const int32_t w = 24;
  const int32_t h = 24;
  Rng rng(101 + S);
  const int64_t cx = sub<S>(12.5);
  const int64_t cy = sub<S>(12.5);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = static_cast<int>(rng.uniform(3, 16));
    std::vector<double> angles;
    for (int i = 0; i < n; ++i) {
      angles.push_back(rng.uniform(0, 1 << 20) * (2 * kPi / (1 << 20)));
    }
    std::sort(angles.begin(), angles.end());
    std::vector<Tri> fan;
    bool convex_gaps = true;
    for (int i = 0; i < n; ++i) {
      const double a0 = angles[static_cast<size_t>(i)];
      const double a1 = angles[static_cast<size_t>((i + 1) % n)] + (i + 1 == n ? 2 * kPi : 0);
      convex_gaps = convex_gaps && a1 - a0 < kPi * 0.95;
      const double r = 6.0 * (1 << S);
      Tri t =
          make_tri(cx, cy, cx + std::llround(r * std::cos(a0)), cy + std::llround(r * std::sin(a0)),
                   cx + std::llround(r * std::cos(a1)), cy + std::llround(r * std::sin(a1)));
      // Clockwise (increasing angle with y down) unless rounding squashed a narrow gap.
      convex_gaps = convex_gaps && ReferenceTriangle(t, S).area2() > 0;
      randomize_order(t, rng);
      fan.push_back(t);
    }
    if (!convex_gaps) {
      continue;  // not a fan around the centre: a gap of half a turn, or a squashed sliver
    }
    const auto got = render_counts<S>(w, h, fan);
    ASSERT_EQ(at(got, w, 12, 12), 1) << "fan of " << n << " triangles, trial " << trial;
    ASSERT_TRUE(CountsMatch(got, reference_counts<S>(w, h, fan), w, h)) << "trial " << trial;
    ASSERT_EQ(*std::max_element(got.begin(), got.end()), 1) << "trial " << trial;
  }
}

TYPED_TEST(FillRule, EveryVertexOrderGivesTheSameCoverageAsTheReference) {
  constexpr int S = TypeParam::value;
  const int32_t w = 40;
  const int32_t h = 30;
  Rng rng(111 + S);
  int64_t covered = 0;
  for (const Shape shape : kAllShapes) {
    for (int i = 0; i < 60; ++i) {
      const Tri t = random_triangle<S>(rng, shape, w, h);
      const auto expected = reference_counts<S>(w, h, {t});
      for (const Tri& o : orders(t)) {
        ASSERT_TRUE(CountsMatch(render_counts<S>(w, h, {o}), expected, w, h))
            << shape_name(shape) << " triangle " << i << " in order " << describe(o);
      }
      covered += std::count(expected.begin(), expected.end(), 1);
    }
  }
  EXPECT_GT(covered, 10000) << "the random triangles should cover a good number of pixels";
}

// ---------------------------------------------------------------------------------------------
// Guard band, degenerate triangles, culling, off-target triangles.

template <class T>
class RasterLimits : public ::testing::Test {};
TYPED_TEST_SUITE(RasterLimits, BothSubpixelBits);

TYPED_TEST(RasterLimits, VerticesAtTheGuardBandEdgesAreDrawnExactly) {
  constexpr int S = TypeParam::value;
  const int32_t lo = kGuardMin<S>;  // -2048 px (-1024 px in the 32-bit profile)
  const int32_t hi = kGuardMax<S>;  // one subpixel under +2048 px (+1024)
  const int32_t w = kFrameSide<S>;
  const int32_t h = kFrameSide<S>;
  // Lengths in units of the guard band's half side g (2048 or 1024 px).
  auto of_g = [](int32_t num) {
    return sub<S>(double(fxr::Profile<S>::kGuardBandPx) * num / 2048);
  };
  const Tri upper = make_tri(lo, lo, hi, lo, lo, hi);
  const Tri lower = make_tri(hi, hi, lo, hi, hi, lo);
  fxr::RasterStats stats;
  const auto got_upper = render_counts<S>(w, h, {upper}, {}, &stats);
  EXPECT_EQ(stats.drawn, 1u);
  EXPECT_TRUE(CountsMatch(got_upper, reference_counts<S>(w, h, {upper}), w, h));
  // Together the two halves of the square [-g, g)^2 cover the whole frame once.
  const auto both = render_counts<S>(w, h, {upper, lower}, {}, &stats);
  EXPECT_TRUE(CountsMatch(both, region(w, h, [](int32_t, int32_t) { return true; }), w, h));
  EXPECT_EQ(stats.written, static_cast<uint32_t>(w * h));
  // A thin triangle along the guard band's left and top edges.
  const Tri corner =
      make_tri(lo, lo, lo + of_g(3000), lo + of_g(2049), lo + of_g(2049), lo + of_g(3000));
  const auto got_corner = render_counts<S>(256, 256, {corner});
  EXPECT_TRUE(CountsMatch(got_corner, reference_counts<S>(256, 256, {corner}), 256, 256));
}

TYPED_TEST(RasterLimits, VerticesAtOrBeyondTheGuardBandEdgeAreOutsideIt) {
  constexpr int S = TypeParam::value;
  const int32_t outside[] = {kGuardMax<S> + 1, kGuardMax<S> + 2, kGuardMin<S> - 1,
                             std::numeric_limits<int32_t>::max(),
                             std::numeric_limits<int32_t>::min()};
  const Tri base = tri_px<S>(1, 1, 30, 2, 4, 20);
  for (int k = 0; k < 3; ++k) {
    for (int axis = 0; axis < 2; ++axis) {
      for (const int32_t v : outside) {
        Tri t = base;
        (axis == 0 ? t.v[k].x : t.v[k].y) = v;
        CountSurface s(32, 32);
        fxr::RasterStats stats;
        const TriangleResult r =
            fxr::draw_triangle<S>(s.target(), {}, t.v[0], t.v[1], t.v[2], &stats);
        EXPECT_EQ(r, TriangleResult::kOutsideGuardBand)
            << "vertex " << k << (axis == 0 ? " x" : " y") << " = " << v;
        EXPECT_EQ(stats.outside_guard_band, 1u);
        EXPECT_EQ(std::count(s.plane(0).begin(), s.plane(0).end(), 0), 32 * 32)
            << "no pixel may be touched";
      }
    }
  }
  // One subpixel inside on every side is fine.
  Tri t = base;
  t.v[0].x = kGuardMin<S>;
  t.v[1].y = kGuardMax<S>;
  CountSurface s(32, 32);
  EXPECT_EQ(fxr::draw_triangle<S>(s.target(), {}, t.v[0], t.v[1], t.v[2]), TriangleResult::kDrawn);
}

TYPED_TEST(RasterLimits, ZeroAreaTrianglesAreDegenerateAndCoverNothing) {
  constexpr int S = TypeParam::value;
  const Tri cases[] = {
      tri_px<S>(0.5, 0.5, 5.5, 5.5, 10.5, 10.5),  // collinear through centres
      tri_px<S>(0.5, 3.5, 10.5, 3.5, 4.5, 3.5),   // horizontal through centres
      tri_px<S>(3.5, 0.5, 3.5, 10.5, 3.5, 4.5),   // vertical through centres
      tri_px<S>(2, 2, 2, 2, 9, 7),                // repeated vertex
      tri_px<S>(4.5, 4.5, 4.5, 4.5, 4.5, 4.5),    // a point on a centre
      make_tri(kGuardMin<S>, kGuardMin<S>, kGuardMax<S>, kGuardMax<S>, 0, 0),  // guard band
                                                                               // diagonal
      make_tri(0, 0, 3 << S, 1 << S, 9 << S, 3 << S),  // collinear, slope 1/3
  };
  for (const Tri& c : cases) {
    for (const Tri& t : orders(c)) {
      CountSurface s(16, 16);
      fxr::RasterStats stats;
      EXPECT_EQ(fxr::draw_triangle<S>(s.target(), {}, t.v[0], t.v[1], t.v[2], &stats),
                TriangleResult::kDegenerate)
          << describe(t);
      EXPECT_EQ(stats.degenerate, 1u);
      EXPECT_EQ(stats.fragments, 0u);
      EXPECT_EQ(std::count(s.plane(0).begin(), s.plane(0).end(), 0), 16 * 16) << describe(t);
    }
  }
}

TYPED_TEST(RasterLimits, CullingFollowsTheScreenWinding) {
  constexpr int S = TypeParam::value;
  // (0,0) -> (8,0) -> (0,8) with y down: right along the top, then down-left: clockwise as
  // seen on the screen (raster_types.hpp names (0,0) (1,0) (0,1) clockwise).
  const Tri cw = tri_px<S>(0, 0, 8, 0, 0, 8);
  Tri ccw = cw;
  std::swap(ccw.v[1], ccw.v[2]);
  ASSERT_GT(ReferenceTriangle(cw, S).area2(), 0);
  const auto expected = reference_counts<S>(12, 12, {cw});
  struct Case {
    CullMode cull;
    const Tri* tri;
    TriangleResult result;
  };
  const Case cases[] = {
      {CullMode::kNone, &cw, TriangleResult::kDrawn},
      {CullMode::kNone, &ccw, TriangleResult::kDrawn},
      {CullMode::kCw, &cw, TriangleResult::kCulled},
      {CullMode::kCw, &ccw, TriangleResult::kDrawn},
      {CullMode::kCcw, &cw, TriangleResult::kDrawn},
      {CullMode::kCcw, &ccw, TriangleResult::kCulled},
  };
  for (const Case& c : cases) {
    for (int rot = 0; rot < 3; ++rot) {  // rotating the order keeps the winding
      Tri t = *c.tri;
      std::rotate(t.v, t.v + rot, t.v + 3);
      fxr::RasterState state;
      state.cull = c.cull;
      CountSurface s(12, 12);
      fxr::RasterStats stats;
      const TriangleResult r =
          fxr::draw_triangle<S>(s.target(), state, t.v[0], t.v[1], t.v[2], &stats);
      EXPECT_EQ(r, c.result) << "cull " << static_cast<int>(c.cull) << " " << describe(t);
      EXPECT_EQ(stats.culled, c.result == TriangleResult::kCulled ? 1u : 0u);
      if (c.result == TriangleResult::kCulled) {
        EXPECT_EQ(std::count(s.plane(0).begin(), s.plane(0).end(), 0), 12 * 12);
      } else {
        EXPECT_TRUE(CountsMatch(s.plane(0), expected, 12, 12)) << describe(t);
      }
    }
  }
  // The winding is decided on the snapped grid, even for the smallest possible area.
  fxr::RasterState cull_cw;
  cull_cw.cull = CullMode::kCw;
  CountSurface s(4, 4);
  const Tri tiny = make_tri(0, 0, 1, 0, 0, 1);
  EXPECT_EQ(fxr::draw_triangle<S>(s.target(), cull_cw, tiny.v[0], tiny.v[1], tiny.v[2]),
            TriangleResult::kCulled);
  EXPECT_EQ(fxr::draw_triangle<S>(s.target(), cull_cw, tiny.v[0], tiny.v[2], tiny.v[1]),
            TriangleResult::kOutsideTarget)
      << "counter-clockwise, not culled; but its box holds no pixel centre";
}

TYPED_TEST(RasterLimits, TrianglesOffTheTargetTouchNothing) {
  constexpr int S = TypeParam::value;
  const int32_t w = 16;
  const int32_t h = 16;
  const Tri cases[] = {
      tri_px<S>(-30, 2, -1, 5, -10, 14),        // left of the frame
      tri_px<S>(20, 2, 40, 5, 30, 14),          // right
      tri_px<S>(2, -20, 14, -3, 8, -0.5),       // above; its lowest point is above row 0's centres
      tri_px<S>(2, 16.5, 14, 18, 8, 40),        // below
      tri_px<S>(3.6, 3.6, 4.4, 3.6, 4.0, 4.4),  // tiny: no centre in its box
      tri_px<S>(16.5, 0, 18, 0, 16.5, 15),      // right of the last column's centres
  };
  for (const Tri& c : cases) {
    for (const Tri& t : orders(c)) {
      CountSurface s(w, h);
      fxr::RasterStats stats;
      EXPECT_EQ(fxr::draw_triangle<S>(s.target(), {}, t.v[0], t.v[1], t.v[2], &stats),
                TriangleResult::kOutsideTarget)
          << describe(t);
      EXPECT_EQ(stats.outside_target, 1u);
      EXPECT_EQ(std::count(s.plane(0).begin(), s.plane(0).end(), 0), w * h) << describe(t);
    }
  }
  // A band: a triangle on rows 0..3 is off a band of rows 8..11, on for the frame.
  const Tri top = tri_px<S>(1, 0, 14, 1, 6, 3.9);
  CountSurface band(w, h, 8, 4);
  EXPECT_EQ(fxr::draw_triangle<S>(band.target(), {}, top.v[0], top.v[1], top.v[2]),
            TriangleResult::kOutsideTarget);
  CountSurface frame(w, h);
  EXPECT_EQ(fxr::draw_triangle<S>(frame.target(), {}, top.v[0], top.v[1], top.v[2]),
            TriangleResult::kDrawn);
  // An invalid target is refused.
  CountSurface empty(0, 0);
  EXPECT_EQ(fxr::draw_triangle<S>(empty.target(), {}, top.v[0], top.v[1], top.v[2]),
            TriangleResult::kOutsideTarget);
}

/// floor(n / d) for d > 0, by the definition.
int64_t floor_quotient(int64_t n, int64_t d) {
  const int64_t q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}

TEST(FixedColumnBound, EqualsTheFloorDivisionOnEveryRowItMayBeUsedFor) {
  // Edges of every slope and the largest row count fixed_bounds_fit allows for their d
  // (rows * d = 2^32 where 4096 rows allow it), with the edge crossing exact pixel centres
  // (remainders 0) and ending just below the next column (remainder d - 1) often.
  constexpr int kS = 8;
  Rng rng(912);
  uint64_t checked = 0;
  uint32_t wrong = 0;
  std::ostringstream first;
  for (int trial = 0; trial < 20000; ++trial) {
    fxr::EdgeFunction e{};
    int64_t a = 0;
    while (a == 0) {
      a = rng.log_uniform(20, true);
    }
    const int64_t d = (a > 0 ? a : -a) << kS;
    const int64_t rows = std::min<int64_t>(4096, (int64_t{1} << 32) / d);
    // Row step B = b 2^S with |B / d| * rows < 2^12, so the bound stays in the guard band,
    // and |b| <= 2^20 as for every edge of a triangle in the guard band (triangle_setup.hpp).
    const int64_t b_max = std::min<int64_t>(
        int64_t{1} << 20, std::max<int64_t>(0, ((int64_t{1} << 12) * (a > 0 ? a : -a)) / rows));
    const int64_t b = rng.uniform(-b_max, b_max);
    const int64_t q0 = rng.uniform(-4000, 4000);
    const int64_t r0 = rng.percent(20) ? 0 : rng.percent(20) ? d - 1 : rng.uniform(0, d - 1);
    e.a = a;
    e.b = b;
    e.bias = rng.uniform(0, 1);
    const int64_t first_y = (rng.uniform(0, 239) << kS) + (int64_t{1} << (kS - 1));
    // c chosen so that E - bias at column 0's centre of the first row is q0 d + r0.
    e.c = q0 * d + r0 - (a * (int64_t{1} << (kS - 1)) + b * first_y - e.bias);
    fxr::scan::FixedColumnBound bound;
    bound.begin<kS>(e, first_y, 0);
    for (int64_t k = 0; k < rows; ++k) {
      const int64_t expected = floor_quotient(q0 * d + r0 + k * b * (int64_t{1} << kS), d);
      if (bound.value() != expected && wrong++ == 0) {
        first << "a " << a << " b " << b << " q0 " << q0 << " r0 " << r0 << " row " << k << ": "
              << bound.value() << " instead of " << expected;
      }
      ++checked;
      bound.next_row();
    }
  }
  EXPECT_EQ(wrong, 0u) << wrong << " of " << checked << " bounds wrong, first: " << first.str();
  EXPECT_GT(checked, 1000000u);
}

TEST(FixedColumnBound, FitsExactlyUpToRowsTimesDOf2To32) {
  fxr::TriangleSetup t{};
  t.edge[0].a = 1 << 12;  // d = 2^20 at S = 8
  t.edge[1].a = -5;
  t.edge[2].a = 0;
  EXPECT_TRUE(fxr::scan::fixed_bounds_fit_by_edges<8>(t, 0, 4095));  // 4096 * 2^20 = 2^32
  EXPECT_FALSE(fxr::scan::fixed_bounds_fit_by_edges<8>(t, 0, 4096));
  EXPECT_TRUE(fxr::scan::fixed_bounds_fit_by_edges<8>(t, 100, 100 + 4095));
  // fixed_bounds_fit itself, for a triangle this tall (its rows contain the walked ones).
  t.iy_max = 4200;
  EXPECT_TRUE(fxr::scan::fixed_bounds_fit<8>(t, 0, 4095));
  EXPECT_FALSE(fxr::scan::fixed_bounds_fit<8>(t, 0, 4096));
}

/// setup_triangle's result for a triangle drawn into a 320 x 240 frame.
template <int S>
fxr::TriangleSetup set_up(const Tri& t) {
  fxr::TriangleSetup setup{};
  const fxr::TargetBounds frame{0, 319, 0, 239};
  const TriangleResult result = fxr::setup_triangle<S, fxr::DepthD16>(
      t.v[0], t.v[1], t.v[2], fxr::CullMode::kNone, frame, &setup);
  EXPECT_EQ(result, TriangleResult::kDrawn) << describe(t);
  return setup;
}

template <int S>
void check_short_triangles_fit_whatever_their_edges() {
  constexpr int64_t kShort = fxr::scan::short_triangle_rows<S>();
  const int32_t one = 1 << S;
  const int32_t half = one / 2;
  constexpr int32_t g = fxr::Profile<S>::kGuardBandPx;
  const int32_t edge = (g << S) - 1;  // the guard band's last subpixel
  // The tallest: y from just past the centre of the row above its first to just short of
  // the one below its last (the largest |a| for its rows), one edge almost flat and across
  // the whole guard band (the smallest |a| with the largest |b|). At S = 4 that y extent
  // does not fit in the guard band (1024 px in the 32-bit profile): the last vertex stops
  // at its edge, and the triangle has as many rows as the guard band holds.
  const int64_t r0 = S == 8 ? 0 : -(g - 1);
  const int64_t y_first = r0 * one - half + 1;
  const int64_t y_last = std::min<int64_t>((r0 + kShort) * one + half - 1, edge);
  const Tri tallest = make_tri(-edge, y_first, edge, y_first + 1, 0, y_last);
  const fxr::TriangleSetup t = set_up<S>(tallest);
  ASSERT_EQ(t.iy_max - t.iy_min + 1, std::min<int64_t>(kShort, 2 * g - 1)) << describe(tallest);
  EXPECT_TRUE(fxr::scan::fixed_bounds_fit_by_edges<S>(t, t.iy_min, t.iy_max));
  // Random short triangles, with their whole row range walked.
  Rng rng(7 + S);
  int checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int64_t y0 = rng.uniform(-(g << S), (g << S) - 1);
    const int64_t span = rng.uniform(0, kShort * one);
    auto x = [&] { return rng.uniform(-(g << S), (g << S) - 1); };
    auto y = [&] { return std::clamp<int64_t>(y0 + rng.uniform(0, span), -(g << S), edge); };
    const Tri tri = make_tri(x(), y0, x(), y(), x(), y());
    fxr::TriangleSetup s{};
    const fxr::TargetBounds everywhere{-4096, 4096, -4096, 4096};
    const TriangleResult result = fxr::setup_triangle<S, fxr::DepthD16>(
        tri.v[0], tri.v[1], tri.v[2], fxr::CullMode::kNone, everywhere, &s);
    if (result != TriangleResult::kDrawn || s.iy_max - s.iy_min + 1 > kShort) {
      continue;
    }
    ++checked;
    ASSERT_TRUE(fxr::scan::fixed_bounds_fit_by_edges<S>(s, s.iy_min, s.iy_max)) << describe(tri);
  }
  EXPECT_GT(checked, 10000);
}

TEST(FixedColumnBound, ShortTrianglesFitWhateverTheirEdges) {
  // fixed_bounds_fit skips the edge checks for triangles of at most short_triangle_rows rows.
  EXPECT_EQ(fxr::scan::short_triangle_rows<8>(), 255);
  EXPECT_EQ(fxr::scan::short_triangle_rows<4>(), 4095);
  check_short_triangles_fit_whatever_their_edges<8>();
  check_short_triangles_fit_whatever_their_edges<4>();
  // One row more and the edge checks can fail: 256 rows with |a| = 257 * 2^8 - 2.
  constexpr int64_t one = 256;
  const Tri tall =
      make_tri(0, -one / 2 + 1, 10 * one, 256 * one + one / 2 - 1, 0, 256 * one + one / 2 - 1);
  const fxr::TriangleSetup t = set_up<8>(tall);
  ASSERT_EQ(t.iy_max - t.iy_min + 1, 256) << describe(tall);
  EXPECT_FALSE(fxr::scan::fixed_bounds_fit_by_edges<8>(t, t.iy_min, t.iy_max));
}

TEST(FixedColumnBound, RefusesAnEdgeWhoseLineLeavesInt32ColumnsWithinTheTriangle) {
  // (n + 1) |b| <= 2^30 |a| for the triangle's n rows (not only the walked ones).
  fxr::TriangleSetup t{};
  t.edge[0].a = 1;
  t.edge[0].b = 1 << 20;
  t.edge[1].a = -5;
  t.iy_min = 0;
  t.iy_max = 1022;  // (1023 + 1) * 2^20 = 2^30: fits
  EXPECT_TRUE(fxr::scan::fixed_bounds_fit<8>(t, 0, 15));
  t.iy_max = 1023;
  EXPECT_FALSE(fxr::scan::fixed_bounds_fit<8>(t, 0, 15));
  t.edge[0].b = -(1 << 20);  // either sign of b
  EXPECT_FALSE(fxr::scan::fixed_bounds_fit<8>(t, 0, 15));
  EXPECT_FALSE(fxr::scan::fixed_bounds_fit_by_edges<8>(t, 0, 15));
}

TEST(FixedColumnBound, ANearlyFlatEdgeAcrossTheGuardBandDrawsABandExactly) {
  // A band of 16 rows at the bottom of 320 x 240, under a triangle 4087 px tall whose top
  // edge falls one subpixel over 4094 px. The walk's precision check passes for 16 rows
  // (16 d <= 2^32), but the top edge's line crosses the band's rows about 2.4e9 columns
  // away: a Q.32 bound there would wrap. The band is inside the triangle: one hit a pixel.
  constexpr int S = 8;
  const int32_t w = 320;
  const int32_t band_y0 = 224;
  const int32_t band_rows = 16;
  const Tri t = make_tri(sub<S>(-2047), sub<S>(-2047), sub<S>(2047), sub<S>(-2047) + 1, sub<S>(0),
                         sub<S>(2040));
  for (const Tri& o : orders(t)) {
    CountSurface band(w, 240, band_y0, band_rows);
    const fxr::RasterStats stats = draw_all<S>(band, {o});
    EXPECT_EQ(stats.drawn, 1u);
    EXPECT_TRUE(CountsMatch(
        band.plane(0), region(w, band_rows, [](int32_t, int32_t) { return true; }), w, band_rows))
        << describe(o);
  }
}

}  // namespace
}  // namespace fxr_test
