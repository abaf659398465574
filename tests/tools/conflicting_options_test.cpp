// Options that contradict each other, or that the chosen mode would ignore, are usage errors
// (exit 2, CLI11's message naming both): `fxr compare a.png b.png --scene demo` must not
// quietly compare the scene alone.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "test_support.hpp"

namespace fxr::test {
namespace {

struct Conflict {
  std::vector<std::string> args;
  std::string first;  ///< the two option names the message must give
  std::string second;
};

TEST(ConflictingOptions, AreUsageErrorsNamingBoth) {
  TempDir dir;
  const std::string png = dir.file("a.png");
  ASSERT_EQ(run_fxr({"render", "shapes", "-o", png, "--size", "16x16"}, dir).exit_code, 0);
  const std::string heat = dir.file("heat.png");
  const std::vector<Conflict> conflicts = {
      {{"compare", png, png, "--scene", "demo"}, "A", "--scene"},
      {{"compare", png, "--scene", "demo"}, "A", "--scene"},
      {{"compare", "--scene", "demo", "--heatmap", heat}, "--heatmap", "--scene"},
      {{"compare", png, png, "--frame", "3"}, "--frame", "--scene"},
      {{"compare", png, png, "--profile", "32"}, "--profile", "--scene"},
      {{"compare", png, png, "--max-position-error", "1"}, "--max-position-error", "--scene"},
      {{"compare", png, png, "--max-depth-error", "2"}, "--max-depth-error", "--scene"},
      {{"compare", png, png, "--max-coverage-mismatch", "2"}, "--max-coverage-mismatch", "--scene"},
      {{"compare", png, png, "--bit-exact", "--max-channel-error", "3"},
       "--max-channel-error",
       "--bit-exact"},
      {{"compare", png, png, "--bit-exact", "--min-psnr", "30"}, "--min-psnr", "--bit-exact"},
      {{"compare", png, png, "--bit-exact", "--max-differing-pixels", "9"},
       "--max-differing-pixels",
       "--bit-exact"},
      {{"run", "--no-video", "--video-matrix", "bt709", "--out", dir.file("o")},
       "--no-video",
       "--video-matrix"},
      {{"raster", dir.file("t.tris"), "--size", "4x4", "-o", dir.file("r.png"), "--profile", "32",
        "--subpixel-bits", "4"},
       "--profile",
       "--subpixel-bits"},
  };
  for (const Conflict& c : conflicts) {
    std::string line = "fxr";
    for (const std::string& a : c.args) {
      line += " " + a;
    }
    const RunResult r = run_fxr(c.args, dir);
    EXPECT_EQ(r.exit_code, 2) << line << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.first), std::string::npos) << line << ": " << r.err;
    EXPECT_NE(r.err.find(c.second), std::string::npos) << line << ": " << r.err;
    const bool needs =
        c.second == "--scene" && c.first.rfind("--", 0) == 0 && c.first != "--heatmap";
    EXPECT_NE(r.err.find(needs ? " requires " : " excludes "), std::string::npos)
        << line << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << line << ": printed a report:\n" << r.out;
  }
  EXPECT_FALSE(file_exists(heat));
  EXPECT_FALSE(file_exists(dir.file("o")));
}

TEST(ConflictingOptions, EachModeKeepsItsOwnOptions) {
  TempDir dir;
  const std::string png = dir.file("a.png");
  ASSERT_EQ(run_fxr({"render", "shapes", "-o", png, "--size", "16x16"}, dir).exit_code, 0);
  RunResult r = run_fxr({"compare", png, png, "--heatmap", dir.file("h.png"), "--min-psnr", "30",
                         "--max-channel-error", "0", "--max-differing-pixels", "0"},
                        dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(file_exists(dir.file("h.png")));
  r = run_fxr(
      {"compare", "--scene", "shapes", "--frame", "1", "--profile", "64", "--max-position-error",
       "1.75", "--max-depth-error", "1", "--max-coverage-mismatch", "0"},
      dir);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

}  // namespace
}  // namespace fxr::test
