// The meshes the header compile test generates at build time and compares against.
#ifndef FXR_TESTS_SCENE_TEST_MESH_DEFINITIONS_HPP
#define FXR_TESTS_SCENE_TEST_MESH_DEFINITIONS_HPP

#include <cstddef>
#include <cstdint>

#include "fxr/scene/mesh_data.hpp"
#include "fxr/scene/texture_header.hpp"
#include "fxr/scene/vertex_normals.hpp"

namespace fxr::scene::test {

inline MeshData torus_2304_mesh() { return make_torus(1, 0.4, 48, 24); }
inline MeshData ico_flat_mesh() { return compute_vertex_normals(make_icosphere(1, 1), 0); }
/// ico_flat_mesh() with a colour per vertex (each byte a different function of the index).
inline MeshData ico_coloured_mesh() {
  MeshData m = ico_flat_mesh();
  for (size_t i = 0; i < m.positions.size(); ++i) {
    m.colours.push_back(Rgb8Colour{static_cast<uint8_t>(i), static_cast<uint8_t>(255 - i),
                                   static_cast<uint8_t>(i * 37 % 256)});
  }
  return m;
}

/// A 13 x 7 RGB image (an odd width: index4 packs a half byte at each row's end) of 13 * 7 = 91
/// distinct colours, so index4 must quantise and index8 keeps them all.
inline TextureSource texture_source() {
  TextureSource s;
  s.width = 13;
  s.height = 7;
  s.channels = 3;
  for (int32_t j = 0; j < s.height; ++j) {
    for (int32_t i = 0; i < s.width; ++i) {
      s.samples.push_back(static_cast<uint8_t>(i * 19));
      s.samples.push_back(static_cast<uint8_t>(j * 37));
      s.samples.push_back(static_cast<uint8_t>((i * 7 + j * 29) % 256));
    }
  }
  return s;
}

/// The formats the generator writes texture_<name>.hpp for.
constexpr const char* kTextureFormats[] = {"rgb565",   "argb1555", "argb4444", "rgb888",
                                           "rgba8888", "gray8",    "index8",   "index4"};

}  // namespace fxr::scene::test

#endif  // FXR_TESTS_SCENE_TEST_MESH_DEFINITIONS_HPP
