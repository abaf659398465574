// `--reference` for `fxr render` and `fxr raster`: the same frames drawn by the double-
// precision reference (tools/reference) instead of the fixed-point core, in the shape the
// commands write (RenderedFrame), so every output option works unchanged; and `fxr render
// --raytrace`, the reference's ray tracer, in the same shape.
//
// The reference draws the whole frame at once (it has no bands) and knows the formats of
// reference::OutputFormat: rgb565, rgb565be, rgb666, rgb888, xrgb8888, gray8, gray4 and
// ycgco444. The other formats are refused with a message, never approximated.
#ifndef FXR_TOOLS_REFERENCE_FRAMES_HPP
#define FXR_TOOLS_REFERENCE_FRAMES_HPP

#include <cstdint>
#include <vector>

#include "fxr/raster_types.hpp"
#include "fxr/reference/formats.hpp"
#include "fxr/reference/raytrace.hpp"
#include "fxr/scene/scene.hpp"
#include "render/format_dispatch.hpp"
#include "render/frame_renderer.hpp"

namespace fxr::tools {

/// The reference's encoder for `id`; false when it has none.
bool reference_format(FormatId id, reference::OutputFormat* out);

/// Fails with a message naming the formats the reference offers when `id` is not one.
Result check_reference_format(FormatId id);

/// Frame k of `scene` through reference::render_scene in the profile of `subpixel_bits` (8,
/// the core scene path's default, or 4), encoded in `format` and decoded back to RGB888. The
/// scene must already be valid (scene::FixedScene::load accepts it): the two renderers take
/// the same inputs.
Result render_reference_scene_frame(const scene::Scene& scene, uint32_t frame, FormatId format,
                                    bool dither, RenderedFrame* out, int subpixel_bits = 8);

/// What the ray tracer did over the frames of a run (`fxr render --raytrace -v`).
struct RaytraceTotals {
  uint64_t triangles = 0;  ///< in the last frame's BVH
  double build_ms = 0;     ///< vertex stage and BVH, all frames
  double trace_ms = 0;
  uint64_t primary_rays = 0;
  uint64_t shadow_rays = 0;
  uint64_t reflection_rays = 0;
  uint64_t refraction_rays = 0;
  int threads = 1;
  void add(const reference::RaytraceFrame& frame);
};

/// Frame k of `scene` ray traced (reference::raytrace_scene with `options`), encoded and
/// decoded like render_reference_scene_frame's; its counts and times added to `totals`.
Result render_raytraced_scene_frame(const scene::Scene& scene, uint32_t frame, FormatId format,
                                    bool dither, RenderedFrame* out,
                                    const reference::RaytraceOptions& options = {},
                                    RaytraceTotals* totals = nullptr);

/// `fxr raster` semantics (black, depth 1.0, LESS, no culling, Gouraud) through the
/// reference's exact rasterizer, on the same parsed vertices the core draws: positions
/// snapped to `subpixel_bits`, z in Q1.30 and colour in Q8.8, all exact in double.
/// `textured` (optional): the list's texturing, each fragment's colour then the reference's
/// exact textured colour (fxr/reference/texture.hpp), rounded. `blended` (optional, not with
/// `textured`): every triangle blended by the reference (fxr/reference/blend.hpp); only into
/// rgb888 and xrgb8888, which hold the reference's RGB888 frame as it is (the core blends
/// with the colour the format decodes, which the reference does not model).
Result render_reference_triangles(const std::vector<RasterVertex>& vertices, int32_t width,
                                  int32_t height, int subpixel_bits, FormatId format, bool dither,
                                  RenderedFrame* out, const TexturedDraw* textured = nullptr,
                                  const BlendedDraw* blended = nullptr,
                                  Rgb8 background = Rgb8{0, 0, 0});

}  // namespace fxr::tools

#endif  // FXR_TOOLS_REFERENCE_FRAMES_HPP
