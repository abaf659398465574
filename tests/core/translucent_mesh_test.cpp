// Translucent meshes (fxr/translucent_mesh.hpp, contract rule 15): the back-to-front order
// (key, then index) whatever the sort meets; layers blended far to near whatever the mesh's
// order; depth tested against opaque surfaces and never written; bands equal to the whole
// frame. In both profiles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "fxr/blend.hpp"
#include "fxr/mesh_pipeline.hpp"
#include "fxr/render_target.hpp"
#include "fxr/scene/fixed_scene.hpp"
#include "fxr/translucent_mesh.hpp"
#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

using fxr::BlendMode;
using fxr::DepthOrderEntry;
using fxr::MeshDraw;
using fxr::MeshView;
using fxr::ShadedVertex;

constexpr int32_t kWidth = 48;
constexpr int32_t kHeight = 40;
const fxr::Rgb8 kBackground{10, 200, 30};

/// Unit quads (two triangles each, front faces towards the eye) at view-space depths z, each
/// of one colour, in the order given; x in [x0, x0 + 1] scaled by `size`.
struct Layers : fxr::scene::FixedMesh {
  void add_quad(double z, double x0, double size, fxr::Rgb8 colour) {
    const auto base = static_cast<uint16_t>(positions.size());
    const auto q16 = [](double v) { return static_cast<int32_t>(v * fxr::kOneQ16); };
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}) {
      positions.push_back(fxr::Vec3{q16((x0 + x) * size), q16((y - 0.5) * size), q16(z)});
      normals.push_back(fxr::Unit3{0, 0, fxr::kOneQ30});
      colours.insert(colours.end(), {colour.r, colour.g, colour.b});
    }
    for (const int k : {0, 1, 2, 0, 2, 3}) {
      indices.push_back(static_cast<uint16_t>(base + k));
    }
  }
};

MeshDraw unlit_draw() {
  MeshDraw d;
  d.projection = fxr::mat4_perspective(fxr::Angle{0x2AAAAAAAu}, kWidth, kHeight,
                                       fxr::Q16_16::from_raw(6554), fxr::Q16_16::from_int(10));
  return d;
}

struct Frame {
  std::vector<uint8_t> rgb;
  std::vector<uint16_t> depth;
  fxr::RasterStats stats;
};

/// The opaque mesh (if any) drawn, then the translucent one back to front, whole (band_rows 0)
/// or in bands of band_rows, from one vertex stage and one sort.
template <int S>
Frame render(const Layers* opaque, const Layers& translucent,
             const fxr::TranslucentSurface& surface, int32_t band_rows = 0) {
  const fxr::Viewport vp = fxr::make_viewport(kWidth, kHeight);
  const MeshDraw draw = unlit_draw();
  std::vector<ShadedVertex> opaque_shaded(opaque == nullptr ? 0 : opaque->positions.size());
  if (opaque != nullptr) {
    fxr::place_vertices<S>(opaque->view(), draw, vp, opaque_shaded.data());
  }
  const MeshView mesh = translucent.view();
  std::vector<ShadedVertex> shaded(mesh.vertex_count);
  fxr::place_vertices<S>(mesh, draw, vp, shaded.data());
  std::vector<DepthOrderEntry> order(mesh.triangle_count);
  const uint32_t count = fxr::order_back_to_front(mesh, shaded.data(), order.data());
  const int32_t rows = band_rows == 0 ? kHeight : band_rows;
  Frame f;
  for (int32_t y0 = 0; y0 < kHeight; y0 += rows) {
    Surface<fxr::FormatRgb888, fxr::DepthD16> band(kWidth, kHeight, y0,
                                                   std::min(rows, kHeight - y0));
    fxr::clear_target(band.target(), kBackground);
    if (opaque != nullptr) {
      fxr::draw_shaded_mesh<S>(band.target(), fxr::RasterState{}, opaque->view(), draw, vp,
                               opaque_shaded.data(), &f.stats);
    }
    fxr::draw_translucent_mesh<S>(band.target(), fxr::RasterState{}, mesh, draw, vp, shaded.data(),
                                  order.data(), count, surface, &f.stats);
    f.rgb.insert(f.rgb.end(), band.plane(0).begin(), band.plane(0).end());
    f.depth.insert(f.depth.end(), band.depth().begin(), band.depth().end());
  }
  return f;
}

