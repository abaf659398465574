// `fxr raster --texture`: golden frames of a receding floor (tests/tools/data/textured, made by
// make_floor.py), one per term — nearest and bilinear, each wrap mode, affine against
// perspective-correct, modulate and replace, perspective colour without a texture — each
// checked three ways: its FNV-1a 64 hash, the committed PNG, and the double-precision
// reference (`--reference`) within the contract's tolerance (rule 13). On a mismatch the
// actual frame and a heat map go to <build>/tests/tools/failures/textured/.
#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "golden_set.hpp"
#include "test_support.hpp"
#include "textured_manifest.hpp"

namespace fxr::test {
namespace {

const std::string kData = textured_data_dir();

std::vector<TexturedEntry> manifest() {
  std::vector<TexturedEntry> entries;
  std::string error;
  if (!read_textured_manifest(kData + "/manifest.txt", &entries, &error)) {
    ADD_FAILURE() << error;
  }
  return entries;
}

/// A manifest entry, or a case of the tests below (hash 0: none).
using TexturedCase = TexturedEntry;

bool nearest(const TexturedCase& c) { return c.sampler.filter == TextureFilter::kNearest; }

std::vector<std::string> raster_args(const TexturedCase& c, const std::string& out,
                                     bool with_texture) {
  std::vector<std::string> args = {
      "raster", kData + "/floor.tris", "--size", "240x160", "--format", "rgb888", "-o", out};
  if (with_texture) {
    args.push_back("--texture");
    args.push_back(kData + "/" + c.texture);
  }
  args.insert(args.end(), c.options.begin(), c.options.end());
  return args;
}

/// Largest channel difference, and the count of channels differing by more than 1.
void difference(const host_sim::Image& a, const host_sim::Image& b, int* max_error,
                size_t* over_one) {
  *max_error = 0;
  *over_one = 0;
  for (size_t i = 0; i < a.data.size() && i < b.data.size(); ++i) {
    const int e = std::abs(int{a.data[i]} - int{b.data[i]});
    *max_error = std::max(*max_error, e);
    *over_one += e > 1 ? 1u : 0u;
  }
}

void keep_failure(const TempDir& dir, const std::string& name, const std::string& actual,
                  const std::string& expected) {
  const std::filesystem::path failures = std::filesystem::current_path() / "failures/textured";
  std::filesystem::create_directories(failures);
  const std::string kept = (failures / (name + ".actual.png")).string();
  std::filesystem::copy_file(actual, kept, std::filesystem::copy_options::overwrite_existing);
  run_fxr({"compare", actual, expected, "--heatmap", (failures / (name + ".diff.png")).string()},
          dir);
  ADD_FAILURE() << name << ": frame kept as " << kept;
}

class TexturedRaster : public ::testing::TestWithParam<TexturedCase> {};

TEST_P(TexturedRaster, FrameEqualsItsGoldenAndHoldsTheContract) {
  const TexturedCase& c = GetParam();
  TempDir dir;
  const std::string core = dir.file("core.png");
  const std::string ref = dir.file("reference.png");
  RunResult r = run_fxr(raster_args(c, core, true), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> ref_args = raster_args(c, ref, true);
  ref_args.push_back("--reference");
  r = run_fxr(ref_args, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const host_sim::Image got = read_test_image(core);
  const host_sim::Image golden = read_test_image(kData + "/frames/" + c.name + ".png");
  const uint64_t hash = golden::hash_rgb(got.data);
  EXPECT_EQ(golden::hex64(hash), golden::hex64(c.hash)) << c.name;
  EXPECT_EQ(golden::hash_rgb(golden.data), c.hash) << c.name << ": the committed PNG";
  if (hash != c.hash) {
    keep_failure(dir, c.name, core, kData + "/frames/" + c.name + ".png");
  }

  // Against the reference: bilinear within 1 LSB everywhere; nearest may take the texel
  // across a boundary where the exact coordinate lies within 2^-6 texel of it (rare).
  int max_error = 0;
  size_t over_one = 0;
  difference(got, read_test_image(ref), &max_error, &over_one);
  if (nearest(c)) {
    EXPECT_LE(over_one, got.data.size() / 1000)
        << c.name << ": " << over_one << " channels differ from the reference by more than 1";
  } else {
    EXPECT_LE(max_error, 1) << c.name << ": " << over_one << " channels differ by more than 1";
  }
}

INSTANTIATE_TEST_SUITE_P(Terms, TexturedRaster, ::testing::ValuesIn(manifest()),
                         [](const ::testing::TestParamInfo<TexturedCase>& param_info) {
                           std::string n = param_info.param.name;
                           for (char& ch : n) {
                             ch = ch == '-' ? '_' : ch;
                           }
                           return n;
                         });

TEST(TexturedRasterOptions, PerspectiveWithoutATextureIsTheReferencesColour) {
  TempDir dir;
  TexturedCase c;
  c.name = "colour";
  c.options = {"--perspective"};
  RunResult r = run_fxr(raster_args(c, dir.file("core.png"), false), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> ref_args = raster_args(c, dir.file("ref.png"), false);
  ref_args.push_back("--reference");
  r = run_fxr(ref_args, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int max_error = 0;
  size_t over_one = 0;
  difference(read_test_image(dir.file("core.png")), read_test_image(dir.file("ref.png")),
             &max_error, &over_one);
  EXPECT_LE(max_error, 1);
  // And it is not the affine frame: the floor's colour bends with depth.
  r = run_fxr(raster_args(TexturedCase{}, dir.file("affine.png"), false), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  difference(read_test_image(dir.file("core.png")), read_test_image(dir.file("affine.png")),
             &max_error, &over_one);
  EXPECT_GT(over_one, 1000u);
}

TEST(TexturedRasterOptions, TextureNeedsTheLongFormAndAnImageItCanRead) {
  TempDir dir;
  write_text(dir.file("short.tris"), "0 0 0.5 255 0 0 10 0 0.5 0 255 0 0 10 0.5 0 0 255\n");
  RunResult r = run_fxr({"raster", dir.file("short.tris"), "--size", "16x16", "-o",
                         dir.file("o.png"), "--texture", kData + "/checker.png"},
                        dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("needs lines of 27 numbers"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir.file("o.png")));
  r = run_fxr({"raster", dir.file("short.tris"), "--size", "16x16", "-o", dir.file("o.png"),
               "--perspective"},
              dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--perspective needs lines of 27 numbers"), std::string::npos) << r.err;
  // A texture file that is not an image, and a bad mode name.
  write_text(dir.file("not.png"), "hello");
  r = run_fxr({"raster", kData + "/floor.tris", "--size", "16x16", "-o", dir.file("o.png"),
               "--texture", dir.file("not.png")},
              dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not.png"), std::string::npos) << r.err;
  r = run_fxr({"raster", kData + "/floor.tris", "--size", "16x16", "-o", dir.file("o.png"),
               "--texture", kData + "/checker.png", "--wrap", "tile"},
              dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(file_exists(dir.file("o.png")));
}

TEST(TexturedRasterOptions, TexelCoordinatesBeyondTheRangeNameTheTriangle) {
  TempDir dir;
  // u = 5000 on the 8-texel checker is 40,000 texels: past the 32,768 a TexCoord holds.
  write_text(dir.file("far.tris"),
             "0 0 0.5 1 255 255 255 5000 0  10 0 0.5 1 255 255 255 1 0  0 10 0.5 1 255 255 255 0 "
             "1\n");
  const RunResult r = run_fxr({"raster", dir.file("far.tris"), "--size", "16x16", "-o",
                               dir.file("o.png"), "--texture", kData + "/checker.png"},
                              dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("triangle 1, vertex 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(-32768, 32768)"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir.file("o.png")));
}

TEST(TexturedRasterOptions, ATextureLargerThan1024IsRefusedByRasterAndConvert) {
  TempDir dir;
  // A 1025 x 1 binary PGM.
  write_text(dir.file("wide.pgm"), "P5\n1025 1\n255\n" + std::string(1025, '\x80'));
  RunResult r = run_fxr({"raster", kData + "/floor.tris", "--size", "16x16", "-o",
                         dir.file("o.png"), "--texture", dir.file("wide.pgm")},
                        dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("at most 1024x1024 texels, this image is 1025x1"), std::string::npos)
      << r.err;
  EXPECT_FALSE(file_exists(dir.file("o.png")));
  r = run_fxr({"convert", dir.file("wide.pgm"), "--header", dir.file("t.hpp")}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("1025x1"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir.file("t.hpp")));
}

TEST(TexturedRasterOptions, ConvertWritesATextureHeader) {
  TempDir dir;
  const RunResult r = run_fxr({"convert", kData + "/checker.png", "--header", dir.file("t.hpp"),
                               "--texel-format", "index4", "--namespace", "app"},
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("checker_texture (8x8 index4, 96 bytes)"), std::string::npos) << r.out;
  const std::string text = read_text(dir.file("t.hpp"));
  EXPECT_NE(text.find("inline constexpr fxr::Texture checker_texture{checker_texels, "
                      "checker_palette, 4, 8, 8, fxr::TexelFormat::kIndex4};"),
            std::string::npos)
      << text;
  // Three colours: the palette holds them exactly, sorted.
  EXPECT_NE(text.find("0x28, 0x3c, 0xa0, 0xff, 0xe6, 0xe6, 0xe6, 0xff, 0xff, 0x00, 0x00, 0xff"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace fxr::test
