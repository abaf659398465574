// Time for the datasheet delays. On a board: a timer; on Linux: clock_nanosleep; in the host
// simulator: a clock that just advances (so the emulator can check every delay the driver
// asked for, and a simulated second costs no wall time).
#ifndef FXR_HAL_CLOCK_HPP
#define FXR_HAL_CLOCK_HPP

#include <stdint.h>

#include "fxr/hal/status.hpp"

namespace fxr::hal {

class Clock {
 public:
  /// Monotonic time in microseconds from an arbitrary start.
  virtual uint64_t now_us() = 0;
  /// Wait at least `us` microseconds.
  virtual Status delay_us(uint32_t us) = 0;

 protected:
  Clock() = default;
  Clock(const Clock&) = default;
  Clock& operator=(const Clock&) = default;
  Clock(Clock&&) = default;
  Clock& operator=(Clock&&) = default;
  ~Clock() = default;
};

/// Wait at least `ms` milliseconds (any value: long waits go in one-second steps).
inline Status delay_ms(Clock& clock, uint32_t ms) {
  while (ms > 1000u) {
    FXR_HAL_TRY(clock.delay_us(1000000u));
    ms -= 1000u;
  }
  return clock.delay_us(ms * 1000u);
}

}  // namespace fxr::hal

#endif  // FXR_HAL_CLOCK_HPP
