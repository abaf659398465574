// The hemicube drawn by the fixed-point core: its delta form factors, the closed forms of
// parallel and perpendicular squares, the rows of a closed box, occlusion, and agreement
// with the ray-cast rows on the Cornell box.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fxr/radiosity/form_factors.hpp"
#include "fxr/radiosity/hemicube.hpp"
#include "fxr/radiosity/progressive_solver.hpp"
#include "fxr/scene/scene_file.hpp"
#include "radiosity_test_support.hpp"

namespace fxr::radiosity {
namespace {

using test::object_form_factor_by_rows;
using test::patches_of;

double relative_error(double value, double expected) {
  return std::fabs(value - expected) / expected;
}

double row_sum(const std::vector<double>& f) {
  double sum = 0;
  for (double v : f) {
    sum += v;
  }
  return sum;
}

TEST(Hemicube, DeltaFormFactorsOfTheFiveFacesSumToOne) {
  for (int n : {8, 64, 256}) {
    double total = 0;
    double top = 0;
    for (int face = 0; face < 5; ++face) {
      const std::vector<double> w = hemicube_face_weights(face, n);
      ASSERT_EQ(w.size(), static_cast<size_t>(n) * static_cast<size_t>(face == 0 ? n : n / 2));
      const double sum = row_sum(w);
      total += sum;
      top = face == 0 ? sum : top;
    }
    // The top face is the square of side 2 at distance 1: 4 s atan(s) / (2 pi) * 2 with
    // s = 1 / sqrt(2) (the centred-square case of the point-to-polygon tests).
    const double s = 1 / std::sqrt(2.0);
    EXPECT_NEAR(top, 4 * s * std::atan(s) / 3.14159265358979323846, 1e-12) << "N " << n;
    EXPECT_NEAR(total, 1, 1e-12) << "N " << n;
  }
  // A pixel of area dA next to the top face's centre weighs about dA / pi. On a side face
  // a pixel at height z over the foot, r from the centroid, weighs z dA / (pi r^4): dA / 4 pi
  // at the top edge's middle (z = 1, r^2 = 2), 64 times less at the foot (z = 1/256).
  const double pi = 3.14159265358979323846;
  const double area = 4.0 / (256 * 256);
  const std::vector<double> top = hemicube_face_weights(0, 256);
  EXPECT_NEAR(top[128 * 256 + 128] / (area / pi), 1, 1e-3);
  const std::vector<double> side = hemicube_face_weights(1, 256);
  EXPECT_NEAR(side[0 * 256 + 128] / (area / (4 * pi)), 1, 0.02);
  EXPECT_NEAR(side[127 * 256 + 128] / (area / (256 * pi)), 1, 0.02);
}

TEST(Hemicube, ParallelOpposedUnitSquaresWithinOnePercent) {
  for (double d : {0.25, 0.5, 1.0, 2.0, 4.0}) {
    const PatchMesh mesh = patches_of(test::parallel_squares(d), 0.25);
    HemicubeRenderer hemicube(mesh, HemicubeOptions{128, 0});
    const double f = object_form_factor_by_rows(mesh, &hemicube, 0, 1);
    const double expected = test::parallel_rectangles_form_factor(1, 1, d);
    std::printf("hemicube parallel d=%g: F=%.6f closed form %.6f relative error %.3g%%\n", d, f,
                expected, 100 * relative_error(f, expected));
    EXPECT_LT(relative_error(f, expected), 0.01) << "d " << d << ": F " << f << ", " << expected;
  }
}

TEST(Hemicube, PerpendicularUnitSquaresSharingAnEdgeWithinOnePercent) {
  // One point a patch (the centroid): the patches along the shared edge are what limits it,
  // so finer patches than the ray caster's 3 x 3 points need.
  for (double edge : {0.25, 0.1}) {
    const PatchMesh mesh = patches_of(test::perpendicular_squares(), edge);
    HemicubeRenderer hemicube(mesh, HemicubeOptions{128, 0});
    const double f = object_form_factor_by_rows(mesh, &hemicube, 0, 1);
    const double expected = test::perpendicular_rectangles_form_factor(1, 1, 1);
    std::printf("hemicube perpendicular, max edge %g: F=%.6f closed form %.6f error %.3g%%\n", edge,
                f, expected, 100 * relative_error(f, expected));
    if (edge <= 0.1) {
      EXPECT_LT(relative_error(f, expected), 0.01) << "edge " << edge << ": F " << f;
    }
  }
}

TEST(Hemicube, ClosedBoxRowsSumToOne) {
  const PatchMesh mesh = patches_of(test::closed_box(1, 0.5, 1), 0.36);
  ASSERT_EQ(mesh.patches.size(), 192u);
  HemicubeRenderer hemicube(mesh, HemicubeOptions{64, 0});  // exact at any N
  double worst = 1;
  uint32_t worst_patch = 0;
  for (uint32_t i = 0; i < mesh.patches.size(); ++i) {
    const double sum = row_sum(hemicube.row(i));
    if (std::fabs(sum - 1) > std::fabs(worst - 1)) {
      worst = sum;
      worst_patch = i;
    }
  }
  std::printf("hemicube closed box: worst row sum %.9f (patch %u), %s\n", worst, worst_patch,
              hemicube.work().c_str());
  // Every pixel of a hemicube inside a closed box shows some wall's front.
  EXPECT_NEAR(worst, 1, 1e-3) << "patch " << worst_patch;
}

TEST(Hemicube, AnOccluderBetweenParallelSquaresBlocksItsShare) {
  scene::Scene s = test::parallel_squares(1);
  s.objects.push_back(test::rectangle({-5, -5, 0.5}, {10, 0, 0}, {0, 10, 0}, 0, 0));
  const PatchMesh mesh = patches_of(s, 0.5);
  HemicubeRenderer hemicube(mesh, HemicubeOptions{});
  EXPECT_EQ(object_form_factor_by_rows(mesh, &hemicube, 0, 1), 0);
  // The plate's back faces the lower square: it hides without receiving.
  EXPECT_EQ(object_form_factor_by_rows(mesh, &hemicube, 0, 2), 0);
  // Its front faces the upper square, which sees it fill its hemisphere's middle.
  EXPECT_GT(object_form_factor_by_rows(mesh, &hemicube, 1, 2), 0.9);
}

TEST(Hemicube, RowsDoNotDependOnTheThreadCount) {
  scene::Scene s = test::perpendicular_squares();
  s.objects.push_back(test::rectangle({0.2, 0.2, 0.5}, {0.3, 0, 0}, {0, 0.3, 0}, 0, 0));
  const PatchMesh mesh = patches_of(s, 0.25);
  HemicubeRenderer one(mesh, HemicubeOptions{64, 1});
  HemicubeRenderer five(mesh, HemicubeOptions{64, 5});
  for (uint32_t i : {0u, 5u, 80u}) {
    EXPECT_EQ(one.row(i), five.row(i)) << "row " << i;
  }
  EXPECT_EQ(one.triangles_drawn(), five.triangles_drawn());
  EXPECT_GT(one.triangles_drawn(), 0u);
}

/// The Cornell box example's patches at the bake's default edge.
PatchMesh cornell_patches(double max_edge) {
  scene::Scene s;
  std::string error;
  EXPECT_TRUE(scene::load_scene_file(FXR_SCENE_EXAMPLES_DIR "/cornell-box.json", &s, &error))
      << error;
  return patches_of(s, max_edge);
}

TEST(Hemicube, AgreesWithTheRayCastRowsOnTheCornellBox) {
  const PatchMesh mesh = cornell_patches(0.36);
  HemicubeRenderer hemicube(mesh, HemicubeOptions{});  // N = 256 (at 128: 0.066 below)
  FormFactorOptions cast_options;
  cast_options.source_samples = 1;  // the centroid's point, as the hemicube's
  cast_options.jitter = false;
  cast_options.target_samples = 4;
  FormFactorCaster caster(mesh, cast_options);
  double worst_sum = 0;
  double worst_l1 = 0;
  const uint32_t n = static_cast<uint32_t>(mesh.patches.size());
  for (uint32_t i = 0; i < n; i += 37) {
    const std::vector<double> a = hemicube.row(i);
    const std::vector<double> b = caster.row(i);
    double l1 = 0;
    for (uint32_t j = 0; j < n; ++j) {
      l1 += std::fabs(a[j] - b[j]);
    }
    worst_l1 = std::max(worst_l1, l1);
    worst_sum = std::max(worst_sum, std::fabs(row_sum(a) - row_sum(b)));
  }
  std::printf(
      "Cornell box, %u patches, every 37th row: largest |row sum difference| %.5f, "
      "largest sum_j |F_hemicube - F_rays| %.5f\n",
      n, worst_sum, worst_l1);
  // The two share nothing but the patches: the z-buffer's pixels against rays and the
  // contour formula. Each row's transported fraction agrees within 1 %, and at most 5 % of
  // a row moves between patches (the hemicube's aliasing at patch outlines).
  EXPECT_LT(worst_sum, 0.01);
  EXPECT_LT(worst_l1, 0.05);
}

TEST(Hemicube, ClosedBoxSolvedWithItAbsorbsWhatTheRayCastSolutionAbsorbs) {
  // The closed box of reflectance 0.5, its ceiling emitting: solved with either method's
  // rows, every channel's absorbed power agrees within 0.5 % of the emitted power, and the
  // hemicube's solution balances (absorbed + escaped + unshot = emitted).
  const PatchMesh mesh = patches_of(test::closed_box(1, 0.5, 1), 0.36);
  HemicubeRenderer hemicube(mesh, HemicubeOptions{128, 0});
  FormFactorCaster caster(mesh, FormFactorOptions{});
  const Solution h = solve_progressive(mesh, &hemicube, SolverOptions{});
  const Solution r = solve_progressive(mesh, &caster, SolverOptions{});
  ASSERT_TRUE(h.converged);
  ASSERT_TRUE(r.converged);
  for (int c = 0; c < 3; ++c) {
    const double accounted = h.absorbed_power[c] + h.escaped_power[c] + h.unshot_power[c];
    EXPECT_NEAR(accounted / h.emitted_power[c], 1, 1e-9) << "channel " << c;
    EXPECT_NEAR(h.absorbed_power[c] / h.emitted_power[c], r.absorbed_power[c] / r.emitted_power[c],
                0.005)
        << "channel " << c << ": hemicube " << h.absorbed_power[c] << ", rays "
        << r.absorbed_power[c] << " of " << h.emitted_power[c];
  }
  std::printf(
      "closed box: hemicube %u shots, %s, absorbed %.5f; rays %u shots, %s, absorbed "
      "%.5f (of %.4f)\n",
      h.iterations, hemicube.work().c_str(), h.absorbed_power[0], r.iterations,
      caster.work().c_str(), r.absorbed_power[0], h.emitted_power[0]);
}

}  // namespace
}  // namespace fxr::radiosity
