#include "fxr/host_sim/image_file.hpp"

#include <cctype>
#include <cstdint>
#include <new>
#include <vector>

#include "fxr/host_sim/atomic_file.hpp"
#include "fxr/host_sim/png_codec.hpp"
#include "fxr/host_sim/pnm_codec.hpp"

namespace fxr::host_sim {
namespace {

std::string lower_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    return "";
  }
  std::string ext = path.substr(dot);
  for (char& c : ext) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return ext;
}

const char* type_name(ImageFileType type) {
  switch (type) {
    case ImageFileType::kPpm:
      return "PPM";
    case ImageFileType::kPgm:
      return "PGM";
    case ImageFileType::kPng:
      return "PNG";
  }
  return "?";
}

Result encode(ImageFileType type, const Image& image, std::vector<uint8_t>* bytes) {
  return type == ImageFileType::kPng ? encode_png(image, bytes) : encode_pnm(image, bytes);
}

Result decode(ImageFileType type, const std::vector<uint8_t>& bytes, const std::string& path,
              Image* image) {
  if (type == ImageFileType::kPng) {
    return decode_png(bytes.data(), bytes.size(), path, image);
  }
  // decode_pnm takes either magic; the extension promises one of them.
  const bool want_ppm = type == ImageFileType::kPpm;
  const uint8_t other = want_ppm ? '5' : '6';
  if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] == other) {
    return Result::error(echo_path(path) + (want_ppm ? ": a .ppm file must hold P6, found P5"
                                                     : ": a .pgm file must hold P5, found P6"));
  }
  return decode_pnm(bytes.data(), bytes.size(), path, image);
}

}  // namespace

Result image_file_type(const std::string& path, ImageFileType* type) {
  const std::string ext = lower_extension(path);
  if (ext == ".ppm") {
    *type = ImageFileType::kPpm;
  } else if (ext == ".pgm") {
    *type = ImageFileType::kPgm;
  } else if (ext == ".png") {
    *type = ImageFileType::kPng;
  } else {
    return Result::error(echo_path(path) + ": unknown image file extension '" + echo_input(ext) +
                         "' (use .ppm, .pgm or .png)");
  }
  return Result();
}

bool file_type_holds(ImageFileType type, int channels) {
  return type == ImageFileType::kPng || (type == ImageFileType::kPpm) == (channels == 3);
}

Result write_image(const std::string& path, const Image& image) {
  ImageFileType type{};
  Result status = image_file_type(path, &type);
  if (!status.ok()) {
    return status;
  }
  if (!image.valid()) {
    return Result::error(echo_path(path) + ": invalid image (size, channels or bit depth)");
  }
  if (!file_type_holds(type, image.channels)) {
    return Result::error(echo_path(path) + ": a " + type_name(type) + " file cannot hold a" +
                         (image.channels == 1 ? " grey" : "n RGB") + " image");
  }
  try {
    std::vector<uint8_t> bytes;
    status = encode(type, image, &bytes);
    if (!status.ok()) {
      return Result::error(echo_path(path) + ": " + status.message());
    }
    return write_file_atomic(path, bytes);
  } catch (const std::bad_alloc&) {
    return Result::error(echo_path(path) + ": out of memory");
  }
}

Result read_image(const std::string& path, Image* image) {
  ImageFileType type{};
  Result status = image_file_type(path, &type);
  if (!status.ok()) {
    return status;
  }
  try {
    std::vector<uint8_t> bytes;
    status = read_file(path, &bytes);
    if (!status.ok()) {
      return status;
    }
    return decode(type, bytes, path, image);
  } catch (const std::bad_alloc&) {
    return Result::error(echo_path(path) + ": out of memory");
  }
}

}  // namespace fxr::host_sim
