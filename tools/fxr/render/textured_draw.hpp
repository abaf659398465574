// How a triangle list is textured: the per-vertex texel coordinates and perspective weights,
// the texture and its sampler, as both the core's renderer (frame_renderer.hpp) and the
// reference's (reference_frames.hpp) draw it.
#ifndef FXR_TOOLS_TEXTURED_DRAW_HPP
#define FXR_TOOLS_TEXTURED_DRAW_HPP

#include <map>
#include <string>
#include <vector>

#include "fxr/host_sim/result.hpp"
#include "fxr/texture.hpp"
#include "fxr/textured_triangle.hpp"
#include "render/triangle_list.hpp"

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

/// The sampler's settings by their command-line names (--filter, --wrap, --combine).
const std::map<std::string, TextureFilter>& texture_filter_names();
const std::map<std::string, TextureWrap>& texture_wrap_names();
const std::map<std::string, TextureCombine>& texture_combine_names();

/// The list's texturing on `texture`: texel coordinates on its sides (texel_coordinate) and
/// each triangle's q from its w (perspective_q30), one TexturedVertex per vertex. Fails for a
/// list without w, u, v (the 18-number form), or naming the triangle and vertex whose
/// coordinate is out of range.
host_sim::Result textured_vertices(const TriangleList& list, const Texture& texture,
                                   std::vector<TexturedVertex>* out);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_TEXTURED_DRAW_HPP
