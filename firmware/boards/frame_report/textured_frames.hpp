// The textured golden frames compiled into the frame-report firmware: the floor of
// tests/tools/data/textured (its triangles as `fxr raster` snaps them; per texture its texel
// coordinates and perspective weights, its RGB888 texels and mipmap levels, all in flash) and
// one entry per line of that folder's manifest.txt, in order. The definition is generated at build
// time
// (`fxr_textured_source`, tests/tools/textured_source.cpp) into textured_frames.cpp.
#ifndef FXR_BOARDS_FRAME_REPORT_TEXTURED_FRAMES_HPP
#define FXR_BOARDS_FRAME_REPORT_TEXTURED_FRAMES_HPP

#include <stdint.h>

#include "fxr/textured_triangle.hpp"

namespace fxr::boards {

struct TexturedFrame {
  const char* name;
  TextureSampler sampler;
  bool perspective;
  const MipmappedTexture* texture;  ///< one level, or the mipmaps (draw_triangle_mipmapped)
  bool mipmap;
  const TexturedVertex* textured;  ///< the scene's texel coordinates on this texture
};

struct TexturedScene {
  int32_t width;
  int32_t height;
  const int32_t (*vertices)[6];  ///< x, y (S = 8 subpixels), z (Q1.30), r, g, b (Q8.8)
  uint32_t vertex_count;         ///< 3 a triangle
};

const TexturedScene& textured_scene();
/// The frames and their number (*count).
const TexturedFrame* textured_frames(uint32_t* count);

}  // namespace fxr::boards

#endif  // FXR_BOARDS_FRAME_REPORT_TEXTURED_FRAMES_HPP
