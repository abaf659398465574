// Vertex normals with a crease angle: feature lines stay sharp, smooth surfaces stay smooth.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "fxr/scene/mesh_data.hpp"
#include "fxr/scene/vertex_normals.hpp"
#include "scene_test_support.hpp"

namespace fxr::scene {
namespace {

using test::dot3;
using test::length3;
using test::unit_face_normal;

/// Every output triangle has the input triangle's corner positions, in order.
void expect_same_triangles(const MeshData& in, const MeshData& out) {
  ASSERT_EQ(in.indices.size(), out.indices.size());
  for (size_t c = 0; c < in.indices.size(); ++c) {
    EXPECT_EQ(in.positions[in.indices[c]], out.positions[out.indices[c]]) << "corner " << c;
  }
}

void expect_unit_normals(const MeshData& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (size_t i = 0; i < m.normals.size(); ++i) {
    EXPECT_NEAR(length3(m.normals[i]), 1, 1e-12) << "vertex " << i;
  }
}

TEST(VertexNormals, CubeAtSixtyDegreesKeepsItsEdges) {
  const MeshData cube = make_cube(1);
  const MeshData m = compute_vertex_normals(cube, 60);
  expect_same_triangles(cube, m);
  expect_unit_normals(m);
  // 8 corners x 3 faces: 24 vertices, each with its face's normal.
  EXPECT_EQ(m.positions.size(), 24u);
  std::set<std::pair<Vec3d, Vec3d>> distinct;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    distinct.insert({m.positions[i], m.normals[i]});
  }
  EXPECT_EQ(distinct.size(), 24u);
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3d f = unit_face_normal(m, t);
    for (int k = 0; k < 3; ++k) {
      const Vec3d& n = m.normals[m.indices[3 * t + k]];
      EXPECT_NEAR(dot3(f, n), 1, 1e-15) << "triangle " << t;
    }
  }
}

TEST(VertexNormals, CubeFullySmoothHasOneDiagonalNormalPerCorner) {
  const MeshData m = compute_vertex_normals(make_cube(2), 180);
  EXPECT_EQ(m.positions.size(), 8u);
  expect_unit_normals(m);
  const double s = 1 / std::sqrt(3.0);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    // Angle weighting: each face meets the corner at 90 degrees however its quad is split.
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(m.normals[i][k], std::copysign(s, m.positions[i][k]), 1e-12) << "vertex " << i;
    }
  }
}

TEST(VertexNormals, AreaWeightingFollowsTheTriangulation) {
  // The same cube weighted by area: a corner touched by both triangles of a face counts that
  // face twice, so some corner normals leave the diagonal. That is why angles are the default.
  const MeshData m = compute_vertex_normals(make_cube(2), 180, NormalWeighting::kArea);
  EXPECT_EQ(m.positions.size(), 8u);
  expect_unit_normals(m);
  const double s = 1 / std::sqrt(3.0);
  size_t off_diagonal = 0;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    off_diagonal += std::fabs(std::fabs(m.normals[i][0]) - s) > 1e-6 ? 1 : 0;
  }
  EXPECT_GT(off_diagonal, 0u);
}

TEST(VertexNormals, CreaseAngleIsAStrictThreshold) {
  // Cube edges are exactly 90 degrees: sharp at a crease of 90, smooth just above.
  EXPECT_EQ(compute_vertex_normals(make_cube(1), 90).positions.size(), 24u);
  EXPECT_EQ(compute_vertex_normals(make_cube(1), 90.5).positions.size(), 8u);
}

TEST(VertexNormals, ZeroIsFlatWithOneNormalPerFaceCorner) {
  const MeshData in = make_icosphere(1, 1);
  const MeshData m = compute_vertex_normals(in, 0);
  expect_same_triangles(in, m);
  EXPECT_EQ(m.positions.size(), m.indices.size());
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3d f = unit_face_normal(m, t);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(dot3(f, m.normals[m.indices[3 * t + k]]), 1, 1e-12);
    }
  }
  // A negative crease angle is clamped to 0.
  EXPECT_EQ(compute_vertex_normals(in, -5).positions.size(), m.positions.size());
}

TEST(VertexNormals, IcosphereStaysSmoothAndRadial) {
  const MeshData in = make_icosphere(1.5, 2);
  const MeshData m = compute_vertex_normals(in, kDefaultCreaseAngleDegrees);
  expect_same_triangles(in, m);
  expect_unit_normals(m);
  EXPECT_EQ(m.positions.size(), in.positions.size()) << "no vertex may be split";
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3d radial{m.positions[i][0] / 1.5, m.positions[i][1] / 1.5, m.positions[i][2] / 1.5};
    EXPECT_GT(dot3(m.normals[i], radial), 0.9995) << "vertex " << i;
  }
}

