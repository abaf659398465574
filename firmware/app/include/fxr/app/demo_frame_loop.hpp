// The demo firmware's frame, shared by every board and by the host reference: one demo
// frame rendered by the band driver into caller buffers (black background, D16 cleared to
// far, depth LESS, no culling, Gouraud), each finished band handed to a sink, which sends
// it to a panel (a board) or keeps it (the host).
//
// Freestanding (no heap, no libc, no floating point, no exceptions). The bytes of a frame do
// not depend on the band height (contract rule 8), so a board rendering in 16-row bands and
// the host rendering the frame whole must agree bit for bit.
#ifndef FXR_APP_DEMO_FRAME_LOOP_HPP
#define FXR_APP_DEMO_FRAME_LOOP_HPP

#include <stdint.h>

#include "fxr/app/demo_scene.hpp"
#include "fxr/band_driver.hpp"
#include "fxr/depth_buffer.hpp"
#include "fxr/pixel_formats.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/render_target.hpp"
#include "fxr/scan_conversion.hpp"

namespace fxr::app {

/// The SSD0323 configuration: Gray4 (the Y of YCgCo) with ordered dithering, D16 depth.
using DemoOledFormat = FormatGray4<true>;
using DemoDepth = DepthD16;
constexpr int32_t kOledWidth = 128;
constexpr int32_t kOledHeight = 64;

/// Buffers: one band (fxr::BandBuffers) and `vertices`, kDemoMaxVertices entries.
template <class Format>
struct DemoFrameBuffers {
  BandBuffers<Format, DemoDepth> band;
  RasterVertex* vertices = nullptr;
};

/// A demo frame's triangles as the band driver draws them: each band cleared to black and
/// far depth, then every triangle with depth LESS, no culling, Gouraud.
struct DemoFrameView {
  const RasterVertex* vertices;
  uint32_t triangle_count;

  template <class Format, class Depth>
  void draw_band(const RenderTarget<Format, Depth>& band, RasterStats* stats) const {
    clear_target(band, Rgb8{0, 0, 0});
    RasterState state;
    state.depth_func = DepthFunc::kLess;
    state.depth_write = true;
    state.cull = CullMode::kNone;
    state.shade = ShadeModel::kGouraud;
    draw_triangles<kDemoSubpixelBits>(band, state, vertices, triangle_count, stats);
  }
};

/// Render demo frame `frame` (width x height) band by band (render_bands); after each band
/// call sink(band), which returns false to stop. `stats` (optional) accumulates over the
/// bands, so a triangle spanning k bands is counted k times in `drawn`. Returns false on bad
/// buffers or when the sink stopped.
template <class Format, class Sink>
bool render_demo_frame(uint32_t frame, int32_t width, int32_t height,
                       const DemoFrameBuffers<Format>& buffers, Sink& sink,
                       RasterStats* stats = nullptr) {
  if (buffers.vertices == nullptr) {
    return false;
  }
  const uint32_t count = demo_frame(frame, width, height, buffers.vertices, kDemoMaxVertices) / 3u;
  DemoFrameView view{buffers.vertices, count};
  return render_bands(width, height, buffers.band, view, sink, stats);
}

}  // namespace fxr::app

#endif  // FXR_APP_DEMO_FRAME_LOOP_HPP
