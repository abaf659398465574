// Clock on CLOCK_MONOTONIC: now_us() from clock_gettime, delay_us() with clock_nanosleep
// (restarted after signals until the whole time has passed).
#ifndef FXR_HAL_LINUX_LINUX_CLOCK_HPP
#define FXR_HAL_LINUX_LINUX_CLOCK_HPP

#include <cstdint>

#include "fxr/hal/clock.hpp"

namespace fxr::hal::linux_backend {

class LinuxClock final : public Clock {
 public:
  uint64_t now_us() override;
  Status delay_us(uint32_t us) override;
};

}  // namespace fxr::hal::linux_backend

#endif  // FXR_HAL_LINUX_LINUX_CLOCK_HPP
