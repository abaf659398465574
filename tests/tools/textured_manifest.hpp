// The textured golden frames' manifest (tests/tools/data/textured/manifest.txt): one frame a
// line, `name hash options...` (`fxr raster` options; --texture names a file of the folder,
// checker.png by default), '#' starting a comment. Read by the textured raster test and
// by the generator of the frame-report firmware's tables (textured_source.cpp).
#ifndef FXR_TESTS_TOOLS_TEXTURED_MANIFEST_HPP
#define FXR_TESTS_TOOLS_TEXTURED_MANIFEST_HPP

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "fxr/texture.hpp"

namespace fxr::test {

struct TexturedEntry {
  std::string name;
  uint64_t hash = 0;
  std::vector<std::string> options;     ///< as given to `fxr raster`, but --texture
  std::string texture = "checker.png";  ///< --texture: a file of the data folder
  TextureSampler sampler;               ///< the options' --filter, --wrap, --combine
  bool perspective = false;             ///< --perspective
  bool mipmap = false;                  ///< --mipmap
};

/// GoogleTest prints an entry by its name.
inline void PrintTo(const TexturedEntry& e, std::ostream* os) { *os << e.name; }

/// The folder of the textured test data (compiled in).
std::string textured_data_dir();

/// Parse the manifest; false with `error` ("<path>:<line>: what") on a malformed line.
bool read_textured_manifest(const std::string& path, std::vector<TexturedEntry>* out,
                            std::string* error);

}  // namespace fxr::test

#endif  // FXR_TESTS_TOOLS_TEXTURED_MANIFEST_HPP
