// Vertex colours in the mesh pipeline (MeshView::colors, contract rule 11): the surface colour
// of an unlit draw. The vertex stage turns 8-bit c into Q8.8 c << 8; a constant colour draws
// as exactly that colour under every shading model; flat shading takes the first vertex's; a
// lit draw ignores them; bands give the bytes of the whole frame. In both profiles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <tuple>
#include <vector>

#include "fxr/lighting.hpp"
#include "fxr/mesh_pipeline.hpp"
#include "fxr/render_target.hpp"
#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

using fxr::MeshDraw;
using fxr::MeshView;
using fxr::ShadedVertex;
using fxr::ShadeModel;

constexpr int32_t kWidth = 64;
constexpr int32_t kHeight = 48;
constexpr int kGrid = 6;  // quads per side
const fxr::Rgb8 kClear{0, 0, 0};

/// A floor at y = -0.5 from in front of the eye (z = 1, behind the near plane: clipped) to
/// z = -6, x in [-2, 2]; normals up, front faces up, colours given per vertex.
struct Floor {
  std::vector<fxr::Vec3> positions;
  std::vector<fxr::Unit3> normals;
  std::vector<uint16_t> indices;
  std::vector<uint8_t> colours;

  explicit Floor(uint32_t seed, bool constant = false, fxr::Rgb8 colour = {200, 100, 50}) {
    Rng rng(seed);
    for (int j = 0; j <= kGrid; ++j) {
      for (int i = 0; i <= kGrid; ++i) {
        positions.push_back(fxr::Vec3{-2 * fxr::kOneQ16 + 4 * fxr::kOneQ16 * i / kGrid,
                                      -fxr::kOneQ16 / 2,
                                      fxr::kOneQ16 - 7 * fxr::kOneQ16 * j / kGrid});
        normals.push_back(fxr::Unit3{0, fxr::kOneQ30, 0});
        for (const uint8_t c : {colour.r, colour.g, colour.b}) {
          colours.push_back(constant ? c : static_cast<uint8_t>(rng.uniform(0, 255)));
        }
      }
    }
    for (int j = 0; j < kGrid; ++j) {
      for (int i = 0; i < kGrid; ++i) {
        const auto v = [](int x, int z) { return static_cast<uint16_t>(z * (kGrid + 1) + x); };
        for (const uint16_t k :
             {v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j), v(i + 1, j + 1), v(i, j + 1)}) {
          indices.push_back(k);
        }
      }
    }
  }
  MeshView view(bool with_colours = true) const {
    return MeshView{positions.data(),
                    normals.data(),
                    static_cast<uint32_t>(positions.size()),
                    indices.data(),
                    static_cast<uint32_t>(indices.size() / 3),
                    with_colours ? colours.data() : nullptr};
  }
};

MeshDraw unlit_draw(ShadeModel shade, bool perspective) {
  MeshDraw d;
  d.projection = fxr::mat4_perspective(fxr::Angle{0x2AAAAAAAu}, kWidth, kHeight,
                                       fxr::Q16_16::from_raw(6554), fxr::Q16_16::from_int(10));
  d.shade = shade;
  d.perspective_correct = perspective;
  return d;
}

struct Lit {
  fxr::Light light;
  fxr::LightingModel model;
  fxr::Material material;
  Lit() {
    light.to_light = fxr::Unit3{0, fxr::kOneQ30, 0};
    model.lights = &light;
    model.light_count = 1;
    for (int c = 0; c < 3; ++c) {
      model.ambient_intensity[c] = fxr::kOneQ16 / 4;
      material.ambient[c] = fxr::kOneQ16 / 2;
      material.diffuse[c] = fxr::kOneQ16 * (c + 1) / 4;
    }
  }
};

struct Frame {
  std::vector<uint8_t> rgb;
  std::vector<uint16_t> depth;
  fxr::RasterStats stats;
};

