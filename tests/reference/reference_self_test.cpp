// The reference on its own, against hand-derived values: snapping ties, the top-left rule,
// shared edges covered once, exact attribute rounding, the vertex stage's matrices and
// lighting, and the output formats. None of this uses the core.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "corpus.hpp"
#include "fxr/reference/formats.hpp"
#include "fxr/reference/pipeline.hpp"
#include "fxr/reference/raster.hpp"

namespace {

using fxr::CullMode;
using fxr::ShadeModel;
using fxr::reference::Fragment;
using fxr::reference::Outcome;
using fxr::reference::rasterize_triangle;
using fxr::reference::SnappedTriangle;
using fxr::reference::SnappedVertex;

SnappedVertex px(double x, double y, double z = 0.5, double c = 100) {
  return SnappedVertex{static_cast<int64_t>(std::llround(x * 256)),
                       static_cast<int64_t>(std::llround(y * 256)),
                       z,
                       c,
                       c,
                       c};
}

std::vector<Fragment> raster(const SnappedTriangle& t, int32_t w = 16, int32_t h = 16) {
  std::vector<Fragment> f;
  rasterize_triangle(t, 8, w, h, CullMode::kNone, ShadeModel::kGouraud, &f);
  return f;
}

TEST(ReferenceSnap, RoundsHalfToEven) {
  // 1/512 px is half a subpixel at S = 8.
  EXPECT_EQ(fxr::reference::snap_coordinate(0.5 / 256, 8), 0);
  EXPECT_EQ(fxr::reference::snap_coordinate(1.5 / 256, 8), 2);
  EXPECT_EQ(fxr::reference::snap_coordinate(2.5 / 256, 8), 2);
  EXPECT_EQ(fxr::reference::snap_coordinate(-0.5 / 256, 8), 0);
  EXPECT_EQ(fxr::reference::snap_coordinate(-1.5 / 256, 8), -2);
  EXPECT_EQ(fxr::reference::snap_coordinate(2.5 / 16, 4), 2);
  EXPECT_EQ(fxr::reference::snap_coordinate(3.5 / 16, 4), 4);
  EXPECT_EQ(fxr::reference::snap_coordinate(10.0, 4), 160);
  EXPECT_EQ(fxr::reference::snap_coordinate(std::nan(""), 8), 0);
}

TEST(ReferenceRaster, RightTriangleCoversTheCentresStrictlyInside) {
  // (0,0) (4,0) (0,4): centres with (i + 1/2) + (j + 1/2) < 4, i.e. i + j < 3; the centres
  // on the hypotenuse (i + j = 3) lie on a right edge and are not covered.
  const auto f = raster({px(0, 0), px(4, 0), px(0, 4)});
  EXPECT_EQ(f.size(), 6u);
  for (const Fragment& fr : f) {
    EXPECT_LT(fr.x + fr.y, 3);
  }
  // The mirror image (1,0)-(5,0)-(5,4) keeps its hypotenuse on its left: the centres on it
  // (x - 1 = 4 - y... i.e. i - j = 1) are covered.
  const auto g = raster({px(1, 0), px(5, 0), px(5, 4)});
  EXPECT_EQ(g.size(), 10u);
}

TEST(ReferenceRaster, TopLeftRuleOnAxisAlignedEdges) {
  // Square [1,3] x [1,3] px split in two: centres (1.5, 1.5) .. (2.5, 2.5) are strictly
  // inside; a square with edges through centres, [0.5, 2.5]^2, owns its top and left rows.
  const SnappedTriangle a{px(0.5, 0.5), px(2.5, 0.5), px(2.5, 2.5)};
  const SnappedTriangle b{px(0.5, 0.5), px(2.5, 2.5), px(0.5, 2.5)};
  std::vector<int> count(16 * 16, 0);
  for (const auto& t : {a, b}) {
    for (const Fragment& fr : raster(t)) {
      ++count[static_cast<size_t>(fr.y * 16 + fr.x)];
    }
  }
  // Covered: columns 0, 1 (the centre column x = 2.5 is a right edge) and rows 0, 1.
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const int expect = (x <= 1 && y <= 1) ? 1 : 0;
      EXPECT_EQ(count[static_cast<size_t>(y * 16 + x)], expect) << x << "," << y;
    }
  }
}

