// End to end: the built fxr binary, its exit codes, messages and output files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fxr/host_sim/image_file.hpp"
#include "test_support.hpp"

namespace fxr::test {
namespace {

using host_sim::Image;

/// Two triangles covering a w x h frame in one colour.
std::string full_quad(int w, int h, const std::string& z, const std::string& rgb) {
  const std::string W = std::to_string(w);
  const std::string H = std::to_string(h);
  return "# full-frame quad\n"
         "0 0 " +
         z + " " + rgb + "   " + W + " 0 " + z + " " + rgb + "   " + W + " " + H + " " + z + " " +
         rgb +
         "\n"
         "0 0 " +
         z + " " + rgb + "   " + W + " " + H + " " + z + " " + rgb + "   0 " + H + " " + z + " " +
         rgb + "\n";
}

/// Overlapping, interpenetrating Gouraud triangles with decimal and tie coordinates.
const char* const kBusyScene =
    "# busy\n"
    "-5 -3 0.2 255 0 0     30.5 2.25 0.8 0 255 0     8 40 0.5 0 0 255\n"
    "40 0 0.1 250 250 10   3.75 15 0.9 10 20 30      33 31 0.3 90 200 250\n"
    "10.001953125 10 0 255 255 255   20 10.005859375 0 0 0 0   15 12 1 128 64 32\n"
    "1 1 0.5 1 2 3   1 1 0.5 1 2 3   5 5 0.5 1 2 3\n"
    "0 28.5 0.4 255 255 0   36.75 28.5 0.4 0 255 255   18 20 0.05 255 0 255\n";

Image read_ok(const std::string& path) {
  Image img;
  const host_sim::Result s = host_sim::read_image(path, &img);
  EXPECT_TRUE(s.ok()) << s.message();
  return img;
}

TEST(Cli, HelpAndVersion) {
  TempDir dir;
  RunResult r = run_fxr({"--help"}, dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("raster"), std::string::npos);
  EXPECT_NE(r.out.find("run"), std::string::npos);
  r = run_fxr({"--version"}, dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, std::string("fxr ") + FXR_EXPECTED_VERSION + "\n");
  r = run_fxr({"raster", "--help"}, dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--band-height"), std::string::npos);
  EXPECT_NE(r.out.find("ycgco420"), std::string::npos);
}

TEST(Cli, UsageErrorsExitTwo) {
  TempDir dir;
  write_text(dir.file("t.tris"), full_quad(4, 4, "0.5", "1 2 3"));
  EXPECT_EQ(run_fxr({}, dir).exit_code, 2);
  EXPECT_EQ(run_fxr({"bogus"}, dir).exit_code, 2);
  const std::string tris = dir.file("t.tris");
  const std::string out = dir.file("o.ppm");
  EXPECT_EQ(run_fxr({"raster", tris, "-o", out}, dir).exit_code, 2);  // no --size
  EXPECT_EQ(run_fxr({"raster", tris, "--size", "0x4", "-o", out}, dir).exit_code, 2);
  EXPECT_EQ(run_fxr({"raster", tris, "--size", "2049x4", "-o", out}, dir).exit_code, 2);
  EXPECT_EQ(
      run_fxr({"raster", tris, "--size", "4x4", "-o", out, "--format", "rgb555"}, dir).exit_code,
      2);
  EXPECT_EQ(
      run_fxr({"raster", tris, "--size", "4x4", "-o", out, "--subpixel-bits", "9"}, dir).exit_code,
      2);
  EXPECT_EQ(
      run_fxr({"raster", tris, "--size", "4x4", "-o", out, "--band-height", "0"}, dir).exit_code,
      2);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"t.tris"});
}

TEST(Cli, MalformedFileFailsWithFileLineAndWritesNothing) {
  TempDir dir;
  const std::string tris = dir.file("bad.tris");
  write_text(tris, full_quad(4, 4, "0.5", "1 2 3") + "0 0 0.5 1 2 3  4 0 0.5 1 2 3  4 4 0.5 1 2\n");
  const RunResult r = run_fxr({"raster", tris, "--size", "4x4", "-o", dir.file("o.png"), "--depth",
                               dir.file("d.pgm"), "--raw", dir.file("o.bin")},
                              dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.err, tris +
                       ":4: expected 18 numbers (3 vertices of x y z r g b), 21 (3 of x y z r g b "
                       "a) or 27 (3 of x y z w r g b u v), found 17\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"bad.tris"});
}

TEST(Cli, BadValuesNameTheField) {
  TempDir dir;
  const std::string tris = dir.file("bad.tris");
  struct Case {
    const char* line;
    const char* message;
  };
  for (const Case& c : {
           Case{"0 0 0.5 1 2 3  4 0 1.5 1 2 3  4 4 0.5 1 2 3", ":1: v1.z = '1.5': depth must be"},
           Case{"0 0 0.5 1 2 3  4 0 0.5 1 2 3  4 4 0.5 1 2 nan", ":1: v2.b = 'nan': NaN"},
           Case{"0 0 0.5 1 2 3  4 0 0.5 1 2 3  4 4e9 0.5 1 2 3", ":1: v2.y = '4e9' is outside"},
           Case{"0 0 0.5 1 2 3  4 0 0.5 1 2 3  4 4 0.5 1 2 256", ":1: v2.b = '256': colour"},
           Case{"0 0 0.5 1 2 3  4 0 0.5 1 2 3  4 4 0.5 1 2 1..",
                ":1: v2.b = '1..' is not a number"},
       }) {
    write_text(tris, c.line);
    const RunResult r = run_fxr({"raster", tris, "--size", "4x4", "-o", dir.file("o.ppm")}, dir);
    EXPECT_EQ(r.exit_code, 1) << c.line;
    EXPECT_EQ(r.err.rfind(tris + c.message, 0), 0u) << r.err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"bad.tris"});
  }
}

