// Translucent scenes through `fxr render` (contract rule 15): the glass-torus example
// (tools/scene/examples/glass-torus.json: a lit opaque torus, a glass torus at alpha 0.4 in
// front of it and an additive ring, back faces drawn) in both profiles, each frame checked
// against its FNV-1a 64 hash, the committed PNG (tests/tools/data/translucent), 7-row bands
// and the double-precision reference (`--reference`); the drawing order does not depend on
// the order of the objects in the file; bad translucency is a one-line error and no file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "golden_set.hpp"
#include "test_support.hpp"

namespace fxr::test {
namespace {

const std::string kData = std::string(FXR_TRANSLUCENT_DATA_DIR);
const std::string kScene = std::string(FXR_EXAMPLES_DIR) + "/glass-torus.json";

struct TranslucentEntry {
  std::string name;
  std::string profile;
  uint64_t hash = 0;
};

void PrintTo(const TranslucentEntry& e, std::ostream* os) { *os << e.name; }

/// manifest.txt: `name profile hash` a line, '#' comments.
std::vector<TranslucentEntry> manifest() {
  std::vector<TranslucentEntry> entries;
  std::ifstream in(kData + "/manifest.txt");
  if (!in) {
    ADD_FAILURE() << "cannot read " << kData << "/manifest.txt";
  }
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line.substr(0, line.find('#')));
    TranslucentEntry e;
    std::string hex;
    if (!(words >> e.name)) {
      continue;
    }
    if (!(words >> e.profile >> hex) || hex.rfind("0x", 0) != 0) {
      ADD_FAILURE() << "manifest line without a profile and a 0x hash: " << line;
      continue;
    }
    e.hash = std::strtoull(hex.c_str() + 2, nullptr, 16);
    entries.push_back(e);
  }
  return entries;
}

std::vector<std::string> render_args(const std::string& scene, const std::string& profile,
                                     const std::string& out) {
  return {"render", scene, "--profile", profile, "--format", "rgb888", "-o", out};
}

class TranslucentScene : public ::testing::TestWithParam<TranslucentEntry> {};

