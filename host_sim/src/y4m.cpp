#include "fxr/host_sim/y4m.hpp"

#include "fxr/host_sim/atomic_file.hpp"

namespace fxr::host_sim {

Y4mVideo::Y4mVideo(int32_t width, int32_t height, Y4mChroma chroma, int32_t fps)
    : width_(width), height_(height), chroma_(chroma) {
  const std::string header = "YUV4MPEG2 W" + std::to_string(width) + " H" + std::to_string(height) +
                             " F" + std::to_string(fps) + ":1 Ip A1:1 " +
                             (chroma == Y4mChroma::k420 ? "C420jpeg XYSCSS=420JPEG" : "C444") +
                             " XCOLORRANGE=FULL XFXR_MATRIX=YCgCo\n";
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

Y4mStream::Y4mStream(int32_t width, int32_t height, Y4mChroma chroma, int32_t fps)
    : layout_(width, height, chroma, fps) {}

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
