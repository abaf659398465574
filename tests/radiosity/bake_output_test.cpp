// Vertex radiosities, PLY bytes, the scene file's `emission`, and `fxr bake` (run_bake).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "commands/bake_command.hpp"
#include "fxr/radiosity/form_factors.hpp"
#include "fxr/radiosity/patches.hpp"
#include "fxr/radiosity/ply_writer.hpp"
#include "fxr/radiosity/progressive_solver.hpp"
#include "fxr/radiosity/vertex_radiosity.hpp"
#include "fxr/scene/scene_file.hpp"
#include "radiosity_test_support.hpp"

namespace fxr::radiosity {
namespace {

const std::string kExamples = FXR_SCENE_EXAMPLES_DIR;

/// Two triangles sharing the edge (1, 2): areas 0.5 and 1.
PatchMesh two_patches() {
  PatchMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 2, 0}};
  Patch a;
  a.vertices = {0, 1, 2};
  a.area = 0.5;
  Patch b;
  b.vertices = {1, 3, 2};
  b.area = 1;
  m.patches = {a, b};
  return m;
}

TEST(VertexRadiosity, AreaWeightedMeanOfThePatchesAround) {
  const PatchMesh m = two_patches();
  const std::vector<Rgbd> v = vertex_radiosity(m, {Rgbd{0.3, 0, 1}, Rgbd{0.6, 0.9, 1}});
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0], (Rgbd{0.3, 0, 1}));
  EXPECT_NEAR(v[1][0], (0.5 * 0.3 + 1 * 0.6) / 1.5, 1e-15);
  EXPECT_NEAR(v[1][1], 0.9 / 1.5, 1e-15);
  EXPECT_EQ(v[3], (Rgbd{0.6, 0.9, 1}));
  const std::vector<Rgb8> c = vertex_colours(v, 1);
  EXPECT_EQ(c[1], (Rgb8{128, 153, 255}));  // 127.5 -> 128 (half up), 153, 255
  EXPECT_EQ(vertex_colours({Rgbd{2, -1, 0.5}}, 0.5)[0], (Rgb8{255, 0, 64}));  // 63.75 -> 64
}

TEST(PlyWriter, BinaryBytesAreTheHeaderThenLittleEndianRecords) {
  const PatchMesh m = two_patches();
  const std::vector<Rgb8> colours = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}};
  const std::vector<uint8_t> bytes =
      ply_bytes(m, colours, PlyEncoding::kBinaryLittleEndian, "test");
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment test\nelement vertex 4\n"
      "property float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      "property uchar green\nproperty uchar blue\nelement face 2\n"
      "property list uchar uint vertex_indices\nend_header\n";
  ASSERT_EQ(bytes.size(), header.size() + 4 * 15 + 2 * 13);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + static_cast<long>(header.size())), header);
  // Vertex 1: x = 1.0f = 0x3F800000, y = z = 0, colour 4 5 6.
  const uint8_t* v1 = bytes.data() + header.size() + 15;
  const std::vector<uint8_t> expected_v1 = {0, 0, 0x80, 0x3F, 0, 0, 0, 0, 0, 0, 0, 0, 4, 5, 6};
  EXPECT_EQ(std::vector<uint8_t>(v1, v1 + 15), expected_v1);
  // Face 1: 3, then 1 3 2 as uint32 little-endian.
  const uint8_t* f1 = bytes.data() + header.size() + 60 + 13;
  const std::vector<uint8_t> expected_f1 = {3, 1, 0, 0, 0, 3, 0, 0, 0, 2, 0, 0, 0};
  EXPECT_EQ(std::vector<uint8_t>(f1, f1 + 13), expected_f1);
}

