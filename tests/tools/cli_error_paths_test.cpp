// End to end: every command's error paths exit non-zero with a message and leave no output
// file behind (not a partial file, and not the first of several outputs either), and scenes
// or meshes beyond the budgets are refused with a message naming the budget.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fxr::test {
namespace {

const char* const kTriangle = "0 0 0.5 255 0 0  4 0 0.5 0 255 0  0 4 0.5 0 0 255\n";

// A PLY header without end_header: assimp 5.2's reader never returns on it (fuzz finding).
const std::string kPlyWithoutEndHeader =
    "ply\n"
    "format ascii 1.0\n"
    "eleme-t vertex 3\n"
    "property float x\n"
    "property float y\n"
    "property float z\n"
    "element face 1\n"
    "property list uchar int vertex_index 0nd_header\n"
    "0 0 0\n"
    "1 0 0\n"
    "0 1 0\n"
    "3 0 1 2\n";

// A binary PLY with an unknown property type, on which assimp's triangulation asserts and
// aborts the process unless fxr refuses it first (fuzz finding).
const std::string kPlyUnknownType = std::string(
                                        "ply\n"
                                        "format binary_little_endian 1.0\n"
                                        "element vertex 3\n"
                                        "property float x\n"
                                        "property aolft y\n"
                                        "property float z\n"
                                        "element face 1\n"
                                        "property list uchar int vertex_indices\n"
                                        "end_header\n") +
                                    std::string(30, '\0') + "\x03" + std::string(12, '\0');

TEST(CliErrorPaths, RasterWritesAllOutputsOrNone) {
  TempDir dir;
  write_text(dir.file("t.tris"), kTriangle);
  // The depth output's folder is missing: the frame must not be written either.
  RunResult r = run_fxr({"raster", dir.file("t.tris"), "--size", "4x4", "-o", dir.file("o.png"),
                         "--depth", dir.file("missing/d.pgm"), "--raw", dir.file("o.bin")},
                        dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir.file("missing/d.pgm") + ": cannot create a temporary file"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"t.tris"});
  r = run_fxr({"raster", dir.file("t.tris"), "--size", "4x4", "-o", dir.file("o.png"), "--raw",
               dir.file("t.tris/o.bin")},
              dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("Not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"t.tris"});
  // The same with every folder present writes all three.
  r = run_fxr({"raster", dir.file("t.tris"), "--size", "4x4", "-o", dir.file("o.png"), "--depth",
               dir.file("d.pgm"), "--raw", dir.file("o.bin")},
              dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"d.pgm", "o.bin", "o.png", "t.tris"}));
}

