// The .y4m videos of `fxr run` and `fxr render`: the integer YCbCr formula, and Debian's
// ffmpeg (what users play and convert them with) decoding them to the frames the PNGs hold.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "fxr/host_sim/image_file.hpp"
#include "fxr/host_sim/y4m.hpp"
#include "test_support.hpp"

namespace fxr::test {
namespace {

using host_sim::Image;
using host_sim::VideoMatrix;

Image solid(int32_t w, int32_t h, uint32_t r, uint32_t g, uint32_t b) {
  Image img = Image::make(w, h, 3, 8);
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      img.set_sample(x, y, 0, r);
      img.set_sample(x, y, 1, g);
      img.set_sample(x, y, 2, b);
    }
  }
  return img;
}

std::vector<int> ycbcr_of(uint32_t r, uint32_t g, uint32_t b, VideoMatrix m) {
  const std::vector<uint8_t> p = host_sim::ycbcr420_planes(solid(2, 2, r, g, b), m);
  return {p[0], p[4], p[5]};
}

/// round(16 + 219 Y'), round(128 + 224 Cb'), round(128 + 224 Cr') in double (KR, KB of the
/// matrix), for RGB in 0..255.
std::vector<int> ycbcr_double(double r, double g, double b, double kr, double kb) {
  const double y = (kr * r + (1 - kr - kb) * g + kb * b) / 255;
  const double cb = (b / 255 - y) / (2 * (1 - kb));
  const double cr = (r / 255 - y) / (2 * (1 - kr));
  return {static_cast<int>(std::lround(16 + 219 * y)),
          static_cast<int>(std::lround(128 + 224 * cb)),
          static_cast<int>(std::lround(128 + 224 * cr))};
}

TEST(Video, YcbcrPlanesFollowBt601AndBt709InLimitedRange) {
  EXPECT_EQ(ycbcr_of(255, 255, 255, VideoMatrix::kBt601), (std::vector<int>{235, 128, 128}));
  EXPECT_EQ(ycbcr_of(0, 0, 0, VideoMatrix::kBt601), (std::vector<int>{16, 128, 128}));
  EXPECT_EQ(ycbcr_of(128, 128, 128, VideoMatrix::kBt709), (std::vector<int>{126, 128, 128}));
  EXPECT_EQ(ycbcr_of(255, 0, 0, VideoMatrix::kBt601), (std::vector<int>{81, 90, 240}));
  EXPECT_EQ(ycbcr_of(0, 0, 255, VideoMatrix::kBt601), (std::vector<int>{41, 240, 110}));
  // Every colour of a coarse cube within 1 of the double-precision formula, per matrix.
  int worst = 0;
  for (uint32_t r = 0; r < 256; r += 17) {
    for (uint32_t g = 0; g < 256; g += 17) {
      for (uint32_t b = 0; b < 256; b += 17) {
        const std::vector<int> m601 = ycbcr_of(r, g, b, VideoMatrix::kBt601);
        const std::vector<int> m709 = ycbcr_of(r, g, b, VideoMatrix::kBt709);
        const std::vector<int> d601 = ycbcr_double(r, g, b, 0.299, 0.114);
        const std::vector<int> d709 = ycbcr_double(r, g, b, 0.2126, 0.0722);
        for (int c = 0; c < 3; ++c) {
          worst = std::max({worst, std::abs(m601[c] - d601[c]), std::abs(m709[c] - d709[c])});
        }
      }
    }
  }
  EXPECT_LE(worst, 1) << "largest difference from the double formula";
}

TEST(Video, ChromaIsTheMeanOfEachBlockIncludingOddEdges) {
  // 3x3: blocks of 4, 2 (right column), 2 (bottom row) and 1 pixel (corner).
  Image img = solid(3, 3, 0, 0, 0);
  for (int c = 0; c < 3; ++c) {
    img.set_sample(2, 0, c, 255);  // white in the right column's first block
    img.set_sample(2, 2, c, 255);  // white corner
  }
  img.set_sample(0, 0, 2, 255);  // blue in the first block
  const std::vector<uint8_t> p = host_sim::ycbcr420_planes(img, VideoMatrix::kBt601);
  ASSERT_EQ(p.size(), 9u + 2 * 4u);
  const uint8_t* cb = p.data() + 9;
  const uint8_t* cr = cb + 4;
  // The first block: one blue pixel of four: Cb = 128 + 112/4, Cr = 128 - 18.3/4.
  EXPECT_EQ(cb[0], 156);
  EXPECT_EQ(cr[0], 123);
  EXPECT_EQ(cb[1], 128);  // black and white: no colour
  EXPECT_EQ(cb[2], 128);
  EXPECT_EQ(cb[3], 128);
  EXPECT_EQ(p[2], 235);  // luma per pixel
  EXPECT_EQ(p[8], 235);
  EXPECT_EQ(p[0], 41);
}

std::string header_of(const std::string& path) {
  const std::string text = read_text(path);
  return text.substr(0, text.find('\n'));
}