TEST(PlyWriter, AsciiBody) {
  const PatchMesh m = two_patches();
  const std::vector<Rgb8> colours = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}};
  const std::vector<uint8_t> bytes = ply_bytes(m, colours, PlyEncoding::kAscii, "");
  const std::string text(bytes.begin(), bytes.end());
  const std::string body = text.substr(text.find("end_header\n") + 11);
  EXPECT_EQ(body, "0 0 0 1 2 3\n1 0 0 4 5 6\n0 1 0 7 8 9\n2 2 0 10 11 12\n3 0 1 2\n3 1 3 2\n");
  EXPECT_EQ(text.rfind("ply\nformat ascii 1.0\nelement vertex 4\n", 0), 0u);
}

TEST(SceneEmission, ParsedValidatedAndDefaultZero) {
  scene::Scene s;
  std::string error;
  ASSERT_TRUE(scene::parse_scene_text(
      R"({"objects": [{"mesh": {"type": "cube"}, "material": {"emission": [1, 0.5, 16]}},
                      {"mesh": {"type": "cube"}}]})",
      "s.json", ".", &s, &error))
      << error;
  EXPECT_EQ(s.objects[0].material.emission, (Rgbd{1, 0.5, 16}));
  EXPECT_EQ(s.objects[1].material.emission, (Rgbd{0, 0, 0}));
  EXPECT_FALSE(scene::parse_scene_text(
      R"({"objects": [{"mesh": {"type": "cube"}, "material": {"emission": [1, -1, 0]}}]})",
      "s.json", ".", &s, &error));
  EXPECT_EQ(error, "s.json: objects[0].material.emission[1]: expected a number in [0, 16], got -1");
  EXPECT_FALSE(scene::parse_scene_text(
      R"({"objects": [{"mesh": {"type": "cube"}, "material": {"emision": [1, 1, 0]}}]})", "s.json",
      ".", &s, &error));
  EXPECT_EQ(error, "s.json: objects[0].material.emision: unknown key (did you mean \"emission\"?)");
}

TEST(CornellBox, EveryWallFacesTheInsideAndTheCeilingLightEmits) {
  scene::Scene s;
  std::string error;
  ASSERT_TRUE(scene::load_scene_file(kExamples + "/cornell-box.json", &s, &error)) << error;
  PatchMesh mesh;
  ASSERT_TRUE(build_patches(s, PatchOptions{}, &mesh, &error)) << error;
  int emitting = 0;
  for (const Patch& p : mesh.patches) {
    if (p.object <= 4) {  // floor, ceiling, back, left, right: normals towards the centre
      const double towards =
          -(p.normal[0] * p.centre[0] + p.normal[1] * p.centre[1] + p.normal[2] * p.centre[2]);
      EXPECT_NEAR(towards, 1, 1e-12) << "object " << p.object;
    }
    if (p.emission[0] > 0) {
      ++emitting;
      EXPECT_NEAR(p.normal[1], -1, 1e-12) << "the light faces down";
    }
  }
  EXPECT_EQ(emitting, 18);  // 0.5 x 0.5: 2 triangles, diagonal 0.71 -> 3 parts: 9 each
}

