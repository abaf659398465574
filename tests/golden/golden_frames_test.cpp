// Golden frames: every entry of manifest.txt (the 64-bit profile) and manifest32.txt (the
// 32-bit one, 4 subpixel bits) is rendered by the core and must hash to the
// recorded FNV-1a 64 (a failure writes the actual frame and a diff heat map to the build
// folder and prints the differing pixels and the largest channel error); the committed PNG
// must hold exactly that frame; bands must not change a byte; and the frame must hold the
// numeric contract against the double-precision reference (tools/reference), so the goldens
// are proven, not only frozen. The tests never rewrite the goldens (`fxr_golden update`).
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "fxr/compare/image_compare.hpp"
#include "fxr/compare/stage_compare.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "golden_set.hpp"

namespace {

/// A manifest entry and the profile (64 or 32) whose manifest holds it.
struct Entry : fxr::golden::Entry {
  int profile = 64;
  int subpixel_bits() const { return fxr::golden::profile_subpixel_bits(profile); }
};

std::vector<Entry> manifest(int profile) {
  std::vector<fxr::golden::Entry> entries;
  std::string error;
  if (!fxr::golden::read_manifest(
          fxr::golden::golden_dir() + "/" + fxr::golden::manifest_file(profile), &entries,
          &error)) {
    ADD_FAILURE() << error;
  }
  std::vector<Entry> out;
  for (const fxr::golden::Entry& e : entries) {
    Entry p;
    static_cast<fxr::golden::Entry&>(p) = e;
    p.profile = profile;
    out.push_back(p);
  }
  return out;
}

/// Both profiles' entries.
std::vector<Entry> all_entries() {
  std::vector<Entry> out = manifest(64);
  for (const Entry& e : manifest(32)) {
    out.push_back(e);
  }
  return out;
}

std::string test_name(const ::testing::TestParamInfo<Entry>& info) {
  std::string s = (info.param.profile == 32 ? "p32_" : "") + info.param.name;
  for (char& c : s) {
    c = std::isalnum(static_cast<unsigned char>(c)) != 0 ? c : '_';
  }
  return s;
}

fxr::scene::Scene load(const Entry& e) {
  fxr::scene::Scene scene;
  std::string error;
  EXPECT_TRUE(fxr::golden::load_entry_scene(fxr::golden::golden_dir(), e, &scene, &error)) << error;
  return scene;
}

fxr::golden::Frame render(const Entry& e, int32_t band_rows) {
  fxr::golden::Frame f;
  std::string error;
  EXPECT_TRUE(
      fxr::golden::render_golden(load(e), e.frame, band_rows, &f, &error, e.subpixel_bits()))
      << error;
  return f;
}

std::string png_path(const Entry& e) {
  return fxr::golden::golden_dir() + "/" + fxr::golden::frames_folder(e.profile) + "/" + e.name +
         ".png";
}

/// On a mismatch: the numbers, and the actual frame and heat map in the build folder.
std::string explain_mismatch(const Entry& e, const fxr::golden::Frame& f) {
  std::ostringstream s;
  s << e.name << ": hash " << fxr::golden::hex64(fxr::golden::hash_rgb(f.rgb)) << ", manifest "
    << fxr::golden::hex64(e.hash) << "\n";
  fxr::host_sim::Image golden;
  const fxr::host_sim::Result read = fxr::host_sim::read_image(png_path(e), &golden);
  std::filesystem::create_directories(FXR_GOLDEN_OUT_DIR);
  const std::string base =
      std::string(FXR_GOLDEN_OUT_DIR) + "/" + (e.profile == 32 ? "p32_" : "") + e.name;
  fxr::host_sim::Image actual = fxr::host_sim::Image::make(f.width, f.height, 3, 8);
  actual.data = f.rgb;
  s << "  actual frame: " << base << ".actual.png"
    << (fxr::host_sim::write_image(base + ".actual.png", actual).ok() ? "" : " (not written)")
    << "\n";
  if (!read.ok()) {
    return s.str() + "  golden PNG: " + read.message() + "\n";
  }
  const fxr::compare::ImageView a{f.width, f.height, 3, f.rgb.data()};
  const fxr::compare::ImageView b{golden.width, golden.height, golden.channels, golden.data.data()};
  const fxr::compare::ImageDiff d = fxr::compare::compare_images(a, b);
  if (!d.valid) {
    return s.str() + "  " + d.problem + "\n";
  }
  const fxr::compare::RgbImage heat = fxr::compare::diff_heat_map(a, b);
  fxr::host_sim::Image diff = fxr::host_sim::Image::make(heat.width, heat.height, 3, 8);
  diff.data = heat.rgb;
  s << "  " << d.differing_pixels << " of " << d.pixels << " pixels differ, max channel error "
    << d.max_abs << " LSB; diff image: " << base << ".diff.png"
    << (fxr::host_sim::write_image(base + ".diff.png", diff).ok() ? "" : " (not written)") << "\n";
  for (const auto& p : d.worst) {
    s << "  (" << p.x << ", " << p.y << "): actual " << p.a[0] << " " << p.a[1] << " " << p.a[2]
      << ", golden " << p.b[0] << " " << p.b[1] << " " << p.b[2] << "\n";
  }
  return s.str();
}

class GoldenFrame : public ::testing::TestWithParam<Entry> {};

TEST_P(GoldenFrame, HashEqualsTheManifest) {
  const Entry& e = GetParam();
  const fxr::golden::Frame f = render(e, 0);
  ASSERT_EQ(f.width, e.width) << e.name << ": the scene's size differs from the manifest's";
  ASSERT_EQ(f.height, e.height);
  EXPECT_GT(f.stats.fragments, 0u) << e.name << " draws nothing";
  EXPECT_EQ(fxr::golden::hash_rgb(f.rgb), e.hash) << explain_mismatch(e, f);
}

TEST_P(GoldenFrame, PngHoldsTheManifestFrame) {
  const Entry& e = GetParam();
  fxr::host_sim::Image png;
  const fxr::host_sim::Result s = fxr::host_sim::read_image(png_path(e), &png);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(png.channels, 3);
  ASSERT_EQ(png.bit_depth, 8);
  EXPECT_EQ(png.width, e.width);
  EXPECT_EQ(png.height, e.height);
  EXPECT_EQ(fxr::golden::hash_rgb(png.data), e.hash)
      << png_path(e) << " does not hold the frame the manifest records";
}

TEST_P(GoldenFrame, BandsGiveTheSameBytes) {
  const Entry& e = GetParam();
  for (const int32_t rows : {16, 7}) {
    const fxr::golden::Frame f = render(e, rows);
    EXPECT_EQ(fxr::golden::hash_rgb(f.rgb), e.hash) << e.name << " in bands of " << rows << " rows";
  }
}

/// The contract's limits (docs/contract.md rules 3-5 and 10;
/// tests/reference/stage_report_test.cpp) in the profile of `subpixel_bits`.
fxr::compare::StageThresholds contract(int subpixel_bits) {
  fxr::compare::StageThresholds t;
  t.raster.max_coverage_mismatches = 0;
  t.raster.max_channel_error = 1;
  t.raster.max_depth_error = 1;
  // The vertex stage's measured bounds (vertex_stage_test.cpp: 1.75 subpixels over all
  // vertices, 1.5 on screen, checked below). camera-inside has a cube corner close to the
  // eye and 335 px left of the frame at 2.08 subpixels: off screen the error grows as w
  // shrinks, so the all-vertex bound here is 2.25. The 32-bit profile's subpixels are 16
  // times larger (S = 4) and it projects with one reciprocal of w (clipping.hpp): its bound
  // is vertex_stage_test.cpp's 32-bit one, 0.6, on and off screen (measured over this set at
  // most 0.521, demo-f5; camera-inside's corner is clipped by the closer guard planes).
  t.max_position_error = subpixel_bits == fxr::kProfile32 ? 0.6 : 2.25;
  t.max_colour_error = 0.0175;
  t.formats_bit_exact = true;
  return t;
}

/// The bound on the screen position of the vertices inside the frame, subpixels.
double on_screen_bound(int subpixel_bits) { return subpixel_bits == fxr::kProfile32 ? 0.6 : 1.5; }

TEST_P(GoldenFrame, HoldsTheContractAgainstTheReference) {
  const Entry& e = GetParam();
  fxr::compare::StageOptions o;
  o.subpixel_bits = e.subpixel_bits();
  o.formats = false;  // the formats stage does not depend on the scene (tests/reference)
  fxr::compare::SceneStageReport r;
  std::string error;
  ASSERT_TRUE(fxr::compare::compare_scene_stages(load(e), e.frame, o, &r, &error)) << error;
  const fxr::compare::Verdict v = fxr::compare::evaluate(r, contract(e.subpixel_bits()));
  EXPECT_TRUE(v.pass) << e.name << "\n" << fxr::compare::to_text(r, &v);
  EXPECT_TRUE(r.triangle_list_reproduces_frame) << e.name;
  EXPECT_LE(r.vertex.max_position_error_on_screen, on_screen_bound(e.subpixel_bits())) << e.name;
  EXPECT_GT(r.raster.fragments_core, 0u);
  std::cout << "[golden] " << e.name << " (S = " << e.subpixel_bits() << "): " << r.vertex.compared
            << " vertices, position " << r.vertex.max_position_error << " subpx (on screen "
            << r.vertex.max_position_error_on_screen << "), colour " << r.vertex.max_colour_error
            << " LSB; raster " << r.raster.coverage_mismatches() << " coverage mismatches, max "
            << r.raster.max_error[0] << "/" << r.raster.max_error[1] << "/" << r.raster.max_error[2]
            << " LSB, depth " << r.raster.max_error[3] << "; end to end PSNR "
            << r.end_to_end_image.psnr_db << " dB\n";
}

INSTANTIATE_TEST_SUITE_P(Manifest, GoldenFrame, ::testing::ValuesIn(all_entries()), test_name);

TEST(GoldenManifest, BothProfilesHoldTheSameEntries) {
  const std::vector<Entry> p64 = manifest(64);
  const std::vector<Entry> p32 = manifest(32);
  ASSERT_EQ(p32.size(), p64.size()) << "manifest32.txt and manifest.txt list different frames";
  for (size_t i = 0; i < p64.size(); ++i) {
    EXPECT_EQ(p32[i].name, p64[i].name);
    EXPECT_EQ(p32[i].scene, p64[i].scene) << p64[i].name;
    EXPECT_EQ(p32[i].frame, p64[i].frame) << p64[i].name;
  }
}

TEST(GoldenManifest, CoversEveryTermOfTheShadingModel) {
  // The set isolates each term of the shading model and the pipeline: keep these entries.
  const std::vector<Entry> entries = manifest(64);
  for (const char* name :
       {"ambient", "diffuse", "specular-phong", "specular-blinn", "light-directional",
        "light-point", "light-spot", "shading-flat", "shading-gouraud", "shading-phong", "cull-on",
        "cull-off", "near-plane", "camera-inside", "torus-2304-f0", "demo-f0"}) {
    bool found = false;
    for (const Entry& e : entries) {
      found = found || e.name == name;
    }
    EXPECT_TRUE(found) << name << " is missing from the manifest";
  }
}

TEST(GoldenManifest, MalformedLinesAreErrorsWithTheLine) {
  const std::string path = std::string(FXR_GOLDEN_OUT_DIR) + "/bad_manifest.txt";
  std::filesystem::create_directories(FXR_GOLDEN_OUT_DIR);
  struct Case {
    const char* text;
    const char* message;
  };
  for (const Case& c : {Case{"a scenes/a.json 0 96x96\n", ":1: expected 5 fields"},
                        Case{"# c\na s 0 96x96 0x12\n", ":2: hash must be"},
                        Case{"a s x 96x96 0x0000000000000000\n", ":1: frame must be"},
                        Case{"a s 0 96 0x0000000000000000\n", ":1: size must be"},
                        Case{"a s 0 9x9 0x0000000000000000\na t 1 9x9 0x0000000000000000\n",
                             ":2: duplicate name"}}) {
    { std::ofstream(path) << c.text; }
    std::vector<fxr::golden::Entry> entries;
    std::string error;
    EXPECT_FALSE(fxr::golden::read_manifest(path, &entries, &error)) << c.text;
    EXPECT_NE(error.find(c.message), std::string::npos) << error;
  }
}

}  // namespace
