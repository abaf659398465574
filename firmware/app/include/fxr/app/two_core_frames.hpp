// The demo frame and a compiled scene frame on two cores (fxr/dual_band_driver.hpp): the
// bytes of render_demo_frame / render_compiled_frame, with the odd bands drawn by a second
// core through a worker (start(BandJob) / wait()) into band buffers of its own.
//
// A compiled frame's view is shared by both cores, so nothing may be written through it
// while they draw: render_compiled_frame lights each vertex lazily, the first time a band
// needs it (place_vertices, then finish_vertex in draw_shaded_mesh), which two cores would
// race on. Here the whole vertex stage (shade_vertex: placed and finished) runs before the
// bands instead, its vertices split in two halves between the cores; the bands then only
// read them. Same bytes (finish_vertex's values do not depend on when it runs), and each
// core lights half the vertices where one core lights those that triangles reach.
//
// Freestanding (no heap, no libc, no floating point, no exceptions).
#ifndef FXR_APP_TWO_CORE_FRAMES_HPP
#define FXR_APP_TWO_CORE_FRAMES_HPP

#include <stdint.h>

#include "fxr/app/compiled_scene.hpp"
#include "fxr/app/demo_frame_loop.hpp"
#include "fxr/dual_band_driver.hpp"
#include "fxr/mesh_pipeline.hpp"

namespace fxr::app {

/// render_demo_frame with the odd bands on the worker's core, drawn into `band_core1` (the
/// band height of buffers.band). The demo's vertices are made on the calling core.
template <class Format, class Sink, class Worker>
bool render_demo_frame_two_cores(uint32_t frame, int32_t width, int32_t height,
                                 const DemoFrameBuffers<Format>& buffers,
                                 const BandBuffers<Format, DemoDepth>& band_core1, Sink& sink,
                                 Worker& worker, RasterStats* stats_core0 = nullptr,
                                 RasterStats* stats_core1 = nullptr) {
  if (buffers.vertices == nullptr) {
    return false;
  }
  const uint32_t count = demo_frame(frame, width, height, buffers.vertices, kDemoMaxVertices) / 3u;
  const DemoFrameView view{buffers.vertices, count};
  return render_bands_two_cores(width, height, buffers.band, band_core1, view, sink, worker,
                                stats_core0, stats_core1);
}

/// The whole vertex stage (shade_vertex) for the frame's vertices [begin, end), counted over
/// its objects in turn as in CompiledFrameBuffers::shaded, in the profile of S subpixel bits.
template <int S>
struct CompiledVertexRange {
  const CompiledFrame* frame;
  Viewport viewport;
  ShadedVertex* shaded;
  uint32_t begin;
  uint32_t end;

  void shade() const {
    uint32_t offset = 0;
    for (uint32_t o = 0; o < frame->object_count; ++o) {
      const CompiledObject& obj = frame->objects[o];
      const uint32_t n = obj.mesh.vertex_count;
      const uint32_t lo = begin > offset ? begin : offset;
      const uint32_t hi = end < offset + n ? end : offset + n;
      if (lo < hi) {
        const VertexStageSetup setup = make_vertex_stage(obj.draw);
        for (uint32_t i = lo; i < hi; ++i) {
          shade_vertex<S>(obj.mesh, obj.draw, viewport, setup, i - offset, shaded[i]);
        }
      }
      offset += n;
    }
  }
  static void run(void* context) { static_cast<const CompiledVertexRange*>(context)->shade(); }
};

/// render_compiled_frame with the vertex stage split between the two cores and the odd bands
/// on the worker's core, drawn into `band_core1` (the band height of buffers.band). Returns
/// false on buffers too small or when the sink stopped. S: the profile's subpixel bits
/// (kProfile64 by default, kProfile32).
template <int S = kProfile64, class Format, class Depth, class Sink, class Worker>
bool render_compiled_frame_two_cores(const CompiledFrame& frame,
                                     const CompiledFrameBuffers<Format, Depth>& buffers,
                                     const BandBuffers<Format, Depth>& band_core1, Sink& sink,
                                     Worker& worker, RasterStats* stats_core0 = nullptr,
                                     RasterStats* stats_core1 = nullptr) {
  if (buffers.shaded == nullptr || buffers.shaded_capacity < frame.vertex_count) {
    return false;
  }
  uint32_t total = 0;
  for (uint32_t o = 0; o < frame.object_count; ++o) {
    total += frame.objects[o].mesh.vertex_count;
    if (total > frame.vertex_count) {
      return false;  // the table's vertex_count is wrong
    }
  }
  const Viewport vp = make_viewport<S>(frame.width, frame.height);
  const uint32_t half = total / 2u;
  CompiledVertexRange<S> second{&frame, vp, buffers.shaded, half, total};
  BandJob job;
  job.run = &CompiledVertexRange<S>::run;
  job.context = &second;
  worker.start(job);
  CompiledVertexRange<S>{&frame, vp, buffers.shaded, 0, half}.shade();
  worker.wait();
  const CompiledFrameView<S> view{frame, vp, buffers.shaded};
  return render_bands_two_cores(frame.width, frame.height, buffers.band, band_core1, view, sink,
                                worker, stats_core0, stats_core1);
}

}  // namespace fxr::app

#endif  // FXR_APP_TWO_CORE_FRAMES_HPP
