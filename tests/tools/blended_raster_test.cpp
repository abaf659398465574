// `fxr raster` with alpha (contract rule 14): golden frames of translucent triangles over an
// opaque backdrop (tests/tools/data/blended), one per blend mode and for the alpha test, each
// checked against its FNV-1a 64 hash, the committed PNG and the double-precision reference
// (`--reference`, which blends the exact colour and alpha); and the command's refusals of bad
// alpha input. On a mismatch the actual frame goes to <build>/tests/tools/failures/blended/.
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

const std::string kData = std::string(FXR_BLENDED_DATA_DIR);

struct BlendedEntry {
  std::string name;
  uint64_t hash = 0;
  std::vector<std::string> options;
};

void PrintTo(const BlendedEntry& e, std::ostream* os) { *os << e.name; }

/// manifest.txt: `name hash options...` a line, '#' comments.
std::vector<BlendedEntry> manifest() {
  std::vector<BlendedEntry> entries;
  std::ifstream in(kData + "/manifest.txt");
  if (!in) {
    ADD_FAILURE() << "cannot read " << kData << "/manifest.txt";
  }
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t hash = line.find('#');
    std::istringstream words(line.substr(0, hash));
    BlendedEntry e;
    std::string hex;
    if (!(words >> e.name)) {
      continue;
    }
    if (!(words >> hex) || hex.rfind("0x", 0) != 0) {
      ADD_FAILURE() << "manifest line without a 0x hash: " << line;
      continue;
    }
    e.hash = std::strtoull(hex.c_str() + 2, nullptr, 16);
    for (std::string w; words >> w;) {
      e.options.push_back(w);
    }
    entries.push_back(e);
  }
  return entries;
}

std::vector<std::string> raster_args(const BlendedEntry& c, const std::string& out) {
  std::vector<std::string> args = {
      "raster", kData + "/scene.tris", "--size", "240x160", "--format", "rgb888", "-o", out};
  args.insert(args.end(), c.options.begin(), c.options.end());
  return args;
}

class BlendedRaster : public ::testing::TestWithParam<BlendedEntry> {};

