// Comparison of two renderings: images (RGB888 or grey), coverage masks and D16 depth
// buffers, with error statistics, a diff heat map, thresholds giving pass/fail, and text
// and JSON reports.
//
// Error of a pixel: the largest absolute difference over its channels (LSB). The histogram
// bins are 0, 1, 2, 3, 4-7, 8-15, 16+. PSNR = 10 log10(255^2 / MSE) over every sample;
// identical images have no finite PSNR (reported as "inf" / JSON null).
#ifndef FXR_COMPARE_IMAGE_COMPARE_HPP
#define FXR_COMPARE_IMAGE_COMPARE_HPP

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fxr::compare {

/// A tightly packed image: rows top to bottom, `channels` bytes per pixel.
struct ImageView {
  int32_t width = 0;
  int32_t height = 0;
  int channels = 3;  ///< 1 (grey) or 3 (RGB)
  const uint8_t* data = nullptr;
};

/// An owned RGB888 image (the heat maps).
struct RgbImage {
  int32_t width = 0;
  int32_t height = 0;
  std::vector<uint8_t> rgb;
};

constexpr int kHistogramBins = 7;
/// Bin of an absolute error: 0, 1, 2, 3, 4-7, 8-15, 16+.
int histogram_bin(int64_t error);
/// "0", "1", "2", "3", "4-7", "8-15", "16+".
const char* histogram_label(int bin);

using Histogram = std::array<uint64_t, kHistogramBins>;

struct ChannelStats {
  uint64_t differing = 0;  ///< samples that differ
  int64_t max_abs = 0;
  double mean_abs = 0;    ///< over every sample compared
  Histogram histogram{};  ///< samples by absolute error
};

struct PixelError {
  int32_t x = 0;
  int32_t y = 0;
  int64_t error = 0;  ///< max over channels
  std::array<int, 3> a{0, 0, 0};
  std::array<int, 3> b{0, 0, 0};
};

struct ImageDiff {
  bool valid = false;  ///< false when the sizes or channel counts differ (see `problem`)
  std::string problem;
  int32_t width = 0;
  int32_t height = 0;
  int channels = 0;
  uint64_t pixels = 0;            ///< compared (not ignored)
  uint64_t ignored = 0;           ///< pixels masked out by the caller
  uint64_t differing_pixels = 0;  ///< pixels with any channel different
  int64_t max_abs = 0;            ///< over every channel
  std::array<ChannelStats, 3> channel{};
  Histogram histogram{};  ///< pixels by their error
  double mse = 0;
  double psnr_db = 0;             ///< +infinity when mse == 0
  std::vector<PixelError> worst;  ///< the largest errors, largest first (ties: scan order)
};

struct ImageCompareOptions {
  int worst_count = 10;
  /// Optional: pixels with a nonzero byte here are not compared (size width * height).
  const std::vector<uint8_t>* ignore = nullptr;
};

ImageDiff compare_images(const ImageView& a, const ImageView& b,
                         const ImageCompareOptions& options = {});

/// Heat map of |a - b| (max over channels): black where equal, then a red scale by bin
/// (1: 64, 2: 96, 3: 128, 4-7: 176, 8-15: 224, 16+: 255 red) and yellow (255, 255, 0) from
/// 64 up. Pixels the ignore mask names are dark blue (0, 0, 96).
RgbImage diff_heat_map(const ImageView& a, const ImageView& b,
                       const std::vector<uint8_t>* ignore = nullptr);
/// The heat-map colour of an error (exposed for tests and legends).
std::array<uint8_t, 3> heat_colour(int64_t error);

struct CoverageDiff {
  bool valid = false;
  std::string problem;
  int32_t width = 0;
  int32_t height = 0;
  uint64_t covered_a = 0;
  uint64_t covered_b = 0;
  uint64_t only_a = 0;
  uint64_t only_b = 0;
  uint64_t mismatches() const { return only_a + only_b; }
  std::vector<std::array<int32_t, 2>> first_mismatches;  ///< up to worst_count, scan order
};

/// Masks of width * height bytes, nonzero = covered.
CoverageDiff compare_coverage(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                              int32_t width, int32_t height, int worst_count = 10);
/// Coverage map: black = neither, grey (96) = both, green = only a, magenta = only b.
RgbImage coverage_map(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int32_t width,
                      int32_t height);

struct DepthError {
  int32_t x = 0;
  int32_t y = 0;
  int64_t error = 0;
  uint32_t a = 0;
  uint32_t b = 0;
};

struct DepthDiff {
  bool valid = false;
  std::string problem;
  int32_t width = 0;
  int32_t height = 0;
  uint64_t compared = 0;
  uint64_t ignored = 0;
  uint64_t differing = 0;
  int64_t max_abs = 0;
  double mean_abs = 0;
  Histogram histogram{};
  std::vector<DepthError> worst;
};

/// D16 buffers of width * height values; `ignore` as for images.
DepthDiff compare_depth16(const std::vector<uint16_t>& a, const std::vector<uint16_t>& b,
                          int32_t width, int32_t height, int worst_count = 10,
                          const std::vector<uint8_t>* ignore = nullptr);

/// Pass/fail limits. A negative limit is not checked.
struct Thresholds {
  int64_t max_coverage_mismatches = 0;
  int64_t max_channel_error = 1;  ///< LSB of 8 bits
  int64_t max_depth_error = 1;    ///< LSB of D16
  int64_t max_differing_pixels = -1;
  double min_psnr_db = -1;
  bool bit_exact = false;  ///< any differing sample, depth value or coverage fails
};

struct Verdict {
  bool pass = true;
  std::vector<std::string> failures;  ///< one line per broken limit
  void fail(std::string why) {
    pass = false;
    failures.push_back(std::move(why));
  }
};

/// What one comparison found; absent parts are not judged.
struct Report {
  std::string title;
  bool has_image = false;
  ImageDiff image;
  bool has_coverage = false;
  CoverageDiff coverage;
  bool has_depth = false;
  DepthDiff depth;
};

Verdict evaluate(const Report& report, const Thresholds& thresholds);

std::string to_text(const Report& report, const Verdict* verdict = nullptr);
std::string to_json(const Report& report, const Verdict* verdict = nullptr);

/// Byte-level comparison of two buffers (encoded frames).
struct ByteDiff {
  uint64_t size_a = 0;
  uint64_t size_b = 0;
  uint64_t differing = 0;  ///< over the common length, plus the length difference
  int64_t first_offset = -1;
  bool identical() const { return size_a == size_b && differing == 0; }
};
ByteDiff compare_bytes(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);

}  // namespace fxr::compare

#endif  // FXR_COMPARE_IMAGE_COMPARE_HPP
