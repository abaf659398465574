// `fxr compare --scene` judges the vertex stage by the documented bounds unless told
// otherwise, and a mesh in tiny units scaled up is as precise as one in world units.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "fxr/compare/vertex_bounds.hpp"
#include "test_support.hpp"

namespace fxr::test {
namespace {

/// "screen position: max X subpixels" of a compare --scene report.
double reported_position_error(const std::string& report) {
  const std::string key = "screen position: max ";
  const std::size_t at = report.find(key);
  EXPECT_NE(at, std::string::npos) << report;
  return at == std::string::npos ? -1 : std::strtod(report.c_str() + at + key.size(), nullptr);
}

/// A torus of ring radius `major` (tube 0.4 major) scaled by `scale`: the same object for
/// every major * scale.
std::string torus_scene(double major, double scale) {
  return R"({"version": 1, "width": 240, "height": 240,
    "camera": {"eye": [0, 0.6, 3], "fovy": 45},
    "lights": [{"type": "directional", "direction": [0.3, 0.5, 1]}],
    "objects": [{"mesh": {"type": "torus", "major": )" +
         std::to_string(major) + R"(, "minor": )" + std::to_string(0.4 * major) +
         R"(, "segments": [48, 24]},
      "scale": )" +
         std::to_string(scale) + R"(, "spin": [{"axis": "x", "degrees_per_frame": 20}]}]})";
}

TEST(CompareDefaults, MeshInTinyUnitsScaledUpMeetsTheBound) {
  TempDir dir;
  write_text(dir.file("world.json"), torus_scene(1, 1));
  write_text(dir.file("tiny.json"), torus_scene(0.01, 100));
  for (const char* frame : {"0", "3"}) {
    const RunResult world =
        run_fxr({"compare", "--scene", dir.file("world.json"), "--frame", frame}, dir);
    const RunResult tiny =
        run_fxr({"compare", "--scene", dir.file("tiny.json"), "--frame", frame}, dir);
    EXPECT_EQ(world.exit_code, 0) << world.out << world.err;
    EXPECT_EQ(tiny.exit_code, 0) << tiny.out << tiny.err;
    const double w = reported_position_error(world.out);
    const double t = reported_position_error(tiny.out);
    EXPECT_LE(t, compare::kVertexBounds64.position) << "frame " << frame << ", world units: " << w;
    EXPECT_LE(t, w + 0.05) << "frame " << frame;
  }
}

TEST(CompareDefaults, TheDocumentedBoundsJudgeByDefault) {
  TempDir dir;
  // shapes' worst vertex: 1.678 subpixels (64-bit), 0.508 (32-bit).
  RunResult r = run_fxr({"compare", "--scene", "shapes"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  // A limit below the error fails with both numbers; a negative one is not checked.
  r = run_fxr({"compare", "--scene", "shapes", "--max-position-error", "1"}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("vertex stage: position error 1.678"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("> 1.0000 subpixels"), std::string::npos) << r.out;
  r = run_fxr({"compare", "--scene", "shapes", "--max-vertex-colour-error", "0.001"}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("vertex stage: colour error"), std::string::npos) << r.out;
  r = run_fxr({"compare", "--scene", "shapes", "--max-vertex-depth-error", "0.001"}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("vertex stage: depth error"), std::string::npos) << r.out;
  // The help names the shared bounds.
  r = run_fxr({"compare", "--help"}, dir);
  EXPECT_NE(r.out.find("documented bound, 1.75, or 0.6 with --profile 32"), std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace fxr::test