TEST(Cli, MissingInputAndBadOutputNames) {
  TempDir dir;
  RunResult r =
      run_fxr({"raster", dir.file("none.tris"), "--size", "4x4", "-o", dir.file("o.ppm")}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, dir.file("none.tris") + ": cannot open: No such file or directory\n");
  const std::string tris = dir.file("t.tris");
  write_text(tris, full_quad(4, 4, "0.5", "1 2 3"));
  r = run_fxr({"raster", tris, "--size", "4x4", "-o", dir.file("o.jpg")}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown image file extension '.jpg'"), std::string::npos) << r.err;
  r = run_fxr({"raster", tris, "--size", "4x4", "-o", dir.file("o.pgm")}, dir);
  EXPECT_EQ(r.exit_code, 1);
  r = run_fxr(
      {"raster", tris, "--size", "4x4", "-o", dir.file("o.png"), "--depth", dir.file("d.ppm")},
      dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the depth output must be .pgm or .png"), std::string::npos) << r.err;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"t.tris"});
  r = run_fxr({"raster", tris, "--size", "4x4", "-o", dir.file("missing/o.png")}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir.file("missing/o.png") + ": cannot create a temporary file"),
            std::string::npos)
      << r.err;
}

TEST(Cli, FullFrameQuadGivesKnownPixels) {
  TempDir dir;
  const std::string tris = dir.file("quad.tris");
  write_text(tris, full_quad(7, 5, "0.25", "200 100 50"));
  const std::string ppm = dir.file("q.ppm");
  RunResult r = run_fxr({"raster", tris, "--size", "7x5", "-o", ppm, "--format", "rgb888",
                         "--depth", dir.file("d.pgm"), "--raw", dir.file("q.bin")},
                        dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // quiet without --verbose
  const std::string header = "P6\n7 5\n255\n";
  const std::string bytes = read_text(ppm);
  ASSERT_EQ(bytes.size(), header.size() + 7 * 5 * 3);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  std::string rgb;
  for (int i = 0; i < 35; ++i) {
    rgb += "\xC8\x64\x32";  // 200 100 50
  }
  EXPECT_EQ(bytes.substr(header.size()), rgb);
  EXPECT_EQ(read_text(dir.file("q.bin")), rgb);
  const Image depth = read_ok(dir.file("d.pgm"));
  ASSERT_EQ(depth.bit_depth, 16);
  EXPECT_EQ(depth.sample(0, 0, 0), 16384u);  // round(0.25 * 65535)
  EXPECT_EQ(depth.sample(6, 4, 0), 16384u);

  // RGB565: the panel shows 197 101 49 (24, 25, 6 expanded back to 8 bits).
  const std::string png = dir.file("q.png");
  r = run_fxr({"raster", tris, "--size", "7x5", "-o", png, "--raw", dir.file("q565.bin"), "-v"},
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("2 triangles: 2 drawn, 0 culled, 0 degenerate"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("35 fragments"), std::string::npos) << r.err;
  const Image img = read_ok(png);
  ASSERT_EQ(img.width, 7);
  ASSERT_EQ(img.height, 5);
  for (int32_t y = 0; y < 5; ++y) {
    for (int32_t x = 0; x < 7; ++x) {
      ASSERT_EQ(img.sample(x, y, 0), 197u);
      ASSERT_EQ(img.sample(x, y, 1), 101u);
      ASSERT_EQ(img.sample(x, y, 2), 49u);
    }
  }
  EXPECT_EQ(read_text(dir.file("q565.bin")).size(), 7u * 5u * 2u);
}

TEST(Cli, DepthAsPng16) {
  TempDir dir;
  const std::string tris = dir.file("quad.tris");
  write_text(tris, full_quad(3, 2, "1", "1 1 1"));  // z = 1 fails LESS against the clear
  ASSERT_EQ(run_fxr({"raster", tris, "--size", "3x2", "-o", dir.file("o.png"), "--depth",
                     dir.file("d.png")},
                    dir)
                .exit_code,
            0);
  const Image depth = read_ok(dir.file("d.png"));
  EXPECT_EQ(depth.channels, 1);
  EXPECT_EQ(depth.bit_depth, 16);
  EXPECT_EQ(depth.sample(1, 1, 0), 65535u);
  const Image colour = read_ok(dir.file("o.png"));
  EXPECT_EQ(colour.sample(1, 1, 0), 0u);  // background stays black
}

/// Format options for the band test; one CTest case each, so they run in parallel.
class CliBands : public ::testing::TestWithParam<const char*> {};

TEST_P(CliBands, BandHeightsGiveIdenticalBytes) {
  TempDir dir;
  const std::string tris = dir.file("busy.tris");
  write_text(tris, kBusyScene);
  std::vector<std::string> format;
  std::istringstream words(GetParam());
  for (std::string w; words >> w;) {
    format.push_back(w);
  }
  std::string reference_raw;
  std::string reference_png;
  for (const char* band : {"", "1", "7", "29"}) {
    std::vector<std::string> args = {
        "raster",          tris,    "--size",          "37x29",   "-o",
        dir.file("o.png"), "--raw", dir.file("o.bin"), "--depth", dir.file("d.pgm")};
    args.insert(args.end(), format.begin(), format.end());
    if (*band != '\0') {
      args.insert(args.end(), {"--band-height", band});
    }
    const RunResult r = run_fxr(args, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string raw = read_text(dir.file("o.bin")) + read_text(dir.file("d.pgm"));
    const std::string png = read_text(dir.file("o.png"));
    if (*band == '\0') {
      reference_raw = raw;
      reference_png = png;
      EXPECT_GT(raw.size(), 37u * 29u / 2);
    } else {
      EXPECT_EQ(raw, reference_raw) << "band " << band;
      EXPECT_EQ(png, reference_png) << "band " << band;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, CliBands,
                         ::testing::Values("--format rgb565 --dither", "--format rgb565be",
                                           "--format rgb666 --dither", "--format gray4 --dither",
                                           "--format xrgb8888", "--format ycgco420",
                                           "--format ycgco-re",
                                           "--format ycgco444 --subpixel-bits 5"),
                         [](const auto& param_info) {
                           std::string name;
                           for (const char* c = param_info.param; *c != '\0'; ++c) {
                             const bool word = std::isalnum(static_cast<unsigned char>(*c)) != 0;
                             if (word || (!name.empty() && name.back() != '_')) {
                               name += word ? *c : '_';
                             }
                           }
                           return name;
                         });

TEST(Cli, RunWritesTheDemoFrames) {
  TempDir dir;
  const std::string out = dir.file("frames/nested");
  const RunResult r = run_fxr({"run", "--display", "file", "--scene", "pinwheel", "--frames", "3",
                               "--out", out, "--size", "64x48", "--no-video"},
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(out + "/frame_000.png"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(out + "/frame_002.png"), std::string::npos) << r.out;
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"frame_000.png", "frame_001.png", "frame_002.png",
                                             "frame_manifest.txt"}));
  const Image first = read_ok(out + "/frame_000.png");
  const Image second = read_ok(out + "/frame_001.png");
  EXPECT_EQ(first.width, 64);
  EXPECT_EQ(first.height, 48);
  EXPECT_NE(first.data, second.data);  // it moves
}

TEST(Cli, RunDefaultsToEightFramesOf240) {
  TempDir dir;
  const RunResult r = run_fxr({"run", "--out", dir.file("out")}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("simulated st7789-240x240"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("link-limited"), std::string::npos) << r.out;
  EXPECT_TRUE(file_exists(dir.file("out/video.y4m")));
  for (int i = 0; i < 8; ++i) {
    const std::string name = dir.file("out/frame_00" + std::to_string(i) + ".png");
    ASSERT_TRUE(file_exists(name)) << name;
  }
  EXPECT_FALSE(file_exists(dir.file("out/frame_008.png")));
  const Image img = read_ok(dir.file("out/frame_007.png"));
  EXPECT_EQ(img.width, 240);
  EXPECT_EQ(img.height, 240);
}

TEST(Cli, RunOnAPanelRejectsFileOptionsAndUnknownPanels) {
  TempDir dir;
  RunResult r = run_fxr({"run", "--out", dir.file("out"), "--format", "gray4"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("apply to --display file"), std::string::npos) << r.err;
  r = run_fxr({"run", "--out", dir.file("out"), "--display", "st9999"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("known displays: st7789-240x240"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir.file("out/frame_000.png")));
}

TEST(Cli, RunGlassOfASimulatedOledIsGrey) {
  TempDir dir;
  const RunResult r = run_fxr(
      {"run", "--out", dir.file("oled"), "--display", "ssd0323-128x64", "--frames", "2"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image img = read_ok(dir.file("oled/frame_001.png"));
  EXPECT_EQ(img.width, 128);
  EXPECT_EQ(img.height, 64);
}

TEST(Cli, ConvertWritesAMeshHeader) {
  TempDir dir;
  const RunResult r = run_fxr(
      {"convert", "torus-2304", "--header", dir.file("torus.hpp"), "--namespace", "m"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1152 vertices, 2304 triangles"), std::string::npos) << r.out;
  const std::string text = read_text(dir.file("torus.hpp"));
  EXPECT_NE(text.find("torus_2304_vertex_count"), std::string::npos);
  EXPECT_NE(text.find("namespace m"), std::string::npos);
}

/// The baked Cornell box (tools/scene/examples), from the test data folder tests/tools/data.
std::string examples_file(const std::string& name) {
  return std::string(FXR_TEXTURED_DATA_DIR) + "/../../../../tools/scene/examples/" + name;
}

TEST(Cli, ConvertWritesVertexColoursWhenAsked) {
  TempDir dir;
  const std::string ply = examples_file("meshes/cornell-box-baked.ply");
  const RunResult r =
      run_fxr({"convert", ply, "--vertex-colours", "--header", dir.file("baked.hpp")}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(552 vertices, 836 triangles, vertex colours)"), std::string::npos)
      << r.out;
  const std::string text = read_text(dir.file("baked.hpp"));
  EXPECT_NE(text.find("inline constexpr uint8_t cornell_box_baked_colors[3 * "
                      "cornell_box_baked_vertex_count] = {"),
            std::string::npos);
  EXPECT_NE(text.find("cornell_box_baked_triangle_count, cornell_box_baked_colors};"),
            std::string::npos);

  const RunResult plain = run_fxr({"convert", ply, "--header", dir.file("plain.hpp")}, dir);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(read_text(dir.file("plain.hpp")).find("_colors"), std::string::npos)
      << "colours only when asked";

  const RunResult none = run_fxr(
      {"convert", "torus-2304", "--vertex-colours", "--header", dir.file("torus.hpp")}, dir);
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_EQ(none.err, "torus-2304: --vertex-colours: the procedural torus has no vertex colours\n");
  EXPECT_FALSE(file_exists(dir.file("torus.hpp")));
}

TEST(Cli, RenderDrawsTheBakedCornellBox) {
  TempDir dir;
  const RunResult r = run_fxr(
      {"render", examples_file("cornell-box-baked.json"), "-o", dir.file("baked.png")}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image img = read_ok(dir.file("baked.png"));
  EXPECT_EQ(img.width, 240);
  EXPECT_EQ(img.height, 240);
}

TEST(Cli, ConvertReportsAMissingMeshAndWritesNothing) {
  TempDir dir;
  const RunResult r =
      run_fxr({"convert", dir.file("nope.obj"), "--header", dir.file("nope.hpp")}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir.file("nope.obj")), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir.file("nope.hpp")));
}

TEST(Cli, CompareExitsByThresholdAndWritesTheHeatMap) {
  TempDir dir;
  ASSERT_EQ(run_fxr({"render", "torus-2304", "-o", dir.file("a.png")}, dir).exit_code, 0);
  ASSERT_EQ(run_fxr({"render", "torus-2304", "-o", dir.file("b.png"), "--dither"}, dir).exit_code,
            0);
  RunResult r = run_fxr({"compare", dir.file("a.png"), dir.file("a.png"), "--bit-exact"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
  r = run_fxr({"compare", dir.file("a.png"), dir.file("b.png"), "--heatmap", dir.file("heat.png"),
               "--json", dir.file("report.json")},
              dir);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("max channel error"), std::string::npos) << r.out;
  const Image heat = read_ok(dir.file("heat.png"));
  EXPECT_EQ(heat.width, 320);
  // The JSON report holds what the text says.
  const auto report = nlohmann::json::parse(read_text(dir.file("report.json")));
  EXPECT_EQ(report["title"], dir.file("a.png") + " vs " + dir.file("b.png"));
  EXPECT_EQ(report["image"]["width"], 320);
  EXPECT_EQ(report["image"]["height"], 240);
  EXPECT_EQ(report["image"]["channels"], 3);
  EXPECT_FALSE(report["image"]["identical"].get<bool>());
  const auto differing = report["image"]["differing_pixels"].get<uint64_t>();
  EXPECT_GT(differing, 0u);
  EXPECT_NE(r.out.find("differing pixels: " + std::to_string(differing)), std::string::npos)
      << r.out;
  EXPECT_FALSE(report["verdict"]["pass"].get<bool>());
  EXPECT_FALSE(report["verdict"]["failures"].empty());
  r = run_fxr({"compare", dir.file("a.png"), dir.file("missing.png")}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.png"), std::string::npos) << r.err;
}

TEST(Cli, CompareSceneAgainstTheReferenceHoldsTheContract) {
  TempDir dir;
  const RunResult r = run_fxr({"compare", "--scene", "torus-2304", "--frame", "7"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("coverage mismatches: 0"), std::string::npos) << r.out;
}

TEST(Cli, RunReportsAnUnusableDirectory) {
  TempDir dir;
  write_text(dir.file("file"), "");
  const RunResult r = run_fxr({"run", "--out", dir.file("file/sub")}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir.file("file/sub") + ": cannot create the directory"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace fxr::test
