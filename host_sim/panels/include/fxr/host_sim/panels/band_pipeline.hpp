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
// RenderCost turns what the core does for a band (the vertices it places, the triangles it sets
// up, the fragments it scans: RasterStats) into nanoseconds.
#ifndef FXR_HOST_SIM_PANELS_BAND_PIPELINE_HPP
#define FXR_HOST_SIM_PANELS_BAND_PIPELINE_HPP

#include <cstdint>
#include <vector>

namespace fxr::host_sim {

/// A deterministic render-time model of one band, in nanoseconds:
///   per_band + per_pixel * band pixels + per_fragment * fragments
///   + per_triangle * triangles set up in the band + per_vertex * vertices placed.
/// per_band stands for a band's own overhead (the walk to its triangles), per_pixel for
/// clearing colour and depth, per_fragment for scan conversion, depth test and shading of one
/// covered pixel centre, per_triangle for a triangle's setup and ramps (a triangle in k bands
/// is set up k times), per_vertex for the vertex stage of one vertex (transform, lighting,
/// placement, and the mesh loop's share of its triangles), charged to the frame's first band.
///
/// The defaults model a Cortex-M4 at 168 MHz (an STM32F4): the M4's instruction counts of
/// torus-2304 frame 0 (firmware/boards/README.md, "where a frame's instructions go"; 16-row
/// bands against the whole frame for per_band) times the boards' estimated 1.37 cycles an
/// instruction, so 8.155 ns an instruction: 980 insn a vertex (411 placement + 349 lighting +
/// 2 x 110 of the mesh loop), 1 328 a triangle (1 036 setup + 292 ramps), 54 a fragment (the
/// row walk's 1.22 M over 22 605 pixels), 0.52 a pixel (the clear), 29 300 a band.
struct RenderCost {
  uint64_t per_band_ns = 239'000;
  uint64_t per_pixel_ns = 4;
  uint64_t per_fragment_ns = 440;
  uint64_t per_vertex_ns = 7'992;
  uint64_t per_triangle_ns = 10'830;

  /// A band has at most 2^22 pixels (2048 x 2048) and fewer than 2^32 fragments, triangles
  /// and vertices; with each cost at most 10^7 ns < 2^24 (fxr run checks) each term stays
  /// below 2^56 and the sum below 2^59. Run totals in uint64 nanoseconds hold 584 years of
  /// simulated time.
  uint64_t band_ns(uint64_t pixels, uint64_t fragments, uint64_t triangles = 0,
                   uint64_t vertices = 0) const {
    return per_band_ns + per_pixel_ns * pixels + per_fragment_ns * fragments +
           per_triangle_ns * triangles + per_vertex_ns * vertices;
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
