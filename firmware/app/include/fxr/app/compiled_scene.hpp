// A scene frame compiled into flash: what the host's FixedScene::plan_frame() produces for
// one frame (meshes in Q16.16 / Q1.30, model-view and projection matrices, view-space
// lights, materials, shading options) written out as constexpr data by a host tool
// (tests/golden: `fxr_golden firmware-source`), and its render through the band driver,
// exactly as the host's SceneRenderer does: the vertex stage once, then per band clear to
// the background and far depth and draw every object with depth LESS. When the caller lends
// RAM for them, the frame's triangles are binned to the bands after the vertex stage
// (fxr/band_bins.hpp), so each band walks only its own triangles.
//
// Freestanding (no heap, no libc, no floating point, no exceptions); the same code renders
// the frame on the host (tests/golden) and on the MPS2 boards, so their bytes must agree.
#ifndef FXR_APP_COMPILED_SCENE_HPP
#define FXR_APP_COMPILED_SCENE_HPP

#include <stdint.h>

#include "fxr/band_bins.hpp"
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

/// Caller-owned buffers: one band (fxr::BandBuffers), the vertex stage's output (at
/// least frame.vertex_count entries) and, optionally, RAM for the band bins: per object
/// band_count + 1 offsets and an entry per (triangle, band) pair it can touch. Without it,
/// or when the frame's bins do not fit, every band walks every triangle (the same bytes).
template <class Format, class Depth>
struct CompiledFrameBuffers {
  BandBuffers<Format, Depth> band;
  ShadedVertex* shaded = nullptr;
  uint32_t shaded_capacity = 0;
  BandBinStorage bins;
};

/// A compiled frame as the band driver draws it, after its vertex stage: each band cleared
/// to the background and far depth, then every object drawn with depth LESS, in the
/// profile of S subpixel bits (kProfile64 or kProfile32, profile.hpp).
template <int S>
struct CompiledFrameView {
  const CompiledFrame& frame;
  Viewport viewport;
  ShadedVertex* shaded;  ///< place_vertices' output, the objects' vertices in turn
  /// bin_compiled_frame's bins, the objects' in turn (bin_rows 0: none, walk every mesh).
  const uint16_t* bin_entries = nullptr;
  const uint32_t* bin_offsets = nullptr;
  int32_t bin_rows = 0;

  template <class Format, class Depth>
  void draw_band(const RenderTarget<Format, Depth>& band, RasterStats* stats) const {
    clear_target(band, frame.clear_colour);
    const RasterState state;  // LESS, depth writes on; cull and shading come from each draw
    uint32_t offset = 0;
    if (bin_rows > 0) {
      MeshBands bands;
      bands.entries = bin_entries;
      bands.offsets = bin_offsets;
      bands.band_rows = bin_rows;
      bands.frame_height = frame.height;
      const uint32_t offsets_per_object = static_cast<uint32_t>(bands.band_count()) + 1u;
      for (uint32_t o = 0; o < frame.object_count; ++o) {
        const CompiledObject& obj = frame.objects[o];
        draw_binned_mesh<S>(band, state, obj.mesh, obj.draw, viewport, shaded + offset, bands,
                            stats);
        offset += obj.mesh.vertex_count;
        bands.entries += bands.entry_count();
        bands.offsets += offsets_per_object;
      }
      return;
    }
    for (uint32_t o = 0; o < frame.object_count; ++o) {
      const CompiledObject& obj = frame.objects[o];
      draw_shaded_mesh<S>(band, state, obj.mesh, obj.draw, viewport, shaded + offset, stats);
      offset += obj.mesh.vertex_count;
    }
  }
};

/// Bin every object of the frame (after its vertex stage, view->shaded) to bands of
/// `band_rows` rows into `storage`, and point the view at the bins. All or nothing: when one
/// object's bins do not fit, the view keeps walking every mesh. A whole-frame band is not
/// binned (its loop is the faster one). Returns true when the frame is binned.
template <int S>
bool bin_compiled_frame(const CompiledFrame& frame, int32_t band_rows, BandBinStorage storage,
                        CompiledFrameView<S>* view) {
  if (band_rows <= 0 || band_rows >= frame.height || storage.offsets == nullptr) {
    return false;
  }
  const uint16_t* const entries = storage.entries;
  const uint32_t* const offsets = storage.offsets;
  uint32_t offset = 0;
  for (uint32_t o = 0; o < frame.object_count; ++o) {
    const CompiledObject& obj = frame.objects[o];
    if (!bin_mesh_triangles<S>(obj.mesh, view->shaded + offset, frame.height, band_rows, &storage)
             .binned()) {
      return false;
    }
    offset += obj.mesh.vertex_count;
  }
  view->bin_entries = entries;
  view->bin_offsets = offsets;
  view->bin_rows = band_rows;
  return true;
}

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
  bin_compiled_frame(frame, buffers.band.band_rows, buffers.bins, &view);
  return render_bands(frame.width, frame.height, buffers.band, view, sink, stats);
}

}  // namespace fxr::app

#endif  // FXR_APP_COMPILED_SCENE_HPP