TEST(ReferenceRaster, WindingDoesNotChangeCoverageAndCullingFollowsIt) {
  const SnappedTriangle cw{px(1.2, 1.1), px(9.7, 3.3), px(4.1, 8.9)};
  const SnappedTriangle ccw{cw[0], cw[2], cw[1]};
  EXPECT_GT(fxr::reference::twice_area(cw), 0);
  const auto f1 = raster(cw);
  const auto f2 = raster(ccw);
  ASSERT_EQ(f1.size(), f2.size());
  for (size_t i = 0; i < f1.size(); ++i) {
    EXPECT_EQ(f1[i].x, f2[i].x);
    EXPECT_EQ(f1[i].y, f2[i].y);
  }
  std::vector<Fragment> f;
  EXPECT_EQ(rasterize_triangle(cw, 8, 16, 16, CullMode::kCw, ShadeModel::kGouraud, &f),
            Outcome::kCulled);
  EXPECT_EQ(rasterize_triangle(ccw, 8, 16, 16, CullMode::kCw, ShadeModel::kGouraud, &f),
            Outcome::kDrawn);
  EXPECT_EQ(rasterize_triangle(ccw, 8, 16, 16, CullMode::kCcw, ShadeModel::kGouraud, &f),
            Outcome::kCulled);
  const SnappedTriangle line{px(1, 1), px(3, 3), px(7, 7)};
  EXPECT_EQ(rasterize_triangle(line, 8, 16, 16, CullMode::kNone, ShadeModel::kGouraud, &f),
            Outcome::kDegenerate);
  EXPECT_TRUE(f.empty());
}

TEST(ReferenceRaster, GuardBandLimits) {
  std::vector<Fragment> f;
  SnappedTriangle t{px(-2048, -2048), px(2047, 0), px(0, 2047)};
  t[1].x = (2048 << 8) - 1;
  EXPECT_EQ(rasterize_triangle(t, 8, 16, 16, CullMode::kNone, ShadeModel::kGouraud, &f),
            Outcome::kDrawn);
  EXPECT_EQ(f.size(), 256u);
  t[1].x = 2048 << 8;
  EXPECT_EQ(rasterize_triangle(t, 8, 16, 16, CullMode::kNone, ShadeModel::kGouraud, &f),
            Outcome::kOutsideGuardBand);
  t[1].x = 0;
  t[0].y = -(2048 << 8) - 1;
  EXPECT_EQ(rasterize_triangle(t, 8, 16, 16, CullMode::kNone, ShadeModel::kGouraud, &f),
            Outcome::kOutsideGuardBand);
}

TEST(ReferenceRaster, SharedEdgesCoverEveryPixelExactlyOnce) {
  // A jittered mesh over the whole frame and past it, both diagonals: every pixel once.
  fxr_test::Rng rng(99);
  const int32_t w = 64;
  const int32_t h = 48;
  const int n = 8;
  for (int s = 4; s <= 8; ++s) {
    std::vector<SnappedVertex> grid;
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        const bool border = i == 0 || j == 0 || i == n || j == n;
        const double x = -2.0 + i * (w + 4.0) / n +
                         (border ? 0 : static_cast<double>(rng.range(-300, 300)) / 100);
        const double y = -2.0 + j * (h + 4.0) / n +
                         (border ? 0 : static_cast<double>(rng.range(-200, 200)) / 100);
        grid.push_back(SnappedVertex{fxr::reference::snap_coordinate(x, s),
                                     fxr::reference::snap_coordinate(y, s), 0.5, 0, 0, 0});
      }
    }
    auto at = [&](int i, int j) { return grid[static_cast<size_t>(j * (n + 1) + i)]; };
    std::vector<int> count(static_cast<size_t>(w * h), 0);
    std::vector<Fragment> f;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        SnappedTriangle t1{at(i, j), at(i + 1, j), at(i + 1, j + 1)};
        SnappedTriangle t2{at(i, j), at(i + 1, j + 1), at(i, j + 1)};
        if ((i + j) % 2 != 0) {
          t1 = {at(i, j), at(i + 1, j), at(i, j + 1)};
          t2 = {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
        }
        for (const auto& t : {t1, t2}) {
          rasterize_triangle(t, s, w, h, CullMode::kNone, ShadeModel::kGouraud, &f);
          for (const Fragment& fr : f) {
            ++count[static_cast<size_t>(fr.y * w + fr.x)];
          }
        }
      }
    }
    for (size_t p = 0; p < count.size(); ++p) {
      ASSERT_EQ(count[p], 1) << "S " << s << " pixel " << p % w << "," << p / w;
    }
  }
}

