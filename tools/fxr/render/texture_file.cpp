#include "render/texture_file.hpp"

#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/image_file.hpp"

namespace fxr::tools {

host_sim::Result load_texture_file(const std::string& path, TextureFile* out) {
  host_sim::Image image;
  host_sim::Result s = host_sim::read_image(path, &image);
  if (!s.ok()) {
    return s;
  }
  const auto max_side = static_cast<int32_t>(kMaxTextureSide);
  if (image.width > max_side || image.height > max_side) {
    return host_sim::Result::error(host_sim::echo_path(path) + ": a texture is at most " +
                                   std::to_string(max_side) + "x" + std::to_string(max_side) +
                                   " texels, this image is " + std::to_string(image.width) + "x" +
                                   std::to_string(image.height));
  }
  const auto channels = static_cast<uint32_t>(image.channels);
  const auto width = static_cast<uint32_t>(image.width);
  out->texels.assign(static_cast<size_t>(width) * channels * static_cast<uint32_t>(image.height),
                     0);
  size_t k = 0;
  for (int32_t y = 0; y < image.height; ++y) {
    for (int32_t x = 0; x < image.width; ++x) {
      for (int c = 0; c < image.channels; ++c) {
        const uint32_t v = image.sample(x, y, c);
        // 16-bit samples to 8 bits, nearest: round(v * 255 / 65535).
        out->texels[k++] =
            static_cast<uint8_t>(image.bit_depth == 16 ? (v * 255u + 32767u) / 65535u : v);
      }
    }
  }
  out->texture = Texture{out->texels.data(),
                         nullptr,
                         width * channels,
                         static_cast<uint16_t>(image.width),
                         static_cast<uint16_t>(image.height),
                         channels == 1 ? TexelFormat::kGray8 : TexelFormat::kRgb888};
  return host_sim::Result();
}

}  // namespace fxr::tools
