// One list of built-in scenes (builtin_scene_list()): every command renders each of them, and
// every help text that names built-in scenes names exactly these.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render/scene_source.hpp"
#include "test_support.hpp"

namespace fxr::test {
namespace {

TEST(BuiltinScenes, OneListWithThePinwheel) {
  const std::vector<std::string> names = tools::builtin_scene_list();
  EXPECT_EQ(names, (std::vector<std::string>{"demo", "torus-2304", "shapes", "pinwheel"}));
  EXPECT_EQ(tools::builtin_scene_text(), "demo, torus-2304, shapes, pinwheel");
}

TEST(BuiltinScenes, EveryHelpTextNamesTheList) {
  TempDir dir;
  const std::string list = "(" + tools::builtin_scene_text() + ")";
  for (const char* command : {"run", "render", "bench", "compare"}) {
    const RunResult r = run_fxr({command, "--help"}, dir);
    ASSERT_EQ(r.exit_code, 0) << command << ": " << r.err;
    EXPECT_NE(r.out.find("built-in scene " + list), std::string::npos)
        << "fxr " << command << " --help does not name " << list << ":\n"
        << r.out;
  }
}

TEST(BuiltinScenes, EveryCommandRendersEveryScene) {
  TempDir dir;
  for (const std::string& scene : tools::builtin_scene_list()) {
    RunResult r = run_fxr({"run", "--scene", scene, "--frames", "1", "--display", "file", "--size",
                           "32x24", "--no-video", "--out", dir.file("run-" + scene)},
                          dir);
    EXPECT_EQ(r.exit_code, 0) << "fxr run --scene " << scene << ": " << r.err;
    EXPECT_TRUE(file_exists(dir.file("run-" + scene + "/frame_000.png"))) << scene;

    const std::string png = dir.file("render-" + scene + ".png");
    r = run_fxr({"render", scene, "-o", png, "--size", "32x24"}, dir);
    EXPECT_EQ(r.exit_code, 0) << "fxr render " << scene << ": " << r.err;
    EXPECT_TRUE(file_exists(png)) << scene;
    r = run_fxr({"render", scene, "-o", dir.file("ref-" + scene + ".png"), "--size", "32x24",
                 "--reference"},
                dir);
    EXPECT_EQ(r.exit_code, 0) << "fxr render --reference " << scene << ": " << r.err;

    r = run_fxr({"bench", scene, "--frames", "1", "--size", "32x24"}, dir);
    EXPECT_EQ(r.exit_code, 0) << "fxr bench " << scene << ": " << r.err;
    EXPECT_NE(r.out.find("scene " + scene + "\nsize 32x24\n"), std::string::npos) << r.out;

    r = run_fxr({"compare", "--scene", scene}, dir);
    EXPECT_EQ(r.exit_code, 0) << "fxr compare --scene " << scene << ": " << r.err << r.out;
    EXPECT_NE(r.out.find("PASS"), std::string::npos) << scene << ":\n" << r.out;
  }
}

TEST(BuiltinScenes, PinwheelRefusesTheMeshOptions) {
  TempDir dir;
  RunResult r = run_fxr({"render", "pinwheel", "-o", dir.file("p.png"), "--shading", "phong"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--shading and --perspective do not apply"), std::string::npos) << r.err;
  r = run_fxr({"bench", "pinwheel", "--compact"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--compact do not apply"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir.file("p.png")));
  // Its vertices are snapped for 8 bits whatever --profile says, and bench says so.
  r = run_fxr({"bench", "pinwheel", "--frames", "1", "--profile", "32"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nprofile 64\n"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace fxr::test