TEST(ReferenceRaster, AttributesAreExactAndRoundHalfUp) {
  // Constant colour 127.5 everywhere: exactly 127.5 at every centre, rounds to 128.
  std::vector<Fragment> f;
  SnappedTriangle t{px(0, 0, 0.25, 127.5), px(8, 0, 0.25, 127.5), px(0, 8, 0.25, 127.5)};
  rasterize_triangle(t, 8, 16, 16, CullMode::kNone, ShadeModel::kGouraud, &f);
  ASSERT_FALSE(f.empty());
  for (const Fragment& fr : f) {
    EXPECT_EQ(fr.rgb[0], 128);
    EXPECT_EQ(fr.colour[0], 127.5);
    // 0.25 * 65535 = 16383.75 -> 16384.
    EXPECT_EQ(fr.depth, 16384);
  }
  // A ramp in x: colour = 10 * x_centre over [0, 16) px: pixel i -> 10 i + 5.
  t = {px(0, 0, 0, 0), px(16, 0, 1, 160), px(0, 16, 0, 0)};
  t[2].r = t[2].g = t[2].b = 0;
  rasterize_triangle(t, 8, 16, 16, CullMode::kNone, ShadeModel::kGouraud, &f);
  for (const Fragment& fr : f) {
    EXPECT_DOUBLE_EQ(fr.colour[0], 10.0 * fr.x + 5) << fr.x << "," << fr.y;
    EXPECT_EQ(fr.rgb[0], 10 * fr.x + 5);
    // z = (x + 1/2) / 16: D16 = round(65535 (2 i + 1) / 32).
    const int64_t num = 65535LL * (2 * fr.x + 1);
    EXPECT_EQ(fr.depth, (2 * num + 32) / 64) << fr.x;
  }
  // Out-of-range values clamp after interpolation.
  t = {px(0, 0, -0.5, -40), px(16, 0, 1.5, 300), px(0, 16, -0.5, -40)};
  rasterize_triangle(t, 8, 16, 16, CullMode::kNone, ShadeModel::kGouraud, &f);
  for (const Fragment& fr : f) {
    const double exact = -40 + 340.0 * (fr.x + 0.5) / 16;
    EXPECT_EQ(fr.rgb[0], exact < 0 ? 0 : exact > 255 ? 255 : std::floor(exact + 0.5));
  }
}

TEST(ReferenceRaster, HugeAndNanAttributesAreClampedNotUndefined) {
  std::vector<Fragment> f;
  SnappedTriangle t{px(0, 0, 1e12, 1e300), px(16, 0, -1e12, -1e300), px(0, 16, std::nan(""), 0)};
  t[2].r = std::nan("");
  rasterize_triangle(t, 8, 16, 16, CullMode::kNone, ShadeModel::kGouraud, &f);
  ASSERT_EQ(f.size(), 120u);  // i + j < 15: the centres on the hypotenuse (a right edge) are out
  for (const Fragment& fr : f) {
    EXPECT_LE(fr.depth, 65535);
    EXPECT_LE(fr.rgb[0], 255);
  }
  // Near vertex 0 the clamped +32768 dominates: saturated outputs.
  EXPECT_EQ(f[0].depth, 65535);
  EXPECT_EQ(f[0].rgb[1], 255);
}