TEST(CliErrorPaths, RenderRefusesBadScenesAndWritesNothing) {
  TempDir dir;
  struct Case {
    const char* name;
    std::string json;
    const char* message;
  };
  // 25 icospheres of 81920 triangles: 2,048,000 > the scene triangle budget of 2,000,000;
  // 17 planes of 251 x 251 vertices: 1,071,017 > the scene vertex budget of 1,048,576.
  std::string many = R"({"objects": [)";
  for (int i = 0; i < 26; ++i) {
    many +=
        std::string(i == 0 ? "" : ", ") + R"({"mesh": {"type": "icosphere", "subdivisions": 6}})";
  }
  many += "]}";
  std::string planes = R"({"objects": [)";
  for (int i = 0; i < 17; ++i) {
    planes +=
        std::string(i == 0 ? "" : ", ") + R"({"mesh": {"type": "plane", "segments": [250, 250]}})";
  }
  planes += "]}";
  write_text(dir.file("hang.ply"), kPlyWithoutEndHeader);
  write_text(dir.file("type.ply"), kPlyUnknownType);
  const Case cases[] = {
      {"truncated.json", R"({"objects": [)", "parse error at line 1"},
      {"unknown.json", R"({"objekts": []})", "unknown key"},
      {"segments.json", R"({"objects": [{"mesh": {"type": "plane", "segments": [300, 300]}}]})",
       "more than the 65535 16-bit indices can address"},
      {"triangle_budget.json", many,
       "objects[24]: the objects so far have 2048000 triangles, more "
       "than the scene triangle budget of 2000000"},
      {"vertex_budget.json", planes,
       "objects[16]: the objects so far have 1071017 vertices, "
       "more than the scene vertex budget of 1048576"},
      {"hang.json", R"({"objects": [{"mesh": "hang.ply"}]})", "PLY header line 3 is malformed"},
      {"type.json", R"({"objects": [{"mesh": "type.ply"}]})", "PLY header line 5 is malformed"},
      {"missing_mesh.json", R"({"objects": [{"mesh": "none.obj"}]})", "none.obj: no such file"},
  };
  std::vector<std::string> inputs = {"hang.ply", "type.ply"};
  for (const Case& c : cases) {
    write_text(dir.file(c.name), c.json);
    inputs.push_back(c.name);
  }
  std::sort(inputs.begin(), inputs.end());
  for (const Case& c : cases) {
    for (const std::vector<std::string>& extra :
         {std::vector<std::string>{}, std::vector<std::string>{"--frames", "3"}}) {
      if (!extra.empty() && c.json.size() > 1000) {
        continue;  // the budget cases cost ~1 s each; one run shows the refusal
      }
      std::vector<std::string> args = {"render", dir.file(c.name), "-o", dir.file("out.png")};
      args.insert(args.end(), extra.begin(), extra.end());
      const RunResult r = run_fxr(args, dir);
      EXPECT_EQ(r.exit_code, 1) << c.name;
      EXPECT_EQ(r.err.rfind(dir.file(c.name) + ": ", 0), 0u) << c.name << ": " << r.err;
      EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
      EXPECT_EQ(dir.entries(), inputs) << c.name;
    }
  }
  // Frames into a folder that does not exist: refused before rendering, nothing written.
  const RunResult r =
      run_fxr({"render", "torus-2304", "-o", dir.file("missing/f.png"), "--frames", "2"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing/f_000.png: cannot create a temporary file"), std::string::npos)
      << r.err;
  EXPECT_EQ(dir.entries(), inputs);
}

TEST(CliErrorPaths, CompareWritesBothReportsOrNeither) {
  TempDir dir;
  ASSERT_EQ(run_fxr({"render", "torus-2304", "-o", dir.file("a.png")}, dir).exit_code, 0);
  RunResult r = run_fxr({"compare", dir.file("a.png"), dir.file("a.png"), "--heatmap",
                         dir.file("heat.png"), "--json", dir.file("missing/r.json")},
                        dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing/r.json: cannot create a temporary file"), std::string::npos)
      << r.err;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.png"});
  write_text(dir.file("bad.png"), "not a png");
  r = run_fxr({"compare", dir.file("a.png"), dir.file("bad.png"), "--heatmap", dir.file("h.png")},
              dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.png"), std::string::npos) << r.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.png", "bad.png"}));
  write_text(dir.file("s.json"), "{");
  r = run_fxr(
      {"compare", "--scene", dir.file("s.json"), "--frame", "0", "--json", dir.file("r.json")},
      dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s.json: parse error"), std::string::npos) << r.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.png", "bad.png", "s.json"}));
}

TEST(CliErrorPaths, ConvertRefusesBadMeshesAndWritesNothing) {
  TempDir dir;
  write_text(dir.file("hang.ply"), kPlyWithoutEndHeader);
  write_text(dir.file("junk.stl"), "solid x\nfacet normal garbage\n");
  write_text(dir.file("tri.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::vector<std::string> inputs = {"hang.ply", "junk.stl", "tri.obj"};
  for (const char* mesh : {"hang.ply", "junk.stl", "none.obj"}) {
    const RunResult r = run_fxr({"convert", dir.file(mesh), "--header", dir.file("m.hpp")}, dir);
    EXPECT_EQ(r.exit_code, 1) << mesh;
    EXPECT_EQ(r.err.rfind(dir.file(mesh) + ": ", 0), 0u) << mesh << ": " << r.err;
    EXPECT_EQ(dir.entries(), inputs) << mesh;
  }
  const RunResult r =
      run_fxr({"convert", dir.file("tri.obj"), "--header", dir.file("missing/m.hpp")}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing/m.hpp"), std::string::npos) << r.err;
  EXPECT_EQ(dir.entries(), inputs);
}

TEST(CliErrorPaths, RunRefusesBadScenesAndWritesNoFrames) {
  TempDir dir;
  write_text(dir.file("hang.ply"), kPlyWithoutEndHeader);
  write_text(dir.file("bad.json"), R"({"objects": [{"mesh": "hang.ply"}]})");
  for (const std::string& scene : {dir.file("bad.json"), std::string("no-such-scene")}) {
    const RunResult r =
        run_fxr({"run", "--scene", scene, "--out", dir.file("out"), "--frames", "2"}, dir);
    EXPECT_EQ(r.exit_code, 1) << scene;
    EXPECT_FALSE(r.err.empty()) << scene;
    EXPECT_FALSE(file_exists(dir.file("out/frame_000.png"))) << scene;
    EXPECT_FALSE(file_exists(dir.file("out/video.y4m"))) << scene;
  }
}

}  // namespace
}  // namespace fxr::test
