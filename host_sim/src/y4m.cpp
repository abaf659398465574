#include "fxr/host_sim/y4m.hpp"

#include <algorithm>

#include "fxr/host_sim/atomic_file.hpp"

namespace fxr::host_sim {
namespace {

/// One matrix's rows at 2^16: luma (sums to round(2^16 219/255)), then Cb and Cr, each summing
/// to 0 so a grey gives 128 exactly. From K_R, K_B (BT.601: 0.299, 0.114; BT.709: 0.2126,
/// 0.0722): luma K * 219/255, the chroma's own colour 112/255, the other two
/// -K/(2 (1 - K_own)) * 224/255 rounded (the green one takes what makes the row sum 0).
struct YcbcrRows {
  int32_t y[3];
  int32_t cb[3];
  int32_t cr[3];
};

constexpr YcbcrRows kBt601Rows{
    {16829, 33039, 6416}, {-9714, -19070, 28784}, {28784, -24103, -4681}};
constexpr YcbcrRows kBt709Rows{
    {11966, 40254, 4064}, {-6596, -22188, 28784}, {28784, -26145, -2639}};

constexpr int64_t kOne = 1 << 16;

int32_t rgb_sample(const Image& img, int32_t x, int32_t y, int c) {
  const uint32_t v = img.sample(x, y, img.channels == 3 ? c : 0);
  return static_cast<int32_t>(img.bit_depth == 16 ? v >> 8 : v);
}

/// 128 + round(sum / (n 2^16)), half up, clamped to the limited chroma range.
uint8_t chroma_of(int64_t sum, int64_t n) {
  const int64_t biased = sum + n * (128 * kOne) + n * kOne / 2;  // >= 0: |sum| <= n 112/255 2^24
  return static_cast<uint8_t>(std::clamp<int64_t>(biased / (n * kOne), 16, 240));
}

}  // namespace

bool parse_video_matrix(const std::string& text, VideoMatrix* matrix) {
  if (text == "bt601") {
    *matrix = VideoMatrix::kBt601;
  } else if (text == "bt709") {
    *matrix = VideoMatrix::kBt709;
  } else if (text == "ycgco") {
    *matrix = VideoMatrix::kYcgco;
  } else {
    return false;
  }
  return true;
}

const char* video_matrix_name(VideoMatrix matrix) {
  switch (matrix) {
    case VideoMatrix::kBt601:
      return "bt601";
    case VideoMatrix::kBt709:
      return "bt709";
    case VideoMatrix::kYcgco:
      return "ycgco";
  }
  return "?";
}

std::vector<uint8_t> ycbcr420_planes(const Image& rgb, VideoMatrix matrix) {
  const YcbcrRows& m = matrix == VideoMatrix::kBt709 ? kBt709Rows : kBt601Rows;
  const int32_t w = rgb.width;
  const int32_t h = rgb.height;
  const int32_t cw = (w + 1) / 2;
  const int32_t ch = (h + 1) / 2;
  const auto luma_size = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const auto chroma_size = static_cast<std::size_t>(cw) * static_cast<std::size_t>(ch);
  std::vector<uint8_t> planes(luma_size + 2 * chroma_size);
  uint8_t* yp = planes.data();
  uint8_t* cbp = yp + luma_size;
  uint8_t* crp = cbp + chroma_size;
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      int64_t sum = kOne / 2;
      for (int c = 0; c < 3; ++c) {
        sum += static_cast<int64_t>(m.y[c]) * rgb_sample(rgb, x, y, c);
      }
      yp[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] =
          static_cast<uint8_t>(16 + sum / kOne);
    }
  }
  for (int32_t by = 0; by < ch; ++by) {
    for (int32_t bx = 0; bx < cw; ++bx) {
      int64_t cb = 0;
      int64_t cr = 0;
      int64_t n = 0;
      for (int32_t y = 2 * by; y < std::min(h, 2 * by + 2); ++y) {
        for (int32_t x = 2 * bx; x < std::min(w, 2 * bx + 2); ++x) {
          for (int c = 0; c < 3; ++c) {
            const int32_t v = rgb_sample(rgb, x, y, c);
            cb += static_cast<int64_t>(m.cb[c]) * v;
            cr += static_cast<int64_t>(m.cr[c]) * v;
          }
          ++n;
        }
      }
      const std::size_t i = static_cast<std::size_t>(by) * static_cast<std::size_t>(cw) +
                            static_cast<std::size_t>(bx);
      cbp[i] = chroma_of(cb, n);
      crp[i] = chroma_of(cr, n);
    }
  }
  return planes;
}

