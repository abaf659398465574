// Progressive refinement: residuals per shot, the iteration cap, and the energy balance
// (emitted = absorbed + escaped + unshot) in a closed box and between two open plates.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fxr/radiosity/progressive_solver.hpp"
#include "radiosity_test_support.hpp"

namespace fxr::radiosity {
namespace {

double channel_sum(const Rgbd& v) { return v[0] + v[1] + v[2]; }

using test::patches_of;

class ClosedBoxSolve : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new PatchMesh(patches_of(test::closed_box(1, kReflectance, 1), 0.36));
    FormFactorCaster caster(*mesh_, FormFactorOptions{});
    SolverOptions options;
    options.tolerance = 1e-4;
    reports_ = new std::vector<IterationReport>();
    solution_ = new Solution(solve_progressive(
        *mesh_, &caster, options, [](const IterationReport& r) { reports_->push_back(r); }));
  }
  static void TearDownTestSuite() {
    delete mesh_;
    delete solution_;
    delete reports_;
  }
  static constexpr double kReflectance = 0.5;
  static PatchMesh* mesh_;
  static Solution* solution_;
  static std::vector<IterationReport>* reports_;
};
PatchMesh* ClosedBoxSolve::mesh_ = nullptr;
Solution* ClosedBoxSolve::solution_ = nullptr;
std::vector<IterationReport>* ClosedBoxSolve::reports_ = nullptr;

TEST_F(ClosedBoxSolve, ConvergesWithANonIncreasingResidualReportedEveryShot) {
  const Solution& s = *solution_;
  ASSERT_TRUE(s.converged) << "residual " << s.residuals.back() << " after " << s.iterations;
  ASSERT_EQ(s.residuals.size(), s.iterations);
  ASSERT_EQ(reports_->size(), s.iterations);
  for (uint32_t k = 0; k < s.iterations; ++k) {
    EXPECT_EQ((*reports_)[k].iteration, k + 1);
    EXPECT_EQ((*reports_)[k].residual, s.residuals[k]);
    if (k > 0) {
      EXPECT_LE(s.residuals[k], s.residuals[k - 1] * (1 + 1e-12)) << "shot " << k + 1;
    }
  }
  EXPECT_LT(s.residuals.back(), 1e-4);
  EXPECT_GE(s.residuals[s.iterations - 2], 1e-4);  // it stopped at the first one below
  std::printf("closed box: %zu patches, %u shots, %u rows, residual %.3g\n", mesh_->patches.size(),
              s.iterations, s.rows_computed, s.residuals.back());
}

TEST_F(ClosedBoxSolve, EnergyIsConservedAndNothingEscapes) {
  const Solution& s = *solution_;
  const double emitted = channel_sum(s.emitted_power);
  const double absorbed = channel_sum(s.absorbed_power);
  const double escaped = channel_sum(s.escaped_power);
  const double unshot = channel_sum(s.unshot_power);
  EXPECT_NEAR(emitted, 3.0, 1e-12);  // the unit ceiling emits 1 per channel
  EXPECT_NEAR(absorbed + escaped + unshot, emitted, 1e-9 * emitted)
      << "absorbed " << absorbed << " escaped " << escaped << " unshot " << unshot;
  // A closed box: what escapes is only the row sums' error.
  EXPECT_LT(std::fabs(escaped), 0.005 * emitted) << "escaped " << escaped;
  EXPECT_NEAR(absorbed, emitted, 0.005 * emitted) << "absorbed " << absorbed;
  // Independently of the bookkeeping: with one reflectance rho everywhere, every bounce keeps
  // rho of the power, so sum A B = emitted / (1 - rho) and B = E + rho H per patch.
  double exitance = 0;
  for (size_t i = 0; i < mesh_->patches.size(); ++i) {
    const Patch& p = mesh_->patches[i];
    exitance += p.area * channel_sum(s.radiosity[i]);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(s.radiosity[i][c], p.emission[c] + kReflectance * s.irradiance[i][c], 1e-12)
          << "patch " << i;
    }
  }
  const double expected = emitted / (1 - kReflectance);
  EXPECT_NEAR(exitance, expected, 0.005 * expected) << "sum A B " << exitance;
  std::printf(
      "closed box: emitted %.6f absorbed %.6f escaped %.3g unshot %.3g; sum A B %.6f, "
      "emitted / (1 - rho) %.6f\n",
      emitted, absorbed, escaped, unshot, exitance, expected);
}

TEST(Solver, OpenPlatesLoseWhatTheFormFactorMisses) {
  // A unit emitter facing a black unit receiver at distance 1: the receiver absorbs
  // F_12 of the power, the rest escapes (closed form of parallel opposed squares).
  scene::Scene s;
  s.objects.push_back(test::rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 1));
  s.objects.push_back(test::rectangle({0, 0, 1}, {0, 1, 0}, {1, 0, 0}, 0, 0));
  const PatchMesh mesh = patches_of(s, 0.25);
  FormFactorCaster caster(mesh, FormFactorOptions{});
  const Solution sol = solve_progressive(mesh, &caster, SolverOptions{});
  const double f = test::parallel_rectangles_form_factor(1, 1, 1);
  const double emitted = channel_sum(sol.emitted_power);
  const double absorbed = channel_sum(sol.absorbed_power);
  const double escaped = channel_sum(sol.escaped_power);
  EXPECT_TRUE(sol.converged);
  EXPECT_EQ(sol.iterations, 72u);  // every emitter patch once; black patches reflect nothing
  EXPECT_NEAR(absorbed, f * emitted, 0.005 * emitted) << "absorbed " << absorbed;
  EXPECT_NEAR(escaped, (1 - f) * emitted, 0.005 * emitted) << "escaped " << escaped;
  EXPECT_NEAR(absorbed + escaped, emitted, 1e-12 * emitted);
}

TEST(Solver, IterationCapStopsUnconverged) {
  const PatchMesh mesh = patches_of(test::closed_box(1, 0.9, 1), 1.5);
  FormFactorCaster caster(mesh, FormFactorOptions{});
  SolverOptions options;
  options.max_iterations = 3;
  const Solution s = solve_progressive(mesh, &caster, options);
  EXPECT_EQ(s.iterations, 3u);
  EXPECT_FALSE(s.converged);
  ASSERT_EQ(s.residuals.size(), 3u);
  EXPECT_GT(s.residuals[2], 1e-3);
}

TEST(Solver, NothingEmittingIsConvergedAtOnce) {
  const PatchMesh mesh = patches_of(test::closed_box(1, 0.5, 0), 1.5);
  FormFactorCaster caster(mesh, FormFactorOptions{});
  const Solution s = solve_progressive(mesh, &caster, SolverOptions{});
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.iterations, 0u);
  EXPECT_EQ(caster.rays_cast(), 0u);
}

}  // namespace
}  // namespace fxr::radiosity
