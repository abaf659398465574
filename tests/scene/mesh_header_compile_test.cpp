// Headers written by write_mesh_header at build time (gen_test_mesh_headers) compile, are
// usable in constant expressions, and hold exactly what FixedScene loads for the same mesh.
#include <gtest/gtest.h>

#include <string>

#include "fxr/scene/fixed_scene.hpp"
#include "fxr/scene/texture_header.hpp"
#include "ico_coloured_mesh.hpp"
#include "ico_flat_mesh.hpp"
#include "test_mesh_definitions.hpp"
#include "texture_argb1555.hpp"
#include "texture_argb4444.hpp"
#include "texture_gray8.hpp"
#include "texture_index4.hpp"
#include "texture_index8.hpp"
#include "texture_rgb565.hpp"
#include "texture_rgb888.hpp"
#include "texture_rgba8888.hpp"
#include "torus_2304_mesh.hpp"

namespace fxr::scene {
namespace {

static_assert(torus_2304_view().vertex_count == 48 * 24);
static_assert(torus_2304_view().triangle_count == 2304);
static_assert(sizeof(torus_2304_indices) == 3 * 2304 * sizeof(uint16_t));
static_assert(fxr_test::meshes::ico_flat_view().triangle_count == 80);
static_assert(fxr_test::meshes::ico_flat_view().vertex_count == 240, "flat: 3 per triangle");
// Vertex (0, 0) of the torus is at (1.4, 0, 0), normal +x.
static_assert(torus_2304_positions[0].x == 91750 && torus_2304_positions[0].y == 0);
static_assert(torus_2304_normals[0].x == kOneQ30);
static_assert(torus_2304_view().colors == nullptr, "no vertex colours");
static_assert(fxr_test::meshes::ico_coloured_view().colors ==
              fxr_test::meshes::ico_coloured_colors);
static_assert(sizeof(fxr_test::meshes::ico_coloured_colors) == 3 * 240);
static_assert(fxr_test::meshes::ico_coloured_colors[3 * 7 + 1] == 255 - 7);

void expect_equal(const MeshView& header, const MeshData& mesh) {
  Scene scene;
  ObjectDesc object;
  object.mesh = mesh;
  scene.objects.push_back(object);
  FixedScene fixed;
  std::string error;
  ASSERT_TRUE(fixed.load(scene, &error)) << error;
  const FixedMesh& q = fixed.objects()[0].mesh;
  ASSERT_EQ(header.vertex_count, q.positions.size());
  ASSERT_EQ(header.triangle_count * 3, q.indices.size());
  for (uint32_t i = 0; i < header.vertex_count; ++i) {
    EXPECT_EQ(header.positions[i].x, q.positions[i].x) << i;
    EXPECT_EQ(header.positions[i].y, q.positions[i].y) << i;
    EXPECT_EQ(header.positions[i].z, q.positions[i].z) << i;
    EXPECT_EQ(header.normals[i].x, q.normals[i].x) << i;
    EXPECT_EQ(header.normals[i].y, q.normals[i].y) << i;
    EXPECT_EQ(header.normals[i].z, q.normals[i].z) << i;
  }
  for (uint32_t i = 0; i < 3 * header.triangle_count; ++i) {
    EXPECT_EQ(header.indices[i], q.indices[i]) << i;
  }
}

TEST(MeshHeaderCompile, TorusHeaderHoldsTheQuantizedTorus) {
  expect_equal(torus_2304_view(), test::torus_2304_mesh());
}

TEST(MeshHeaderCompile, NamespacedIcosphereHeaderHoldsTheQuantizedMesh) {
  expect_equal(fxr_test::meshes::ico_flat_view(), test::ico_flat_mesh());
}

TEST(MeshHeaderCompile, VertexColoursAreTheMeshBytes) {
  const MeshData mesh = test::ico_coloured_mesh();
  const MeshView header = fxr_test::meshes::ico_coloured_view();
  expect_equal(header, mesh);
  ASSERT_EQ(header.vertex_count, mesh.colours.size());
  for (uint32_t i = 0; i < header.vertex_count; ++i) {
    for (uint32_t c = 0; c < 3; ++c) {
      EXPECT_EQ(header.colors[3 * i + c], mesh.colours[i][c]) << "vertex " << i << " channel " << c;
    }
  }
}

// Texture headers: usable in constant expressions, and the bytes of encode_texture.
static_assert(fxr_test::textures::texture_index4_texture.width == 13);
static_assert(fxr_test::textures::texture_index4_texture.row_bytes == 7, "13 nibbles a row");
static_assert(fxr_test::textures::texture_rgb565_texture.format == TexelFormat::kRgb565);

void expect_texture(const Texture& header, const std::string& format_name) {
  TexelFormat format{};
  ASSERT_TRUE(parse_texel_format(format_name, &format));
  EncodedTexture encoded;
  std::string error;
  ASSERT_TRUE(encode_texture(test::texture_source(), format, &encoded, &error)) << error;
  EXPECT_EQ(header.format, format) << format_name;
  EXPECT_EQ(header.width, encoded.width);
  EXPECT_EQ(header.height, encoded.height);
  EXPECT_EQ(header.row_bytes, encoded.row_bytes);
  ASSERT_TRUE(header.valid()) << format_name;
  EXPECT_EQ(std::vector<uint8_t>(header.texels, header.texels + encoded.texels.size()),
            encoded.texels)
      << format_name;
  if (!encoded.palette.empty()) {
    ASSERT_NE(header.palette, nullptr);
    EXPECT_EQ(std::vector<uint8_t>(header.palette, header.palette + encoded.palette.size()),
              encoded.palette)
        << format_name;
  } else {
    EXPECT_EQ(header.palette, nullptr);
  }
}

TEST(TextureHeader, CompiledHeadersHoldTheEncodedBytes) {
  namespace t = fxr_test::textures;
  expect_texture(t::texture_rgb565_texture, "rgb565");
  expect_texture(t::texture_argb1555_texture, "argb1555");
  expect_texture(t::texture_argb4444_texture, "argb4444");
  expect_texture(t::texture_rgb888_texture, "rgb888");
  expect_texture(t::texture_rgba8888_texture, "rgba8888");
  expect_texture(t::texture_gray8_texture, "gray8");
  expect_texture(t::texture_index8_texture, "index8");
  expect_texture(t::texture_index4_texture, "index4");
}

}  // namespace
}  // namespace fxr::scene
