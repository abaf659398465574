// Mesh headers: the exact text for a small mesh, determinism, and the refusals.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "fxr/scene/mesh_header.hpp"
#include "fxr/scene/vertex_normals.hpp"

namespace fxr::scene {
namespace {

MeshData one_triangle() {
  MeshData m;
  m.positions = {{0, 0, 0}, {1.5, 0, 0}, {0, -0.25, 2}};
  m.normals = {{0, 0, 1}, {0, 0, 2}, {0.6, 0, -0.8}};
  m.indices = {0, 1, 2};
  return m;
}

std::string header_text(const MeshData& m, const std::string& name,
                        const MeshHeaderOptions& options = {}) {
  std::ostringstream out;
  std::string error;
  EXPECT_TRUE(write_mesh_header(m, name, out, &error, options)) << error;
  return out.str();
}

TEST(MeshHeader, TextOfOneTriangle) {
  MeshHeaderOptions options;
  options.description = "from a test";
  EXPECT_EQ(
      header_text(one_triangle(), "tri", options),
      R"(// tri: a mesh for the fxr core, written by fxr::scene::write_mesh_header. Do not edit.
// from a test
// Vertices: 3, triangles: 1. Positions Q16.16 in model space, unit normals Q1.30,
// 16-bit indices, counter-clockwise front faces: the formats of fxr::MeshView.
#ifndef FXR_MESH_TRI_HPP
#define FXR_MESH_TRI_HPP

#include <stdint.h>

#include "fxr/mesh_pipeline.hpp"

inline constexpr uint32_t tri_vertex_count = 3;
inline constexpr uint32_t tri_triangle_count = 1;

inline constexpr fxr::Vec3 tri_positions[tri_vertex_count] = {
    {0, 0, 0},
    {98304, 0, 0},
    {0, -16384, 131072},
};

inline constexpr fxr::Unit3 tri_normals[tri_vertex_count] = {
    {0, 0, 1073741824},
    {0, 0, 1073741824},
    {644245094, 0, -858993459},
};

inline constexpr uint16_t tri_indices[3 * tri_triangle_count] = {
    0, 1, 2,
};

constexpr fxr::MeshView tri_view() {
  return fxr::MeshView{tri_positions, tri_normals, tri_vertex_count,
                       tri_indices, tri_triangle_count};
}

#endif  // FXR_MESH_TRI_HPP
)");
}

TEST(MeshHeader, NamespaceWrapsTheDefinitions) {
  MeshHeaderOptions options;
  options.name_space = "app::meshes";
  const std::string text = header_text(one_triangle(), "tri", options);
  EXPECT_NE(text.find("#ifndef FXR_MESH_APP__MESHES_TRI_HPP\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nnamespace app::meshes {\n\ninline constexpr uint32_t tri_vertex_count"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("}\n\n}  // namespace app::meshes\n\n#endif"), std::string::npos) << text;
}

TEST(MeshHeader, SameMeshGivesTheSameBytes) {
  const MeshData m = compute_vertex_normals(make_icosphere(1, 2), 30);
  const std::string a = header_text(m, "ball");
  EXPECT_EQ(a, header_text(m, "ball"));
  EXPECT_NE(a.find("ball_vertex_count = " + std::to_string(m.positions.size()) + ";"),
            std::string::npos);
  EXPECT_NE(a.find("ball_triangle_count = 320;"), std::string::npos);
}

void expect_refused(const MeshData& m, const std::string& name, const std::string& what,
                    const MeshHeaderOptions& options = {}) {
  std::ostringstream out;
  std::string error;
  EXPECT_FALSE(write_mesh_header(m, name, out, &error, options)) << name;
  EXPECT_TRUE(out.str().empty()) << "nothing is written on failure";
  EXPECT_EQ(error.rfind("mesh header \"" + name + "\": ", 0), 0u) << error;
  EXPECT_NE(error.find(what), std::string::npos) << error;
}

TEST(MeshHeader, RefusesBadNamesAndMeshes) {
  const MeshData good = one_triangle();
  for (const char* name : {"", "3d", "my-mesh", "class", "__x", "_Upper", "a b"}) {
    expect_refused(good, name, "not a valid C++ identifier");
  }
  EXPECT_TRUE(is_valid_mesh_name("torus_2304"));
  EXPECT_TRUE(is_valid_mesh_name("_lower"));
  MeshHeaderOptions bad_namespace;
  bad_namespace.name_space = "app::";
  expect_refused(good, "tri", "not a valid C++ namespace name", bad_namespace);

  MeshData empty;
  expect_refused(empty, "empty", "no triangles");
  MeshData out_of_range = good;
  out_of_range.indices[2] = 3;
  expect_refused(out_of_range, "oor", "index 2 = 3 is out of range");
  MeshData far = good;
  far.positions[1] = {20000, 0, 0};
  expect_refused(far, "far", "beyond +-16384");
  MeshData no_normals = good;
  no_normals.normals.pop_back();
  expect_refused(no_normals, "nn", "not one normal per vertex");
  MeshData big;
  big.positions.assign(65536, Vec3d{0, 0, 0});
  big.normals.assign(65536, Vec3d{0, 0, 1});
  big.indices = {0, 1, 2};
  expect_refused(big, "big", "65536 vertices exceed the 65535");
}

}  // namespace
}  // namespace fxr::scene
