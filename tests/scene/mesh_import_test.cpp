// Mesh import through assimp: OBJ, STL (ASCII and binary), PLY (ASCII and binary), written
// by the tests, and the errors for bad files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "fxr/scene/mesh_import.hpp"
#include "scene_test_support.hpp"

namespace fxr::scene {
namespace {

using test::dot3;
using test::length3;
using test::ScratchDir;
using test::signed_volume;
using test::unit_face_normal;

// A unit cube of quads, counter-clockwise seen from outside, with texture coordinates and
// deliberately wrong normals in the file: the importer must ignore both.
const char* const kCubeObj = R"(# unit cube
o cube
v -0.5 -0.5 -0.5
v  0.5 -0.5 -0.5
v  0.5  0.5 -0.5
v -0.5  0.5 -0.5
v -0.5 -0.5  0.5
v  0.5 -0.5  0.5
v  0.5  0.5  0.5
v -0.5  0.5  0.5
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
f 1/1/1 4/2/1 3/3/1 2/4/1
f 5/1/1 6/2/1 7/3/1 8/4/1
f 1/1/1 2/2/1 6/3/1 5/4/1
f 4/1/1 8/2/1 7/3/1 3/4/1
f 1/1/1 5/2/1 8/3/1 4/4/1
f 2/1/1 3/2/1 7/3/1 6/4/1
)";

// The tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1), outward faces, volume 1/6.
const Vec3d kTetra[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const int kTetraFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string tetra_stl_ascii() {
  std::string s = "solid tetra\n";
  for (const auto& f : kTetraFaces) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (int k : f) {
      s += "      vertex " + std::to_string(kTetra[k][0]) + " " + std::to_string(kTetra[k][1]) +
           " " + std::to_string(kTetra[k][2]) + "\n";
    }
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid tetra\n";
}

std::vector<std::array<Vec3d, 3>> tetra_triangles() {
  std::vector<std::array<Vec3d, 3>> t;
  for (const auto& f : kTetraFaces) {
    t.push_back({kTetra[f[0]], kTetra[f[1]], kTetra[f[2]]});
  }
  return t;
}

const char* const kCubePly = R"(ply
format ascii 1.0
comment unit cube of quads
element vertex 8
property float x
property float y
property float z
element face 6
property list uchar int vertex_indices
end_header
-0.5 -0.5 -0.5
0.5 -0.5 -0.5
0.5 0.5 -0.5
-0.5 0.5 -0.5
-0.5 -0.5 0.5
0.5 -0.5 0.5
0.5 0.5 0.5
-0.5 0.5 0.5
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 3 7 6 2
4 0 4 7 3
4 1 2 6 5
)";

std::string tetra_ply_binary() {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nelement face 4\n"
      "property list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* p, size_t n) {
    // The tests run on little-endian hosts (x86-64, arm); bytes are copied as they are.
    s.append(static_cast<const char*>(p), n);
  };
  for (const Vec3d& v : kTetra) {
    for (double c : v) {
      const auto f = static_cast<float>(c);
      put(&f, 4);
    }
  }
  for (const auto& f : kTetraFaces) {
    const uint8_t n = 3;
    put(&n, 1);
    for (int k : f) {
      const int32_t i = k;
      put(&i, 4);
    }
  }
  return s;
}

/// Closed, counter-clockwise outside, every vertex normal on its face's side.
void expect_well_formed(const MeshData& m, double volume) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  EXPECT_NEAR(signed_volume(m), volume, 1e-6);
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3d f = unit_face_normal(m, t);
    for (int k = 0; k < 3; ++k) {
      const Vec3d& n = m.normals[m.indices[3 * t + k]];
      EXPECT_NEAR(length3(n), 1, 1e-12);
      EXPECT_GT(dot3(f, n), 0) << "triangle " << t;
    }
  }
  EXPECT_TRUE(test::edge_census(m).closed());
}

TEST(MeshImport, ObjQuadsAreTriangulatedAndFileNormalsIgnored) {
  const ScratchDir dir;
  const std::string path = dir.write("cube.obj", kCubeObj);
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, ImportOptions{}, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 12u);
  EXPECT_EQ(m.positions.size(), 24u) << "crease 60: three normals per corner";
  expect_well_formed(m, 1.0);
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    EXPECT_NEAR(dot3(unit_face_normal(m, t), m.normals[m.indices[3 * t]]), 1, 1e-12);
  }
}

TEST(MeshImport, ObjVerticesAreJoinedDespiteTextureCoordinates) {
  const ScratchDir dir;
  const std::string path = dir.write("cube.obj", kCubeObj);
  ImportOptions smooth;
  smooth.crease_angle_degrees = 180;
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, smooth, &m, &error)) << error;
  EXPECT_EQ(m.positions.size(), 8u);
  expect_well_formed(m, 1.0);
  ImportOptions flat;
  flat.crease_angle_degrees = 0;
  ASSERT_TRUE(import_mesh(path, flat, &m, &error)) << error;
  EXPECT_EQ(m.positions.size(), 36u);
}