TEST(VertexNormals, UvSphereIsSmoothAcrossItsSeamAndPoles) {
  // The generator duplicates the seam column and the pole rows; by position they are one
  // vertex each, so the result has slices * (stacks - 1) + 2 vertices and radial normals.
  const int slices = 24;
  const int stacks = 12;
  const MeshData in = make_uv_sphere(1, slices, stacks);
  const MeshData m = compute_vertex_normals(in, 60);
  expect_same_triangles(in, m);
  expect_unit_normals(m);
  EXPECT_EQ(m.positions.size(), size_t{slices * (stacks - 1) + 2});
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_GT(dot3(m.normals[i], m.positions[i]), 0.999) << "vertex " << i;
  }
}

TEST(VertexNormals, TorusMatchesItsAnalyticNormals) {
  const MeshData in = make_torus(1, 0.4, 48, 24);
  const MeshData m = compute_vertex_normals(in, 60);
  ASSERT_EQ(m.positions.size(), in.positions.size()) << "nothing split, nothing joined";
  std::map<Vec3d, size_t> analytic;
  for (size_t i = 0; i < in.positions.size(); ++i) {
    analytic[in.positions[i]] = i;
  }
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const auto it = analytic.find(m.positions[i]);
    ASSERT_NE(it, analytic.end());
    EXPECT_GT(dot3(m.normals[i], in.normals[it->second]), 0.9999) << "vertex " << i;
  }
}

TEST(VertexNormals, FoldSplitsOnlyTheCreaseVertices) {
  // A floor square and a wall square meeting at a 90-degree fold along the z axis, and a
  // second wall square continuing the wall flat. The two vertices on the fold split (one
  // normal per side); the flat seam between the wall squares stays joined.
  MeshData m;
  m.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0},  // floor (normal +y)
                 {0, 1, 0}, {0, 1, 1},                        // wall (normal +x)
                 {0, 2, 0}, {0, 2, 1}};                       // wall, continued
  m.normals.assign(m.positions.size(), Vec3d{0, 0, 0});
  m.indices = {0, 1, 2, 0, 2, 3,  // floor: CCW seen from +y
               0, 4, 5, 0, 5, 1,  // wall: CCW seen from +x
               4, 6, 7, 4, 7, 5};
  const MeshData out = compute_vertex_normals(m, 60);
  expect_same_triangles(m, out);
  EXPECT_EQ(out.positions.size(), 10u) << "8 positions, the 2 on the fold split";
  for (size_t t = 0; t < out.triangle_count(); ++t) {
    const Vec3d f = unit_face_normal(out, t);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(dot3(f, out.normals[out.indices[3 * t + k]]), 1, 1e-12) << "triangle " << t;
    }
  }
  EXPECT_EQ(compute_vertex_normals(m, 120).positions.size(), 8u);
}

TEST(VertexNormals, DegenerateTrianglesAndUnusedVerticesAreHarmless) {
  MeshData m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 2, 2}, {5, 5, 5}};
  m.normals.assign(m.positions.size(), Vec3d{0, 0, 0});
  m.indices = {0, 1, 2,   // proper, normal +z
               0, 1, 1,   // zero area
               3, 3, 3};  // a point
  const MeshData out = compute_vertex_normals(m, 60);
  expect_same_triangles(m, out);
  expect_unit_normals(out);
  EXPECT_EQ(out.positions.size(), 4u) << "vertex 4 is unused; corners of degenerate faces join";
  for (uint32_t c : {0u, 1u, 2u, 3u, 4u, 5u}) {
    EXPECT_NEAR(out.normals[out.indices[c]][2], 1, 1e-12) << "corner " << c;
  }
  EXPECT_EQ(out.normals[out.indices[6]], (Vec3d{0, 0, 1}));
}

TEST(VertexNormals, IndexOutOfRangeGivesAnEmptyMesh) {
  MeshData m = make_cube(1);
  m.indices[5] = 24;
  const MeshData out = compute_vertex_normals(m, 60);
  EXPECT_TRUE(out.positions.empty());
  EXPECT_TRUE(out.indices.empty());
}

TEST(VertexNormals, OutputIsDeterministic) {
  const MeshData in = make_icosphere(1, 2);
  const MeshData a = compute_vertex_normals(in, 30);
  const MeshData b = compute_vertex_normals(in, 30);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.indices, b.indices);
}

}  // namespace
}  // namespace fxr::scene
