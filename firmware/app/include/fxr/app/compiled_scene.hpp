// A scene frame compiled into flash: what the host's FixedScene::plan_frame() produces for
// one frame (meshes in Q16.16 / Q1.30, model-view and projection matrices, view-space
// lights, materials, shading options) written out as constexpr data by a host tool
// (tests/golden: `fxr_golden firmware-source`), and its render through the band driver,
// exactly as the host's SceneRenderer does: the vertex stage once, then per band clear to
// the background and far depth and draw every object with depth LESS.
//
// Freestanding (no heap, no libc, no floating point, no exceptions); the same code renders
// the frame on the host (tests/golden) and on the MPS2 boards, so their bytes must agree.
#ifndef FXR_APP_COMPILED_SCENE_HPP
#define FXR_APP_COMPILED_SCENE_HPP

#include <stdint.h>

#include "fxr/band_driver.hpp"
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

/// Caller-owned buffers: one band (fxr::BandBuffers) and the vertex stage's output (at
/// least frame.vertex_count entries).
template <class Format, class Depth>
struct CompiledFrameBuffers {
  BandBuffers<Format, Depth> band;
  ShadedVertex* shaded = nullptr;
  uint32_t shaded_capacity = 0;
};

/// A compiled frame as the band driver draws it, after its vertex stage: each band cleared
/// to the background and far depth, then every object drawn with depth LESS, in the
/// profile of S subpixel bits (kProfile64 or kProfile32, profile.hpp).
template <int S>
struct CompiledFrameView {
  const CompiledFrame& frame;
  Viewport viewport;
  ShadedVertex* shaded;  ///< place_vertices' output, the objects' vertices in turn

  template <class Format, class Depth>
  void draw_band(const RenderTarget<Format, Depth>& band, RasterStats* stats) const {
    clear_target(band, frame.clear_colour);
    const RasterState state;  // LESS, depth writes on; cull and shading come from each draw
    uint32_t offset = 0;
    for (uint32_t o = 0; o < frame.object_count; ++o) {
      const CompiledObject& obj = frame.objects[o];
      draw_shaded_mesh<S>(band, state, obj.mesh, obj.draw, viewport, shaded + offset, stats);
      offset += obj.mesh.vertex_count;
    }
  }
};

/// Render `frame` band by band (render_bands): the vertex stage once, then per band the
/// view's draw and sink(band), which returns false to stop. `stats` (optional) accumulates
/// over the bands. Returns false on buffers too small or when the sink stopped. S: the
/// profile's subpixel bits (kProfile64 by default, kProfile32).
template <int S = kProfile64, class Format, class Depth, class Sink>
bool render_compiled_frame(const CompiledFrame& frame,
                           const CompiledFrameBuffers<Format, Depth>& buffers, Sink& sink,
                           RasterStats* stats = nullptr) {
  if (buffers.shaded == nullptr || buffers.shaded_capacity < frame.vertex_count) {
    return false;
  }
  const Viewport vp = make_viewport<S>(frame.width, frame.height);
  uint32_t offset = 0;
  for (uint32_t o = 0; o < frame.object_count; ++o) {
    const CompiledObject& obj = frame.objects[o];
    if (offset + obj.mesh.vertex_count > frame.vertex_count) {
      return false;  // the table's vertex_count is wrong
    }
    place_vertices<S>(obj.mesh, obj.draw, vp, buffers.shaded + offset);
    offset += obj.mesh.vertex_count;
  }
  CompiledFrameView<S> view{frame, vp, buffers.shaded};
  return render_bands(frame.width, frame.height, buffers.band, view, sink, stats);
}

}  // namespace fxr::app

#endif  // FXR_APP_COMPILED_SCENE_HPP