Y4mVideo::Y4mVideo(int32_t width, int32_t height, Y4mChroma chroma, int32_t fps, VideoMatrix matrix)
    : width_(width), height_(height), chroma_(chroma) {
  const std::string colour = matrix == VideoMatrix::kYcgco
                                 ? " XCOLORRANGE=FULL XFXR_MATRIX=YCgCo"
                                 : std::string(" XCOLORRANGE=LIMITED XFXR_MATRIX=") +
                                       (matrix == VideoMatrix::kBt709 ? "BT709" : "BT601");
  const std::string header = "YUV4MPEG2 W" + std::to_string(width) + " H" + std::to_string(height) +
                             " F" + std::to_string(fps) + ":1 Ip A1:1 " +
                             (chroma == Y4mChroma::k420 ? "C420jpeg XYSCSS=420JPEG" : "C444") +
                             colour + "\n";
  bytes_.assign(header.begin(), header.end());
  header_bytes_ = bytes_.size();
}

std::vector<uint8_t> Y4mVideo::header() const {
  return std::vector<uint8_t>(bytes_.begin(),
                              bytes_.begin() + static_cast<std::ptrdiff_t>(header_bytes_));
}

std::size_t Y4mVideo::frame_bytes() const {
  const auto w = static_cast<std::size_t>(width_);
  const auto h = static_cast<std::size_t>(height_);
  const std::size_t chroma = chroma_ == Y4mChroma::k444 ? w * h : ((w + 1) / 2) * ((h + 1) / 2);
  return w * h + 2 * chroma;
}

Result Y4mVideo::add_frame(const std::vector<uint8_t>& planes) {
  if (planes.size() != frame_bytes()) {
    return Result::error("y4m: frame of " + std::to_string(planes.size()) + " bytes, expected " +
                         std::to_string(frame_bytes()));
  }
  static constexpr char kFrame[] = "FRAME\n";
  bytes_.insert(bytes_.end(), kFrame, kFrame + sizeof(kFrame) - 1);
  bytes_.insert(bytes_.end(), planes.begin(), planes.end());
  ++frames_;
  return Result();
}

Result Y4mVideo::write(const std::string& path) const { return write_file_atomic(path, bytes_); }

Y4mStream::Y4mStream(int32_t width, int32_t height, Y4mChroma chroma, int32_t fps,
                     VideoMatrix matrix)
    : layout_(width, height, chroma, fps, matrix) {}

Result Y4mStream::open(const std::string& path) {
  frames_ = 0;
  Result s = file_.open(path);
  if (s.ok()) {
    const std::vector<uint8_t> header = layout_.header();
    s = file_.write(header.data(), header.size());
  }
  return s;
}

Result Y4mStream::add_frame(const std::vector<uint8_t>& planes) {
  if (planes.size() != frame_bytes()) {
    return Result::error("y4m: frame of " + std::to_string(planes.size()) + " bytes, expected " +
                         std::to_string(frame_bytes()));
  }
  static constexpr char kFrame[] = "FRAME\n";
  Result s = file_.write(reinterpret_cast<const uint8_t*>(kFrame), sizeof(kFrame) - 1);
  if (s.ok()) {
    s = file_.write(planes.data(), planes.size());
  }
  frames_ += s.ok() ? 1 : 0;
  return s;
}

}  // namespace fxr::host_sim
