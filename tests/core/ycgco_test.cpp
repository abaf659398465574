// YCgCo (ITU-T H.273 MatrixCoefficients 8) and lossless YCgCo-R (16: YCgCo-Re, 17: YCgCo-Ro)
// over all 2^24 RGB888 colours, and the 4:2:0 row-streaming encoder against the H.273
// definition evaluated in double.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "fxr/ycgco.hpp"
#include "fxr/ycgco420.hpp"
#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

/// H.273 Round(x) = Sign(x) * Floor(Abs(x) + 0.5).
double h273_round(double x) { return x < 0 ? -std::floor(-x + 0.5) : std::floor(x + 0.5); }
int clip8(double v) { return static_cast<int>(std::min(255.0, std::max(0.0, v))); }

struct Ycgco8Ref {
  int y, cg, co;
};
/// Full-range 8-bit YCgCo from the H.273 equations (E'Y = 0.25 R + 0.5 G + 0.25 B,
/// E'Cg = -0.25 R + 0.5 G - 0.25 B, E'Co = 0.5 R - 0.5 B, in 8-bit units), in double.
Ycgco8Ref h273_ycgco(int r, int g, int b) {
  const double ey = 0.25 * r + 0.5 * g + 0.25 * b;
  const double ecg = -0.25 * r + 0.5 * g - 0.25 * b;
  const double eco = 0.5 * r - 0.5 * b;
  return Ycgco8Ref{clip8(h273_round(ey)), clip8(h273_round(ecg) + 128),
                   clip8(h273_round(eco) + 128)};
}

/// floor(v / 2) without relying on >> of negative values.
int floor_half(int v) { return static_cast<int>(std::floor(v / 2.0)); }

template <int kExtraBits>
void check_ycgco_r_exhaustively() {
  const int offset = 1 << (8 + kExtraBits - 1);
  const int limit = 1 << (8 + kExtraBits);
  int64_t lossy = 0;
  int64_t formula = 0;
  int first_lossy = -1;
  int first_formula = -1;
  int max_sample[3] = {0, 0, 0};
  int min_sample[3] = {limit, limit, limit};
  for (int rgb = 0; rgb < (1 << 24); ++rgb) {
    const int r = rgb >> 16;
    const int g = (rgb >> 8) & 255;
    const int b = rgb & 255;
    const fxr::YcgcoR s = fxr::rgb_to_ycgco_r<kExtraBits>(
        static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b));
    // The lifting transform written out: Co = R - B, t = B + floor(Co / 2), Cg = G - t,
    // Y = t + floor(Cg / 2); chroma carries the offset 2^(bit depth - 1).
    const int co = r - b;
    const int t = b + floor_half(co);
    const int cg = g - t;
    const int y = t + floor_half(cg);
    if (s.y != y || s.cg != cg + offset || s.co != co + offset) {
      first_formula = formula == 0 ? rgb : first_formula;
      ++formula;
    }
    const int samples[3] = {s.y, s.cg, s.co};
    for (int k = 0; k < 3; ++k) {
      max_sample[k] = std::max(max_sample[k], samples[k]);
      min_sample[k] = std::min(min_sample[k], samples[k]);
    }
    const fxr::Rgb8 back = fxr::ycgco_r_to_rgb<kExtraBits>(s);
    if (back.r != r || back.g != g || back.b != b) {
      first_lossy = lossy == 0 ? rgb : first_lossy;
      ++lossy;
    }
  }
  EXPECT_EQ(lossy, 0) << "YCgCo-R(+" << kExtraBits << ") does not round-trip for " << lossy
                      << " colours, first 0x" << std::hex << first_lossy;
  EXPECT_EQ(formula, 0) << "YCgCo-R(+" << kExtraBits << ") differs from the lifting equations for "
                        << formula << " colours, first 0x" << std::hex << first_formula;
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(min_sample[k], 0) << "plane " << k;
    EXPECT_LT(max_sample[k], limit) << "plane " << k << " of YCgCo-R(+" << kExtraBits
                                    << ") must fit " << 8 + kExtraBits << " bits";
  }
  // The ranges the lifting gives for 8-bit RGB: Y 0..255, Cg and Co offset +-255.
  EXPECT_EQ(max_sample[0], 255);
  EXPECT_EQ(min_sample[1], offset - 255);
  EXPECT_EQ(max_sample[1], offset + 255);
  EXPECT_EQ(min_sample[2], offset - 255);
  EXPECT_EQ(max_sample[2], offset + 255);
}

TEST(YcgcoR, ReIsLosslessOverAllRgb888ColoursAndFitsTenBits) { check_ycgco_r_exhaustively<2>(); }

