// The fixed-point vertex stage against double precision (docs/contract.md rule 10: its
// measured error is documented and reported stage by stage). Over frames 0..99 of every built-in
// scene, the core's snapped screen positions and lit colours are compared with the reference's
// unsnapped double values, in each profile (rule 12: the 32-bit one projects with one reciprocal
// of w); the bounds below sit just above the measured maxima (printed by the test), so a change
// that makes the vertex stage less precise fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "fxr/compare/stage_compare.hpp"
#include "fxr/compare/vertex_bounds.hpp"
#include "fxr/scene/fixed_scene.hpp"
#include "fxr/scene/scene.hpp"

namespace {

// Measured (see the test's output): keep these just above the figures it prints.
// Measured on x86-64 over every built-in scene, frames 0..99 (the core is bit-exact on every
// target; the double side may differ by ulps). The 64-bit profile (S = 8): position 1.678
// subpixels (shapes, a floor vertex off the screen; 1.432 for vertices on the screen,
// torus-2304), lit colour 0.0160 LSB (demo, its point light), window depth 0.271 D16 LSB
// (torus-2304).
// The bounds themselves: fxr::compare::kVertexBounds64 and kVertexBounds32 (vertex_bounds.hpp).
using Bounds = fxr::compare::VertexStageBounds;
constexpr const Bounds& kProfile64Bounds = fxr::compare::kVertexBounds64;
// The 32-bit profile (S = 4, its projection from one reciprocal of w, clipping.hpp): position
// 0.545 subpixels (demo, on the screen; the reciprocal adds less than 1e-4 to the exact divide),
// lit colour and window depth as above (0.0160 LSB, 0.271 D16 LSB: the same lighting, and the
// depth's error is the clip coordinates').
constexpr const Bounds& kProfile32Bounds = fxr::compare::kVertexBounds32;
constexpr uint32_t kFrames = 100;

struct Sweep {
  const char* scene;
  uint32_t frames;
};

void sweep_every_scene(int subpixel_bits, const Bounds& bounds) {
  double max_pos = 0;
  double max_pos_on_screen = 0;
  uint64_t on_screen = 0;
  double max_colour = 0;
  double max_depth = 0;
  double sum_pos = 0;
  double sum_colour = 0;
  uint64_t compared = 0;
  uint64_t snapped_differently = 0;
  fxr::compare::VertexSample worst_pos;
  fxr::compare::VertexSample worst_colour;
  std::string worst_pos_where;
  std::string worst_colour_where;
  const std::string profile = subpixel_bits == fxr::kProfile32 ? "32-bit" : "64-bit";
  for (const std::string& name : fxr::scene::builtin_scene_names()) {
    const Sweep s{name.c_str(), kFrames};
    const auto scene = fxr::scene::builtin_scene(name);
    ASSERT_TRUE(scene.has_value());
    fxr::scene::FixedScene fixed;
    std::string error;
    ASSERT_TRUE(fixed.load(*scene, &error)) << error;
    double scene_pos = 0;
    double scene_colour = 0;
    for (uint32_t k = 0; k < s.frames; ++k) {
      const auto r = fxr::compare::compare_vertex_stage(*scene, fixed, k, subpixel_bits);
      scene_pos = std::max(scene_pos, r.max_position_error);
      scene_colour = std::max(scene_colour, r.max_colour_error);
      ASSERT_GT(r.compared, 0u);
      compared += r.compared;
      snapped_differently += r.snapped_differently;
      sum_pos += r.mean_position_error * static_cast<double>(r.compared);
      sum_colour += r.mean_colour_error * static_cast<double>(r.compared);
      max_depth = std::max(max_depth, r.max_depth_error);
      max_pos_on_screen = std::max(max_pos_on_screen, r.max_position_error_on_screen);
      on_screen += r.on_screen;
      const std::string where = std::string(s.scene) + " frame " + std::to_string(k);
      if (r.max_position_error > max_pos) {
        max_pos = r.max_position_error;
        worst_pos = r.worst_position;
        worst_pos_where = where;
      }
      if (r.max_colour_error > max_colour) {
        max_colour = r.max_colour_error;
        worst_colour = r.worst_colour;
        worst_colour_where = where;
      }
    }
    std::cout << "[reference] " << profile << " " << s.scene << " frames 0.." << s.frames - 1
              << ": max position error " << scene_pos << " subpixels, max colour error "
              << scene_colour << " LSB\n";
  }
  std::cout << "[reference] " << profile << " profile (S = " << subpixel_bits
            << "), vertex stage over " << compared << " vertices:\n"
            << "[reference]   screen position: max " << max_pos << " subpixels (mean "
            << sum_pos / static_cast<double>(compared) << "), at " << worst_pos_where << " object "
            << worst_pos.object << " vertex " << worst_pos.vertex << "; " << snapped_differently
            << " vertices snap differently from double\n"
            << "[reference]   on screen (" << on_screen << " vertices): max " << max_pos_on_screen
            << " subpixels\n"
            << "[reference]   lit colour: max " << max_colour << " LSB (mean "
            << sum_colour / static_cast<double>(compared) << "), at " << worst_colour_where
            << " object " << worst_colour.object << " vertex " << worst_colour.vertex << "\n"
            << "[reference]   window depth: max " << max_depth << " D16 LSB\n";
  EXPECT_LE(max_pos, bounds.position);
  EXPECT_LE(max_pos_on_screen, bounds.position_on_screen);
  EXPECT_LE(max_colour, bounds.colour);
  EXPECT_LE(max_depth, bounds.depth);
  // Snapping alone puts a vertex up to half a subpixel from its exact position.
  EXPECT_GE(max_pos, 0.25);
}

TEST(VertexStage, ErrorAgainstDoubleStaysWithinTheMeasuredBounds) {
  sweep_every_scene(fxr::kProfile64, kProfile64Bounds);
}

TEST(VertexStage, ErrorAgainstDoubleStaysWithinTheMeasuredBoundsInThe32BitProfile) {
  sweep_every_scene(fxr::kProfile32, kProfile32Bounds);
}

/// The largest position error over frames 0..frames-1 of `scene`, its first object's mesh
/// divided by `units` and its scale multiplied by it (the same world-space object, written in
/// other units).
double max_position_error_in_units(const char* name, double units, uint32_t frames) {
  auto scene = fxr::scene::builtin_scene(name);
  EXPECT_TRUE(scene.has_value());
  fxr::scene::ObjectDesc& obj = scene->objects.at(0);
  for (fxr::scene::Vec3d& p : obj.mesh.positions) {
    for (double& c : p) {
      c /= units;
    }
  }
  obj.scale *= units;
  fxr::scene::FixedScene fixed;
  std::string error;
  EXPECT_TRUE(fixed.load(*scene, &error)) << error;
  double worst = 0;
  for (uint32_t k = 0; k < frames; ++k) {
    worst =
        std::max(worst, fxr::compare::compare_vertex_stage(*scene, fixed, k).max_position_error);
  }
  return worst;
}

// The vertex precision does not depend on the mesh's units: a mesh written in hundredths (or
// in twelfths, like a scan in metres shown x12) and scaled back up meets the same bound as
// the mesh in world units, and errs about as much.
TEST(VertexStage, PrecisionDoesNotDependOnTheMeshUnits) {
  const double world = max_position_error_in_units("torus-2304", 1, 10);
  for (double units : {100.0, 12.0}) {
    const double scaled = max_position_error_in_units("torus-2304", units, 10);
    std::cout << "[reference] torus-2304 in units of 1/" << units << ", scaled x" << units
              << ": max position error " << scaled << " subpixels (world units: " << world << ")\n";
    EXPECT_LE(scaled, kProfile64Bounds.position) << "mesh in units of 1/" << units;
    EXPECT_LE(scaled, world + 0.05) << "mesh in units of 1/" << units;
  }
}

/// The number after `cell_start` in the last cell of the line of `path` that starts with
/// `row` (a table row of the docs), or -1.
double documented_bound(const std::string& path, const std::string& row, char after = '|') {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(row, 0) != 0) {
      continue;
    }
    const std::size_t end = line.find_last_of('|');
    const std::size_t start = line.find_last_of('|', end - 1);
    const std::string cell = line.substr(start + 1, end - start - 1);
    const std::size_t at = after == '|' ? 0 : cell.find(after) + 1;
    return std::strtod(cell.c_str() + at, nullptr);
  }
  ADD_FAILURE() << path << ": no row starting with '" << row << "'";
  return -1;
}

