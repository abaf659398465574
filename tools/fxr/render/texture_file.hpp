// A texture read from an image file (PNG or PPM/PGM through host_sim's readers) for
// `fxr raster --texture`: RGB images become RGB888 textures, grey ones Gray8; 16-bit samples
// are rounded to 8 bits. Sides up to fxr::kMaxTextureSide.
#ifndef FXR_TOOLS_TEXTURE_FILE_HPP
#define FXR_TOOLS_TEXTURE_FILE_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/host_sim/result.hpp"
#include "fxr/texture.hpp"

namespace fxr::tools {

/// A texture that owns its texels (the Texture points into `texels`: keep it in place).
struct TextureFile {
  std::vector<uint8_t> texels;
  Texture texture;
  TextureFile() = default;
  TextureFile(const TextureFile&) = delete;
  TextureFile& operator=(const TextureFile&) = delete;
};

/// Read `path` into `out`; errors name the file.
host_sim::Result load_texture_file(const std::string& path, TextureFile* out);

/// A texture's mipmap levels (fxr::MipmappedTexture): level k + 1 is level k halved, each
/// texel the mean of the 2 x 2 texels it covers (2 x 1 or 1 x 2 once a side is 1), per channel,
/// rounded half up. The chain points into `texels` and `levels`: keep it in place.
struct MipmapChain {
  std::vector<std::vector<uint8_t>> texels;
  std::vector<Texture> levels;
  MipmappedTexture chain;
  MipmapChain() = default;
  MipmapChain(const MipmapChain&) = delete;
  MipmapChain& operator=(const MipmapChain&) = delete;
};

/// Every level of `base` (an RGB888 or Gray8 texture) down to 1 x 1. Fails unless both sides
/// are powers of two.
host_sim::Result build_mipmaps(const Texture& base, MipmapChain* out);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_TEXTURE_FILE_HPP
