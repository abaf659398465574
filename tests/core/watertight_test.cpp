// Watertightness (contract rule 3: triangles sharing an edge cover each of its pixels exactly
// once): meshes that tile a rectangle exactly — jittered grids with both diagonals, fans of
// thin slivers around an interior point, fans of long slivers from a corner, sliver strips
// and a mesh spanning the whole guard band — each triangle in a random vertex order and
// winding. The hit-counting format must show every pixel whose centre lies in the rectangle
// exactly once (the top-left rule makes its left and top sides inclusive), nothing outside,
// at S = 4 and S = 8.
#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

/// Mirror a mesh inside its own rectangle (the rectangle, hence the expectation, stays).
void mirror(Mesh& m, bool in_x, bool in_y) {
  for (Tri& t : m.tris) {
    for (RasterVertex& v : t.v) {
      v.x = in_x ? static_cast<int32_t>(m.x0 + m.x1 - v.x) : v.x;
      v.y = in_y ? static_cast<int32_t>(m.y0 + m.y1 - v.y) : v.y;
    }
  }
  if (in_x) {
    m.name += " mirrored in x";
  }
  if (in_y) {
    m.name += " mirrored in y";
  }
}

/// Renders the mesh and compares with the rectangle's pixels.
template <int S>
::testing::AssertionResult TilesItsRectangle(const Mesh& m, int32_t w, int32_t h) {
  fxr::RasterStats stats;
  const std::vector<uint8_t> got = render_counts<S>(w, h, m.tris, {}, &stats);
  const ::testing::AssertionResult r = CountsMatch(got, rectangle_counts<S>(m, w, h), w, h);
  if (!r) {
    return ::testing::AssertionFailure()
           << m.name << " of " << m.tris.size() << " triangles over [" << m.x0 << ", " << m.x1
           << ") x [" << m.y0 << ", " << m.y1 << ") subpixels (S = " << S << "): " << r.message();
  }
  if (stats.degenerate != 0 || stats.culled != 0 || stats.outside_guard_band != 0) {
    return ::testing::AssertionFailure()
           << m.name << ": " << stats.degenerate << " degenerate, " << stats.culled << " culled, "
           << stats.outside_guard_band << " outside the guard band";
  }
  return ::testing::AssertionSuccess();
}

/// A random rectangle inside a w x h frame with a margin of at least 3 px; its corners are on
/// random subpixels, sometimes exactly on pixel centres or pixel corners.
template <int S>
void random_rectangle(Rng& rng, int32_t w, int32_t h, int64_t* x0, int64_t* y0, int64_t* x1,
                      int64_t* y1) {
  const int64_t one = int64_t{1} << S;
  auto coord = [&](int64_t lo_px, int64_t hi_px) {
    const int64_t px = rng.uniform(lo_px, hi_px);
    switch (rng.uniform(0, 3)) {
      case 0:
        return px * one;  // pixel corner
      case 1:
        return px * one + one / 2;  // pixel centre
      default:
        return px * one + rng.uniform(0, one - 1);
    }
  };
  *x0 = coord(3, w / 4);
  *y0 = coord(3, h / 4);
  *x1 = coord(w - w / 4, w - 4);
  *y1 = coord(h - h / 4, h - 4);
}

template <class T>
class Watertight : public ::testing::Test {};
TYPED_TEST_SUITE(Watertight, BothSubpixelBits);

TYPED_TEST(Watertight, JitteredGridsWithBothDiagonalsTileTheRectangle) {
  constexpr int S = TypeParam::value;
  const int64_t one = int64_t{1} << S;
  const int32_t w = 160;
  const int32_t h = 120;
  struct Config {
    int nx, ny;
    int64_t jitter;  // subpixels
    const char* what;
  };
  const Config configs[] = {
      {10, 8, 3 * one, "12 px cells, multi-pixel jitter"},
      {30, 22, one + one / 2, "4 px cells, 1.5 px jitter"},
      {70, 50, one / 3, "1.7 px cells, sub-pixel jitter"},
      {110, 80, one / 5, "1 px cells, sub-pixel jitter"},
      {4, 60, one / 2, "long thin cells"},
  };
  Rng rng(201 + S);
  for (const Config& c : configs) {
    for (int trial = 0; trial < 4; ++trial) {
      int64_t x0 = 0;
      int64_t y0 = 0;
      int64_t x1 = 0;
      int64_t y1 = 0;
      random_rectangle<S>(rng, w, h, &x0, &y0, &x1, &y1);
      Mesh m = jittered_grid(rng, x0, y0, x1, y1, c.nx, c.ny, c.jitter);
      mirror(m, rng.coin(), rng.coin());
      ASSERT_TRUE(TilesItsRectangle<S>(m, w, h)) << c.what << ", trial " << trial;
    }
  }
}

