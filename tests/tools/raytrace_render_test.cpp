// `fxr render --raytrace`: the reference's ray tracer writes the frame like any render, -v
// counts its rays, --max-depth and --shadow-samples reach it, and its usage errors (with
// --reference, --band-height, the pinwheel, options out of range) are refused with a message.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fxr/host_sim/image_file.hpp"
#include "test_support.hpp"

namespace fxr::test {
namespace {

TEST(RaytraceRender, WritesTheFrameWithShadows) {
  TempDir dir;
  const std::string traced = dir.file("traced.png");
  const std::string core = dir.file("core.png");
  RunResult r =
      run_fxr({"render", "shapes", "--raytrace", "-o", traced, "--format", "rgb888", "-v"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("shapes (ray traced), 1 frame(s), 30178 fragments"), std::string::npos)
      << r.err;
  // 240 x 240 primary rays; nothing in shapes reflects or refracts.
  EXPECT_NE(r.err.find("; BVH of 404 triangles built in "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" ms; 57600 primary, "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" shadow, 0 reflection, 0 refraction rays traced in "), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(" M rays/s)"), std::string::npos) << r.err;
  r = run_fxr(
      {"render", "shapes", "--shading", "phong", "--perspective", "-o", core, "--format", "rgb888"},
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  host_sim::Image a;
  host_sim::Image b;
  ASSERT_TRUE(host_sim::read_image(traced, &a).ok());
  ASSERT_TRUE(host_sim::read_image(core, &b).ok());
  ASSERT_EQ(a.data.size(), b.data.size());
  // The shadows: the floor under the ball and the cube keeps only its ambient term
  // (26, 32, 31 with both lights blocked) where the core, which has no shadows, lights it.
  size_t ambient_only = 0;
  for (size_t at = 0; at + 2 < a.data.size(); at += 3) {
    if (a.data[at] == 26 && a.data[at + 1] == 32 && a.data[at + 2] == 31 && b.data[at + 1] > 60) {
      ++ambient_only;
    }
  }
  EXPECT_GT(ambient_only, 500u);
}

/// A mirror floor (reflectivity 0.5) under a cube lit by a round light (radius 0.3).
constexpr const char* kMirrorScene = R"({
  "width": 64, "height": 48,
  "camera": {"eye": [0, 1.5, 4], "target": [0, 0.4, 0]},
  "lights": [{"type": "point", "position": [1, 3, 2], "radius": 0.3}],
  "objects": [
    {"mesh": {"type": "plane", "width": 6, "depth": 6},
     "material": {"ambient": [0.1, 0.1, 0.1], "reflectivity": 0.5}},
    {"mesh": {"type": "cube"}, "translation": [0, 0.8, 0],
     "material": {"ambient": [0.2, 0.1, 0.1], "diffuse": [0.9, 0.3, 0.2]}}
  ]
})";

/// The number before `label` in the -v line ("123 reflection" -> 123), or -1.
long count_before(const std::string& line, const std::string& label) {
  const size_t at = line.find(" " + label);
  if (at == std::string::npos) {
    return -1;
  }
  const size_t start = line.rfind(' ', at - 1);
  return std::stol(line.substr(start + 1, at - start - 1));
}

TEST(RaytraceRender, MaxDepthAndShadowSamplesReachTheTracer) {
  TempDir dir;
  write_text(dir.file("mirror.json"), kMirrorScene);
  RunResult r = run_fxr(
      {"render", dir.file("mirror.json"), "--raytrace", "-o", dir.file("a.png"), "-v"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const long reflections = count_before(r.err, "reflection");
  const long shadows = count_before(r.err, "shadow,");
  EXPECT_GT(reflections, 500) << r.err;
  r = run_fxr({"render", dir.file("mirror.json"), "--raytrace", "--max-depth", "0",
               "--shadow-samples", "4", "-o", dir.file("b.png"), "-v"},
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_before(r.err, "reflection"), 0) << r.err;
  // Fewer samples per lit point, and no shadow rays from the mirrored hits.
  EXPECT_GT(count_before(r.err, "shadow,"), 0) << r.err;
  EXPECT_LT(count_before(r.err, "shadow,") * 3, shadows) << r.err;
  EXPECT_NE(read_text(dir.file("a.png")), read_text(dir.file("b.png")));
}

TEST(RaytraceRender, UsageErrors) {
  TempDir dir;
  const std::string out = dir.file("x.png");
  RunResult r = run_fxr({"render", "shapes", "--raytrace", "--reference", "-o", out}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--raytrace"), std::string::npos) << r.err;
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--shading", "flat"}, {"--perspective"}, {"--profile", "32"}}) {
    std::vector<std::string> args = {"render", "shapes", "--raytrace", "-o", out};
    args.insert(args.end(), extra.begin(), extra.end());
    r = run_fxr(args, dir);
    EXPECT_EQ(r.exit_code, 2) << extra[0] << ": " << r.err;
    EXPECT_NE(r.err.find(extra[0]), std::string::npos) << r.err;
  }
  r = run_fxr({"render", "shapes", "--raytrace", "--band-height", "8", "-o", out}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--raytrace draws the whole frame"), std::string::npos) << r.err;
  r = run_fxr({"render", "pinwheel", "--raytrace", "-o", out}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--raytrace needs a built-in or JSON scene"), std::string::npos) << r.err;
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--max-depth", "33"},
                                              {"--max-depth", "-1"},
                                              {"--shadow-samples", "0"},
                                              {"--shadow-samples", "4097"},
                                              {"--max-depth", "two"}}) {
    r = run_fxr({"render", "shapes", "--raytrace", bad[0], bad[1], "-o", out}, dir);
    EXPECT_EQ(r.exit_code, 2) << bad[0] << " " << bad[1] << ": " << r.err;
    EXPECT_NE(r.err.find(bad[0]), std::string::npos) << r.err;
  }
  for (const char* option : {"--max-depth", "--shadow-samples"}) {
    r = run_fxr({"render", "shapes", option, "3", "-o", out}, dir);
    EXPECT_EQ(r.exit_code, 2) << option << ": " << r.err;
    EXPECT_NE(r.err.find(std::string(option) + " requires --raytrace"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(file_exists(out));
  r = run_fxr({"render", "shapes", "--raytrace", "--format", "rgb444", "-o", out}, dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(file_exists(out));
}

}  // namespace
}  // namespace fxr::test