/// The frame, whole (band_rows 0) or in bands of band_rows, from one place_vertices.
template <int S>
Frame render(const MeshView& mesh, const MeshDraw& draw, int32_t band_rows = 0) {
  const fxr::Viewport vp = fxr::make_viewport(kWidth, kHeight);
  std::vector<ShadedVertex> shaded(mesh.vertex_count);
  fxr::place_vertices<S>(mesh, draw, vp, shaded.data());
  const int32_t rows = band_rows == 0 ? kHeight : band_rows;
  Frame f;
  for (int32_t y0 = 0; y0 < kHeight; y0 += rows) {
    Surface<fxr::FormatRgb888, fxr::DepthD16> band(kWidth, kHeight, y0,
                                                   std::min(rows, kHeight - y0));
    fxr::clear_target(band.target(), kClear);
    fxr::draw_shaded_mesh<S>(band.target(), fxr::RasterState{}, mesh, draw, vp, shaded.data(),
                             &f.stats);
    f.rgb.insert(f.rgb.end(), band.plane(0).begin(), band.plane(0).end());
    f.depth.insert(f.depth.end(), band.depth().begin(), band.depth().end());
  }
  return f;
}

/// The colours of the pixels a triangle wrote (depth below the far value).
std::set<std::tuple<int, int, int>> written_colours(const Frame& f) {
  std::set<std::tuple<int, int, int>> out;
  for (size_t i = 0; i < f.depth.size(); ++i) {
    if (f.depth[i] != fxr::DepthD16::kMax) {
      out.emplace(f.rgb[3 * i], f.rgb[3 * i + 1], f.rgb[3 * i + 2]);
    }
  }
  return out;
}

size_t first_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  return static_cast<size_t>(std::mismatch(a.begin(), a.end(), b.begin()).first - a.begin());
}

template <class P>
class VertexColours : public ::testing::Test {};
using Profiles = ::testing::Types<SubpixelBits<8>, SubpixelBits<4>>;
TYPED_TEST_SUITE(VertexColours, Profiles);

TYPED_TEST(VertexColours, VertexStageGivesTheByteTimes256) {
  constexpr int S = TypeParam::value;
  const Floor floor(11);
  const MeshView mesh = floor.view();
  const fxr::Viewport vp = fxr::make_viewport(kWidth, kHeight);
  std::vector<ShadedVertex> shaded(mesh.vertex_count);
  fxr::shade_vertices<S>(mesh, unlit_draw(ShadeModel::kGouraud, false), vp, shaded.data());
  int projected = 0;
  for (uint32_t i = 0; i < mesh.vertex_count; ++i) {
    const ShadedVertex& v = shaded[i];
    const size_t at = size_t{3} * i;
    const int want[3] = {floor.colours[at] << 8, floor.colours[at + 1] << 8,
                         floor.colours[at + 2] << 8};
    EXPECT_EQ(v.clip.r, want[0]) << "vertex " << i;
    EXPECT_EQ(v.clip.g, want[1]) << "vertex " << i;
    EXPECT_EQ(v.clip.b, want[2]) << "vertex " << i;
    if ((v.outcode & fxr::kClipMustClip) == 0 && v.clip.w > 0) {
      ++projected;
      EXPECT_EQ(v.screen.r, want[0]) << "vertex " << i;
      EXPECT_EQ(v.screen.g, want[1]) << "vertex " << i;
      EXPECT_EQ(v.screen.b, want[2]) << "vertex " << i;
    }
  }
  EXPECT_GT(projected, 10) << "of " << mesh.vertex_count;
  EXPECT_LT(projected, static_cast<int>(mesh.vertex_count)) << "the near row must be clipped";
}

TYPED_TEST(VertexColours, ConstantColourDrawsExactlyUnderEveryShadingModel) {
  constexpr int S = TypeParam::value;
  const Floor floor(12, true, fxr::Rgb8{200, 100, 50});
  const std::set<std::tuple<int, int, int>> want{{200, 100, 50}};
  for (const ShadeModel shade : {ShadeModel::kFlat, ShadeModel::kGouraud, ShadeModel::kPhong}) {
    for (const bool perspective : {false, true}) {
      const Frame f = render<S>(floor.view(), unlit_draw(shade, perspective));
      EXPECT_EQ(written_colours(f), want)
          << "shade " << static_cast<int>(shade) << " perspective " << perspective;
      EXPECT_GT(f.stats.written, 1000u) << "shade " << static_cast<int>(shade);
    }
  }
}

