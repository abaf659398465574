// The instruction clock of the QEMU RISC-V boards: minstret, the retired-instruction counter
// (one tick an instruction; under -icount shift=0 QEMU returns its instruction count).
// Freestanding, header-only.
#ifndef FXR_BOARDS_RISCV_HPP
#define FXR_BOARDS_RISCV_HPP

#include <stdint.h>

#include "fxr/boards/text_out.hpp"
#include "fxr/hal/clock.hpp"

namespace fxr::boards {

class InstretClock final : public hal::Clock {
 public:
  /// `insn_hz`: instructions a second (under -icount shift=0, 10^9: one a nanosecond).
  explicit constexpr InstretClock(uint32_t insn_hz) : per_us_(insn_hz / 1000000u) {}

  void start() {}
  /// Instructions retired so far (64 bits from two 32-bit halves, read until they agree).
  uint64_t ticks() {
    for (;;) {
      uint32_t hi = 0;
      uint32_t lo = 0;
      uint32_t hi2 = 0;
      // Zicsr, which binutils wants named apart from rv32imac.
      __asm__ volatile(
          ".option push\n\t.option arch, +zicsr\n\t"
          "csrr %0, minstreth\n\tcsrr %1, minstret\n\tcsrr %2, minstreth\n\t"
          ".option pop"
          : "=r"(hi), "=r"(lo), "=r"(hi2));
      if (hi == hi2) {
        return (uint64_t{hi} << 32) | lo;
      }
    }
  }
  uint64_t now_us() override { return ticks() / (per_us_ == 0 ? 1u : per_us_); }
  hal::Status delay_us(uint32_t us) override {
    const uint64_t end = now_us() + us;
    while (now_us() < end) {
    }
    return hal::kOkStatus;
  }

 private:
  uint32_t per_us_;
};

}  // namespace fxr::boards

#endif  // FXR_BOARDS_RISCV_HPP
