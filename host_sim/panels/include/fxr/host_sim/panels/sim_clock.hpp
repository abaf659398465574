// A simulated clock: time moves only when someone asks it to (a driver's delay, a byte on the
// simulated link), so a 120 ms datasheet wait costs no wall time and the emulators can check
// every delay against it, to the nanosecond.
#ifndef FXR_HOST_SIM_PANELS_SIM_CLOCK_HPP
#define FXR_HOST_SIM_PANELS_SIM_CLOCK_HPP

#include <cstdint>

#include "fxr/hal/clock.hpp"

namespace fxr::host_sim {

class SimClock final : public hal::Clock {
 public:
  uint64_t now_us() override { return now_ns_ / 1000u; }
  hal::Status delay_us(uint32_t us) override {
    now_ns_ += uint64_t{us} * 1000u;
    delayed_ns_ += uint64_t{us} * 1000u;
    return hal::kOkStatus;
  }

  uint64_t now_ns() const { return now_ns_; }
  void advance_ns(uint64_t ns) { now_ns_ += ns; }
  /// Time spent in delay_us() (the rest is link time).
  uint64_t delayed_ns() const { return delayed_ns_; }

 private:
  uint64_t now_ns_ = 0;
  uint64_t delayed_ns_ = 0;
};

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_PANELS_SIM_CLOCK_HPP
