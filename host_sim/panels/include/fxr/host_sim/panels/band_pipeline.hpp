// The timeline of band streaming with DMA: a firmware renders a band into one of B band
// buffers, hands it to the SPI DMA and renders the next band into the next buffer while the
// first is on the bus. With B = 2, rendering band k + 1 overlaps sending band k, so the display
// runs at min(render fps, link fps); with B = 1 each band waits for the previous transfer and
// the frame time is the serial sum of render and link time.
//
// For band k (counting over the whole run, so the first band of a frame overlaps the last
// band of the one before):
//   render_start[k] = max(render_end[k-1], send_end[k-B])   (a free buffer and a free core)
//   render_end[k]   = render_start[k] + render_ns[k]
//   send_start[k]   = max(send_end[k-1], render_end[k])     (a free bus and a rendered band)
//   send_end[k]     = send_start[k] + link_ns[k]
// Time starts at 0 with the first render; everything is integer nanoseconds, so tests can
// assert exact values.
//
// Render time is not measured on the host (that would make the figures depend on the machine):
// RenderCost turns what the core reports for a band (RasterStats fragments) into nanoseconds.
#ifndef FXR_HOST_SIM_PANELS_BAND_PIPELINE_HPP
#define FXR_HOST_SIM_PANELS_BAND_PIPELINE_HPP

#include <cstdint>
#include <vector>

namespace fxr::host_sim {

/// A deterministic render-time model of one band, in nanoseconds:
///   per_band + per_pixel * band pixels + per_fragment * fragments.
/// per_band stands for the walk over the triangles, per_pixel for clearing colour and depth,
/// per_fragment for scan conversion, depth test and shading of one covered pixel centre.
struct RenderCost {
  uint64_t per_band_ns = 20'000;
  uint64_t per_pixel_ns = 10;
  uint64_t per_fragment_ns = 100;

  /// A band has at most 2^22 pixels (2048 x 2048) and fewer than 2^32 fragments; with each
  /// cost at most 10^7 ns < 2^24 (fxr run checks) the sum stays below 2^57. Run totals in
  /// uint64 nanoseconds hold 584 years of simulated time.
  uint64_t band_ns(uint64_t pixels, uint64_t fragments) const {
    return per_band_ns + per_pixel_ns * pixels + per_fragment_ns * fragments;
  }
};

/// When one band was rendered and sent.
struct BandTiming {
  uint64_t render_start_ns = 0;
  uint64_t render_end_ns = 0;
  uint64_t send_start_ns = 0;
  uint64_t send_end_ns = 0;
};

/// The figures of a run.
struct PipelineFigures {
  uint32_t buffers = 0;
  uint64_t frames = 0;
  uint64_t bands = 0;
  uint64_t render_ns = 0;       ///< sum of the bands' render times
  uint64_t link_ns = 0;         ///< sum of the bands' SCK times
  uint64_t elapsed_ns = 0;      ///< end of the last transfer
  double render_fps = 0;        ///< frames / render_ns: what the renderer alone allows
  double link_fps = 0;          ///< frames / link_ns: what the link alone allows
  double display_fps = 0;       ///< frames / elapsed_ns: what the glass shows
  double bus_busy_percent = 0;  ///< 100 * link_ns / elapsed_ns
};

class BandPipeline {
 public:
  /// `buffers`: band buffers, at least 1 (0 is taken as 1).
  explicit BandPipeline(uint32_t buffers);

  /// Schedule the next band; returns when it was rendered and sent.
  BandTiming add_band(uint64_t render_ns, uint64_t link_ns);
  /// The bands added since the last call make one frame.
  void end_frame() { ++frames_; }

  PipelineFigures figures() const;

 private:
  uint32_t buffers_;
  std::vector<uint64_t> send_end_;  ///< ring: send end of the last `buffers_` bands
  uint64_t bands_ = 0;
  uint64_t frames_ = 0;
  uint64_t render_free_ns_ = 0;  ///< end of the last render
  uint64_t bus_free_ns_ = 0;     ///< end of the last transfer
  uint64_t render_ns_ = 0;
  uint64_t link_ns_ = 0;
};

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_PANELS_BAND_PIPELINE_HPP