TYPED_TEST(VertexColours, FlatShadingTakesTheFirstVertexColour) {
  constexpr int S = TypeParam::value;
  // Two triangles side by side, no shared vertices: first vertices red and blue, the others
  // colours that must not show.
  const std::vector<fxr::Vec3> positions = {
      {-fxr::kOneQ16, -fxr::kOneQ16 / 2, -3 * fxr::kOneQ16},
      {0, -fxr::kOneQ16 / 2, -3 * fxr::kOneQ16},
      {-fxr::kOneQ16 / 2, fxr::kOneQ16 / 2, -3 * fxr::kOneQ16},
      {fxr::kOneQ16 / 8, -fxr::kOneQ16 / 2, -3 * fxr::kOneQ16},
      {fxr::kOneQ16, -fxr::kOneQ16 / 2, -3 * fxr::kOneQ16},
      {fxr::kOneQ16 / 2, fxr::kOneQ16 / 2, -3 * fxr::kOneQ16}};
  const std::vector<fxr::Unit3> normals(6, fxr::Unit3{0, 0, fxr::kOneQ30});
  const std::vector<uint16_t> indices = {0, 1, 2, 3, 4, 5};
  const std::vector<uint8_t> colours = {255, 0, 0, 9, 9, 9, 7, 7, 7, 0, 0, 255, 5, 5, 5, 3, 3, 3};
  const MeshView mesh{positions.data(), normals.data(), 6, indices.data(), 2, colours.data()};
  const Frame f = render<S>(mesh, unlit_draw(ShadeModel::kFlat, false));
  const std::set<std::tuple<int, int, int>> want{{255, 0, 0}, {0, 0, 255}};
  EXPECT_EQ(written_colours(f), want);
}

TYPED_TEST(VertexColours, LitDrawsIgnoreThem) {
  constexpr int S = TypeParam::value;
  const Floor floor(13);
  const Lit lit;
  for (const ShadeModel shade : {ShadeModel::kFlat, ShadeModel::kGouraud, ShadeModel::kPhong}) {
    MeshDraw draw = unlit_draw(shade, false);
    draw.lighting = &lit.model;
    draw.material = &lit.material;
    const Frame with = render<S>(floor.view(true), draw);
    const Frame without = render<S>(floor.view(false), draw);
    EXPECT_EQ(first_difference(with.rgb, without.rgb), with.rgb.size())
        << "shade " << static_cast<int>(shade) << ": first differing byte";
    EXPECT_GT(with.stats.written, 1000u);
  }
}

TYPED_TEST(VertexColours, NoColoursDrawsAsWhiteColours) {
  constexpr int S = TypeParam::value;
  const Floor white(14, true, fxr::Rgb8{255, 255, 255});
  for (const ShadeModel shade : {ShadeModel::kFlat, ShadeModel::kGouraud, ShadeModel::kPhong}) {
    const MeshDraw draw = unlit_draw(shade, true);
    const Frame with = render<S>(white.view(true), draw);
    const Frame without = render<S>(white.view(false), draw);
    EXPECT_EQ(first_difference(with.rgb, without.rgb), with.rgb.size())
        << "shade " << static_cast<int>(shade) << ": first differing byte";
  }
}

TYPED_TEST(VertexColours, BandsGiveTheWholeFrame) {
  constexpr int S = TypeParam::value;
  const Floor floor(15);
  for (const ShadeModel shade : {ShadeModel::kFlat, ShadeModel::kGouraud}) {
    for (const bool perspective : {false, true}) {
      const MeshDraw draw = unlit_draw(shade, perspective);
      const Frame whole = render<S>(floor.view(), draw);
      // Flat: one colour per visible triangle (a few dozen); Gouraud: a gradient.
      EXPECT_GT(written_colours(whole).size(), shade == ShadeModel::kFlat ? 20u : 1000u)
          << "shade " << static_cast<int>(shade);
      for (const int32_t rows : {16, 7, 1}) {
        const Frame banded = render<S>(floor.view(), draw, rows);
        ASSERT_EQ(banded.rgb.size(), whole.rgb.size());
        EXPECT_EQ(first_difference(whole.rgb, banded.rgb), whole.rgb.size())
            << rows << "-row bands, shade " << static_cast<int>(shade) << " perspective "
            << perspective << ": first differing byte";
        EXPECT_TRUE(banded.depth == whole.depth) << rows << "-row bands";
      }
    }
  }
}

}  // namespace
}  // namespace fxr_test
