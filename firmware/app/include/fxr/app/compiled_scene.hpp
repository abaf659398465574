// A scene frame compiled into flash: what the host's FixedScene::plan_frame() produces for
// one frame (meshes in Q16.16 / Q1.30, model-view and projection matrices, view-space
// lights, materials, shading options) written out as constexpr data by a host tool
// (tests/golden: `fxr_golden firmware-source`), and the band loop that renders it exactly as
// the host's SceneRenderer does: the vertex stage once, then per band clear to the
// background and far depth and draw every object with depth LESS.
//
// Freestanding (no heap, no libc, no floating point, no exceptions); the same code renders
// the frame on the host (tests/golden) and on the MPS2 boards, so their bytes must agree.
#ifndef FXR_APP_COMPILED_SCENE_HPP
#define FXR_APP_COMPILED_SCENE_HPP

#include <stdint.h>

#include "fxr/mesh_pipeline.hpp"
#include "fxr/render_target.hpp"
#include "fxr/scan_conversion.hpp"
#include "fxr/ycgco.hpp"

namespace fxr::app {

/// One object: its mesh and its draw (matrices, lighting and material point into flash).
struct CompiledObject {
  MeshView mesh;
  MeshDraw draw;
};

/// One frame of one scene.
struct CompiledFrame {
  const char* name;  ///< the manifest's entry name
  int32_t width;     ///< 1..2048
  int32_t height;
  Rgb8 clear_colour;
  const CompiledObject* objects;
  uint32_t object_count;
  uint32_t vertex_count;  ///< sum over the objects: ShadedVertex entries the renderer needs
};

/// Caller-owned buffers for one band (band_rows rows of `stride` bytes, band_rows * width
/// depth values) and the vertex stage's output (at least frame.vertex_count entries).
template <class Format, class Depth>
struct CompiledBandBuffers {
  uint8_t* colour = nullptr;
  uint32_t stride = 0;
  typename Depth::value_type* depth = nullptr;
  int32_t band_rows = 0;
  ShadedVertex* shaded = nullptr;
  uint32_t shaded_capacity = 0;
};

/// Render `frame` band by band; after each band call sink(band_y0, rows, colour, stride),
/// which returns false to stop. `stats` (optional) accumulates over the bands. Returns false
/// on buffers too small or when the sink stopped.
template <class Format, class Depth, class Sink>
bool render_compiled_frame(const CompiledFrame& frame,
                           const CompiledBandBuffers<Format, Depth>& buffers, Sink& sink,
                           RasterStats* stats = nullptr) {
  if (buffers.shaded == nullptr || buffers.shaded_capacity < frame.vertex_count ||
      buffers.band_rows <= 0 || buffers.stride < Format::row_bytes(frame.width, 0)) {
    return false;
  }
  const Viewport vp = make_viewport(frame.width, frame.height);
  uint32_t offset = 0;
  for (uint32_t o = 0; o < frame.object_count; ++o) {
    const CompiledObject& obj = frame.objects[o];
    if (offset + obj.mesh.vertex_count > frame.vertex_count) {
      return false;  // the table's vertex_count is wrong
    }
    place_vertices<kDefaultSubpixelBits>(obj.mesh, obj.draw, vp, buffers.shaded + offset);
    offset += obj.mesh.vertex_count;
  }
  const RasterState state;  // LESS, depth writes on; cull and shading come from each draw
  for (int32_t y0 = 0; y0 < frame.height; y0 += buffers.band_rows) {
    RenderTarget<Format, Depth> rt;
    rt.frame_width = frame.width;
    rt.frame_height = frame.height;
    rt.band_y0 = y0;
    rt.band_rows = frame.height - y0 < buffers.band_rows ? frame.height - y0 : buffers.band_rows;
    rt.plane[0] = buffers.colour;
    rt.plane_stride[0] = buffers.stride;
    rt.depth = buffers.depth;
    if (!rt.valid()) {
      return false;
    }
    clear_target(rt, frame.clear_colour);
    offset = 0;
    for (uint32_t o = 0; o < frame.object_count; ++o) {
      const CompiledObject& obj = frame.objects[o];
      draw_shaded_mesh<kDefaultSubpixelBits>(rt, state, obj.mesh, obj.draw, vp,
                                             buffers.shaded + offset, stats);
      offset += obj.mesh.vertex_count;
    }
    if (!sink(y0, rt.band_rows, static_cast<const uint8_t*>(buffers.colour), buffers.stride)) {
      return false;
    }
  }
  return true;
}

}  // namespace fxr::app

#endif  // FXR_APP_COMPILED_SCENE_HPP