TEST(MeshImport, ObjNegativeIndicesAndLines) {
  const ScratchDir dir;
  const std::string path = dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nf -3 -2 -1\n");
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, ImportOptions{}, &m, &error)) << error;
  ASSERT_EQ(m.triangle_count(), 1u) << "the line is skipped";
  EXPECT_NEAR(unit_face_normal(m, 0)[2], 1, 1e-12);
  EXPECT_NEAR(m.normals[0][2], 1, 1e-12);
}

TEST(MeshImport, StlAscii) {
  const ScratchDir dir;
  const std::string path = dir.write("tetra.stl", tetra_stl_ascii());
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, ImportOptions{}, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 4u);
  EXPECT_EQ(m.positions.size(), 12u) << "every tetrahedron edge is a crease at 60 degrees";
  expect_well_formed(m, 1.0 / 6);
}

TEST(MeshImport, StlBinaryIsJoinedByPosition) {
  const ScratchDir dir;
  const std::string path = dir.write("tetra.stl", test::binary_stl(tetra_triangles()));
  ImportOptions smooth;
  smooth.crease_angle_degrees = 180;
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, smooth, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 4u);
  EXPECT_EQ(m.positions.size(), 4u) << "12 STL corners joined into 4 vertices";
  expect_well_formed(m, 1.0 / 6);
}

TEST(MeshImport, PlyAscii) {
  const ScratchDir dir;
  const std::string path = dir.write("cube.ply", kCubePly);
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, ImportOptions{}, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 12u);
  EXPECT_EQ(m.positions.size(), 24u);
  expect_well_formed(m, 1.0);
}

TEST(MeshImport, PlyBinary) {
  const ScratchDir dir;
  const std::string path = dir.write("tetra.PLY", tetra_ply_binary());
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, ImportOptions{}, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 4u);
  expect_well_formed(m, 1.0 / 6);
}

/// Import must fail; the message starts with the path and contains `what`.
void expect_import_error(const std::string& path, const std::string& what,
                         const ImportOptions& options = {}) {
  MeshData m;
  m.positions = {{7, 7, 7}};
  std::string error;
  EXPECT_FALSE(import_mesh(path, options, &m, &error));
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
  EXPECT_NE(error.find(what), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
  EXPECT_EQ(m.positions.size(), 1u) << "the output is untouched on failure";
}

TEST(MeshImportErrors, MissingFile) {
  const ScratchDir dir;
  expect_import_error((dir.path() / "nothing.obj").string(), "no such file");
}

TEST(MeshImportErrors, DirectoryAndUnsupportedExtension) {
  const ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "folder.obj");
  expect_import_error((dir.path() / "folder.obj").string(), "not a regular file");
  expect_import_error(dir.write("cube.off", "OFF\n"), "unsupported mesh format");
}

TEST(MeshImportErrors, EmptyFiles) {
  const ScratchDir dir;
  for (const char* name : {"empty.obj", "empty.stl", "empty.ply"}) {
    MeshData m;
    std::string error;
    const std::string path = dir.write(name, "");
    EXPECT_FALSE(import_mesh(path, ImportOptions{}, &m, &error)) << name;
    EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
  }
  expect_import_error(dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no triangles");
  expect_import_error(dir.write("line.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n"),
                      "no triangles");
}

TEST(MeshImportErrors, ObjIndexOutOfRange) {
  const ScratchDir dir;
  expect_import_error(dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "out of range");
}

TEST(MeshImportErrors, PlyIndexOutOfRange) {
  const ScratchDir dir;
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
  MeshData m;
  std::string error;
  const std::string path = dir.write("bad.ply", ply);
  EXPECT_FALSE(import_mesh(path, ImportOptions{}, &m, &error));
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
}

TEST(MeshImportErrors, NonFiniteCoordinates) {
  const ScratchDir dir;
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    auto t = tetra_triangles();
    t[2][1][0] = bad;
    expect_import_error(dir.write("nan.stl", test::binary_stl(t)), "NaN or infinite");
  }
}

TEST(MeshImportErrors, Budgets) {
  const ScratchDir dir;
  const std::string path = dir.write("cube.obj", kCubeObj);
  ImportOptions few_vertices;
  few_vertices.max_vertices = 23;
  expect_import_error(path, "24 vertices", few_vertices);
  expect_import_error(path, "exceed the vertex budget of 23", few_vertices);
  few_vertices.crease_angle_degrees = 180;  // 8 vertices fit
  MeshData m;
  std::string error;
  EXPECT_TRUE(import_mesh(path, few_vertices, &m, &error)) << error;
  ImportOptions few_triangles;
  few_triangles.max_triangles = 11;
  expect_import_error(path, "12 triangles exceed the triangle budget of 11", few_triangles);
}

}  // namespace
}  // namespace fxr::scene