// The README's and the contract's tables print the bounds of vertex_bounds.hpp (what the
// tests enforce and `fxr compare --scene` applies by default).
TEST(VertexStage, TheDocumentsTablesPrintTheSharedBounds) {
  const std::string readme = std::string(FXR_SOURCE_DIR) + "/README.md";
  const std::string contract = std::string(FXR_SOURCE_DIR) + "/docs/contract.md";
  const Bounds& b = kProfile64Bounds;
  const Bounds& n = kProfile32Bounds;
  EXPECT_EQ(documented_bound(readme, "| screen position (before snapping) |"), b.position);
  EXPECT_EQ(documented_bound(readme, "| screen position (before snapping) |", '('),
            b.position_on_screen);
  EXPECT_EQ(documented_bound(readme, "| lit colour |"), b.colour);
  EXPECT_EQ(documented_bound(readme, "| window depth |"), b.depth);
  EXPECT_EQ(documented_bound(contract, "| screen position before snapping |"), b.position);
  EXPECT_EQ(documented_bound(contract, "| screen position before snapping |", '('),
            b.position_on_screen);
  EXPECT_EQ(documented_bound(contract, "| lit colour |"), b.colour);
  EXPECT_EQ(documented_bound(contract, "| window depth |"), b.depth);
  EXPECT_EQ(documented_bound(contract, "| 32-bit profile: screen position before snapping"),
            n.position);
  EXPECT_EQ(documented_bound(contract, "| 32-bit profile: screen position before snapping", '('),
            n.position_on_screen);
  EXPECT_EQ(documented_bound(contract, "| 32-bit profile: window depth |"), n.depth);
}

// Regression: mat4_transform_point formed its translation term as `int64_t{m[i][3]} << 16`,
// a left shift of a negative value (undefined in C++17) for every negative translation, so
// every scene whose camera is not at the origin (torus-2304's eye at z = 3.2 gives m[2][3] =
// -209715) aborted under the debug preset's UBSan. Fixed in the core (9c5b7e5, a multiply);
// this is the smallest input that showed it.
TEST(CoreVertexStage, TransformPointWithNegativeTranslationIsDefined) {
  const fxr::Mat4 m = fxr::mat4_translate(fxr::Vec3{-3 * fxr::kOneQ16, 0, 0});
  const fxr::Vec4 p = fxr::mat4_transform_point(m, fxr::Vec3{fxr::kOneQ16, 0, 0});
  EXPECT_EQ(p.x, -2 * fxr::kOneQ16);
  EXPECT_EQ(p.w, fxr::kOneQ16);
}

}  // namespace