TEST(YcgcoR, RoIsLosslessOverAllRgb888ColoursAndFitsNineBits) { check_ycgco_r_exhaustively<1>(); }

TEST(Ycgco8, MatchesTheH273EquationsForAllRgb888Colours) {
  int64_t mismatches = 0;
  int first = -1;
  std::ostringstream detail;
  int max_inverse_error = 0;
  int worst_inverse = -1;
  for (int rgb = 0; rgb < (1 << 24); ++rgb) {
    const int r = rgb >> 16;
    const int g = (rgb >> 8) & 255;
    const int b = rgb & 255;
    const fxr::Ycgco8 s = fxr::rgb_to_ycgco(static_cast<uint8_t>(r), static_cast<uint8_t>(g),
                                            static_cast<uint8_t>(b));
    const Ycgco8Ref ref = h273_ycgco(r, g, b);
    if (s.y != ref.y || s.cg != ref.cg || s.co != ref.co) {
      if (mismatches == 0) {
        first = rgb;
        detail << "got " << int{s.y} << "," << int{s.cg} << "," << int{s.co} << " expected "
               << ref.y << "," << ref.cg << "," << ref.co;
      }
      ++mismatches;
    }
    // The viewing inverse loses at most one level per channel.
    const fxr::Rgb8 back = fxr::ycgco_to_rgb(s);
    const int err = std::max({std::abs(back.r - r), std::abs(back.g - g), std::abs(back.b - b)});
    if (err > max_inverse_error) {
      max_inverse_error = err;
      worst_inverse = rgb;
    }
  }
  EXPECT_EQ(mismatches, 0) << mismatches << " colours differ from H.273, first 0x" << std::hex
                           << first << ": " << detail.str();
  EXPECT_LE(max_inverse_error, 1) << "ycgco_to_rgb error " << max_inverse_error << " at 0x"
                                  << std::hex << worst_inverse;
}

TEST(Ycgco8, KnownSamples) {
  const fxr::Ycgco8 red = fxr::rgb_to_ycgco(255, 0, 0);
  EXPECT_EQ((std::vector<int>{red.y, red.cg, red.co}), (std::vector<int>{64, 64, 255}));
  const fxr::Ycgco8 grey = fxr::rgb_to_ycgco(77, 77, 77);
  EXPECT_EQ((std::vector<int>{grey.y, grey.cg, grey.co}), (std::vector<int>{77, 128, 128}));
  const fxr::Ycgco8 tie = fxr::rgb_to_ycgco(0, 0, 1);  // Co = Round(-0.5) = -1
  EXPECT_EQ(tie.co, 127);
  EXPECT_EQ(fxr::ycgco_luma(1, 1, 0), 1);  // 0.75 -> 1
  EXPECT_EQ(fxr::ycgco_luma(1, 0, 0), 0);  // 0.25 -> 0
}

// ---------------------------------------------------------------------------------------------
// 4:2:0

struct Planes420 {
  Planes420(int32_t w, int32_t h, uint32_t y_pad, uint32_t c_pad)
      : width(w),
        height(h),
        y_stride(static_cast<uint32_t>(w) + y_pad),
        c_stride(static_cast<uint32_t>((w + 1) / 2) + c_pad),
        y(y_stride * static_cast<uint32_t>(h), 0xEE),
        cg(c_stride * static_cast<uint32_t>((h + 1) / 2), 0xEE),
        co(cg.size(), 0xEE) {}
  fxr::Ycgco420Planes planes() {
    return fxr::Ycgco420Planes{y.data(), cg.data(), co.data(), y_stride, c_stride};
  }
  int32_t width;
  int32_t height;
  uint32_t y_stride;
  uint32_t c_stride;
  std::vector<uint8_t> y;
  std::vector<uint8_t> cg;
  std::vector<uint8_t> co;
};

/// Chroma of the 2x2 block (cx, cy) from the definition: the mean of E'Cg (E'Co) over the
/// block's pixels (1, 2 or 4 at odd edges; exact in double), then Round, +128, Clip.
void reference_chroma(const std::vector<uint8_t>& rgb, int32_t w, int32_t h, int32_t cx, int32_t cy,
                      int* cg, int* co) {
  double sum_cg = 0;
  double sum_co = 0;
  int n = 0;
  for (int32_t y = 2 * cy; y < std::min(h, 2 * cy + 2); ++y) {
    for (int32_t x = 2 * cx; x < std::min(w, 2 * cx + 2); ++x) {
      const uint8_t* p = &rgb[static_cast<size_t>(3 * (y * w + x))];
      sum_cg += -0.25 * p[0] + 0.5 * p[1] - 0.25 * p[2];
      sum_co += 0.5 * p[0] - 0.5 * p[2];
      ++n;
    }
  }
  *cg = clip8(h273_round(sum_cg / n) + 128);
  *co = clip8(h273_round(sum_co / n) + 128);
}