TEST(CornellBox, WallsTakeTheirColourAndBleedIt) {
  scene::Scene s;
  std::string error;
  ASSERT_TRUE(scene::load_scene_file(kExamples + "/cornell-box.json", &s, &error)) << error;
  PatchMesh mesh;
  PatchOptions patch_options;
  patch_options.max_edge = 0.5;
  ASSERT_TRUE(build_patches(s, patch_options, &mesh, &error)) << error;
  FormFactorOptions ff;
  ff.source_samples = 1;
  ff.target_samples = 1;
  FormFactorCaster caster(mesh, ff);
  SolverOptions solver;
  solver.tolerance = 1e-2;
  const Solution sol = solve_progressive(mesh, &caster, solver);
  ASSERT_TRUE(sol.converged) << sol.residuals.back();
  // The front is open: power escapes, and the balance holds.
  const double emitted = sol.emitted_power[0] + sol.emitted_power[1] + sol.emitted_power[2];
  const double absorbed = sol.absorbed_power[0] + sol.absorbed_power[1] + sol.absorbed_power[2];
  const double escaped = sol.escaped_power[0] + sol.escaped_power[1] + sol.escaped_power[2];
  const double unshot = sol.unshot_power[0] + sol.unshot_power[1] + sol.unshot_power[2];
  EXPECT_NEAR(emitted, 0.25 * (12 + 11 + 9), 1e-12);
  EXPECT_NEAR(absorbed + escaped + unshot, emitted, 1e-9 * emitted)
      << "absorbed " << absorbed << " escaped " << escaped << " unshot " << unshot;
  EXPECT_GT(escaped, 0.1 * emitted) << escaped;
  // Mean radiosity of the left (object 3) and right (4) walls, and of the back wall's
  // (object 2) patches in its left and right quarters.
  Rgbd left{};
  Rgbd right{};
  Rgbd back_left{};
  Rgbd back_right{};
  for (size_t i = 0; i < mesh.patches.size(); ++i) {
    const Patch& p = mesh.patches[i];
    Rgbd* into = p.object == 3                         ? &left
                 : p.object == 4                       ? &right
                 : p.object == 2 && p.centre[0] < -0.5 ? &back_left
                 : p.object == 2 && p.centre[0] > 0.5  ? &back_right
                                                       : nullptr;
    for (int c = 0; into != nullptr && c < 3; ++c) {
      (*into)[c] += p.area * sol.radiosity[i][c];
    }
  }
  EXPECT_GT(left[0], 4 * left[1]) << "left wall r " << left[0] << " g " << left[1];
  EXPECT_GT(right[1], 2 * right[0]) << "right wall r " << right[0] << " g " << right[1];
  // The back wall is white: next to the red wall it is redder than next to the green one.
  EXPECT_GT(back_left[0] / back_left[1], back_right[0] / back_right[1])
      << "r/g " << back_left[0] / back_left[1] << " vs " << back_right[0] / back_right[1];
  EXPECT_LT(back_left[1] / back_left[0], back_right[1] / back_right[0]);
}

std::string read_bytes(const std::string& path) {
  std::string bytes;
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    char chunk[4096];
    for (size_t n; (n = std::fread(chunk, 1, sizeof(chunk), f)) > 0;) {
      bytes.append(chunk, n);
    }
    std::fclose(f);
  }
  return bytes;
}

class BakeCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("fxr_bake_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  tools::BakeOptions coarse(const std::string& out) const {
    tools::BakeOptions o;
    o.scene = kExamples + "/cornell-box.json";
    o.output = (dir_ / out).string();
    o.max_edge = 1.5;  // coarse and quick: 240 patches, one point and one ray per pair
    o.source_samples = 1;
    o.target_samples = 1;
    o.tolerance = 1e-2;
    o.progress_every = 0;
    return o;
  }
  std::filesystem::path dir_;
};

