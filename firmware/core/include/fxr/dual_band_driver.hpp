// The band driver on two cores (contract rule 8): core 0 draws the even bands, a second core
// the odd ones, each into buffers of its own, and the sink still receives the bands in frame
// order. The RP2040, RP2350 and ESP32 have two cores; so has QEMU's mps2-an521.
//
// The second core is reached through a worker, the only thing that knows what a core is:
//   void start(const BandJob& job)  the other core begins job.run(job.context); returns at once
//   void wait()                     returns once that run has returned, its writes visible here
// One job at a time: wait() follows every start(). A board implements it with a mailbox in
// shared RAM and its barriers (firmware/boards/mps2_an521), the host with a thread
// (host_sim: fxr/host_sim/thread_band_worker.hpp).
//
// The schedule, for bands 2k and 2k+1:
//   core 0: start(band 2k+1) | draw band 2k | sink(band 2k) | wait() | sink(band 2k+1)
//   core 1:                    draw band 2k+1 ...............|
// so core 0 hands band 2k to the sink while core 1 draws band 2k+1. Every value the core
// computes for a pixel depends only on its window position and the triangle, so the bytes
// are render_bands' (any band height, either core).
//
// The scene is shared by both cores: draw_band must be const and write nothing but the band
// and the stats it is given (fxr/app: DemoFrameView; CompiledFrameView once every vertex is
// finished, see fxr/app/two_core_frames.hpp; not CompactFrameView, whose vertex cache is
// shared state).
//
// Freestanding: no heap, no libc, no floating point, no exceptions.
#ifndef FXR_DUAL_BAND_DRIVER_HPP
#define FXR_DUAL_BAND_DRIVER_HPP

#include <stdint.h>

#include "fxr/band_driver.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/render_target.hpp"

namespace fxr {

/// Work handed to the other core: run(context). Plain data, so that a mailbox in shared
/// memory can carry it.
struct BandJob {
  void (*run)(void* context) = nullptr;
  void* context = nullptr;
};

namespace detail {

/// The second core's band: what its job draws. Written by core 0 before start(), read by
/// the other core until wait() returns.
template <class Format, class Depth, class Scene>
struct SecondCoreBand {
  const Scene* scene;
  RenderTarget<Format, Depth> target;
  RasterStats* stats;

  static void run(void* context) {
    const SecondCoreBand& self = *static_cast<const SecondCoreBand*>(context);
    self.scene->draw_band(self.target, self.stats);
  }
};

}  // namespace detail

/// render_bands() on two cores: the bands of `buffers_core0` are 0, 2, 4, ... drawn by the
/// calling core, those of `buffers_core1` (the same band_rows) 1, 3, 5, ... drawn through
/// `worker`; sink(target) receives every band in frame order and returns false to stop.
/// `stats_core0` / `stats_core1` (optional, distinct) accumulate each core's bands.
/// Returns false, as render_bands does at the same band, when a band's target is not valid
/// (sizes, a missing buffer, a stride below the row), when the band heights differ, or when
/// the sink stopped; the other core is idle again whenever this returns.
/// Cost: per pair of bands two targets, one start() and one wait(); the work is the scene's
/// and the sink's.
template <class Format, class Depth, class Scene, class Sink, class Worker>
bool render_bands_two_cores(int32_t width, int32_t height,
                            const BandBuffers<Format, Depth>& buffers_core0,
                            const BandBuffers<Format, Depth>& buffers_core1, const Scene& scene,
                            Sink& sink, Worker& worker, RasterStats* stats_core0 = nullptr,
                            RasterStats* stats_core1 = nullptr) {
  const int32_t rows = buffers_core0.band_rows;
  if (rows <= 0 || height <= 0 || buffers_core1.band_rows != rows) {
    return false;
  }
  using Second = detail::SecondCoreBand<Format, Depth, Scene>;
  Second second{&scene, RenderTarget<Format, Depth>{}, stats_core1};
  BandJob job;
  job.run = &Second::run;
  job.context = &second;
  for (int32_t y0 = 0; y0 < height; y0 += 2 * rows) {
    const RenderTarget<Format, Depth> mine = buffers_core0.band(width, height, y0);
    if (!mine.valid()) {
      return false;
    }
    const bool pair = height - y0 > rows;  // a band follows this one
    bool started = false;
    if (pair) {
      second.target = buffers_core1.band(width, height, y0 + rows);
      started = second.target.valid();
      if (started) {
        worker.start(job);
      }
    }
    scene.draw_band(mine, stats_core0);
    const bool ok = sink(mine);
    if (started) {
      worker.wait();
    }
    if (!ok || (pair && (!started || !sink(second.target)))) {
      return false;
    }
  }
  return true;
}

}  // namespace fxr

#endif  // FXR_DUAL_BAND_DRIVER_HPP
