// Form factors against closed forms (parallel opposed and perpendicular rectangles), the
// analytic point-to-polygon kernel, and the row sums of a closed box.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fxr/radiosity/form_factors.hpp"
#include "radiosity_test_support.hpp"

namespace fxr::radiosity {
namespace {

using test::object_form_factor;

using test::parallel_squares;
using test::patches_of;
using test::perpendicular_squares;

TEST(ClosedForms, KnownValuesAndLimits) {
  // Unit squares: both are 0.1998 and 0.2000 to four places in the tables of view factors.
  EXPECT_NEAR(test::parallel_rectangles_form_factor(1, 1, 1), 0.19982, 1e-5);
  EXPECT_NEAR(test::perpendicular_rectangles_form_factor(1, 1, 1), 0.20004, 1e-5);
  // Close plates see only each other; a wall of unbounded height takes half the floor's.
  EXPECT_NEAR(test::parallel_rectangles_form_factor(1, 1, 1e-4), 1, 2e-4);
  EXPECT_NEAR(test::perpendicular_rectangles_form_factor(1e-4, 1e4, 1), 0.5, 1e-3);
}

TEST(PointToTriangle, CentredSquareAndClipping) {
  // A square of side 2a at distance 1 over the point, as two triangles. Its four quarters
  // are rectangles a x a with a corner over the point, each (corner form of the point-to-
  // parallel-rectangle factor) (1/2pi) * 2 * s * atan(s), s = a / sqrt(1 + a^2).
  const double a = 1;
  const std::array<Vec3d, 3> t1{{{-a, -a, 1}, {a, -a, 1}, {a, a, 1}}};
  const std::array<Vec3d, 3> t2{{{-a, -a, 1}, {a, a, 1}, {-a, a, 1}}};
  const Vec3d x{0, 0, 0};
  const Vec3d up{0, 0, 1};
  const double f =
      point_to_triangle_form_factor(x, up, t1) + point_to_triangle_form_factor(x, up, t2);
  const double s = a / std::sqrt(1 + a * a);
  const double expected = 4 / (2 * 3.14159265358979323846) * 2 * s * std::atan(s);
  EXPECT_NEAR(f, expected, 1e-14) << "f " << f << " expected " << expected;
  // Facing away sees nothing; the part behind the tangent plane is clipped off: the
  // straddling triangle counts as its part with z >= 0.
  EXPECT_EQ(point_to_triangle_form_factor(x, {0, 0, -1}, t1), 0);
  const std::array<Vec3d, 3> straddling{{{1, -1, -1}, {1, 1, -1}, {1, 0, 1}}};
  const std::array<Vec3d, 3> front_part{{{1, -0.5, 0}, {1, 0.5, 0}, {1, 0, 1}}};
  const double clipped = point_to_triangle_form_factor(x, up, straddling);
  const double part = point_to_triangle_form_factor(x, up, front_part);
  EXPECT_GT(part, 0);
  EXPECT_NEAR(clipped, part, 1e-15) << "clipped " << clipped << ", front part " << part;
}

struct Measured {
  double value;
  double expected;
  double relative_error() const { return std::fabs(value - expected) / expected; }
};

Measured parallel(double d, const FormFactorOptions& options, double max_edge) {
  const PatchMesh mesh = patches_of(parallel_squares(d), max_edge);
  FormFactorCaster caster(mesh, options);
  return {object_form_factor(mesh, &caster, 0, 1), test::parallel_rectangles_form_factor(1, 1, d)};
}

Measured perpendicular(const FormFactorOptions& options, double max_edge) {
  const PatchMesh mesh = patches_of(perpendicular_squares(), max_edge);
  FormFactorCaster caster(mesh, options);
  return {object_form_factor(mesh, &caster, 0, 1),
          test::perpendicular_rectangles_form_factor(1, 1, 1)};
}

TEST(FormFactors, ParallelOpposedUnitSquaresWithinOnePercent) {
  const FormFactorOptions options;  // the defaults: 9 points, 4 rays each
  for (double d : {0.25, 0.5, 1.0, 2.0, 4.0}) {
    const Measured m = parallel(d, options, 0.25);
    std::printf("parallel d=%g: F=%.6f closed form %.6f relative error %.3g%%\n", d, m.value,
                m.expected, 100 * m.relative_error());
    EXPECT_LT(m.relative_error(), 0.01)
        << "d " << d << ": F " << m.value << ", closed form " << m.expected;
  }
}

TEST(FormFactors, PerpendicularUnitSquaresSharingAnEdgeWithinOnePercent) {
  const FormFactorOptions options;
  const Measured m = perpendicular(options, 0.25);
  std::printf("perpendicular: F=%.6f closed form %.6f relative error %.3g%%\n", m.value, m.expected,
              100 * m.relative_error());
  EXPECT_LT(m.relative_error(), 0.01) << "F " << m.value << ", closed form " << m.expected;
}

TEST(FormFactors, PointToPointKernelIsWorseAtTheSharedEdge) {
  // The plain double sum, same points: its kernel is unbounded where the squares meet. The
  // test records the errors of both kernels and that the default one is the better there.
  FormFactorOptions point_to_point;
  point_to_point.kernel = FormFactorKernel::kPointToPoint;
  const Measured pp = perpendicular(point_to_point, 0.25);
  const Measured pp_parallel = parallel(1, point_to_point, 0.25);
  const Measured def = perpendicular(FormFactorOptions{}, 0.25);
  std::printf("point-to-point: perpendicular F=%.6f (%.3g%%), parallel d=1 F=%.6f (%.3g%%)\n",
              pp.value, 100 * pp.relative_error(), pp_parallel.value,
              100 * pp_parallel.relative_error());
  EXPECT_LT(def.relative_error(), pp.relative_error())
      << "point-to-patch " << def.value << ", point-to-point " << pp.value << ", closed form "
      << def.expected;
  EXPECT_LT(pp_parallel.relative_error(), 0.02) << "F " << pp_parallel.value;
}

TEST(FormFactors, ErrorBySampleCount) {
  // k_s^2 points on the source, k_t^2 = 4 rays each; the squares at max edge 0.25 (72
  // patches each). Every count from 2 up stays within 1 %.
  for (int k = 1; k <= 4; ++k) {
    FormFactorOptions options;
    options.source_samples = k;
    const Measured perp = perpendicular(options, 0.25);
    const Measured par = parallel(1, options, 0.25);
    std::printf("k_s=%d: perpendicular error %.3g%%, parallel d=1 error %.3g%%\n", k,
                100 * perp.relative_error(), 100 * par.relative_error());
    if (k >= 2) {
      EXPECT_LT(perp.relative_error(), 0.01) << "k_s " << k << ": F " << perp.value;
      EXPECT_LT(par.relative_error(), 0.01) << "k_s " << k << ": F " << par.value;
    }
  }
}

TEST(FormFactors, SameSeedSameNumbersOtherSeedOtherNumbers) {
  const PatchMesh mesh = patches_of(perpendicular_squares(), 0.5);
  FormFactorOptions options;
  FormFactorCaster a(mesh, options);
  FormFactorCaster b(mesh, options);
  options.seed = 2;
  FormFactorCaster c(mesh, options);
  EXPECT_EQ(a.row(0), b.row(0));
  EXPECT_NE(a.row(0), c.row(0));
}

TEST(FormFactors, RowsDoNotDependOnTheThreadCount) {
  scene::Scene s = perpendicular_squares();
  s.objects.push_back(test::rectangle({0.2, 0.2, 0.5}, {0.3, 0, 0}, {0, 0.3, 0}, 0, 0));
  const PatchMesh mesh = patches_of(s, 0.25);
  FormFactorOptions options;
  options.threads = 1;
  FormFactorCaster one(mesh, options);
  options.threads = 3;
  FormFactorCaster three(mesh, options);
  for (uint32_t i : {0u, 5u, 80u}) {
    EXPECT_EQ(one.row(i), three.row(i)) << "row " << i;
  }
  EXPECT_EQ(one.rays_cast(), three.rays_cast());
  EXPECT_GT(one.rays_cast(), 0u);
}

TEST(FormFactors, AnOccluderBetweenParallelSquaresBlocksItsShare) {
  // A large plate halfway between two squares at distance 1 hides them from each other.
  scene::Scene s = parallel_squares(1);
  s.objects.push_back(test::rectangle({-5, -5, 0.5}, {10, 0, 0}, {0, 10, 0}, 0, 0));
  const PatchMesh mesh = patches_of(s, 0.5);
  FormFactorCaster caster(mesh, FormFactorOptions{});
  EXPECT_EQ(object_form_factor(mesh, &caster, 0, 1), 0);
  EXPECT_GT(caster.rays_cast(), 0u);
}

TEST(FormFactors, ClosedBoxRowsSumToOneWithinOnePercent) {
  const scene::Scene box = test::closed_box(1, 0.5, 1);
  const PatchMesh mesh = patches_of(box, 0.36);  // 4 x 4 per face triangle: 192 patches
  ASSERT_EQ(mesh.patches.size(), 192u);
  FormFactorCaster caster(mesh, FormFactorOptions{});
  double worst = 1;
  uint32_t worst_patch = 0;
  for (uint32_t i = 0; i < mesh.patches.size(); ++i) {
    double sum = 0;
    for (double f : caster.row(i)) {
      sum += f;
    }
    if (std::fabs(sum - 1) > std::fabs(worst - 1)) {
      worst = sum;
      worst_patch = i;
    }
  }
  std::printf("closed box: 192 patches, worst row sum %.9f (patch %u), %llu rays\n", worst,
              worst_patch, static_cast<unsigned long long>(caster.rays_cast()));
  EXPECT_NEAR(worst, 1, 0.01) << "patch " << worst_patch;
}

}  // namespace
}  // namespace fxr::radiosity
