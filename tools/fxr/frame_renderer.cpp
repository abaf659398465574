#include "frame_renderer.hpp"

#include <algorithm>
#include <string>

#include "frame_assembly.hpp"

namespace fxr::tools {
namespace {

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

  void count(RasterStats* stats) const {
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

/// Draw every triangle into one band; fragments add up over the bands.
template <int S, class Format>
void draw_band(const RenderTarget<Format, DepthD16>& target, const RenderRequest& request,
               FrameOutcomes* outcomes, RasterStats* stats) {
  const RasterState state{};  // LESS, depth writes on, no culling, Gouraud
  const RasterVertex* v = request.vertices;
  RasterStats band{};
  for (std::size_t i = 0; i + 3 <= request.vertex_count; i += 3) {
    outcomes->record(i / 3, draw_triangle<S>(target, state, v[i], v[i + 1], v[i + 2], &band));
  }
  stats->fragments += band.fragments;
  stats->written += band.written;
}

template <int S, class Tag>
void render_bands(const RenderRequest& request, RenderedFrame* out) {
  using Traits = OutputTraits<Tag>;
  using Format = typename Traits::RasterFormat;
  const int32_t band_rows =
      request.band_height <= 0 ? request.height : std::min(request.band_height, request.height);
  BandBuffers<Format> band(request.width, band_rows);
  typename Traits::Assembler frame(request.width, request.height);
  out->depth = host_sim::Image::make(request.width, request.height, 1, 16);
  out->stats = RasterStats{};
  FrameOutcomes outcomes(request.vertex_count / 3);
  for (int32_t y0 = 0; y0 < request.height; y0 += band_rows) {
    const int32_t rows = std::min(band_rows, request.height - y0);
    const RenderTarget<Format, DepthD16> target =
        band.target(request.width, request.height, y0, rows);
    clear_target(target, Rgb8{0, 0, 0});  // black, depth to the far value 1.0
    draw_band<S>(target, request, &outcomes, &out->stats);
    frame.take_band(target);
    copy_depth(target, &out->depth);
  }
  outcomes.count(&out->stats);
  frame.finish(out);
}

}  // namespace

Status render_frame(const RenderRequest& request, RenderedFrame* out) {
  if (request.width < 1 || request.width > kMaxFrameSide || request.height < 1 ||
      request.height > kMaxFrameSide) {
    return Status::error("frame size must be 1..2048 on each side, got " +
                         std::to_string(request.width) + "x" + std::to_string(request.height));
  }
  if (request.subpixel_bits < 4 || request.subpixel_bits > 8) {
    return Status::error("subpixel bits must be 4..8");
  }
  if (request.vertices == nullptr && request.vertex_count != 0) {
    return Status::error("no vertices");
  }
  dispatch_subpixel_bits(request.subpixel_bits, [&](auto s) {
    dispatch_format(request.format, request.dither, [&](auto tag) {
      render_bands<decltype(s)::value, decltype(tag)>(request, out);
    });
  });
  return Status();
}

}  // namespace fxr::tools
