// Renders a list of snapped triangles into a whole frame, band by band, in any of the
// output formats: the host side of what a panel's firmware does, kept as plain data so the
// commands can write it to files.
#ifndef FXR_TOOLS_FRAME_RENDERER_HPP
#define FXR_TOOLS_FRAME_RENDERER_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fxr/blend.hpp"
#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/result.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/scan_conversion.hpp"
#include "fxr/scene/scene_renderer.hpp"
#include "render/format_dispatch.hpp"
#include "render/frame_counts.hpp"
#include "render/textured_draw.hpp"

namespace fxr::tools {

using host_sim::Result;

/// How a list with alpha is drawn: one alpha per vertex (0..255) and the blend of its
/// translucent triangles.
struct BlendedDraw {
  const uint8_t* alpha = nullptr;
  BlendState blend{};
};

/// The blend of the triangle of vertices i, i + 1, i + 2: one whose three alphas are 255 is
/// opaque (BlendMode::kOpaque: not blended, depth written), the others take draw.blend; the
/// alpha test applies to both.
inline BlendState triangle_blend(const BlendedDraw& draw, std::size_t i) {
  const bool opaque = draw.alpha[i] == 255 && draw.alpha[i + 1] == 255 && draw.alpha[i + 2] == 255;
  return opaque ? BlendState{BlendMode::kOpaque, draw.blend.alpha_test} : draw.blend;
}

/// Background cleared to `background` (black), depth to 1.0 (D16), test LESS, no culling, Gouraud.
struct RenderRequest {
  const RasterVertex* vertices = nullptr;  ///< consecutive triples, snapped to subpixel_bits
  std::size_t vertex_count = 0;  ///< a multiple of 3 (a trailing partial triangle is ignored)
  int32_t width = 0;             ///< 1..2048
  int32_t height = 0;            ///< 1..2048
  FormatId format = FormatId::kRgb565;
  bool dither = false;
  int32_t band_height = 0;  ///< rows per band; <= 0 or >= height renders the frame whole
  int subpixel_bits = 8;    ///< 4..8
  /// Textured (or perspective-correct) lists: draw_triangle_textured with these, one
  /// TexturedVertex per vertex; null: draw_triangle's Gouraud.
  const TexturedDraw* textured = nullptr;
  /// Translucent lists: draw_triangle_blended with these (not with `textured`); null: opaque.
  const BlendedDraw* blended = nullptr;
  Rgb8 background{0, 0, 0};  ///< the clear colour
};

struct RenderedFrame {
  std::vector<uint8_t> raw;  ///< the format's bytes, planes concatenated, rows unpadded
  host_sim::Image rgb;       ///< RGB888 decoded through the format (what the panel shows)
  host_sim::Image depth;     ///< the D16 buffer as a 16-bit grey image
  FrameCounts stats;         ///< per frame: each triangle counted once, fragments of all bands
};

/// Render the request into `out`; fails only on an invalid request.
Result render_frame(const RenderRequest& request, RenderedFrame* out);

/// A frame of a scene whose vertex stage has run (SceneRenderer::prepare), band by band.
struct SceneRenderRequest {
  scene::SceneRenderer* renderer = nullptr;  ///< prepared; drawing finishes its vertices
  int32_t width = 0;                         ///< the scene's frame size
  int32_t height = 0;
  FormatId format = FormatId::kRgb565;
  bool dither = false;
  int32_t band_height = 0;  ///< rows per band; <= 0 or >= height renders the frame whole
};

/// Render the prepared scene frame into `out` (stats: fragments summed over the bands).
Result render_scene_frame(const SceneRenderRequest& request, RenderedFrame* out);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_FRAME_RENDERER_HPP