TEST_P(TranslucentScene, FrameEqualsItsGoldenAndTheReference) {
  const TranslucentEntry& c = GetParam();
  TempDir dir;
  const std::string core = dir.file("core.png");
  RunResult r = run_fxr(render_args(kScene, c.profile, core), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> args = render_args(kScene, c.profile, dir.file("reference.png"));
  args.emplace_back("--reference");
  r = run_fxr(args, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  args = render_args(kScene, c.profile, dir.file("bands.png"));
  args.insert(args.end(), {"--band-height", "7"});
  r = run_fxr(args, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const host_sim::Image got = read_test_image(core);
  const uint64_t hash = golden::hash_rgb(got.data);
  EXPECT_EQ(golden::hex64(hash), golden::hex64(c.hash)) << c.name;
  EXPECT_EQ(golden::hash_rgb(read_test_image(kData + "/frames/" + c.name + ".png").data), c.hash)
      << c.name << ": the committed PNG";
  EXPECT_EQ(read_test_image(dir.file("bands.png")).data, got.data) << c.name << ": 7-row bands";
  if (hash != c.hash) {
    const std::filesystem::path failures = std::filesystem::current_path() / "failures/translucent";
    std::filesystem::create_directories(failures);
    std::filesystem::copy_file(core, failures / (c.name + ".actual.png"),
                               std::filesystem::copy_options::overwrite_existing);
  }
  // Inside the surfaces the core's lit colour is within 1 LSB of the exact one (rule 4) and
  // each layer's blend rounds once, so the frames agree within 1 LSB (measured: 320 pixels of
  // 57,600 differ, each by 1, in the 64-bit profile; 511 in the 32-bit one). The vertices'
  // positions differ by up to the vertex stage's bound (rule 10), so a pixel centre on a
  // silhouette may be covered in one frame and not in the other: 2 pixels in each profile.
  const host_sim::Image exact = read_test_image(dir.file("reference.png"));
  ASSERT_EQ(exact.data.size(), got.data.size());
  size_t beyond_one = 0;
  size_t differing = 0;
  for (size_t p = 0; p + 2 < got.data.size(); p += 3) {
    int e = 0;
    for (size_t k = 0; k < 3; ++k) {
      e = std::max(e, std::abs(int{got.data[p + k]} - int{exact.data[p + k]}));
    }
    beyond_one += e > 1 ? 1u : 0u;
    differing += e != 0 ? 1u : 0u;
  }
  EXPECT_LE(beyond_one, 8u) << c.name << ": pixels more than 1 LSB from the reference";
  EXPECT_LT(differing, got.data.size() / 3 / 50) << c.name << ": pixels differing at all";
}

INSTANTIATE_TEST_SUITE_P(Profiles, TranslucentScene, ::testing::ValuesIn(manifest()),
                         [](const ::testing::TestParamInfo<TranslucentEntry>& param_info) {
                           std::string n = param_info.param.name;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

/// A square of side `side` facing the eye (+z) at (x, y, z), its material's members `material`.
std::string square(double side, double x, double y, double z, const std::string& material) {
  std::ostringstream o;
  o << R"({"mesh": {"type": "plane", "width": )" << side << R"(, "depth": )" << side
    << R"(}, "rotation": [{"axis": "x", "degrees": 90}], "translation": [)" << x << ", " << y
    << ", " << z << R"(], "material": {)" << material << "}}";
  return o.str();
}

/// Three translucent squares (alpha 0.5; the far one additive) at depths -1, -2, -3 in front
/// of an opaque one, in the file order `order` (indices into near, middle, far).
std::string layered_scene(const std::vector<int>& order) {
  const std::string layers[] = {
      square(1.2, 0.2, 0, -1, R"("ambient": [0.9, 0.1, 0.1], "diffuse": [0, 0, 0], "alpha": 0.5)"),
      square(1.6, 0, 0.2, -2, R"("ambient": [0.1, 0.9, 0.1], "diffuse": [0, 0, 0], "alpha": 0.5)"),
      square(2.4, -0.2, 0, -3,
             R"("ambient": [0.1, 0.1, 0.9], "diffuse": [0, 0, 0], "alpha": 0.5, "blend": "add")")};
  std::string s = R"({"version": 1, "width": 64, "height": 48, "cull_back_faces": false,
                      "camera": {"eye": [0, 0, 1], "target": [0, 0, 0]}, "objects": [)" +
                  square(6, 0, 0, -4, R"("ambient": [0.5, 0.5, 0.5], "diffuse": [0, 0, 0])");
  for (const int k : order) {
    s += ", " + layers[k];
  }
  return s + "]}";
}

TEST(TranslucentSceneOrder, TheFileOrderOfTheObjectsDoesNotMatter) {
  TempDir dir;
  std::vector<std::vector<uint8_t>> frames;
  for (const std::vector<int>& order :
       {std::vector<int>{0, 1, 2}, std::vector<int>{2, 1, 0}, std::vector<int>{1, 0, 2}}) {
    const std::string scene = dir.file("layers.json");
    std::ofstream(scene) << layered_scene(order);
    const std::string out = dir.file("layers.png");
    const RunResult r = run_fxr(render_args(scene, "64", out), dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    frames.push_back(read_test_image(out).data);
  }
  EXPECT_EQ(frames[1], frames[0]);
  EXPECT_EQ(frames[2], frames[0]);
  // The centre pixel holds all four: grey, then blue (added), green and red blended.
  const size_t centre = size_t{3} * (24 * 64 + 32);
  EXPECT_GT(frames[0][centre], frames[0][centre + 1]) << "red is the nearest layer";
}

TEST(TranslucentSceneErrors, BadTranslucencyWritesNothing) {
  TempDir dir;
  const struct {
    const char* material;
    const char* options;
    const char* message;
  } cases[] = {
      {R"("alpha": 1.5)", "", "objects[0].material.alpha: expected a number in [0, 1], got 1.5"},
      {R"("alpha": -1)", "", "objects[0].material.alpha: expected a number in [0, 1], got -1"},
      {R"("blend": "screen")", "", "objects[0].material.blend: "},
      {R"("alpha": 0.5)", R"("shading": "phong",)", "a translucent material"},
  };
  for (const auto& c : cases) {
    const std::string scene = dir.file("bad.json");
    std::ofstream(scene) << "{" << c.options
                         << R"("objects": [{"mesh": {"type": "cube"}, "material": {)" << c.material
                         << "}}]}";
    const std::string out = dir.file("bad.png");
    const RunResult r = run_fxr({"render", scene, "-o", out}, dir);
    EXPECT_EQ(r.exit_code, 1) << c.material;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.material;
  }
  // The command line's --shading and --perspective are checked too.
  for (const char* option : {"--shading", "--perspective"}) {
    std::vector<std::string> args = {"render", kScene, "-o", dir.file("bad.png"), option};
    if (std::string(option) == "--shading") {
      args.emplace_back("phong");
    }
    const RunResult r = run_fxr(args, dir);
    EXPECT_EQ(r.exit_code, 1) << option;
    EXPECT_NE(r.err.find("object 1: material: a translucent material"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad.png"))) << option;
  }
  // The stage comparison and the compact renderer say what they do not cover.
  RunResult r = run_fxr({"compare", "--scene", kScene}, dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("objects[1] is translucent"), std::string::npos) << r.err;
  r = run_fxr({"bench", kScene, "--compact", "--frames", "1"}, dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--compact: objects[1] is translucent"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fxr::test