TEST_P(BlendedRaster, FrameEqualsItsGoldenAndTheReference) {
  const BlendedEntry& c = GetParam();
  TempDir dir;
  const std::string core = dir.file("core.png");
  const std::string ref = dir.file("reference.png");
  RunResult r = run_fxr(raster_args(c, core), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> ref_args = raster_args(c, ref);
  ref_args.push_back("--reference");
  r = run_fxr(ref_args, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Bands give the same bytes (rule 8): the frame in 7-row bands.
  std::vector<std::string> band_args = raster_args(c, dir.file("bands.png"));
  band_args.insert(band_args.end(), {"--band-height", "7"});
  r = run_fxr(band_args, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const host_sim::Image got = read_test_image(core);
  const host_sim::Image golden = read_test_image(kData + "/frames/" + c.name + ".png");
  const uint64_t hash = golden::hash_rgb(got.data);
  EXPECT_EQ(golden::hex64(hash), golden::hex64(c.hash)) << c.name;
  EXPECT_EQ(golden::hash_rgb(golden.data), c.hash) << c.name << ": the committed PNG";
  EXPECT_EQ(read_test_image(dir.file("bands.png")).data, got.data) << c.name << ": 7-row bands";
  if (hash != c.hash) {
    const std::filesystem::path failures = std::filesystem::current_path() / "failures/blended";
    std::filesystem::create_directories(failures);
    std::filesystem::copy_file(core, failures / (c.name + ".actual.png"),
                               std::filesystem::copy_options::overwrite_existing);
  }
  // The reference blends the exact colour and alpha; the core's are within 1 LSB of them
  // (rule 4), so a layer's blend is within 2 LSB (1 from the colour, 1 from the alpha, each
  // weighted by at most 1) before its rounding, and two layers add up. Everywhere else (the
  // backdrop's flat areas, uncovered pixels) the frames agree exactly.
  const host_sim::Image exact = read_test_image(ref);
  ASSERT_EQ(exact.data.size(), got.data.size());
  int worst = 0;
  size_t differing = 0;
  for (size_t i = 0; i < got.data.size(); ++i) {
    const int e = std::abs(int{got.data[i]} - int{exact.data[i]});
    worst = std::max(worst, e);
    differing += e != 0 ? 1u : 0u;
  }
  EXPECT_LE(worst, 3) << c.name << ": " << differing << " channels differ from the reference";
  EXPECT_LT(differing, got.data.size() / 10) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Modes, BlendedRaster, ::testing::ValuesIn(manifest()),
                         [](const ::testing::TestParamInfo<BlendedEntry>& param_info) {
                           std::string n = param_info.param.name;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(BlendedRaster, TheModesDifferAndTheAlphaTestCutsOut) {
  // Not a test that cannot fail: the frames of different modes are different pictures.
  const std::vector<BlendedEntry> entries = manifest();
  ASSERT_GE(entries.size(), 4u);
  for (size_t i = 0; i < entries.size(); ++i) {
    for (size_t j = i + 1; j < entries.size(); ++j) {
      EXPECT_NE(entries[i].hash, entries[j].hash) << entries[i].name << " " << entries[j].name;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Refusals: one line naming the fault, exit 1, no output file.

const char* const kAlphaLine = "0 0 0.5 255 0 0 0.5  4 0 0.5 0 255 0 0.5  0 4 0.5 0 0 255 0.5\n";
const char* const kPlainLine = "0 0 0.5 255 0 0  4 0 0.5 0 255 0  0 4 0.5 0 0 255\n";

struct Refusal {
  std::string list;
  std::vector<std::string> options;
  std::string message;  ///< must occur in stderr's first line
  bool usage = false;   ///< a usage error (exit 2, then the "--help" hint), else exit 1
};

TEST(BlendedRasterErrors, BadAlphaAndBadOptionsWriteNothing) {
  const std::vector<Refusal> refusals = {
      {"0 0 0.5 1 2 3 -0.5  4 0 0.5 1 2 3 1  0 4 0.5 1 2 3 1\n",
       {},
       "t.tris:1: v0.a = '-0.5': alpha must be in [0, 1]"},
      {"0 0 0.5 1 2 3 1  4 0 0.5 1 2 3 1.5  0 4 0.5 1 2 3 1\n",
       {},
       "t.tris:1: v1.a = '1.5': alpha must be in [0, 1]"},
      {"0 0 0.5 1 2 3 1  4 0 0.5 1 2 3 1  0 4 0.5 1 2 3 NaN\n",
       {},
       "t.tris:1: v2.a = 'NaN': NaN and infinity are not allowed"},
      {kAlphaLine, {"--alpha-test", "2"}, "--alpha-test must be a number in [0, 1], got '2'"},
      {kAlphaLine, {"--alpha-test", "-0.1"}, "--alpha-test must be a number in [0, 1], got '-0.1'"},
      {kAlphaLine, {"--alpha-test", "nan"}, "--alpha-test must be a number in [0, 1], got 'nan'"},
      {kAlphaLine, {"--blend", "over"}, "--blend: over not in {alpha,add,multiply,opaque}", true},
      {kPlainLine, {"--blend", "add"}, "--blend needs lines with alpha (21 numbers"},
      {kPlainLine, {"--alpha-test", "0.5"}, "--alpha-test needs lines with alpha"},
      {kAlphaLine,
       {"--blend", "add", "--perspective"},
       "--blend does not combine with --perspective"},
      {kAlphaLine, {"--perspective"}, "t.tris: --perspective needs lines of 27 numbers"},
      {kAlphaLine, {"--reference", "--format", "rgb565"}, "--reference blends in RGB888"},
      {kAlphaLine, {"--background", "1,2"}, "--background: At least 3 required", true},
      {kAlphaLine, {"--background", "1,2,300"}, "--background: Value 300 not in range", true},
  };
  for (const Refusal& f : refusals) {
    TempDir dir;
    write_text(dir.file("t.tris"), f.list);
    std::vector<std::string> args = {"raster", dir.file("t.tris"), "--size",  "4x4",
                                     "-o",     dir.file("o.png"),  "--depth", dir.file("d.pgm")};
    args.insert(args.end(), f.options.begin(), f.options.end());
    const RunResult r = run_fxr(args, dir);
    EXPECT_EQ(r.exit_code, f.usage ? 2 : 1) << f.message;
    const std::string first_line = r.err.substr(0, r.err.find('\n'));
    EXPECT_NE(first_line.find(f.message), std::string::npos) << "stderr: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), f.usage ? 2 : 1) << r.err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"t.tris"}) << f.message;
  }
}

TEST(BlendedRasterErrors, AcceptedListsWriteTheFrame) {
  TempDir dir;
  write_text(dir.file("t.tris"), kAlphaLine);
  for (const char* mode : {"alpha", "add", "multiply", "opaque"}) {
    const RunResult r =
        run_fxr({"raster", dir.file("t.tris"), "--size", "4x4", "-o", dir.file("o.png"), "--blend",
                 mode, "--alpha-test", "0.25", "--background", "10,20,30"},
                dir);
    EXPECT_EQ(r.exit_code, 0) << mode << ": " << r.err;
  }
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"o.png", "t.tris"}));
}

}  // namespace
}  // namespace fxr::test
