#include "fxr/hal/linux/linux_clock.hpp"

#include <time.h>

#include <cerrno>

namespace fxr::hal::linux_backend {

uint64_t LinuxClock::now_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000u + static_cast<uint64_t>(ts.tv_nsec) / 1000u;
}

Status LinuxClock::delay_us(uint32_t us) {
  timespec until{};
  clock_gettime(CLOCK_MONOTONIC, &until);
  until.tv_sec += static_cast<time_t>(us / 1000000u);
  until.tv_nsec += static_cast<long>(us % 1000000u) * 1000;
  if (until.tv_nsec >= 1000000000) {
    until.tv_sec += 1;
    until.tv_nsec -= 1000000000;
  }
  int r;
  do {
    r = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr);
  } while (r == EINTR);
  return r == 0 ? kOkStatus : Status::error(StatusCode::kIoError, r);
}

}  // namespace fxr::hal::linux_backend
