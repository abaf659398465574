// `fxr raster --reference` and `fxr render --reference`: the double-precision reference
// (tools/reference) behind the commands' outputs. Known pixels through the binary, the
// core and the reference byte for byte where the contract makes them equal (constant
// attributes), within 1 LSB where it bounds them (Gouraud), and the refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "commands/render_command.hpp"
#include "fxr/compare/image_compare.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "render/format_dispatch.hpp"
#include "render/frame_renderer.hpp"
#include "render/reference_frames.hpp"
#include "render/triangle_list.hpp"
#include "test_support.hpp"

namespace fxr::test {
namespace {

using host_sim::Image;
using tools::FormatId;
using tools::RenderedFrame;

Image read_ok(const std::string& path) {
  Image img;
  const host_sim::Result s = host_sim::read_image(path, &img);
  EXPECT_TRUE(s.ok()) << s.message();
  return img;
}

std::vector<RasterVertex> parse(const std::string& text, int subpixel_bits) {
  std::istringstream in(text);
  std::vector<RasterVertex> v;
  const host_sim::Result s = tools::parse_triangle_list(in, "test", subpixel_bits, &v);
  EXPECT_TRUE(s.ok()) << s.message();
  return v;
}

RenderedFrame core_frame(const std::vector<RasterVertex>& v, int32_t w, int32_t h, int s,
                         FormatId format, bool dither) {
  tools::RenderRequest request;
  request.vertices = v.data();
  request.vertex_count = v.size();
  request.width = w;
  request.height = h;
  request.format = format;
  request.dither = dither;
  request.subpixel_bits = s;
  RenderedFrame frame;
  const host_sim::Result st = tools::render_frame(request, &frame);
  EXPECT_TRUE(st.ok()) << st.message();
  return frame;
}

RenderedFrame reference_frame(const std::vector<RasterVertex>& v, int32_t w, int32_t h, int s,
                              FormatId format, bool dither) {
  RenderedFrame frame;
  const host_sim::Result st = tools::render_reference_triangles(v, w, h, s, format, dither, &frame);
  EXPECT_TRUE(st.ok()) << st.message();
  return frame;
}

/// Index of the first differing byte, or -1.
long first_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) {
      return static_cast<long>(i);
    }
  }
  return a.size() == b.size() ? -1 : static_cast<long>(n);
}

// One colour and one depth per triangle: every fragment's attributes are exact, so the
// contract leaves no freedom and the two renderers must agree byte for byte in every
// format. Ties on the subpixel grid, shared edges (the fill rule), a sliver, overlaps
// decided by depth, a degenerate triangle. Every z * 65535 is at least 1/4 from a rounding
// tie (0.4, 0.25, 0.125, 0.75, 0.0625, 0.6), so the core's 1 LSB depth freedom is not used.
const char* const kFlatTriangles =
    "0 0 0.4 200 100 50        40.5 0 0.4 200 100 50      0 30.25 0.4 200 100 50\n"
    "40.5 0 0.25 10 220 90     40.5 30.25 0.25 10 220 90  0 30.25 0.25 10 220 90\n"
    "3.5 3.5 0.125 255 255 255 36.5 4.5 0.125 255 255 255 3.5 4.0 0.125 255 255 255\n"
    "10 5 0.75 1 2 3           30 25 0.75 1 2 3           10 25 0.75 1 2 3\n"
    "12 8 0.0625 90 0 180      24 20 0.0625 90 0 180      18 14 0.0625 90 0 180\n"
    "20.00390625 2 0.6 33 66 99  20.00390625 28 0.6 33 66 99  35 15.5 0.6 33 66 99\n";

class ReferenceRasterFormats : public ::testing::TestWithParam<const char*> {};

