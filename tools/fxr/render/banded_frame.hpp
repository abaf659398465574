// The banded frame loop of render_frame and render_scene_frame (frame_renderer.cpp), and the
// triangle list's drawer per subpixel precision S. Internal to the fxr command: each S is
// instantiated in its own translation unit (triangle_list_frame.cpp.in, one per S), because
// the core's draw calls for every output format and draw kind take minutes to compile in one.
#ifndef FXR_TOOLS_BANDED_FRAME_HPP
#define FXR_TOOLS_BANDED_FRAME_HPP

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fxr/blended_triangle.hpp"
#include "render/frame_assembly.hpp"
#include "render/frame_renderer.hpp"

namespace fxr::tools {
namespace banded_frame {

/// What became of each triangle over the whole frame. Culling, degeneracy and the guard
/// band do not depend on the band, but a band that a triangle misses reports it as
/// kOutsideTarget; so a triangle counts as drawn when any band drew it, and as outside the
/// target only when every band missed it (it lies off screen).
class FrameOutcomes {
 public:
  explicit FrameOutcomes(std::size_t triangles)
      : outcome_(triangles, TriangleResult::kOutsideTarget) {}

  void record(std::size_t triangle, TriangleResult band_result) {
    TriangleResult& o = outcome_[triangle];
    o = o == TriangleResult::kDrawn ? o : band_result;
  }

  void count(FrameCounts* stats) const {
    for (const TriangleResult r : outcome_) {
      stats->drawn += r == TriangleResult::kDrawn ? 1u : 0u;
      stats->culled += r == TriangleResult::kCulled ? 1u : 0u;
      stats->degenerate += r == TriangleResult::kDegenerate ? 1u : 0u;
      stats->outside_guard_band += r == TriangleResult::kOutsideGuardBand ? 1u : 0u;
      stats->outside_target += r == TriangleResult::kOutsideTarget ? 1u : 0u;
    }
  }

 private:
  std::vector<TriangleResult> outcome_;
};

template <class Format>
void copy_depth(const RenderTarget<Format, DepthD16>& band, host_sim::Image* depth) {
  for (int32_t row = 0; row < band.band_rows; ++row) {
    const uint16_t* src = band.depth + static_cast<std::size_t>(row) * band.frame_width;
    for (int32_t x = 0; x < band.frame_width; ++x) {
      depth->set_sample(x, band.band_y0 + row, 0, src[x]);
    }
  }
}

/// Draws a triangle list into each band; fragments add up over the bands and triangles in 64
/// bits (the core counts one call in 32: 2,500 triangles filling 2048x2048 would wrap).
template <int S>
class TriangleListDrawer {
 public:
  explicit TriangleListDrawer(const RenderRequest& request)
      : request_(request), outcomes_(request.vertex_count / 3) {}

  template <class Format>
  void draw_band(const RenderTarget<Format, DepthD16>& target, RasterStats* /*unused*/) {
    clear_target(target, request_.background);  // depth to the far value 1.0
    const RasterState state{};                  // LESS, depth writes on, no culling, Gouraud
    for (std::size_t i = 0; i + 3 <= request_.vertex_count; i += 3) {
      RasterStats triangle{};  // at most one frame's pixels: no wrap in 32 bits
      outcomes_.record(i / 3, draw_one(target, state, i, &triangle));
      fragments_ += triangle.fragments;
      written_ += triangle.written;
    }
  }

  /// The triangle of vertices i, i + 1, i + 2, textured when the request says so.
  template <class Format>
  TriangleResult draw_one(const RenderTarget<Format, DepthD16>& target, const RasterState& state,
                          std::size_t i, RasterStats* stats) const {
    const RasterVertex* v = request_.vertices;
    const TexturedDraw* t = request_.textured;
    if (const BlendedDraw* b = request_.blended; b != nullptr) {
      const uint8_t alpha[3] = {b->alpha[i], b->alpha[i + 1], b->alpha[i + 2]};
      return draw_triangle_blended<S>(target, state, v[i], v[i + 1], v[i + 2], alpha,
                                      triangle_blend(*b, i), stats);
    }
    if (t == nullptr) {
      return draw_triangle<S>(target, state, v[i], v[i + 1], v[i + 2], stats);
    }
    const TexturedVertex tex[3] = {t->vertices[i], t->vertices[i + 1], t->vertices[i + 2]};
    if (t->mipmaps != nullptr) {
      return draw_triangle_mipmapped<S>(target, state, v[i], v[i + 1], v[i + 2], tex, *t->mipmaps,
                                        t->sampler, t->perspective, stats);
    }
    return draw_triangle_textured<S>(target, state, v[i], v[i + 1], v[i + 2], tex, *t->texture,
                                     t->sampler, t->perspective, stats);
  }

  void finish(FrameCounts* stats) const {
    outcomes_.count(stats);
    stats->fragments += fragments_;
    stats->written += written_;
  }

 private:
  const RenderRequest& request_;
  FrameOutcomes outcomes_;
  uint64_t fragments_ = 0;
  uint64_t written_ = 0;
};

/// The frame in bands of `band_height` rows (<= 0: whole) through the core's band driver,
/// each band drawn by `scene` (a scene view: draw_band(target, stats)), then assembled and
/// decoded. False when the band buffers make no valid target (a size the checks let by).
template <class Tag, class Scene>
bool render_banded_frame(int32_t width, int32_t height, int32_t band_height, Scene& scene,
                         RenderedFrame* out) {
  using Traits = OutputTraits<Tag>;
  using Format = typename Traits::RasterFormat;
  const int32_t band_rows = band_height <= 0 ? height : std::min(band_height, height);
  BandStorage<Format> band(width, band_rows);
  typename Traits::Assembler frame(width, height);
  out->depth = host_sim::Image::make(width, height, 1, 16);
  out->stats = FrameCounts{};
  BandCounter<Scene> counted(scene, &out->stats);
  auto take = [&](const RenderTarget<Format, DepthD16>& target) {
    frame.take_band(target);
    copy_depth(target, &out->depth);
    return true;
  };
  if (!render_bands(width, height, band.buffers(), counted, take)) {
    return false;
  }
  frame.finish(out);
  return true;
}

}  // namespace banded_frame

/// render_frame for one subpixel precision S, the request checked by the caller; false when
/// the band buffers make no valid target.
template <int S>
bool render_triangle_list(const RenderRequest& request, RenderedFrame* out) {
  return dispatch_format(request.format, request.dither, [&](auto tag) {
    banded_frame::TriangleListDrawer<S> drawer(request);
    if (!banded_frame::render_banded_frame<decltype(tag)>(request.width, request.height,
                                                          request.band_height, drawer, out)) {
      return false;
    }
    drawer.finish(&out->stats);
    return true;
  });
}

extern template bool render_triangle_list<4>(const RenderRequest&, RenderedFrame*);
extern template bool render_triangle_list<5>(const RenderRequest&, RenderedFrame*);
extern template bool render_triangle_list<6>(const RenderRequest&, RenderedFrame*);
extern template bool render_triangle_list<7>(const RenderRequest&, RenderedFrame*);
extern template bool render_triangle_list<8>(const RenderRequest&, RenderedFrame*);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_BANDED_FRAME_HPP