TEST_F(BakeCommand, WritesTheSameBytesTwice) {
  std::ostringstream err;
  ASSERT_EQ(tools::run_bake(coarse("a.ply"), err), 0) << err.str();
  ASSERT_EQ(tools::run_bake(coarse("b.ply"), err), 0) << err.str();
  const std::string a = read_bytes((dir_ / "a.ply").string());
  EXPECT_EQ(a, read_bytes((dir_ / "b.ply").string()));
  EXPECT_EQ(a.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(err.str().find("fxr bake: "), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("residual"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("fxr bake: power (channels summed): emitted 8, absorbed "),
            std::string::npos)
      << err.str();
  // The walls' colours: the left wall is red, the right one green (channel order r g b).
  tools::BakeOptions ascii = coarse("c.ply");
  ascii.ascii = true;
  ASSERT_EQ(tools::run_bake(ascii, err), 0) << err.str();
  EXPECT_EQ(read_bytes((dir_ / "c.ply").string()).rfind("ply\nformat ascii 1.0\n", 0), 0u);
}

TEST_F(BakeCommand, TheHemicubeBakesTheSamePatchesTheSameBytesEveryRun) {
  // --form-factors hemicube: the same patches and faces as the rays' bake (only the colours
  // differ: how close they are is the Hemicube suite's business), its own report, and the
  // same bytes twice.
  std::ostringstream rays_err;
  ASSERT_EQ(tools::run_bake(coarse("rays.ply"), rays_err), 0) << rays_err.str();
  tools::BakeOptions o = coarse("hemicube.ply");
  o.hemicube = true;
  o.hemicube_resolution = 32;
  std::ostringstream err;
  ASSERT_EQ(tools::run_bake(o, err), 0) << err.str();
  EXPECT_NE(err.str().find(" hemicubes of 32 px ("), std::string::npos) << err.str();
  o.output = (dir_ / "again.ply").string();
  ASSERT_EQ(tools::run_bake(o, err), 0) << err.str();
  const std::string a = read_bytes((dir_ / "rays.ply").string());
  const std::string b = read_bytes((dir_ / "hemicube.ply").string());
  EXPECT_EQ(b, read_bytes((dir_ / "again.ply").string()));
  ASSERT_EQ(a.size(), b.size());
  const size_t body = a.find("end_header\n") + 11;
  ASSERT_EQ(a.substr(0, body), b.substr(0, body));
  // Binary vertices: 3 floats then r, g, b (15 bytes each), then the faces.
  const size_t digits = a.find("element vertex ") + 15;
  const size_t count = std::stoul(a.substr(digits, a.find('\n', digits) - digits));
  size_t differing = 0;
  for (size_t v = 0; v < count; ++v) {
    ASSERT_EQ(a.compare(body + 15 * v, 12, b, body + 15 * v, 12), 0) << "vertex " << v;
    differing += a.compare(body + 15 * v + 12, 3, b, body + 15 * v + 12, 3) != 0 ? 1 : 0;
  }
  EXPECT_EQ(a.substr(body + 15 * count), b.substr(body + 15 * count));
  EXPECT_GT(differing, 0u) << "the colours are the hemicube's own";
}

TEST_F(BakeCommand, OnATerminalAProgressBarInsteadOfResidualLines) {
  EXPECT_EQ(tools::bake_progress(1, 1e-3), 0);
  EXPECT_NEAR(tools::bake_progress(std::sqrt(1e-3), 1e-3), 0.5, 1e-12);
  EXPECT_EQ(tools::bake_progress(1e-3, 1e-3), 1);
  EXPECT_EQ(tools::bake_progress(0, 0), 1);
  tools::BakeOptions o = coarse("bar.ply");
  o.progress_bar = true;
  o.progress_every = 1;  // the bar replaces these lines
  std::ostringstream err;
  ASSERT_EQ(tools::run_bake(o, err), 0) << err.str();
  const std::string text = err.str();
  const size_t last = text.rfind("\rbaking [");
  ASSERT_NE(last, std::string::npos) << text;
  EXPECT_NE(text.find("\rbaking [##############################] shot ", last), std::string::npos)
      << "the last bar is full: " << text.substr(last, 80);
  EXPECT_EQ(text.find("fxr bake: shot "), std::string::npos) << text;
  // The bar's line ends before the summary.
  EXPECT_NE(text.find(" of the emitted power \nfxr bake: "), std::string::npos) << text;
}

TEST_F(BakeCommand, BadInputIsOneLineAndNoFile) {
  struct Case {
    std::string scene_text;  ///< written to bad.json ("" : no file)
    double max_edge;
    std::string expected_end;
  };
  const std::vector<Case> cases = {
      {"", 0.6, "no such file"},
      {R"({"objects": [{"mesh": {"type": "cube"}}]})", 0.6,
       "no material has an emission: there is no light to bake"},
      {R"({"objects": [{"mesh": {"type": "cube"}, "material": {"diffuse": [1.5, 0, 0],
          "emission": [1, 1, 1]}}]})",
       0.6,
       "objects[0].material.diffuse: a radiosity reflectance must be in [0, 1], got 1.5 in "
       "channel 0"},
      {R"({"objects": [{"mesh": {"type": "cube"}, "material": {"emission": [1, 1, 1]}}]})", 1e-4,
       "use a longer edge"},
  };
  for (const Case& c : cases) {
    const std::string scene = (dir_ / "bad.json").string();
    std::filesystem::remove(scene);
    if (!c.scene_text.empty()) {
      std::ofstream(scene) << c.scene_text;
    }
    tools::BakeOptions o = coarse("out.ply");
    o.scene = scene;
    o.max_edge = c.max_edge;
    std::ostringstream err;
    EXPECT_EQ(tools::run_bake(o, err), 1) << err.str();
    const std::string text = err.str();
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.find('\n'), text.size() - 1) << text;
    EXPECT_NE(text.find(c.expected_end + "\n"), std::string::npos) << text;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out.ply")) << text;
  }
}