TEST_P(ReferenceRasterFormats, ConstantAttributesMatchTheCoreByteForByte) {
  FormatId format{};
  std::string name = GetParam();
  const bool dither = name.size() > 7 && name.compare(name.size() - 7, 7, "_dither") == 0;
  if (dither) {
    name.resize(name.size() - 7);
  }
  ASSERT_TRUE(tools::parse_format(name, &format)) << name;
  for (int s : {4, 8}) {
    const std::vector<RasterVertex> v = parse(kFlatTriangles, s);
    ASSERT_EQ(v.size(), 18u);
    const RenderedFrame core = core_frame(v, 41, 31, s, format, dither);
    const RenderedFrame ref = reference_frame(v, 41, 31, s, format, dither);
    ASSERT_EQ(ref.raw.size(), core.raw.size()) << name << " S=" << s;
    EXPECT_EQ(first_difference(ref.raw, core.raw), -1) << name << " S=" << s;
    EXPECT_EQ(first_difference(ref.rgb.data, core.rgb.data), -1) << name << " S=" << s;
    EXPECT_EQ(first_difference(ref.depth.data, core.depth.data), -1) << name << " S=" << s;
    EXPECT_EQ(ref.stats.drawn, core.stats.drawn) << "S=" << s;
    EXPECT_EQ(ref.stats.degenerate, core.stats.degenerate) << "S=" << s;
    EXPECT_EQ(ref.stats.fragments, core.stats.fragments) << "S=" << s;
    EXPECT_EQ(ref.stats.written, core.stats.written) << "S=" << s;
    // Overlaps were decided by depth: some fragments failed the test.
    EXPECT_GT(ref.stats.fragments, ref.stats.written) << "S=" << s;
    EXPECT_GT(ref.stats.written, 1000u) << "S=" << s;
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, ReferenceRasterFormats,
                         ::testing::Values("rgb565", "rgb565_dither", "rgb565be", "rgb666_dither",
                                           "rgb888", "xrgb8888", "gray8", "gray4", "gray4_dither",
                                           "ycgco444"));

// Gouraud triangles that do not overlap: coverage is exact, colour and depth within 1 LSB.
TEST(ReferenceRaster, GouraudWithinOneLsbOfTheCore) {
  const char* const tris =
      "0.5 0.5 0.1 255 0 0     60.25 3 0.9 0 255 0     4 44.75 0.5 0 0 255\n"
      "62 2 0.0 250 250 10     63.5 47 1 10 20 30       20 47.5 0.3 90 200 250\n"
      "30 10 0.7 1 2 3         50 12 0.2 254 3 128      40 20 0.45 77 177 27\n";
  const std::vector<RasterVertex> v = parse(tris, 8);
  const RenderedFrame core = core_frame(v, 64, 48, 8, FormatId::kRgb888, false);
  const RenderedFrame ref = reference_frame(v, 64, 48, 8, FormatId::kRgb888, false);
  EXPECT_EQ(ref.stats.fragments, core.stats.fragments);
  const compare::ImageDiff d =
      compare::compare_images({64, 48, 3, core.rgb.data.data()}, {64, 48, 3, ref.rgb.data.data()});
  ASSERT_TRUE(d.valid) << d.problem;
  EXPECT_LE(d.max_abs, 1) << d.differing_pixels << " pixels differ";
  uint32_t max_depth_error = 0;
  uint32_t covered = 0;
  for (int32_t y = 0; y < 48; ++y) {
    for (int32_t x = 0; x < 64; ++x) {
      const uint32_t a = core.depth.sample(x, y, 0);
      const uint32_t b = ref.depth.sample(x, y, 0);
      ASSERT_EQ(a == 0xFFFF, b == 0xFFFF) << "coverage differs at " << x << "," << y;
      covered += a != 0xFFFF ? 1 : 0;
      max_depth_error = std::max(max_depth_error, a > b ? a - b : b - a);
    }
  }
  EXPECT_LE(max_depth_error, 1u);
  EXPECT_GT(covered, 1000u);
}

/// Two triangles covering a w x h frame in one colour.
std::string full_quad(int w, int h, const std::string& z, const std::string& rgb) {
  const std::string W = std::to_string(w);
  const std::string H = std::to_string(h);
  const std::string a = "0 0 " + z + " " + rgb + "  ";
  const std::string b = W + " 0 " + z + " " + rgb + "  ";
  const std::string c = W + " " + H + " " + z + " " + rgb + "  ";
  const std::string d = "0 " + H + " " + z + " " + rgb + "\n";
  return a + b + c + "\n" + a + c + d;
}

TEST(ReferenceCli, RasterQuadGivesKnownPixels) {
  TempDir dir;
  const std::string tris = dir.file("quad.tris");
  write_text(tris, full_quad(7, 5, "0.25", "200 100 50"));
  RunResult r =
      run_fxr({"raster", tris, "--size", "7x5", "-o", dir.file("q.ppm"), "--format", "rgb888",
               "--depth", dir.file("d.pgm"), "--raw", dir.file("q.bin"), "--reference", "-v"},
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("fxr raster (reference): "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 triangles: 2 drawn, 0 culled, 0 degenerate"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("35 fragments"), std::string::npos) << r.err;
  std::string rgb;
  for (int i = 0; i < 35; ++i) {
    rgb += "\xC8\x64\x32";  // 200 100 50
  }
  EXPECT_EQ(read_text(dir.file("q.bin")), rgb);
  const Image depth = read_ok(dir.file("d.pgm"));
  ASSERT_EQ(depth.bit_depth, 16);
  EXPECT_EQ(depth.sample(0, 0, 0), 16384u);  // round(0.25 * 65535)
  EXPECT_EQ(depth.sample(6, 4, 0), 16384u);

  // RGB565 on the reference's encoder: 24, 25, 6, shown as 197 101 49.
  r = run_fxr({"raster", tris, "--size", "7x5", "-o", dir.file("q.png"), "--reference"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image img = read_ok(dir.file("q.png"));
  ASSERT_EQ(img.width, 7);
  EXPECT_EQ(img.sample(3, 2, 0), 197u);
  EXPECT_EQ(img.sample(3, 2, 1), 101u);
  EXPECT_EQ(img.sample(3, 2, 2), 49u);
}

TEST(ReferenceCli, RefusesWhatTheReferenceDoesNotHaveAndWritesNothing) {
  TempDir dir;
  const std::string tris = dir.file("quad.tris");
  write_text(tris, full_quad(4, 4, "0.5", "1 2 3"));
  RunResult r = run_fxr({"raster", tris, "--size", "4x4", "-o", dir.file("o.png"), "--format",
                         "ycgco420", "--reference"},
                        dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the reference has no ycgco420 encoder; use one of rgb565"),
            std::string::npos)
      << r.err;
  r = run_fxr({"raster", tris, "--size", "4x4", "-o", dir.file("o.png"), "--band-height", "2",
               "--reference"},
              dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--band-height does not apply"), std::string::npos) << r.err;
  r = run_fxr({"render", "shapes", "-o", dir.file("s.png"), "--format", "ycgco-re", "--reference"},
              dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no ycgco-re encoder"), std::string::npos) << r.err;
  r = run_fxr({"render", "shapes", "-o", dir.file("s.y4m"), "--format", "ycgco420", "--reference"},
              dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no ycgco420 encoder"), std::string::npos) << r.err;
  const std::vector<std::string> left = dir.entries();
  EXPECT_EQ(left, std::vector<std::string>({"quad.tris"})) << left.size() << " entries";
}

TEST(ReferenceCli, RenderWritesReferenceFramesAndA444Video) {
  TempDir dir;
  RunResult r = run_fxr({"render", "demo", "-o", dir.file("p.png"), "--frames", "2", "--size",
                         "64x48", "--reference", "-v"},
                        dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("(reference), 2 frame(s)"), std::string::npos) << r.err;
  const Image f0 = read_ok(dir.file("p_000.png"));
  const Image f1 = read_ok(dir.file("p_001.png"));
  ASSERT_EQ(f0.width, 64);
  ASSERT_EQ(f0.height, 48);
  EXPECT_NE(f0.data, f1.data);  // the scene animates

  // No --format: BT.601 4:2:0 of the reference's RGB888 frames.
  r = run_fxr({"render", "demo", "-o", dir.file("q.y4m"), "--frames", "2", "--size", "64x48",
               "--reference"},
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string ycbcr = read_text(dir.file("q.y4m"));
  EXPECT_NE(ycbcr.substr(0, ycbcr.find('\n')).find("C420jpeg"), std::string::npos)
      << ycbcr.substr(0, ycbcr.find('\n'));
  EXPECT_EQ(ycbcr.size() - ycbcr.find('\n') - 1, 2 * (6 + 64 * 48 + 2 * 32 * 24u));

  // --video-matrix ycgco: YCgCo 4:4:4 (the reference has no 4:2:0 encoder).
  r = run_fxr({"render", "demo", "-o", dir.file("p.y4m"), "--frames", "2", "--size", "64x48",
               "--reference", "--video-matrix", "ycgco"},
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string y4m = read_text(dir.file("p.y4m"));
  EXPECT_EQ(y4m.rfind("YUV4MPEG2 W64 H48 ", 0), 0u) << y4m.substr(0, 40);
  EXPECT_NE(y4m.substr(0, y4m.find('\n')).find("C444"), std::string::npos)
      << y4m.substr(0, y4m.find('\n'));
  EXPECT_EQ(y4m.size() - y4m.find('\n') - 1, 2 * (6 + 64 * 48 * 3u));  // FRAME\n + 3 planes
}

// End to end a frame of the core and of the reference differ only where the vertex stage's
// sub-subpixel position error moves an edge across a pixel centre (README, "Proof against
// the reference"): few pixels, and the images are otherwise equal within 1 LSB.
TEST(ReferenceRender, CoreAndReferenceFramesAgreeExceptAtEdges) {
  TempDir dir;
  for (const char* scene : {"torus-2304", "shapes"}) {
    tools::RenderOptions o;
    o.scene = scene;
    o.first_frame = 7;
    o.format = FormatId::kRgb888;
    o.output = dir.file("core.png");
    std::ostringstream out;
    std::ostringstream err;
    ASSERT_EQ(tools::run_render(o, out, err, false), 0) << err.str();
    o.reference = true;
    o.output = dir.file("reference.png");
    ASSERT_EQ(tools::run_render(o, out, err, false), 0) << err.str();
    const Image a = read_ok(dir.file("core.png"));
    const Image b = read_ok(dir.file("reference.png"));
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    const compare::ImageDiff d = compare::compare_images({a.width, a.height, 3, a.data.data()},
                                                         {b.width, b.height, 3, b.data.data()});
    ASSERT_TRUE(d.valid) << d.problem;
    const uint64_t pixels = static_cast<uint64_t>(a.width) * static_cast<uint64_t>(a.height);
    const uint64_t beyond_one_lsb = d.pixels - d.histogram[0] - d.histogram[1];
    // Measured: see the failure message; the bound is 1 % of the frame.
    EXPECT_LE(beyond_one_lsb * 100, pixels)
        << scene << ": " << beyond_one_lsb << " of " << pixels << " pixels differ by more than "
        << "1 LSB (max " << d.max_abs << ", PSNR " << d.psnr_db << " dB)";
    EXPECT_GT(d.psnr_db, 35.0) << scene;
  }
}

}  // namespace
}  // namespace fxr::test
