// Winding, watertightness and normals of every procedural mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "fxr/scene/mesh_data.hpp"
#include "scene_test_support.hpp"

namespace fxr::scene {
namespace {

using test::dot3;
using test::edge_census;
using test::length3;
using test::signed_volume;
using test::unit_face_normal;

constexpr double kPi = 3.14159265358979323846;

struct ClosedCase {
  std::string name;
  std::function<MeshData()> make;
  double volume;            ///< of the ideal solid
  double volume_tolerance;  ///< relative: the polyhedron is inscribed
  double min_normal_dot;    ///< face normal . vertex normal, at least
};

std::vector<ClosedCase> closed_cases() {
  const double torus_volume = 2 * kPi * kPi * 1.0 * 0.4 * 0.4;
  return {
      {"cube_1", [] { return make_cube(1); }, 1, 1e-12, 1 - 1e-12},
      {"cube_2_5", [] { return make_cube(2.5); }, 2.5 * 2.5 * 2.5, 1e-12, 1 - 1e-12},
      {"uv_sphere_32x16", [] { return make_uv_sphere(1, 32, 16); }, 4 * kPi / 3, 0.03, 0.97},
      {"uv_sphere_3x2", [] { return make_uv_sphere(2, 3, 2); }, 32 * kPi / 3, 0.9, 0.0},
      {"icosphere_0", [] { return make_icosphere(1, 0); }, 4 * kPi / 3, 0.45, 0.75},
      {"icosphere_2", [] { return make_icosphere(1, 2); }, 4 * kPi / 3, 0.05, 0.98},
      {"icosphere_3", [] { return make_icosphere(0.5, 3); }, kPi / 6, 0.02, 0.99},
      {"torus_2304", [] { return make_torus(1, 0.4, 48, 24); }, torus_volume, 0.02, 0.97},
      {"torus_3x3", [] { return make_torus(2, 0.5, 3, 3); }, 2 * kPi * kPi * 2 * 0.25, 0.9, 0.0},
  };
}

void PrintTo(const ClosedCase& c, std::ostream* os) { *os << c.name; }

class ClosedMesh : public ::testing::TestWithParam<ClosedCase> {};

TEST_P(ClosedMesh, FacesTurnCounterClockwiseSeenFromOutside) {
  const ClosedCase& c = GetParam();
  const MeshData m = c.make();
  const double v = signed_volume(m);
  EXPECT_GT(v, 0) << "negative volume: faces are wound clockwise";
  EXPECT_NEAR(v, c.volume, c.volume * c.volume_tolerance);
}

TEST_P(ClosedMesh, IsWatertight) {
  const MeshData m = GetParam().make();
  const test::EdgeCensus e = edge_census(m);
  EXPECT_EQ(e.unmatched, 0u) << "edges without an opposite half-edge (holes)";
  EXPECT_EQ(e.repeated, 0u) << "edges used twice in the same direction (winding flips)";
  EXPECT_EQ(e.degenerate, 0u);
  EXPECT_EQ(e.directed_edges, 3 * size_t{m.triangle_count()});
}

TEST_P(ClosedMesh, VertexNormalsAreUnitAndAgreeWithFaces) {
  const ClosedCase& c = GetParam();
  const MeshData m = c.make();
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (size_t i = 0; i < m.normals.size(); ++i) {
    EXPECT_NEAR(length3(m.normals[i]), 1, 1e-12) << "vertex " << i;
  }
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3d f = unit_face_normal(m, t);
    ASSERT_NEAR(length3(f), 1, 1e-12) << "triangle " << t << " is degenerate";
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = m.indices[3 * t + k];
      EXPECT_GT(dot3(f, m.normals[v]), c.min_normal_dot) << "triangle " << t << " vertex " << v;
      EXPECT_GT(dot3(f, m.normals[v]), 0) << "triangle " << t << " vertex " << v;
    }
  }
}

TEST_P(ClosedMesh, IndicesAreInRange) {
  const MeshData m = GetParam().make();
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (uint32_t i : m.indices) {
    ASSERT_LT(i, m.positions.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Procedural, ClosedMesh, ::testing::ValuesIn(closed_cases()),
                         [](const ::testing::TestParamInfo<ClosedCase>& param_info) {
                           return param_info.param.name;
                         });

TEST(ProceduralMesh, PlaneFacesUpAndHasOnlyItsRimOpen) {
  const int nx = 4;
  const int nz = 5;
  const MeshData m = make_plane(2, 3, nx, nz);
  EXPECT_EQ(m.triangle_count(), 2u * nx * nz);
  double area = 0;
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3d f = unit_face_normal(m, t);
    EXPECT_NEAR(f[1], 1, 1e-12) << "triangle " << t << " does not face +y";
    const Vec3d& a = m.positions[m.indices[3 * t]];
    const Vec3d& b = m.positions[m.indices[3 * t + 1]];
    const Vec3d& c = m.positions[m.indices[3 * t + 2]];
    // y-component of (b - a) x (c - a), i.e. twice the area seen from above.
    area += ((b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2])) / 2;
  }
  EXPECT_NEAR(area, 6, 1e-12);
  for (const Vec3d& n : m.normals) {
    EXPECT_EQ(n, (Vec3d{0, 1, 0}));
  }
  const test::EdgeCensus e = edge_census(m);
  EXPECT_EQ(e.repeated, 0u);
  EXPECT_EQ(e.degenerate, 0u);
  EXPECT_EQ(e.unmatched, size_t{2 * (nx + nz)}) << "only the rim may be open";
}

TEST(ProceduralMesh, CubeHasOneNormalPerFace) {
  const MeshData m = make_cube(1);
  EXPECT_EQ(m.positions.size(), 24u);
  EXPECT_EQ(m.triangle_count(), 12u);
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3d f = unit_face_normal(m, t);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(m.normals[m.indices[3 * t + k]], f);
    }
  }
}

TEST(ProceduralMesh, TorusVertexLayoutIsAsDocumented) {
  // Vertex (i, j) at index i * minor_segments + j, ring radius 1 + 0.4 cos(w).
  const MeshData m = make_torus(1, 0.4, 48, 24);
  ASSERT_EQ(m.positions.size(), 48u * 24u);
  EXPECT_EQ(m.triangle_count(), 2304u);
  const Vec3d& p = m.positions[12 * 24 + 6];  // u = 90 degrees, w = 90 degrees
  EXPECT_NEAR(p[0], 0, 1e-12);
  EXPECT_NEAR(p[1], 1, 1e-12);
  EXPECT_NEAR(p[2], 0.4, 1e-12);
}

}  // namespace
}  // namespace fxr::scene
