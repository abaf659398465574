// A compiled scene frame (compiled_scene.hpp) through the compact banded renderer
// (fxr/banded_mesh.hpp): everything in one BandedMeshWorkspace, no ShadedVertex array. The
// bytes equal render_compiled_frame's (and so the golden manifest's).
//
// Freestanding (no heap, no libc, no floating point, no exceptions).
#ifndef FXR_APP_COMPILED_SCENE_BANDED_HPP
#define FXR_APP_COMPILED_SCENE_BANDED_HPP

#include <stdint.h>

#include "fxr/app/compiled_scene.hpp"
#include "fxr/banded_mesh.hpp"

namespace fxr::app {

/// A compiled frame as the band driver draws it through the compact renderer, after pass 1
/// (classify_vertex_bands, classify_triangle_blocks) has filled the workspace.
template <int S, class Workspace>
struct CompactFrameView {
  const CompiledFrame& frame;
  Viewport viewport;
  BandBuckets buckets;
  Workspace& ws;

  template <class Format, class Depth>
  void draw_band(const RenderTarget<Format, Depth>& band, RasterStats* stats) const {
    clear_target(band, frame.clear_colour);
    const RasterState state;  // LESS, depth writes on; cull and shading come from each draw
    uint32_t vertex_base = 0;
    uint32_t block_base = 0;
    for (uint32_t o = 0; o < frame.object_count; ++o) {
      const CompiledObject& obj = frame.objects[o];
      draw_mesh_band<S>(band, state, obj.mesh, obj.draw, viewport, buckets,
                        ws.buckets + vertex_base, ws.blocks + block_base, vertex_base, &ws.cache,
                        stats);
      vertex_base += obj.mesh.vertex_count;
      block_base += triangle_block_bytes(obj.mesh.triangle_count);
    }
  }
};

/// Render `frame` band by band in `ws` (a BandedMeshWorkspace) through render_bands; after
/// each band call sink(band), which returns false to stop. Returns false when the frame
/// does not fit the workspace (width, vertices, triangles) or the sink stopped. S: the
/// profile's subpixel bits (kProfile64 by default, kProfile32).
template <int S = kProfile64, class Workspace, class Sink>
bool render_compiled_frame_compact(const CompiledFrame& frame, Workspace& ws, Sink& sink,
                                   RasterStats* stats = nullptr) {
  uint32_t vertices = 0;
  uint32_t block_bytes = 0;
  for (uint32_t o = 0; o < frame.object_count; ++o) {
    vertices += frame.objects[o].mesh.vertex_count;
    block_bytes += triangle_block_bytes(frame.objects[o].mesh.triangle_count);
  }
  if (frame.width > Workspace::kWidth || vertices > Workspace::kBucketBytes ||
      block_bytes > Workspace::kBlockBytes || vertices > 65535u) {
    return false;
  }
  const Viewport vp = make_viewport<S>(frame.width, frame.height);
  const BandBuckets buckets = make_band_buckets(frame.height, Workspace::kRows);
  ws.cache.clear();
  uint32_t vertex_base = 0;
  uint32_t block_base = 0;
  for (uint32_t o = 0; o < frame.object_count; ++o) {  // pass 1
    const CompiledObject& obj = frame.objects[o];
    classify_vertex_bands<S>(obj.mesh, obj.draw, vp, buckets, ws.buckets + vertex_base);
    classify_triangle_blocks(obj.mesh, ws.buckets + vertex_base, ws.blocks + block_base);
    vertex_base += obj.mesh.vertex_count;
    block_base += triangle_block_bytes(obj.mesh.triangle_count);
  }
  CompactFrameView<S, Workspace> view{frame, vp, buckets, ws};
  return render_bands(frame.width, frame.height, ws.band_buffers(frame.width), view, sink, stats);
}

}  // namespace fxr::app

#endif  // FXR_APP_COMPILED_SCENE_BANDED_HPP
