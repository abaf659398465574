#include "fxr/host_sim/panels/simulated_display.hpp"

#include <cstdio>
#include <sstream>

#include "fxr/host_sim/panels/emulator_catalog.hpp"
#include "fxr/host_sim/panels/link_budget.hpp"

namespace fxr::host_sim {

std::string describe(const hal::Status& status, const std::string& what) {
  std::ostringstream m;
  m << what << ": " << hal::status_code_name(status.code);
  if (status.detail != 0) {
    m << " (detail " << status.detail << ")";
  }
  return m.str();
}

SimulatedDisplay::SimulatedDisplay(const SimulatedDisplayConfig& config)
    : config_(config),
      pins_(clock_, config.reset_pin, true),
      link_(clock_, config.sck_hz, config.max_transfer_bytes) {}

Result SimulatedDisplay::create(const SimulatedDisplayConfig& config,
                                std::unique_ptr<SimulatedDisplay>* out) {
  const EmulatorModule* module = find_emulator_module(config.panel);
  std::unique_ptr<SimulatedDisplay> sim(new SimulatedDisplay(config));
  if (module != nullptr) {
    sim->emulator_ = make_emulator(*module);
  }
  hal::PanelOptions options;
  if (module == nullptr || !hal::default_panel_options(config.panel, &options)) {
    std::string known;
    for (const EmulatorModule& m : emulator_modules()) {
      known += (known.empty() ? "" : ", ") + m.name;
    }
    return Result::error("unknown display '" + config.panel + "'; known displays: " + known);
  }
  options.rotation = config.rotation;
  sim->driver_ = hal::make_panel_driver(
      config.panel, hal::PanelIo{&sim->link_, &sim->pins_, &sim->clock_}, &options);
  sim->link_.attach(sim->emulator_.get());
  sim->pins_.attach(sim->emulator_.get());
  hal::Panel& panel = sim->driver_->panel();
  sim->framebuffer_.assign(hal::DamageTrackingDisplay::required_bytes(panel), 0);
  hal::DamageOptions damage;
  damage.full_updates = !config.damage_tracking;
  sim->display_ = std::make_unique<hal::DamageTrackingDisplay>(
      panel, sim->framebuffer_.data(), static_cast<uint32_t>(sim->framebuffer_.size()), damage);
  *out = std::move(sim);
  return Result();
}

Result SimulatedDisplay::check_protocol(const char* when) const {
  if (emulator_->error_count() == 0) {
    return Result();
  }
  return Result::error(std::string("simulated ") + config_.panel + ": protocol error(s) " + when +
                       ":\n" + emulator_->error_report());
}

Result SimulatedDisplay::init() {
  const hal::Status s = driver_->panel().init();
  if (!s.ok()) {
    return Result::error(describe(s, "simulated " + config_.panel + ": panel init failed"));
  }
  display_->invalidate();
  frames_ = 0;
  frame_bytes_ = 0;
  return check_protocol("during init");
}

Result SimulatedDisplay::present() { return present_rows(0, display_->height()); }

Result SimulatedDisplay::present_rows(int32_t y0, int32_t rows) {
  const LinkCounters before = link_.counters();
  const hal::Status s = display_->flush_rows(y0, rows);
  if (!s.ok()) {
    return Result::error(describe(s, "simulated " + config_.panel + ": flush failed"));
  }
  const LinkCounters sent = link_.counters() - before;
  const hal::FlushStats& flush = display_->last_flush();
  if (y0 == 0) {
    pending_ = FrameLink{};
    pending_.flush.full_frame = true;
  }
  pending_.link = LinkCounters{
      pending_.link.bytes + sent.bytes,           pending_.link.command_bytes + sent.command_bytes,
      pending_.link.data_bytes + sent.data_bytes, pending_.link.writes + sent.writes,
      pending_.link.transfers + sent.transfers,   pending_.link.dc_changes + sent.dc_changes,
      pending_.link.busy_ns + sent.busy_ns};
  pending_.flush.rects += flush.rects;
  pending_.flush.pixels += flush.pixels;
  pending_.flush.bytes += flush.bytes;
  // A frame of bands went whole when each of its bands went out as one whole rectangle.
  const bool band_whole =
      flush.rects == 1 &&
      flush.pixels == static_cast<uint32_t>(rows) * static_cast<uint32_t>(display_->width());
  pending_.flush.full_frame = pending_.flush.full_frame && band_whole;
  if (y0 + rows == display_->height()) {
    last_ = pending_;
    last_.link_fps = link_fps(config_.sck_hz, static_cast<double>(last_.link.bytes));
    ++frames_;
    frame_bytes_ += last_.link.bytes;
  }
  return check_protocol("in a frame");
}

LinkSummary SimulatedDisplay::summary() const {
  LinkSummary s;
  s.frames = frames_;
  s.bytes = frame_bytes_;
  s.bytes_per_frame =
      frames_ == 0 ? 0.0 : static_cast<double>(frame_bytes_) / static_cast<double>(frames_);
  s.link_fps = link_fps(config_.sck_hz, s.bytes_per_frame);
  const hal::Panel& p = driver_->panel();
  s.full_frame_bytes =
      full_frame_bytes(p.width(), p.height(), p.pixel_format(), p.window_overhead_bytes());
  s.full_frame_link_fps = link_fps(config_.sck_hz, static_cast<double>(s.full_frame_bytes));
  s.pixel_only_fps =
      full_frame_fps(config_.sck_hz, p.width(), p.height(), hal::bits_per_pixel(p.pixel_format()));
  return s;
}

std::string SimulatedDisplay::summary_text() const {
  const LinkSummary s = summary();
  char buf[256];
  const int n =
      std::snprintf(buf, sizeof buf,
                    "%llu frames, %.0f bytes/frame (full frame %llu), link-limited %.1f fps "
                    "(full frames %.1f fps) at %.2f MHz",
                    static_cast<unsigned long long>(s.frames), s.bytes_per_frame,
                    static_cast<unsigned long long>(s.full_frame_bytes), s.link_fps,
                    s.full_frame_link_fps, static_cast<double>(config_.sck_hz) / 1e6);
  return n > 0 ? std::string(buf) : std::string();
}

}  // namespace fxr::host_sim
