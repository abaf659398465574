// Image files by extension: .ppm (P6, RGB), .pgm (P5, grey) and .png (grey or RGB), 8 or
// 16 bits per sample. Writes are atomic (atomic_file.hpp). Extensions are matched
// case-insensitively; any other extension is an error.
#ifndef FXR_HOST_SIM_IMAGE_FILE_HPP
#define FXR_HOST_SIM_IMAGE_FILE_HPP

#include <string>

#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/result.hpp"

namespace fxr::host_sim {

enum class ImageFileType { kPpm, kPgm, kPng };

/// The file type of `path` from its extension, or an error naming the accepted ones.
Result image_file_type(const std::string& path, ImageFileType* type);

/// True when a file of `type` can hold an image with `channels` channels
/// (PPM: RGB only, PGM: grey only, PNG: both).
bool file_type_holds(ImageFileType type, int channels);

/// Write `image` to `path` in the format its extension names (atomically).
Result write_image(const std::string& path, const Image& image);

/// Read `path` in the format its extension names (.ppm must hold P6, .pgm P5).
Result read_image(const std::string& path, Image* image);

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_IMAGE_FILE_HPP
