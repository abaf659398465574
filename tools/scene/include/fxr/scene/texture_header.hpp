// A texture as a C++17 header for firmware: its texels (and palette) as constexpr bytes in one
// of the core's texel formats (fxr/texture.hpp), so a board samples it from flash.
//
// For a texture called `checker` the header defines (in the options' namespace if given):
//   alignas(4) inline constexpr uint8_t checker_texels[...];   // rows top to bottom
//   inline constexpr uint8_t checker_palette[...];             // palette formats only, RGBA
//   inline constexpr fxr::Texture checker_texture;
// Encoding from 8-bit RGB: an n-bit channel is q_n(c) = floor((c (2^n - 1) + 127) / 255) (the
// rounding of the pixel formats), alpha is opaque (255, or the top bit / nibble set), Gray8 of
// an RGB image is the Y of the pixel formats, (R + 2G + B + 2) >> 2, and the palette formats
// quantise to 256 or 16 colours (palette_quantizer.hpp). The text is deterministic, includes
// only <stdint.h> and "fxr/texture.hpp", and compiles freestanding.
#ifndef FXR_SCENE_TEXTURE_HEADER_HPP
#define FXR_SCENE_TEXTURE_HEADER_HPP

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "fxr/scene/mesh_header.hpp"
#include "fxr/texture.hpp"

namespace fxr::scene {

/// 8-bit samples of an image, rows top to bottom: 1 (grey) or 3 (RGB) channels.
struct TextureSource {
  int32_t width = 0;
  int32_t height = 0;
  int channels = 3;
  std::vector<uint8_t> samples;
};

/// A texture's bytes in a texel format, as fxr::Texture reads them.
struct EncodedTexture {
  TexelFormat format = TexelFormat::kRgb565;
  uint16_t width = 0;
  uint16_t height = 0;
  uint32_t row_bytes = 0;
  std::vector<uint8_t> texels;
  std::vector<uint8_t> palette;  ///< palette_entries(format) RGBA entries, or empty

  /// The texture over these bytes (valid while this object lives, unmoved).
  Texture view() const {
    return Texture{texels.data(), palette.empty() ? nullptr : palette.data(),
                   row_bytes,     width,
                   height,        format};
  }
};

/// The texel formats by their command-line names (rgb565, argb1555, argb4444, rgb888,
/// rgba8888, gray8, index8, index4).
bool parse_texel_format(const std::string& name, TexelFormat* out);
const char* texel_format_name(TexelFormat format);

/// Encode `source` (sides 1..kMaxTextureSide). False with `error` on a bad size.
bool encode_texture(const TextureSource& source, TexelFormat format, EncodedTexture* out,
                    std::string* error);

/// Write the header; the options' namespace and description as for meshes (subpixel_bits is
/// not used). False with `error` for an invalid name or namespace.
bool write_texture_header(const EncodedTexture& texture, const std::string& name, std::ostream& out,
                          std::string* error, const MeshHeaderOptions& options = {});

}  // namespace fxr::scene

#endif  // FXR_SCENE_TEXTURE_HEADER_HPP