std::vector<uint8_t> random_image(Rng& rng, int32_t w, int32_t h) {
  std::vector<uint8_t> rgb(static_cast<size_t>(3 * w * h));
  const bool extremes = rng.coin();  // saturated colours reach the chroma clip
  for (uint8_t& v : rgb) {
    v = static_cast<uint8_t>(extremes ? (rng.coin() ? 255 : rng.uniform(0, 3))
                                      : rng.uniform(0, 255));
  }
  return rgb;
}

TEST(Ycgco420, EncoderMatchesTheBlockMeanDefinitionAtEverySize) {
  Rng rng(81);
  const int32_t sizes[][2] = {{1, 1}, {2, 2}, {1, 5}, {5, 1}, {7, 5}, {8, 6}, {33, 17}, {64, 3}};
  for (const auto& size : sizes) {
    for (int trial = 0; trial < 20; ++trial) {
      const int32_t w = size[0];
      const int32_t h = size[1];
      const std::vector<uint8_t> rgb = random_image(rng, w, h);
      Planes420 out(w, h, 3, 2);
      std::vector<uint8_t> pending(static_cast<size_t>(3 * w));
      fxr::Ycgco420Encoder enc(out.planes(), w, h, pending.data());
      for (int32_t y = 0; y < h; ++y) {
        ASSERT_TRUE(enc.push_row(y, &rgb[static_cast<size_t>(3 * w * y)])) << "row " << y;
      }
      EXPECT_FALSE(enc.push_row(h, rgb.data())) << "a row past the frame is refused";
      int64_t bad = 0;
      std::ostringstream first;
      for (int32_t y = 0; y < h; ++y) {
        for (int32_t x = 0; x < w; ++x) {
          const uint8_t* p = &rgb[static_cast<size_t>(3 * (y * w + x))];
          const int expected = static_cast<int>(h273_round(0.25 * p[0] + 0.5 * p[1] + 0.25 * p[2]));
          const int got = out.y[y * out.y_stride + static_cast<uint32_t>(x)];
          if (got != expected && bad++ == 0) {
            first << "Y at (" << x << "," << y << "): got " << got << " expected " << expected;
          }
        }
        for (uint32_t x = static_cast<uint32_t>(w); x < out.y_stride; ++x) {
          ASSERT_EQ(out.y[y * out.y_stride + x], 0xEE) << "Y stride padding written";
        }
      }
      for (int32_t cy = 0; cy < (h + 1) / 2; ++cy) {
        for (int32_t cx = 0; cx < (w + 1) / 2; ++cx) {
          int cg = 0;
          int co = 0;
          reference_chroma(rgb, w, h, cx, cy, &cg, &co);
          const uint32_t i = static_cast<uint32_t>(cy) * out.c_stride + static_cast<uint32_t>(cx);
          if ((out.cg[i] != cg || out.co[i] != co) && bad++ == 0) {
            first << "chroma block (" << cx << "," << cy << "): got Cg " << int{out.cg[i]} << " Co "
                  << int{out.co[i]} << " expected " << cg << ", " << co;
          }
        }
        for (uint32_t x = static_cast<uint32_t>((w + 1) / 2); x < out.c_stride; ++x) {
          ASSERT_EQ(out.cg[cy * out.c_stride + x], 0xEE) << "chroma stride padding written";
        }
      }
      ASSERT_EQ(bad, 0) << w << "x" << h << " trial " << trial << ": " << bad
                        << " wrong samples; first " << first.str();
    }
  }
}

TEST(Ycgco420, EncoderRefusesRowsOutOfOrder) {
  const int32_t w = 4;
  const int32_t h = 4;
  Planes420 out(w, h, 0, 0);
  std::vector<uint8_t> pending(3 * w);
  std::vector<uint8_t> row(3 * w, 100);
  fxr::Ycgco420Encoder enc(out.planes(), w, h, pending.data());
  EXPECT_FALSE(enc.push_row(1, row.data())) << "must start at row 0";
  EXPECT_TRUE(enc.push_row(0, row.data()));
  EXPECT_FALSE(enc.push_row(0, row.data())) << "row 0 twice";
  EXPECT_FALSE(enc.push_row(2, row.data())) << "skipping row 1";
  EXPECT_TRUE(enc.push_row(1, row.data()));
  EXPECT_FALSE(enc.push_row(-1, row.data()));
}

}  // namespace
}  // namespace fxr_test