TEST(ReferenceRaster, FlatShadingTakesTheFirstVertex) {
  std::vector<Fragment> f;
  SnappedTriangle t{px(0, 0, 0.5, 10.5), px(8, 0, 0.5, 200), px(0, 8, 0.5, 50)};
  rasterize_triangle(t, 8, 16, 16, CullMode::kNone, ShadeModel::kFlat, &f);
  ASSERT_FALSE(f.empty());
  for (const Fragment& fr : f) {
    EXPECT_EQ(fr.rgb[1], 11);
  }
}

TEST(ReferenceRaster, DepthTestAndAmbiguity) {
  // Two overlapping squares: the nearer wins whatever the order; equal-ish depth flags.
  const auto quad = [](double z, double c) {
    return std::vector<SnappedTriangle>{{px(0, 0, z, c), px(4, 0, z, c), px(4, 4, z, c)},
                                        {px(0, 0, z, c), px(4, 4, z, c), px(0, 4, z, c)}};
  };
  std::vector<SnappedTriangle> list = quad(0.5, 200);
  for (const auto& t : quad(0.25, 50)) {
    list.push_back(t);
  }
  auto frame = fxr::reference::render_snapped(list, 4, 4, fxr::reference::RasterOptions{});
  EXPECT_EQ(frame.image.rgb[0], 50);
  EXPECT_EQ(frame.counts.written, 32u);
  EXPECT_EQ(frame.depth_ambiguous[0], 0);
  list = quad(0.5, 200);
  for (const auto& t : quad(0.5 + 1.0 / 65535, 50)) {  // one LSB behind: ambiguous
    list.push_back(t);
  }
  frame = fxr::reference::render_snapped(list, 4, 4, fxr::reference::RasterOptions{});
  EXPECT_EQ(frame.image.rgb[0], 200);
  EXPECT_EQ(frame.depth_ambiguous[0], 1);
}

TEST(ReferenceRaster, PointQueriesAgreeWithTheRasterizer) {
  // covers_pixel and interpolate_at_pixel at every centre of a 24 x 20 frame: covered exactly
  // where rasterize_triangle gives a fragment, with the fragment's barycentric weights.
  const SnappedTriangle tris[] = {
      {px(0, 0), px(8, 0), px(0, 8)},                    // axis-aligned edges through no centre
      {px(0.5, 0.5), px(10.5, 0.5), px(0.5, 10.5)},      // edges through centres: top-left rule
      {px(3.25, 17.5), px(20.75, 2.5), px(12.5, 19.5)},  // counter-clockwise
      {px(1, 1), px(5, 5), px(9, 9)},                    // zero area
  };
  const double values[3] = {10.0, -3.0, 200.0};
  int64_t covered = 0;
  for (const SnappedTriangle& t : tris) {
    const std::vector<Fragment> f = raster(t, 24, 20);
    std::vector<int> hit(24 * 20, -1);
    for (size_t i = 0; i < f.size(); ++i) {
      hit[static_cast<size_t>(f[i].y * 24 + f[i].x)] = static_cast<int>(i);
    }
    for (int32_t y = 0; y < 20; ++y) {
      for (int32_t x = 0; x < 24; ++x) {
        const int at = hit[static_cast<size_t>(y * 24 + x)];
        ASSERT_EQ(fxr::reference::covers_pixel(t, 8, x, y), at >= 0) << x << "," << y;
        if (at < 0) {
          continue;
        }
        ++covered;
        const Fragment& fr = f[static_cast<size_t>(at)];
        const double expected =
            values[0] * fr.weight[0] + values[1] * fr.weight[1] + values[2] * fr.weight[2];
        EXPECT_NEAR(fxr::reference::interpolate_at_pixel(t, 8, x, y, values), expected, 1e-9)
            << x << "," << y;
      }
    }
  }
  EXPECT_GT(covered, 150);
  // The samples themselves: exact edge values, zero area covers nothing.
  const fxr::reference::PointSample p = fxr::reference::sample_point(tris[0], 128, 128);
  EXPECT_TRUE(p.covered);
  EXPECT_EQ(p.area, 2048 * 2048);
  EXPECT_EQ(p.edge[0] + p.edge[1] + p.edge[2], p.area);
  EXPECT_FALSE(fxr::reference::sample_point(tris[3], 5 * 256, 5 * 256).covered);
}