/// The pixel at (x, y) of the frame.
fxr::Rgb8 pixel(const Frame& f, int32_t x, int32_t y) {
  const size_t i = 3 * (static_cast<size_t>(y) * kWidth + x);
  return fxr::Rgb8{f.rgb[i], f.rgb[i + 1], f.rgb[i + 2]};
}

/// `colours` blended over `d` in the order given, channel by channel (fxr/blend.hpp).
fxr::Rgb8 blended_over(fxr::Rgb8 d, const std::vector<fxr::Rgb8>& colours, BlendMode mode,
                       uint32_t alpha) {
  for (const fxr::Rgb8& s : colours) {
    d = fxr::Rgb8{static_cast<uint8_t>(fxr::blend_channel(mode, alpha, s.r, d.r)),
                  static_cast<uint8_t>(fxr::blend_channel(mode, alpha, s.g, d.g)),
                  static_cast<uint8_t>(fxr::blend_channel(mode, alpha, s.b, d.b))};
  }
  return d;
}

::testing::AssertionResult SamePixel(fxr::Rgb8 got, fxr::Rgb8 want) {
  if (got.r == want.r && got.g == want.g && got.b == want.b) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "got (" << int{got.r} << ", " << int{got.g} << ", " << int{got.b} << "), want ("
         << int{want.r} << ", " << int{want.g} << ", " << int{want.b} << ")";
}

const fxr::Rgb8 kRed{220, 20, 20};
const fxr::Rgb8 kWhite{240, 240, 240};
const fxr::Rgb8 kBlue{20, 40, 230};

/// Three overlapping layers, listed in `order` (indices into near, middle, far).
Layers three_layers(const std::vector<int>& order) {
  const double z[3] = {-2.0, -3.0, -4.0};
  const fxr::Rgb8 colour[3] = {kRed, kWhite, kBlue};
  Layers m;
  for (const int k : order) {
    m.add_quad(z[k], -0.5, 1.2 - 0.1 * k, colour[k]);
  }
  return m;
}

TEST(TranslucentOrder, IsKeyThenIndexWithDroppedTrianglesLeftOut) {
  Rng rng(71);
  for (int round = 0; round < 200; ++round) {
    const uint32_t n = static_cast<uint32_t>(rng.uniform(0, 90));
    std::vector<ShadedVertex> shaded(3 * n + 1);
    std::vector<uint16_t> indices;
    std::vector<DepthOrderEntry> want;
    for (uint32_t t = 0; t < n; ++t) {
      int64_t key = 0;
      for (uint32_t k = 0; k < 3; ++k) {
        ShadedVertex& v = shaded[3 * t + k];
        // Few distinct depths, so equal keys are common; the extremes test the int64 sum.
        const int64_t pick = rng.uniform(0, 5);
        v.clip.view.z = pick == 0 ? INT32_MIN : pick == 1 ? INT32_MAX : static_cast<int32_t>(pick);
        v.outcode = 0;
        key += v.clip.view.z;
        indices.push_back(static_cast<uint16_t>(3 * t + k));
      }
      const int64_t drop = rng.uniform(0, 9);
      if (drop == 0) {
        indices.back() = static_cast<uint16_t>(shaded.size());  // out of range
      } else if (drop == 1) {
        for (uint32_t k = 0; k < 3; ++k) {
          shaded[3 * t + k].outcode = fxr::kClipNear;  // all three beyond the near plane
        }
      } else {
        want.push_back(DepthOrderEntry{key, t});
      }
    }
    std::stable_sort(
        want.begin(), want.end(),
        [](const DepthOrderEntry& a, const DepthOrderEntry& b) { return a.key < b.key; });
    const MeshView mesh{nullptr,        nullptr, static_cast<uint32_t>(shaded.size()),
                        indices.data(), n,       nullptr};
    std::vector<DepthOrderEntry> got(n);
    const uint32_t count = fxr::order_back_to_front(mesh, shaded.data(), got.data());
    ASSERT_EQ(count, want.size()) << "round " << round;
    for (uint32_t i = 0; i < count; ++i) {
      ASSERT_EQ(got[i].key, want[i].key) << "round " << round << ", entry " << i;
      ASSERT_EQ(got[i].triangle, want[i].triangle) << "round " << round << ", entry " << i;
    }
  }
}

