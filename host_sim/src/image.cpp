#include "fxr/host_sim/image.hpp"

namespace fxr::host_sim {

Image Image::make(int32_t width, int32_t height, int channels, int bit_depth) {
  Image image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.bit_depth = bit_depth;
  image.data.assign(image.row_bytes() * static_cast<std::size_t>(height), 0);
  return image;
}

bool Image::valid() const {
  const bool sizes = width >= 1 && height >= 1 && width <= kMaxImageSide && height <= kMaxImageSide;
  const bool layout = (channels == 1 || channels == 3) && (bit_depth == 8 || bit_depth == 16);
  return sizes && layout && data.size() == row_bytes() * static_cast<std::size_t>(height);
}

std::size_t Image::row_bytes() const {
  return static_cast<std::size_t>(width) * static_cast<std::size_t>(channels) * bytes_per_sample();
}

std::size_t Image::sample_offset(int32_t x, int32_t y, int channel) const {
  return static_cast<std::size_t>(y) * row_bytes() +
         (static_cast<std::size_t>(x) * static_cast<std::size_t>(channels) +
          static_cast<std::size_t>(channel)) *
             bytes_per_sample();
}

uint32_t Image::sample(int32_t x, int32_t y, int channel) const {
  const std::size_t i = sample_offset(x, y, channel);
  return bit_depth == 16 ? (uint32_t{data[i]} << 8) | data[i + 1] : data[i];
}

void Image::set_sample(int32_t x, int32_t y, int channel, uint32_t value) {
  const std::size_t i = sample_offset(x, y, channel);
  if (bit_depth == 16) {
    data[i] = static_cast<uint8_t>(value >> 8);
    data[i + 1] = static_cast<uint8_t>(value);
  } else {
    data[i] = static_cast<uint8_t>(value);
  }
}

}  // namespace fxr::host_sim