TEST_F(BakeCommand, TheBakedPlyIsAVertexColouredMeshSource) {
  tools::BakeOptions o = coarse("baked.ply");
  o.ascii = true;
  std::ostringstream err;
  ASSERT_EQ(tools::run_bake(o, err), 0) << err.str();
  // The file's vertices: x y z (9 significant digits: the floats exactly) and r g b.
  using Vertex = std::tuple<float, float, float, int, int, int>;
  std::istringstream in(read_bytes(o.output));
  std::string line;
  size_t vertices = 0;
  while (std::getline(in, line) && line != "end_header") {
    if (line.rfind("element vertex ", 0) == 0) {
      vertices = std::stoul(line.substr(15));
    }
  }
  std::set<Vertex> file;
  std::set<std::tuple<int, int, int>> colours;
  for (size_t i = 0; i < vertices; ++i) {
    std::string x, y, z;
    int r = 0, g = 0, b = 0;
    in >> x >> y >> z >> r >> g >> b;
    file.emplace(std::strtof(x.c_str(), nullptr), std::strtof(y.c_str(), nullptr),
                 std::strtof(z.c_str(), nullptr), r, g, b);
    colours.emplace(r, g, b);
  }
  ASSERT_GT(vertices, 100u);
  EXPECT_GT(colours.size(), 50u) << "the bake's colours vary";

  const std::string scene = (dir_ / "view.json").string();
  std::ofstream(scene)
      << R"({"objects": [{"mesh": "baked.ply", "material": {"vertex_colours": true}}]})";
  scene::Scene s;
  std::string error;
  ASSERT_TRUE(scene::load_scene_file(scene, &s, &error)) << error;
  ASSERT_EQ(s.objects.size(), 1u);
  const scene::MeshData& m = s.objects[0].mesh;
  ASSERT_EQ(m.colours.size(), m.positions.size());
  std::set<Vertex> imported;
  for (size_t v = 0; v < m.positions.size(); ++v) {
    imported.emplace(static_cast<float>(m.positions[v][0]), static_cast<float>(m.positions[v][1]),
                     static_cast<float>(m.positions[v][2]), m.colours[v][0], m.colours[v][1],
                     m.colours[v][2]);
  }
  EXPECT_EQ(imported, file) << "every (position, colour) of the file, and no other ("
                            << imported.size() << " imported, " << file.size() << " in the file)";

  // Baking it again is refused: it has no reflectance left.
  tools::BakeOptions again = coarse("again.ply");
  again.scene = scene;
  std::ostringstream again_err;
  EXPECT_EQ(tools::run_bake(again, again_err), 1);
  EXPECT_EQ(again_err.str(), scene +
                                 ": objects[0].material.vertex_colours: a vertex-coloured object "
                                 "has no reflectance to bake (it is already baked)\n");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "again.ply"));
}

TEST_F(BakeCommand, AnOutputInAMissingFolderIsRefusedBeforeTheWork) {
  tools::BakeOptions o = coarse("no/such/folder/out.ply");
  std::ostringstream err;
  EXPECT_EQ(tools::run_bake(o, err), 1);
  EXPECT_EQ(err.str(), o.output + ": no such folder: " + (dir_ / "no/such/folder").string() + "\n");
}

}  // namespace
}  // namespace fxr::radiosity
