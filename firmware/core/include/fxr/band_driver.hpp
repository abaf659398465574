// The band driver: one frame rendered band by band into the caller's buffers (contract
// rule 8). The boards, the firmware app and every host tool render through it.
//
// A microcontroller rarely has RAM for a whole frame's colour and depth, so the frame is
// cut into horizontal bands of a few rows. For each band the driver makes a render target
// over the same caller-owned buffers, asks the scene to draw it, and hands the finished
// band to a sink (a panel's address window and pixel write, a file, a hash). Every value
// the core computes for a pixel depends only on the pixel's window position and the
// triangle, so any band height gives the bytes of the whole frame, and this loop is the
// one place where that is arranged.
//
// Freestanding: no heap, no libc, no floating point, no exceptions.
#ifndef FXR_BAND_DRIVER_HPP
#define FXR_BAND_DRIVER_HPP

#include <stdint.h>

#include "fxr/raster_types.hpp"
#include "fxr/render_target.hpp"

namespace fxr {

/// Caller-owned buffers for one band of `band_rows` rows: each colour plane holds
/// band_rows rows of plane_stride[p] bytes, `depth` band_rows * frame width values (unused
/// without depth). The same buffers serve every band of the frame in turn.
template <class Format, class Depth>
struct BandBuffers {
  uint8_t* plane[3] = {nullptr, nullptr, nullptr};
  uint32_t plane_stride[3] = {0, 0, 0};
  typename Depth::value_type* depth = nullptr;
  int32_t band_rows = 0;

  /// Buffers of a one-plane format (every format but the planar YCgCo ones).
  static BandBuffers single_plane(uint8_t* colour, uint32_t stride,
                                  typename Depth::value_type* depth, int32_t band_rows) {
    BandBuffers b;
    b.plane[0] = colour;
    b.plane_stride[0] = stride;
    b.depth = depth;
    b.band_rows = band_rows;
    return b;
  }

  /// The target for frame rows [y0, y0 + band_rows) of a width x height frame (fewer rows
  /// for the last band). Not checked: RenderTarget::valid() tells.
  RenderTarget<Format, Depth> band(int32_t width, int32_t height, int32_t y0) const {
    RenderTarget<Format, Depth> t;
    t.frame_width = width;
    t.frame_height = height;
    t.band_y0 = y0;
    t.band_rows = height - y0 < band_rows ? height - y0 : band_rows;
    for (int p = 0; p < 3; ++p) {
      t.plane[p] = plane[p];
      t.plane_stride[p] = plane_stride[p];
    }
    t.depth = depth;
    return t;
  }
};

/// Render a width x height frame band by band over `buffers`:
///   for each band, top to bottom: scene.draw_band(target, stats), which clears the band
///   and draws the frame's content into it; then sink(target), which takes the finished
///   band and returns false to stop.
/// `scene` is anything with draw_band(const RenderTarget<Format, Depth>&, RasterStats*):
/// work done once per frame (the vertex stage) happens before this call. `stats`
/// (optional) accumulates over the bands, so a triangle that k bands draw counts k times.
/// Returns false when the buffers do not make a valid target (sizes, a missing buffer, a
/// stride below the row), before drawing anything into that band, or when the sink stopped.
/// Cost: per band one target and the two calls; the work is the scene's and the sink's.
template <class Format, class Depth, class Scene, class Sink>
bool render_bands(int32_t width, int32_t height, const BandBuffers<Format, Depth>& buffers,
                  Scene& scene, Sink& sink, RasterStats* stats = nullptr) {
  if (buffers.band_rows <= 0 || height <= 0) {
    return false;
  }
  for (int32_t y0 = 0; y0 < height; y0 += buffers.band_rows) {
    const RenderTarget<Format, Depth> target = buffers.band(width, height, y0);
    if (!target.valid()) {
      return false;
    }
    scene.draw_band(target, stats);
    if (!sink(target)) {
      return false;
    }
  }
  return true;
}

}  // namespace fxr

#endif  // FXR_BAND_DRIVER_HPP
