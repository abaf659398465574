// Bad scenes and meshes through `fxr render`: a missing scene file, a wrong type,
// a NaN coordinate, an empty mesh and an out-of-range index each give a one-line message
// naming the file (and the key), exit status 1, and write nothing: no output file, no
// temporary file left in the output folder.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "test_support.hpp"

namespace {

using fxr::test::TempDir;

struct BadCase {
  const char* name;
  const char* scene_json;            ///< null: the scene file is missing
  const char* mesh_obj;              ///< written as mesh.obj when not null
  std::vector<const char*> message;  ///< parts the error must contain
};

constexpr const char* kMeshScene =
    R"({"width": 32, "height": 32, "objects": [{"mesh": "mesh.obj"}]})";

TEST(BadScenes, RenderFailsWithAClearMessageAndWritesNothing) {
  const std::vector<BadCase> cases = {
      {"missing scene file", nullptr, nullptr, {"missing.json"}},
      {"wrong type", R"({"width": "96"})", nullptr, {"width", "expected"}},
      {"wrong type in an object",
       R"({"objects": [{"mesh": {"type": "cube", "size": [1]}}]})",
       nullptr,
       {"objects[0].mesh.size"}},
      {"NaN coordinate",
       kMeshScene,
       "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n",
       {"objects[0].mesh", "mesh.obj"}},
      {"empty mesh", kMeshScene, "v 0 0 0\nv 1 0 0\nv 0 1 0\n", {"objects[0].mesh", "mesh.obj"}},
      {"index out of range",
       kMeshScene,
       "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n",
       {"objects[0].mesh", "mesh.obj"}},
      {"missing mesh file",
       R"({"objects": [{"mesh": "nowhere.obj"}]})",
       nullptr,
       {"objects[0].mesh", "nowhere.obj"}},
      {"NaN-like number", R"({"camera": {"fovy": 1e999}})", nullptr, {"scene.json"}},
  };
  for (const BadCase& c : cases) {
    TempDir dir;
    const std::string scene = dir.file(c.scene_json != nullptr ? "scene.json" : "missing.json");
    if (c.scene_json != nullptr) {
      fxr::test::write_text(scene, c.scene_json);
    }
    if (c.mesh_obj != nullptr) {
      fxr::test::write_text(dir.file("mesh.obj"), c.mesh_obj);
    }
    const std::vector<std::string> before = dir.entries();
    for (const char* out : {"out.png", "frames.png"}) {
      std::vector<std::string> args = {"render", scene, "-o", dir.file(out)};
      if (std::string(out) == "frames.png") {
        args.insert(args.end(), {"--frames", "3"});
      }
      const fxr::test::RunResult r = fxr::test::run_fxr(args, dir);
      EXPECT_EQ(r.exit_code, 1) << c.name << ": " << r.err;
      for (const char* part : c.message) {
        EXPECT_NE(r.err.find(part), std::string::npos)
            << c.name << ": the message should name \"" << part << "\": " << r.err;
      }
      EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << c.name << ": one line: " << r.err;
      EXPECT_EQ(dir.entries(), before) << c.name << ": files were written";
    }
  }
}

}  // namespace
