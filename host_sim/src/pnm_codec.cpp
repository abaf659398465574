#include "fxr/host_sim/pnm_codec.hpp"

#include <utility>

namespace fxr::host_sim {
namespace {

/// Reads the ASCII header fields of a Netpbm file.
class HeaderReader {
 public:
  HeaderReader(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  /// Skip whitespace and '#' comments (which run to the end of the line).
  void skip_space() {
    while (pos_ < size_) {
      if (data_[pos_] == '#') {
        while (pos_ < size_ && data_[pos_] != '\n' && data_[pos_] != '\r') {
          ++pos_;
        }
      } else if (is_space(data_[pos_])) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  /// A decimal field in [1, limit]; false when absent, malformed or out of range.
  bool read_number(uint32_t limit, uint32_t* value) {
    skip_space();
    uint64_t v = 0;
    const std::size_t start = pos_;
    while (pos_ < size_ && data_[pos_] >= '0' && data_[pos_] <= '9' && v <= limit) {
      v = v * 10 + (data_[pos_] - '0');
      ++pos_;
    }
    if (pos_ == start || v == 0 || v > limit || (pos_ < size_ && !is_space(data_[pos_]))) {
      return false;
    }
    *value = static_cast<uint32_t>(v);
    return true;
  }

  /// Exactly one whitespace byte separates maxval from the pixel data.
  bool end_header() {
    if (pos_ >= size_ || !is_space(data_[pos_])) {
      return false;
    }
    ++pos_;
    return true;
  }

  std::size_t position() const { return pos_; }

 private:
  static bool is_space(uint8_t c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }

  const uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 2;  // after the magic number
};

}  // namespace

Result encode_pnm(const Image& image, std::vector<uint8_t>* out) {
  if (!image.valid()) {
    return Result::error("invalid image (size, channels or bit depth)");
  }
  const std::string header = std::string(image.channels == 1 ? "P5" : "P6") + "\n" +
                             std::to_string(image.width) + " " + std::to_string(image.height) +
                             "\n" + (image.bit_depth == 16 ? "65535" : "255") + "\n";
  out->assign(header.begin(), header.end());
  out->insert(out->end(), image.data.begin(), image.data.end());
  return Result();
}

Result decode_pnm(const uint8_t* data, std::size_t size, const std::string& name, Image* out) {
  if (size < 2 || data[0] != 'P' || (data[1] != '5' && data[1] != '6')) {
    return Result::error(name + ": not a binary PGM/PPM file (expected P5 or P6)");
  }
  HeaderReader header(data, size);
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t maxval = 0;
  const auto side = static_cast<uint32_t>(kMaxImageSide);
  if (!header.read_number(side, &width) || !header.read_number(side, &height)) {
    return Result::error(name + ": bad width or height (1.." + std::to_string(side) + ")");
  }
  if (!header.read_number(65535, &maxval) || !header.end_header()) {
    return Result::error(name + ": bad maxval");
  }
  if (maxval != 255 && maxval != 65535) {
    return Result::error(name + ": unsupported maxval " + std::to_string(maxval) +
                         " (only 255 and 65535)");
  }
  const int channels = data[1] == '5' ? 1 : 3;
  const int bit_depth = maxval == 255 ? 8 : 16;
  // The bytes the header claims, checked against the file before anything is allocated.
  const std::size_t need = std::size_t{width} * height * static_cast<std::size_t>(channels) *
                           static_cast<std::size_t>(bit_depth / 8);
  if (size - header.position() < need) {
    return Result::error(name + ": truncated pixel data (" +
                         std::to_string(size - header.position()) + " of " + std::to_string(need) +
                         " bytes)");
  }
  Image image =
      Image::make(static_cast<int32_t>(width), static_cast<int32_t>(height), channels, bit_depth);
  const uint8_t* pixels = data + header.position();
  image.data.assign(pixels, pixels + need);
  *out = std::move(image);
  return Result();
}

}  // namespace fxr::host_sim
