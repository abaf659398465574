// How a triangle list is textured: the per-vertex texel coordinates and perspective weights,
// the texture and its sampler, as both the core's renderer (frame_renderer.hpp) and the
// reference's (reference_frames.hpp) draw it.
#ifndef FXR_TOOLS_TEXTURED_DRAW_HPP
#define FXR_TOOLS_TEXTURED_DRAW_HPP

#include "fxr/texture.hpp"
#include "fxr/textured_triangle.hpp"

namespace fxr::tools {

struct TexturedDraw {
  const TexturedVertex* vertices = nullptr;  ///< one per vertex of the list
  const Texture* texture = nullptr;          ///< never null (a white texel for colour only)
  TextureSampler sampler{};
  bool perspective = false;  ///< interpolate with the vertices' q, else affinely
  /// With mipmaps (one level a triangle, draw_triangle_mipmapped): levels[0] is *texture.
  const MipmappedTexture* mipmaps = nullptr;
};

/// One white opaque texel: modulate with it gives the shaded colour, rounded as Gouraud
/// rounds it, so a perspective-correct list without a texture draws through the same path.
const Texture& white_texel();

}  // namespace fxr::tools

#endif  // FXR_TOOLS_TEXTURED_DRAW_HPP
