// Patches: counts, areas, welded vertices, normals, budgets.
#include <gtest/gtest.h>

#include <cmath>

#include "fxr/radiosity/patches.hpp"
#include "fxr/radiosity/sample_pattern.hpp"
#include "fxr/scene/mesh_data.hpp"
#include "radiosity_test_support.hpp"

namespace fxr::radiosity {
namespace {

TEST(Patches, UnitSquareSplitsEachTriangleBySixAndWeldsTheDiagonal) {
  scene::Scene s;
  s.objects.push_back(test::rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0.5, 2));
  PatchMesh mesh;
  std::string error;
  PatchOptions options;
  options.max_edge = 0.25;  // the diagonal, sqrt 2, needs ceil(5.66) = 6 parts
  ASSERT_TRUE(build_patches(s, options, &mesh, &error)) << error;
  EXPECT_EQ(mesh.patches.size(), 2u * 36u);
  // A 6 x 6 lattice of the square, the diagonal's points shared: 7 * 7 vertices.
  EXPECT_EQ(mesh.positions.size(), 49u);
  double area = 0;
  for (const Patch& p : mesh.patches) {
    area += p.area;
    EXPECT_NEAR(p.normal[2], 1, 1e-15)
        << "normal (" << p.normal[0] << ", " << p.normal[1] << ", " << p.normal[2] << ")";
    EXPECT_EQ(p.emission[1], 2);
    EXPECT_EQ(p.reflectance[0], 0.5);
    EXPECT_NEAR(p.area, 1.0 / 72, 1e-15);
  }
  EXPECT_NEAR(area, 1, 1e-13);
}

TEST(Patches, WorldTransformAndDegenerateTrianglesDropped) {
  scene::Scene s;
  scene::ObjectDesc o;
  o.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  o.mesh.indices = {0, 1, 2, 0, 1, 3};  // the second is a line: dropped
  o.translation = {10, 0, 0};
  o.scale = 2;
  s.objects.push_back(o);
  PatchMesh mesh;
  std::string error;
  PatchOptions options;
  options.max_edge = 10;
  ASSERT_TRUE(build_patches(s, options, &mesh, &error)) << error;
  ASSERT_EQ(mesh.patches.size(), 1u);
  EXPECT_EQ(mesh.positions[mesh.patches[0].vertices[1]], (Vec3d{12, 0, 0}));
  EXPECT_NEAR(mesh.patches[0].area, 2, 1e-15);
}

TEST(Patches, CubeCornersStaySplitAcrossFaces) {
  scene::Scene s;
  scene::ObjectDesc o;
  o.mesh = scene::make_cube(1);
  s.objects.push_back(o);
  PatchMesh mesh;
  std::string error;
  PatchOptions options;
  options.max_edge = 0.5;  // diagonal sqrt 2 -> 3 parts: 9 per triangle, 16 vertices a face
  ASSERT_TRUE(build_patches(s, options, &mesh, &error)) << error;
  EXPECT_EQ(mesh.patches.size(), 6u * 2u * 9u);
  EXPECT_EQ(mesh.positions.size(), 6u * 16u);
}

TEST(Patches, BudgetRefusedBeforeAnyPatchIsMade) {
  scene::Scene s;
  s.objects.push_back(test::rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0.5, 0));
  PatchMesh mesh;
  std::string error;
  PatchOptions options;
  options.max_edge = 0.01;  // 142^2 * 2 = 40328 patches
  options.max_patches = 40000;
  EXPECT_FALSE(build_patches(s, options, &mesh, &error));
  EXPECT_EQ(error,
            "patches of at most 0.01 units would be more than 40000 (40328 by object 0): use a "
            "longer edge");
  EXPECT_TRUE(mesh.patches.empty());
  options.max_edge = 0;
  EXPECT_FALSE(build_patches(s, options, &mesh, &error));
  EXPECT_EQ(error, "the patch edge length must be a number > 0, got 0");
}

TEST(SamplePattern, CentroidsAreAnEqualWeightQuadrature) {
  const std::array<Vec3d, 3> t{{{0, 0, 0}, {3, 0, 0}, {0, 3, 0}}};
  const std::vector<Vec3d> points = triangle_samples(t, 3, false, 1, 0);
  ASSERT_EQ(points.size(), 9u);
  double mx = 0;
  double my = 0;
  for (const Vec3d& p : points) {
    mx += p[0] / 9;
    my += p[1] / 9;
  }
  EXPECT_NEAR(mx, 1, 1e-15);  // the triangle's centroid
  EXPECT_NEAR(my, 1, 1e-15);
  EXPECT_NEAR(points[0][0], 1.0 / 3, 1e-15);  // the first cell's centroid
}

TEST(SamplePattern, JitterIsSeededAndStaysInItsCell) {
  const std::array<Vec3d, 3> t{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};
  const std::vector<Vec3d> a = triangle_samples(t, 4, true, 7, 3);
  const std::vector<Vec3d> b = triangle_samples(t, 4, true, 7, 3);
  const std::vector<Vec3d> c = triangle_samples(t, 4, true, 8, 3);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // Cell (0, 0) is the corner triangle x, y >= 0, x + y <= 1/4.
  EXPECT_GE(a[0][0], 0);
  EXPECT_GE(a[0][1], 0);
  EXPECT_LE(a[0][0] + a[0][1], 0.25 + 1e-15) << a[0][0] << " " << a[0][1];
  SplitMix64 rng(0);
  EXPECT_EQ(rng.next(), 0xE220A8397B1DCDAFULL);  // the generator's published first output
}

}  // namespace
}  // namespace fxr::radiosity