template <class P>
class TranslucentMesh : public ::testing::Test {};
using Profiles = ::testing::Types<SubpixelBits<8>, SubpixelBits<4>>;
TYPED_TEST_SUITE(TranslucentMesh, Profiles);

TYPED_TEST(TranslucentMesh, LayersBlendFarToNearWhateverTheMeshOrder) {
  constexpr int S = TypeParam::value;
  for (const BlendMode mode : {BlendMode::kAlpha, BlendMode::kAdd, BlendMode::kMultiply}) {
    const fxr::TranslucentSurface surface{fxr::BlendState{mode, 0}, 100};
    const Frame near_first = render<S>(nullptr, three_layers({0, 1, 2}), surface);
    const fxr::Rgb8 want = blended_over(kBackground, {kBlue, kWhite, kRed}, mode, surface.alpha);
    EXPECT_TRUE(SamePixel(pixel(near_first, kWidth / 2, kHeight / 2), want))
        << "blend mode " << static_cast<int>(mode);
    for (const std::vector<int>& order : {std::vector<int>{2, 1, 0}, std::vector<int>{1, 2, 0}}) {
      const Frame other = render<S>(nullptr, three_layers(order), surface);
      EXPECT_EQ(other.rgb, near_first.rgb) << "blend mode " << static_cast<int>(mode);
    }
    // Never a depth write: the depth buffer stays cleared.
    EXPECT_EQ(std::count(near_first.depth.begin(), near_first.depth.end(), fxr::DepthD16::kMax),
              static_cast<std::ptrdiff_t>(near_first.depth.size()));
  }
}

TYPED_TEST(TranslucentMesh, OpaqueSurfacesHideTheLayersBehindThem) {
  constexpr int S = TypeParam::value;
  // An opaque wall between the near layer and the two far ones, over the left half.
  Layers wall;
  wall.add_quad(-2.5, -1.0, 3.0, fxr::Rgb8{90, 90, 90});
  const fxr::TranslucentSurface surface{fxr::BlendState{BlendMode::kAlpha, 0}, 160};
  const Layers layers = three_layers({1, 0, 2});
  const Frame f = render<S>(&wall, layers, surface);
  const Frame wall_only = render<S>(&wall, Layers{}, surface);
  // Left of centre: the wall, then only the near layer over it.
  EXPECT_TRUE(SamePixel(pixel(f, kWidth / 2 - 3, kHeight / 2),
                        blended_over(fxr::Rgb8{90, 90, 90}, {kRed}, BlendMode::kAlpha, 160)));
  // Right of centre: the background and all three layers.
  EXPECT_TRUE(SamePixel(pixel(f, kWidth / 2 + 3, kHeight / 2),
                        blended_over(kBackground, {kBlue, kWhite, kRed}, BlendMode::kAlpha, 160)));
  EXPECT_EQ(f.depth, wall_only.depth) << "translucent triangles wrote depth";
}

TYPED_TEST(TranslucentMesh, BandsGiveTheWholeFrame) {
  constexpr int S = TypeParam::value;
  Layers wall;
  wall.add_quad(-3.5, -2.0, 1.3, fxr::Rgb8{90, 120, 90});
  const Layers layers = three_layers({2, 0, 1});
  const fxr::TranslucentSurface surface{fxr::BlendState{BlendMode::kAlpha, 0}, 77};
  const Frame whole = render<S>(&wall, layers, surface);
  for (int32_t rows = 1; rows <= 16; ++rows) {
    const Frame banded = render<S>(&wall, layers, surface, rows);
    EXPECT_EQ(banded.rgb, whole.rgb) << rows << "-row bands";
    EXPECT_EQ(banded.depth, whole.depth) << rows << "-row bands";
  }
}

}  // namespace
}  // namespace fxr_test
