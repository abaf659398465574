#include "fxr/scene/texture_header.hpp"

#include <iomanip>
#include <locale>
#include <sstream>

#include "fxr/scene/palette_quantizer.hpp"

namespace fxr::scene {
namespace {

struct FormatName {
  TexelFormat format;
  const char* name;
  const char* enumerator;
};
constexpr FormatName kFormats[] = {
    {TexelFormat::kRgb565, "rgb565", "kRgb565"},
    {TexelFormat::kArgb1555, "argb1555", "kArgb1555"},
    {TexelFormat::kArgb4444, "argb4444", "kArgb4444"},
    {TexelFormat::kRgb888, "rgb888", "kRgb888"},
    {TexelFormat::kRgba8888, "rgba8888", "kRgba8888"},
    {TexelFormat::kGray8, "gray8", "kGray8"},
    {TexelFormat::kIndex8, "index8", "kIndex8"},
    {TexelFormat::kIndex4, "index4", "kIndex4"},
};

const FormatName& entry(TexelFormat format) {
  for (const FormatName& f : kFormats) {
    if (f.format == format) {
      return f;
    }
  }
  return kFormats[0];
}

/// q_n(c) = floor((c (2^n - 1) + 127) / 255): the pixel formats' rounding.
uint32_t quantize(uint32_t c, int bits) { return (c * ((1u << bits) - 1) + 127) / 255; }

void put16(std::vector<uint8_t>& out, size_t at, uint32_t v) {
  out[at] = static_cast<uint8_t>(v);
  out[at + 1] = static_cast<uint8_t>(v >> 8);
}

}  // namespace

bool parse_texel_format(const std::string& name, TexelFormat* out) {
  for (const FormatName& f : kFormats) {
    if (name == f.name) {
      *out = f.format;
      return true;
    }
  }
  return false;
}

const char* texel_format_name(TexelFormat format) { return entry(format).name; }

bool encode_texture(const TextureSource& source, TexelFormat format, EncodedTexture* out,
                    std::string* error) {
  const auto max_side = static_cast<int32_t>(kMaxTextureSide);
  if (source.width < 1 || source.height < 1 || source.width > max_side ||
      source.height > max_side) {
    *error = "a texture is 1..1024 texels a side, this image is " + std::to_string(source.width) +
             "x" + std::to_string(source.height);
    return false;
  }
  if ((source.channels != 1 && source.channels != 3) ||
      source.samples.size() != static_cast<size_t>(source.width) *
                                   static_cast<size_t>(source.height) *
                                   static_cast<size_t>(source.channels)) {
    *error = "texture samples must be 1 or 3 channels of 8 bits";
    return false;
  }
  const auto width = static_cast<uint32_t>(source.width);
  const auto height = static_cast<uint32_t>(source.height);
  std::vector<Rgb> rgb(static_cast<size_t>(width) * height);
  std::vector<uint8_t> grey(rgb.size());
  for (size_t i = 0; i < rgb.size(); ++i) {
    if (source.channels == 1) {
      const uint8_t g = source.samples[i];
      rgb[i] = {g, g, g};
      grey[i] = g;
    } else {
      const uint8_t* p = &source.samples[3 * i];
      rgb[i] = {p[0], p[1], p[2]};
      grey[i] = static_cast<uint8_t>((p[0] + 2u * p[1] + p[2] + 2u) >> 2);  // the Y of Gray8
    }
  }
  EncodedTexture t;
  t.format = format;
  t.width = static_cast<uint16_t>(width);
  t.height = static_cast<uint16_t>(height);
  t.row_bytes = (width * texel_bits(format) + 7) / 8;
  t.texels.assign(static_cast<size_t>(t.row_bytes) * height, 0);
  Palette palette;
  if (palette_entries(format) != 0) {
    palette = quantize_palette(rgb, palette_entries(format));
    t.palette.assign(4 * static_cast<size_t>(palette_entries(format)), 0);
    for (size_t e = 0; e < palette.entries.size(); ++e) {
      for (size_t c = 0; c < 3; ++c) {
        t.palette[4 * e + c] = palette.entries[e][c];
      }
      t.palette[4 * e + 3] = 255;
    }
  }
  for (uint32_t j = 0; j < height; ++j) {
    for (uint32_t i = 0; i < width; ++i) {
      const size_t k = static_cast<size_t>(j) * width + i;
      const size_t row = static_cast<size_t>(j) * t.row_bytes;
      const uint32_t r = rgb[k][0];
      const uint32_t g = rgb[k][1];
      const uint32_t b = rgb[k][2];
      switch (format) {
        case TexelFormat::kRgb565:
          put16(t.texels, row + 2 * i, quantize(r, 5) << 11 | quantize(g, 6) << 5 | quantize(b, 5));
          break;
        case TexelFormat::kArgb1555:
          put16(t.texels, row + 2 * i,
                1u << 15 | quantize(r, 5) << 10 | quantize(g, 5) << 5 | quantize(b, 5));
          break;
        case TexelFormat::kArgb4444:
          put16(t.texels, row + 2 * i,
                15u << 12 | quantize(r, 4) << 8 | quantize(g, 4) << 4 | quantize(b, 4));
          break;
        case TexelFormat::kRgb888:
          for (size_t c = 0; c < 3; ++c) {
            t.texels[row + 3 * i + c] = rgb[k][c];
          }
          break;
        case TexelFormat::kRgba8888:
          for (size_t c = 0; c < 3; ++c) {
            t.texels[row + 4 * i + c] = rgb[k][c];
          }
          t.texels[row + 4 * i + 3] = 255;
          break;
        case TexelFormat::kGray8:
          t.texels[row + i] = grey[k];
          break;
        case TexelFormat::kIndex8:
          t.texels[row + i] = palette.indices[k];
          break;
        case TexelFormat::kIndex4:
          // The even texel of a pair in the high nibble.
          t.texels[row + i / 2] |=
              static_cast<uint8_t>((i % 2 == 0) ? palette.indices[k] << 4 : palette.indices[k]);
          break;
      }
    }
  }
  *out = std::move(t);
  return true;
}

bool write_texture_header(const EncodedTexture& texture, const std::string& name, std::ostream& out,
                          std::string* error, const MeshHeaderOptions& options) {
  if (!is_valid_mesh_name(name)) {
    *error = "\"" + name + "\" is not a valid C++ identifier";
    return false;
  }
  if (!options.name_space.empty() && !is_valid_namespace(options.name_space)) {
    *error = "namespace \"" + options.name_space + "\" is not a valid C++ namespace name";
    return false;
  }
  const FormatName& f = entry(texture.format);
  const std::string guard = header_guard("TEXTURE", options.name_space, name);
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << "// " << name << ": a texture for the fxr core, written by "
    << "fxr::scene::write_texture_header. Do not edit.\n";
  if (!options.description.empty()) {
    s << "// " << options.description << "\n";
  }
  s << "// " << texture.width << "x" << texture.height << " texels, " << f.name << " ("
    << "fxr::TexelFormat::" << f.enumerator << "), " << texture.row_bytes
    << " bytes a row, rows top to bottom.\n"
    << "#ifndef " << guard << "\n#define " << guard << "\n\n"
    << "#include <stdint.h>\n\n#include \"fxr/texture.hpp\"\n\n";
  if (!options.name_space.empty()) {
    s << "namespace " << options.name_space << " {\n\n";
  }
  const auto bytes = [&s](const std::vector<uint8_t>& v) {
    for (size_t i = 0; i < v.size(); ++i) {
      s << (i % 16 == 0 ? "    " : " ") << "0x" << std::hex << std::setw(2) << std::setfill('0')
        << int{v[i]} << std::dec << ",";
      if (i % 16 == 15 || i + 1 == v.size()) {
        s << "\n";
      }
    }
  };
  s << "alignas(4) inline constexpr uint8_t " << name << "_texels[" << texture.texels.size()
    << "] = {\n";
  bytes(texture.texels);
  s << "};\n\n";
  if (!texture.palette.empty()) {
    s << "inline constexpr uint8_t " << name << "_palette[" << texture.palette.size()
      << "] = {  // RGBA\n";
    bytes(texture.palette);
    s << "};\n\n";
  }
  s << "inline constexpr fxr::Texture " << name << "_texture{" << name << "_texels, "
    << (texture.palette.empty() ? std::string("nullptr") : name + "_palette") << ", "
    << texture.row_bytes << ", " << texture.width << ", " << texture.height
    << ", fxr::TexelFormat::" << f.enumerator << "};\n\n";
  if (!options.name_space.empty()) {
    s << "}  // namespace " << options.name_space << "\n\n";
  }
  s << "#endif  // " << guard << "\n";
  out << s.str();
  if (!out) {
    *error = "texture header \"" + name + "\": write failed";
    return false;
  }
  return true;
}

}  // namespace fxr::scene