TEST(Video, HeadersNameTheRangeAndTheSiting) {
  TempDir dir;
  RunResult r = run_fxr({"run", "--frames", "1", "--out", dir.file("a")}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(header_of(dir.file("a/video.y4m")),
            "YUV4MPEG2 W240 H240 F25:1 Ip A1:1 C420jpeg XYSCSS=420JPEG XCOLORRANGE=LIMITED "
            "XFXR_MATRIX=BT601");
  r = run_fxr({"run", "--frames", "1", "--out", dir.file("b"), "--video-matrix", "ycgco"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(header_of(dir.file("b/video.y4m")),
            "YUV4MPEG2 W240 H240 F25:1 Ip A1:1 C420jpeg XYSCSS=420JPEG XCOLORRANGE=FULL "
            "XFXR_MATRIX=YCgCo");
  r = run_fxr(
      {"render", "demo", "-o", dir.file("c.y4m"), "--size", "64x48", "--video-matrix", "bt709"},
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(header_of(dir.file("c.y4m"))
                .find("C420jpeg XYSCSS=420JPEG XCOLORRANGE=LIMITED "
                      "XFXR_MATRIX=BT709"),
            std::string::npos)
      << header_of(dir.file("c.y4m"));
  // --format ycgco444 keeps its own planes (the YCgCo video of before).
  r = run_fxr(
      {"render", "demo", "-o", dir.file("d.y4m"), "--size", "64x48", "--format", "ycgco444"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(header_of(dir.file("d.y4m")).find("C444 XCOLORRANGE=FULL XFXR_MATRIX=YCgCo"),
            std::string::npos)
      << header_of(dir.file("d.y4m"));
  r = run_fxr({"render", "demo", "-o", dir.file("e.png"), "--video-matrix", "bt601"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--video-matrix applies to a .y4m output"), std::string::npos) << r.err;
  r = run_fxr({"run", "--no-video", "--video-matrix", "bt601", "--out", dir.file("f")}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

bool have_ffmpeg() {
  const TempDir scratch;
  return run_program({"ffmpeg", "-version"}, scratch).exit_code == 0;
}

/// Decode every frame of `video` with ffmpeg's defaults (plus `filter`, if any) into
/// `stem`_001.png ...
void ffmpeg_decode(const std::string& video, const std::string& filter, const std::string& stem,
                   const TempDir& dir) {
  std::vector<std::string> cmd = {"ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-i", video};
  if (!filter.empty()) {
    cmd.insert(cmd.end(), {"-vf", filter});
  }
  cmd.push_back(stem + "_%03d.png");
  const RunResult r = run_program(cmd, dir);
  ASSERT_EQ(r.exit_code, 0) << "ffmpeg on " << video << ": " << r.err;
}

/// "dec_001.png" for frame 0 (ffmpeg counts from 1).
std::string decoded_name(int frame) {
  std::string number = std::to_string(frame + 1);
  number.insert(0, number.size() < 3 ? 3 - number.size() : 0, '0');
  return "dec_" + number + ".png";
}

double psnr_db(const Image& a, const Image& b) {
  double se = 0;
  for (int32_t y = 0; y < a.height; ++y) {
    for (int32_t x = 0; x < a.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double d = static_cast<double>(a.sample(x, y, c)) - b.sample(x, y, c);
        se += d * d;
      }
    }
  }
  const double mse = se / (3.0 * a.width * a.height);
  return mse == 0 ? 99.0 : 10 * std::log10(255.0 * 255.0 / mse);
}

/// PSNR of the ffmpeg decode of frame k against `frame_png(k)`, for every frame.
template <class FrameName>
void expect_decoded_psnr(const std::string& video, const std::string& filter, const TempDir& dir,
                         int frames, FrameName frame_png, double min_db) {
  ffmpeg_decode(video, filter, dir.file("dec"), dir);
  for (int k = 0; k < frames; ++k) {
    const std::string name = decoded_name(k);
    Image want;
    Image got;
    ASSERT_TRUE(host_sim::read_image(frame_png(k), &want).ok()) << frame_png(k);
    ASSERT_TRUE(host_sim::read_image(dir.file(name), &got).ok()) << name;
    ASSERT_EQ(got.width, want.width);
    ASSERT_EQ(got.height, want.height);
    ASSERT_EQ(got.channels, 3);
    ASSERT_EQ(want.channels, 3);
    const double db = psnr_db(want, got);
    EXPECT_GE(db, min_db) << video << " frame " << k << ": ffmpeg's decode is " << db << " dB from "
                          << frame_png(k);
  }
  EXPECT_FALSE(file_exists(dir.file(decoded_name(frames))))
      << "ffmpeg decoded more than " << frames << " frames";
}

TEST(VideoFfmpeg, RunVideoDecodesToThePngFrames) {
  if (!have_ffmpeg()) {
    GTEST_SKIP() << "ffmpeg is not installed (tools/apt-packages.txt lists it)";
  }
  TempDir dir;
  const RunResult r = run_fxr({"run", "--frames", "3", "--out", dir.file("out")}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_decoded_psnr(
      dir.file("out/video.y4m"), "", dir, 3,
      [&dir](int k) { return dir.file("out/frame_00" + std::to_string(k) + ".png"); }, 40.0);
}

TEST(VideoFfmpeg, RenderVideoDecodesToThePngFramesInBothMatrices) {
  if (!have_ffmpeg()) {
    GTEST_SKIP() << "ffmpeg is not installed (tools/apt-packages.txt lists it)";
  }
  TempDir dir;
  RunResult r = run_fxr(
      {"render", "torus-2304", "-o", dir.file("f.png"), "--frames", "2", "--format", "rgb888"},
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto png = [&dir](int k) { return dir.file("f_00" + std::to_string(k) + ".png"); };
  r = run_fxr({"render", "torus-2304", "-o", dir.file("v601.y4m"), "--frames", "2"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_decoded_psnr(dir.file("v601.y4m"), "", dir, 2, png, 40.0);
  // BT.709: Y4M cannot say so, so the decode is told.
  r = run_fxr({"render", "torus-2304", "-o", dir.file("v709.y4m"), "--frames", "2",
               "--video-matrix", "bt709"},
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_decoded_psnr(dir.file("v709.y4m"), "scale=in_color_matrix=bt709", dir, 2, png, 40.0);
}

}  // namespace
}  // namespace fxr::test
