#include "fxr/host_sim/panels/band_pipeline.hpp"

#include <algorithm>

namespace fxr::host_sim {

BandPipeline::BandPipeline(uint32_t buffers)
    : buffers_(std::max(buffers, 1u)), send_end_(buffers_, 0) {}

BandTiming BandPipeline::add_band(uint64_t render_ns, uint64_t link_ns) {
  // The buffer band k renders into was last used by band k - B: free once that one was sent
  // (the ring slot still holds 0 while fewer than B bands have been scheduled).
  uint64_t& slot = send_end_[bands_ % buffers_];
  BandTiming t;
  t.render_start_ns = std::max(render_free_ns_, slot);
  t.render_end_ns = t.render_start_ns + render_ns;
  t.send_start_ns = std::max(bus_free_ns_, t.render_end_ns);
  t.send_end_ns = t.send_start_ns + link_ns;
  slot = t.send_end_ns;
  render_free_ns_ = t.render_end_ns;
  bus_free_ns_ = t.send_end_ns;
  render_ns_ += render_ns;
  link_ns_ += link_ns;
  ++bands_;
  return t;
}

PipelineFigures BandPipeline::figures() const {
  PipelineFigures f;
  f.buffers = buffers_;
  f.frames = frames_;
  f.bands = bands_;
  f.render_ns = render_ns_;
  f.link_ns = link_ns_;
  f.elapsed_ns = bus_free_ns_;
  const double frames = static_cast<double>(frames_);
  auto per_second = [frames](uint64_t ns) {
    return ns > 0 ? frames * 1e9 / static_cast<double>(ns) : 0.0;
  };
  f.render_fps = per_second(render_ns_);
  f.link_fps = per_second(link_ns_);
  f.display_fps = per_second(bus_free_ns_);
  f.bus_busy_percent =
      bus_free_ns_ > 0 ? 100.0 * static_cast<double>(link_ns_) / static_cast<double>(bus_free_ns_)
                       : 0.0;
  return f;
}

}  // namespace fxr::host_sim
