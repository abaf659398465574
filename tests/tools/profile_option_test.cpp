// --profile 64|32 (docs/contract.md rule 12) end to end through the fxr binary: each profile
// renders its golden set's frame (tests/golden/manifest.txt, manifest32.txt), a frame beyond
// the 32-bit profile's largest is refused with the limit named and nothing written, and every
// command that renders takes the option.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fxr/app/frame_hash.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "golden_set.hpp"
#include "test_support.hpp"

namespace fxr::test {
namespace {

/// The manifest hash of entry `name` in the profile's golden set.
uint64_t golden_hash(int profile, const std::string& name) {
  std::vector<golden::Entry> entries;
  std::string error;
  EXPECT_TRUE(golden::read_manifest(golden::golden_dir() + "/" + golden::manifest_file(profile),
                                    &entries, &error))
      << error;
  for (const golden::Entry& e : entries) {
    if (e.name == name) {
      return e.hash;
    }
  }
  ADD_FAILURE() << name << " is not in " << golden::manifest_file(profile);
  return 0;
}

uint64_t png_hash(const std::string& path) {
  host_sim::Image img;
  const host_sim::Result s = host_sim::read_image(path, &img);
  EXPECT_TRUE(s.ok()) << s.message();
  app::FrameHash64 h;
  h.add(img.data.data(), static_cast<uint32_t>(img.data.size()));
  return h.value;
}

TEST(ProfileOption, RenderGivesEachProfilesGoldenFrame) {
  TempDir dir;
  for (const int profile : {64, 32}) {
    const std::string png = dir.file("torus" + std::to_string(profile) + ".png");
    const RunResult r = run_fxr({"render", "torus-2304", "--format", "rgb888", "--profile",
                                 std::to_string(profile), "-o", png},
                                dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(golden::hex64(png_hash(png)), golden::hex64(golden_hash(profile, "torus-2304-f0")))
        << "profile " << profile;
  }
  // Without the option: the 64-bit profile.
  const RunResult r =
      run_fxr({"render", "torus-2304", "--format", "rgb888", "-o", dir.file("d.png")}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(png_hash(dir.file("d.png")), golden_hash(64, "torus-2304-f0"));
}

TEST(ProfileOption, AFrameBeyondThe32BitProfileIsRefusedAndNothingWritten) {
  TempDir dir;
  const RunResult r = run_fxr(
      {"render", "torus-2304", "--profile", "32", "--size", "1200x100", "-o", dir.file("big.png")},
      dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("1200x100 is larger than the 32-bit profile's frames (at most 1016 px"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(file_exists(dir.file("big.png")));
  // The 64-bit profile takes it.
  const RunResult ok =
      run_fxr({"render", "torus-2304", "--size", "1200x100", "-o", dir.file("big.png")}, dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(ProfileOption, OnlySixtyFourAndThirtyTwoAreProfiles) {
  TempDir dir;
  const RunResult r =
      run_fxr({"render", "torus-2304", "--profile", "16", "-o", dir.file("x.png")}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--profile"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir.file("x.png")));
}

TEST(ProfileOption, EveryRenderingCommandTakesIt) {
  TempDir dir;
  RunResult r = run_fxr({"bench", "torus-2304", "--profile", "32"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("profile 32\n"), std::string::npos) << r.out;
  r = run_fxr({"bench", "torus-2304"}, dir);
  EXPECT_NE(r.out.find("profile 64\n"), std::string::npos) << r.out;
  // The 32-bit profile holds the contract against the reference, stage by stage.
  r = run_fxr({"compare", "--scene", "torus-2304", "--profile", "32"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run_fxr({"run", "--frames", "1", "--profile", "32", "--out", dir.file("run")}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_fxr({"convert", "torus-2304", "--header", dir.file("t.hpp"), "--profile", "32"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_text(dir.file("t.hpp")).find("inline constexpr int torus_2304_subpixel_bits = 4;"),
            std::string::npos);
  // fxr raster: --profile 32 is --subpixel-bits 4; both at once are refused.
  write_text(dir.file("t.tris"), "0 0 0.5 255 0 0  30 0 0.5 0 255 0  0 30 0.5 0 0 255\n");
  r = run_fxr(
      {"raster", dir.file("t.tris"), "--size", "32x32", "--profile", "32", "-o", dir.file("a.png")},
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_fxr({"raster", dir.file("t.tris"), "--size", "32x32", "--subpixel-bits", "4", "-o",
               dir.file("b.png")},
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir.file("a.png")), read_text(dir.file("b.png")));
  r = run_fxr({"raster", dir.file("t.tris"), "--size", "32x32", "--profile", "32",
               "--subpixel-bits", "8", "-o", dir.file("c.png")},
              dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

}  // namespace
}  // namespace fxr::test
