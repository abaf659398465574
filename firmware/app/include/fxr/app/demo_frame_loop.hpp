// The demo firmware's frame loop, shared by every board and by the host reference: render
// one demo frame band by band into caller buffers (black background, D16 cleared to far,
// depth LESS, no culling, Gouraud) and hand each finished band to a sink, which sends it to
// a panel (a board) or keeps it (the host). Also the frame hash the boards print.
//
// Freestanding (no heap, no libc, no floating point, no exceptions). The bytes of a frame do
// not depend on the band height (contract rule 8), so a board rendering in 16-row bands and
// the host rendering the frame whole must agree bit for bit.
#ifndef FXR_APP_DEMO_FRAME_LOOP_HPP
#define FXR_APP_DEMO_FRAME_LOOP_HPP

#include <stdint.h>

#include "fxr/app/demo_scene.hpp"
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

/// FNV-1a, 32 bits, over the frame's bytes in row order (rows unpadded): the frame hash the
/// boards print and the host recomputes.
struct FrameHash {
  uint32_t value = 2166136261u;
  void add(const uint8_t* bytes, uint32_t count) {
    for (uint32_t i = 0; i < count; ++i) {
      value = (value ^ bytes[i]) * 16777619u;
    }
  }
};

/// Buffers for one band: `colour` holds band_rows rows of `stride` bytes, `depth` band_rows *
/// width values, `vertices` kDemoMaxVertices entries.
template <class Format>
struct DemoBandBuffers {
  uint8_t* colour = nullptr;
  uint32_t stride = 0;
  DemoDepth::value_type* depth = nullptr;
  int32_t band_rows = 0;
  RasterVertex* vertices = nullptr;
};

/// Render demo frame `frame` (width x height) band by band; after each band call
/// sink(band_y0, rows, colour, stride), which returns false to stop. `stats` (optional)
/// accumulates over the bands, so a triangle spanning k bands is counted k times in `drawn`.
/// Returns false on bad buffers or when the sink stopped.
template <class Format, class Sink>
bool render_demo_frame(uint32_t frame, int32_t width, int32_t height,
                       const DemoBandBuffers<Format>& buffers, Sink& sink,
                       RasterStats* stats = nullptr) {
  if (buffers.vertices == nullptr || buffers.band_rows <= 0) {
    return false;
  }
  const uint32_t count = demo_frame(frame, width, height, buffers.vertices, kDemoMaxVertices) / 3u;
  RasterState state;
  state.depth_func = DepthFunc::kLess;
  state.depth_write = true;
  state.cull = CullMode::kNone;
  state.shade = ShadeModel::kGouraud;
  for (int32_t y0 = 0; y0 < height; y0 += buffers.band_rows) {
    RenderTarget<Format, DemoDepth> rt;
    rt.frame_width = width;
    rt.frame_height = height;
    rt.band_y0 = y0;
    rt.band_rows = height - y0 < buffers.band_rows ? height - y0 : buffers.band_rows;
    rt.plane[0] = buffers.colour;
    rt.plane_stride[0] = buffers.stride;
    rt.depth = buffers.depth;
    if (!rt.valid()) {
      return false;
    }
    clear_target(rt, Rgb8{0, 0, 0});
    draw_triangles<kDemoSubpixelBits>(rt, state, buffers.vertices, count, stats);
    if (!sink(y0, rt.band_rows, static_cast<const uint8_t*>(buffers.colour), buffers.stride)) {
      return false;
    }
  }
  return true;
}

}  // namespace fxr::app

#endif  // FXR_APP_DEMO_FRAME_LOOP_HPP
