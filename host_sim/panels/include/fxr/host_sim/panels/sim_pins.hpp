// Simulated pins: reset and backlight changes go to the panel emulator with the simulated
// time, so it can check the reset pulse and show the backlight. Which pins are wired is up to
// the test (no reset pin: the driver must reset in software).
#ifndef FXR_HOST_SIM_PANELS_SIM_PINS_HPP
#define FXR_HOST_SIM_PANELS_SIM_PINS_HPP

#include <cstdint>

#include "fxr/hal/pins.hpp"
#include "fxr/host_sim/panels/panel_emulator.hpp"
#include "fxr/host_sim/panels/sim_clock.hpp"

namespace fxr::host_sim {

class SimPins final : public hal::Pins {
 public:
  explicit SimPins(SimClock& clock, bool reset_wired = true, bool backlight_wired = true)
      : clock_(&clock) {
    wired_[static_cast<int>(hal::Pin::kReset)] = reset_wired;
    wired_[static_cast<int>(hal::Pin::kBacklight)] = backlight_wired;
  }

  void attach(PanelEmulator* emulator) {
    emulator_ = emulator;
    if (emulator_ != nullptr) {
      emulator_->set_backlight_wired(has(hal::Pin::kBacklight));
    }
  }
  void set_wired(hal::Pin pin, bool wired) { wired_[static_cast<int>(pin)] = wired; }

  bool has(hal::Pin pin) const override { return wired_[static_cast<int>(pin)]; }
  hal::Status set(hal::Pin pin, hal::Level level) override {
    if (!has(pin)) {
      return hal::Status::error(hal::StatusCode::kNotSupported);
    }
    level_[static_cast<int>(pin)] = level;
    ++changes_;
    if (emulator_ != nullptr) {
      emulator_->set_pin(pin, level, clock_->now_ns());
    }
    return hal::kOkStatus;
  }

  hal::Level level(hal::Pin pin) const { return level_[static_cast<int>(pin)]; }
  uint64_t changes() const { return changes_; }

 private:
  SimClock* clock_;
  PanelEmulator* emulator_ = nullptr;
  bool wired_[4] = {false, false, false, false};
  hal::Level level_[4] = {hal::Level::kHigh, hal::Level::kLow, hal::Level::kLow, hal::Level::kHigh};
  uint64_t changes_ = 0;
};

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_PANELS_SIM_PINS_HPP
