// Headers written by write_mesh_header at build time (gen_test_mesh_headers) compile, are
// usable in constant expressions, and hold exactly what FixedScene loads for the same mesh.
#include <gtest/gtest.h>

#include "fxr/scene/fixed_scene.hpp"
#include "ico_flat_mesh.hpp"
#include "test_mesh_definitions.hpp"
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

}  // namespace
}  // namespace fxr::scene
