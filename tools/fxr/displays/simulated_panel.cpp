#include "displays/run_display.hpp"

#include "fxr/host_sim/panels/panel_catalog.hpp"
#include "fxr/host_sim/panels/simulated_display.hpp"

namespace fxr::tools {
namespace {

hal::Rotation rotation_of(uint32_t degrees) {
  return degrees == 90    ? hal::Rotation::k90
         : degrees == 180 ? hal::Rotation::k180
         : degrees == 270 ? hal::Rotation::k270
                          : hal::Rotation::k0;
}

class SimulatedRunDisplay final : public RunDisplay {
 public:
  explicit SimulatedRunDisplay(std::unique_ptr<host_sim::SimulatedDisplay> sim)
      : sim_(std::move(sim)) {}
  hal::Display& display() override { return sim_->display(); }
  Status present() override { return sim_->present(); }
  Status recover(std::ostream&) override {
    return Status::error("simulated " + sim_->config().panel + ": the emulator has no recovery");
  }
  std::optional<host_sim::Image> glass() const override { return sim_->glass(); }
  host_sim::SimulatedDisplay* simulated() override { return sim_.get(); }
  std::string name() const override { return "simulated " + sim_->config().panel; }
  std::string summary_text() const override { return "link " + sim_->summary_text(); }

 private:
  std::unique_ptr<host_sim::SimulatedDisplay> sim_;
};

}  // namespace

std::string resolve_panel_name(const std::string& name) {
  const std::vector<std::string> names = host_sim::panel_driver_names();
  for (const std::string& n : names) {
    if (n == name) {
      return n;
    }
  }
  for (const std::string& n : names) {  // a driver name: its first (most common) module
    if (n.size() > name.size() && n.compare(0, name.size(), name) == 0 && n[name.size()] == '-') {
      return n;
    }
  }
  return std::string();
}

Status make_simulated_display(const std::string& panel, const DisplaySettings& settings,
                              bool full_frames, std::unique_ptr<RunDisplay>* out) {
  host_sim::SimulatedDisplayConfig config;
  const std::string resolved = resolve_panel_name(panel);
  config.panel = resolved.empty() ? panel : resolved;  // unknown: create() lists the names
  config.sck_hz = settings.speed_hz.value_or(62'500'000);
  config.rotation = rotation_of(settings.rotate.value_or(0));
  config.damage_tracking = !full_frames;
  std::unique_ptr<host_sim::SimulatedDisplay> sim;
  Status s = host_sim::SimulatedDisplay::create(config, &sim);
  if (!s.ok()) {
    return Status::error("fxr run: " + s.message() + "; or --display gud, or --display file");
  }
  s = sim->init();
  if (!s.ok()) {
    return s;
  }
  *out = std::make_unique<SimulatedRunDisplay>(std::move(sim));
  return Status();
}

#ifndef FXR_HAVE_SPI_PANELS
Status make_spi_panel_display(const std::string&, const DisplaySettings& settings, bool,
                              const RunDisplayTuning&, std::unique_ptr<RunDisplay>*) {
  return Status::error("fxr run: --spi " + settings.spi.value_or("") +
                       ": this fxr was built without libgpiod (apt-get install libgpiod-dev "
                       "and rebuild) - no real SPI panels");
}
#endif

#ifndef FXR_HAVE_GUD
Status make_gud_display(const DisplaySettings&, const RunDisplayTuning&,
                        std::unique_ptr<RunDisplay>*) {
  return Status::error(
      "fxr run: --display gud: this fxr was built without libusb-1.0 and liblz4 "
      "(apt-get install libusb-1.0-0-dev liblz4-dev and rebuild)");
}
#endif

}  // namespace fxr::tools