TYPED_TEST(Watertight, FansOfThinSliversAroundAnInteriorPointTileTheRectangle) {
  constexpr int S = TypeParam::value;
  const int32_t w = 150;
  const int32_t h = 110;
  Rng rng(211 + S);
  for (const int per_side : {3, 10, 40, 120}) {
    for (int trial = 0; trial < 4; ++trial) {
      int64_t x0 = 0;
      int64_t y0 = 0;
      int64_t x1 = 0;
      int64_t y1 = 0;
      random_rectangle<S>(rng, w, h, &x0, &y0, &x1, &y1);
      const Mesh m = centre_fan(rng, x0, y0, x1, y1, per_side);
      ASSERT_TRUE(TilesItsRectangle<S>(m, w, h)) << per_side << " points per side, trial " << trial;
    }
  }
}

TYPED_TEST(Watertight, FansOfLongSliversFromACornerTileTheRectangle) {
  constexpr int S = TypeParam::value;
  const int32_t w = 150;
  const int32_t h = 110;
  Rng rng(221 + S);
  for (const int per_side : {2, 15, 60, 150}) {
    for (int trial = 0; trial < 4; ++trial) {
      int64_t x0 = 0;
      int64_t y0 = 0;
      int64_t x1 = 0;
      int64_t y1 = 0;
      random_rectangle<S>(rng, w, h, &x0, &y0, &x1, &y1);
      Mesh m = corner_fan(rng, x0, y0, x1, y1, per_side);
      mirror(m, rng.coin(), rng.coin());  // fans from every corner
      ASSERT_TRUE(TilesItsRectangle<S>(m, w, h)) << per_side << " points per side, trial " << trial;
    }
  }
}

TYPED_TEST(Watertight, SliverStripsTileTheRectangle) {
  constexpr int S = TypeParam::value;
  const int64_t one = int64_t{1} << S;
  const int32_t w = 200;
  const int32_t h = 200;
  Rng rng(231 + S);
  for (int trial = 0; trial < 6; ++trial) {
    // Tall and narrow (long, nearly vertical slivers) and wide and flat (nearly horizontal).
    const int64_t x0 = 5 * one + rng.uniform(0, one);
    const int64_t y0 = 4 * one + rng.uniform(0, one);
    const int64_t narrow = rng.uniform(one / 2, 6 * one);
    const int64_t length = rng.uniform(150 * one, 190 * one);
    const int per_side = static_cast<int>(rng.uniform(2, 80));
    const Mesh tall = strip(rng, x0, y0, x0 + narrow, y0 + length, per_side, false);
    ASSERT_TRUE(TilesItsRectangle<S>(tall, w, h)) << "trial " << trial;
    const Mesh flat = strip(rng, x0, y0, x0 + length, y0 + narrow, per_side, true);
    ASSERT_TRUE(TilesItsRectangle<S>(flat, w, h)) << "trial " << trial;
    int64_t rx0 = 0;
    int64_t ry0 = 0;
    int64_t rx1 = 0;
    int64_t ry1 = 0;
    random_rectangle<S>(rng, w, h, &rx0, &ry0, &rx1, &ry1);
    Mesh square = strip(rng, rx0, ry0, rx1, ry1, per_side, rng.coin());
    mirror(square, rng.coin(), rng.coin());
    ASSERT_TRUE(TilesItsRectangle<S>(square, w, h)) << "trial " << trial;
  }
}

TYPED_TEST(Watertight, MeshesSpanningTheWholeGuardBandTileTheFrame) {
  constexpr int S = TypeParam::value;
  const int64_t one = int64_t{1} << S;
  // The rectangle is the guard band itself, [-2048, 2048 - 1/2^S] px: every pixel of the
  // largest frame is inside, once. The edges are as long as the core allows.
  const int64_t lo = kGuardMin<S>;
  const int64_t hi = kGuardMax<S>;
  Rng rng(241 + S);
  const int32_t side = kFrameSide<S>;
  Mesh grid = jittered_grid(rng, lo, lo, hi, hi, 7, 5, 150 * one);
  ASSERT_TRUE(TilesItsRectangle<S>(grid, side, side));
  Mesh fan = centre_fan(rng, lo, lo, hi, hi, 25);
  ASSERT_TRUE(TilesItsRectangle<S>(fan, side / 2, side / 2));
  Mesh corner = corner_fan(rng, lo, lo, hi, hi, 40);
  mirror(corner, true, true);  // from the far corner (+2048, +2048): slivers across the frame
  ASSERT_TRUE(TilesItsRectangle<S>(corner, side / 2, side / 2));
}

}  // namespace
}  // namespace fxr_test
