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

host_sim::Result build_mipmaps(const Texture& base, MipmapChain* out) {
  const uint32_t w0 = base.width;
  const uint32_t h0 = base.height;
  if ((w0 & (w0 - 1)) != 0 || (h0 & (h0 - 1)) != 0) {
    return host_sim::Result::error("mipmaps need a texture whose sides are powers of two, not " +
                                   std::to_string(w0) + "x" + std::to_string(h0));
  }
  const uint32_t channels = base.format == TexelFormat::kGray8 ? 1 : 3;
  out->texels.clear();
  out->texels.emplace_back(base.texels, base.texels + static_cast<size_t>(base.row_bytes) * h0);
  uint32_t w = w0;
  uint32_t h = h0;
  while (w > 1 || h > 1) {
    const uint32_t nw = w > 1 ? w / 2 : 1;
    const uint32_t nh = h > 1 ? h / 2 : 1;
    const std::vector<uint8_t>& src = out->texels.back();
    const size_t src_row = static_cast<size_t>(w) * channels;
    std::vector<uint8_t> dst(static_cast<size_t>(nw) * nh * channels);
    const uint32_t fx = w > 1 ? 2 : 1;
    const uint32_t fy = h > 1 ? 2 : 1;
    for (uint32_t j = 0; j < nh; ++j) {
      for (uint32_t i = 0; i < nw; ++i) {
        for (uint32_t c = 0; c < channels; ++c) {
          uint32_t sum = 0;
          for (uint32_t dy = 0; dy < fy; ++dy) {
            for (uint32_t dx = 0; dx < fx; ++dx) {
              sum += src[(j * fy + dy) * src_row + (i * fx + dx) * channels + c];
            }
          }
          const uint32_t n = fx * fy;
          dst[(static_cast<size_t>(j) * nw + i) * channels + c] =
              static_cast<uint8_t>((2 * sum + n) / (2 * n));  // half up
        }
      }
    }
    out->texels.push_back(std::move(dst));
    w = nw;
    h = nh;
  }
  out->levels.clear();
  for (size_t k = 0; k < out->texels.size(); ++k) {
    const uint32_t wk = w0 >> k == 0 ? 1 : w0 >> k;
    const uint32_t hk = h0 >> k == 0 ? 1 : h0 >> k;
    out->levels.push_back(Texture{out->texels[k].data(), nullptr, wk * channels,
                                  static_cast<uint16_t>(wk), static_cast<uint16_t>(hk),
                                  base.format});
  }
  out->chain = MipmappedTexture{out->levels.data(), static_cast<uint32_t>(out->levels.size())};
  return host_sim::Result();
}

}  // namespace fxr::tools