TEST(ReferenceTriangleList, FxrRasterSemantics) {
  // Black background, depth cleared to 1.0, LESS, no culling.
  std::vector<fxr::reference::ScreenTriangle> list;
  list.push_back({fxr::reference::ScreenVertex{0, 0, 0.5, 255, 0, 0},
                  fxr::reference::ScreenVertex{0, 8, 0.5, 255, 0, 0},
                  fxr::reference::ScreenVertex{8, 0, 0.5, 255, 0, 0}});  // CCW on screen
  const auto frame = fxr::reference::render_triangle_list(list, 8, 8);
  EXPECT_EQ(frame.counts.drawn, 1u);
  EXPECT_EQ(frame.image.rgb[0], 255);
  EXPECT_EQ(frame.depth[0], 32768);  // round(0.5 * 65535) = round(32767.5), ties up
  EXPECT_EQ(frame.image.rgb[3 * 63], 0);
  EXPECT_EQ(frame.depth[63], 65535);
}

TEST(ReferenceFormats, BayerMatrixIsTheClassicRecursiveOne) {
  // B_2 = [0 2; 3 1] scaled recursively: B_2n = [4B, 4B+2; 4B+3, 4B+1].
  uint32_t m[8][8];
  m[0][0] = 0;
  for (int size = 1; size < 8; size *= 2) {
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        const uint32_t b = 4 * m[y][x];
        m[y][x] = b;
        m[y][x + size] = b + 2;
        m[y + size][x] = b + 3;
        m[y + size][x + size] = b + 1;
      }
    }
  }
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      EXPECT_EQ(fxr::reference::bayer_index(x, y), m[y][x]) << x << "," << y;
      EXPECT_EQ(fxr::reference::bayer_index(x + 8, y + 16), m[y][x]);
      EXPECT_EQ(fxr::reference::dither_threshold(x, y), 4 * m[y][x] + 2);
    }
  }
}

TEST(ReferenceFormats, HandValues) {
  using fxr::reference::OutputFormat;
  fxr::reference::RgbImage img = fxr::reference::RgbImage::make(3, 1);
  const uint8_t px3[9] = {255, 128, 0, 10, 20, 30, 1, 2, 1};
  img.rgb.assign(px3, px3 + 9);
  // RGB565 of (255, 128, 0): r 31, g round(128 * 63 / 255) = 32, b 0: 0xFC00.
  const auto be = fxr::reference::encode(img, OutputFormat::kRgb565BigEndian, false);
  EXPECT_EQ(be[0], 0xFC);
  EXPECT_EQ(be[1], 0x00);
  // Gray8: (255 + 256 + 0) / 4 = 127.75 -> 128; (10 + 40 + 30) / 4 = 20; (1 + 4 + 1) / 4 =
  // 1.5 -> 2 (half away from zero).
  const auto g8 = fxr::reference::encode(img, OutputFormat::kGray8, false);
  EXPECT_EQ(g8, (std::vector<uint8_t>{128, 20, 2}));
  // Gray4: 128 * 15 / 255 = 7.53 -> 8, 20 -> 1.18 -> 1, 2 -> 0; odd width: last low nibble 0.
  const auto g4 = fxr::reference::encode(img, OutputFormat::kGray4, false);
  EXPECT_EQ(g4, (std::vector<uint8_t>{0x81, 0x00}));
  // YCgCo of (255, 128, 0): Cg = round(-63.75 + 64) + 128 = 128, Co = round(127.5) + 128 = 256
  // -> clipped 255.
  const auto yc = fxr::reference::encode(img, OutputFormat::kYcgco444, false);
  EXPECT_EQ(yc[0], 128);
  EXPECT_EQ(yc[3], 128);
  EXPECT_EQ(yc[6], 255);
  // (10, 20, 30): Cg = round(-2.5 + 10 - 7.5) = 0 -> 128, Co = round(-10) + 128 = 118.
  EXPECT_EQ(yc[4], 128);
  EXPECT_EQ(yc[7], 118);
  // Dithered quantization at (0, 0): threshold 2, floor((c * max + 2) / 255).
  EXPECT_EQ(fxr::reference::quantize(8, 5, true, 0, 0), (8u * 31 + 2) / 255);
  EXPECT_EQ(fxr::reference::quantize(9, 5, true, 7, 7), (9u * 31 + 4 * 21 + 2) / 255);
  // Decoding RGB888 and grey round-trips.
  const auto back = fxr::reference::decode(
      fxr::reference::encode(img, OutputFormat::kXrgb8888, false), 3, 1, OutputFormat::kXrgb8888);
  EXPECT_EQ(back.rgb, img.rgb);
}

