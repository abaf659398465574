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

}  // namespace fxr::tools

#endif  // FXR_TOOLS_TEXTURE_FILE_HPP