TEST(ReferenceVertexStage, MatricesAndLighting) {
  using fxr::reference::Mat4d;
  const Mat4d v = fxr::reference::look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
  EXPECT_DOUBLE_EQ(v[2][3], -3);
  EXPECT_DOUBLE_EQ(v[0][0], 1);
  const Mat4d p = fxr::reference::perspective(90, 2, 1, 3);
  EXPECT_NEAR(p[1][1], 1, 1e-15);
  EXPECT_NEAR(p[0][0], 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(p[2][2], -2);
  EXPECT_DOUBLE_EQ(p[2][3], -3);
  const Mat4d r = fxr::reference::rotation('z', 90);
  EXPECT_NEAR(r[1][0], 1, 1e-15);  // x axis to y
  // A one-vertex "scene": a point straight ahead, lit head-on by a white directional light
  // with k_d = 0.5, k_a = 0.1, I_a = 1, no specular: 0.6 * 255 = 153.
  fxr::scene::Scene s;
  s.width = 100;
  s.height = 50;
  fxr::scene::LightDesc l;
  l.direction = {0, 0, 1};
  s.lights.push_back(l);
  fxr::scene::ObjectDesc o;
  o.mesh.positions = {{0, 0, 0}, {0.5, 0.25, 0}};
  o.mesh.normals = {{0, 0, 1}, {0, 0, 1}};
  o.mesh.indices = {0, 1, 0};
  o.material.diffuse = {0.5, 0.5, 0.5};
  o.material.ambient = {0.1, 0.1, 0.1};
  s.objects.push_back(o);
  const auto stage = fxr::reference::run_vertex_stage(s, 0);
  const auto& sv = stage.objects[0].vertices;
  EXPECT_NEAR(sv[0].colour[0], 153, 1e-9);
  EXPECT_NEAR(sv[0].screen_x, 50, 1e-9);
  EXPECT_NEAR(sv[0].screen_y, 25, 1e-9);
  // (0.5, 0.25, 0) at distance 3 with fovy 60: y_ndc = 0.25 * cot(30) / 3.
  const double f = 1 / std::tan(3.14159265358979323846 / 6);
  EXPECT_NEAR(sv[1].screen_x, (0.5 * f / 2 / 3 + 1) * 50, 1e-9);
  EXPECT_NEAR(sv[1].screen_y, (1 - 0.25 * f / 3) * 25, 1e-9);
  // z_w for z_view = -3 with near 0.1, far 10.
  const double n = 0.1;
  const double fa = 10;
  const double zc = (fa + n) / (n - fa) * -3 + 2 * fa * n / (n - fa);
  EXPECT_NEAR(sv[0].window_z, (zc / 3 + 1) / 2, 1e-12);
}

}  // namespace
