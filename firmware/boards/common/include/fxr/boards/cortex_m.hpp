// Register access and the SysTick tick shared by the QEMU Cortex-M boards (the text writer
// is fxr/boards/text_out.hpp).
// Freestanding: no libc, no heap; header-only so each board's main.cpp pulls in what it uses.
#ifndef FXR_BOARDS_CORTEX_M_HPP
#define FXR_BOARDS_CORTEX_M_HPP

#include <stdint.h>

#include "fxr/boards/text_out.hpp"
#include "fxr/hal/clock.hpp"

namespace fxr::boards {

inline volatile uint32_t& reg(uint32_t address) {
  return *reinterpret_cast<volatile uint32_t*>(static_cast<uintptr_t>(address));
}

/// SysTick on the processor clock, free running over its 24 bits; the wrap interrupt
/// (SysTick_Handler, which the board forwards to on_wrap()) extends it to 64 bits.
class SysTickClock final : public hal::Clock {
 public:
  static constexpr uint32_t kCtrl = 0xE000E010u;
  static constexpr uint32_t kLoad = 0xE000E014u;
  static constexpr uint32_t kVal = 0xE000E018u;
  static constexpr uint32_t kPeriod = 1u << 24;

  /// `core_hz`: the processor clock SysTick counts (QEMU's board model decides it).
  explicit constexpr SysTickClock(uint32_t core_hz) : ticks_per_us_(core_hz / 1000000u) {}

  void start() {
    reg(kCtrl) = 0;
    reg(kLoad) = kPeriod - 1u;
    reg(kVal) = 0;
    reg(kCtrl) = 7u;  // enable, interrupt on wrap, processor clock
    // The counter loads LOAD on its first tick; until then VAL reads 0. Bounded wait.
    for (uint32_t i = 0; i < 100000u && (reg(kVal) & (kPeriod - 1u)) == 0u; ++i) {
    }
  }
  void on_wrap() { wraps() = wraps() + 1u; }

  /// Processor-clock ticks since start().
  uint64_t ticks() {
    for (;;) {
      const uint32_t before = wraps();
      const uint32_t value = reg(kVal) & (kPeriod - 1u);
      if (before == wraps()) {
        return uint64_t{before} * kPeriod + (kPeriod - 1u - value);
      }
    }
  }
  uint64_t now_us() override { return ticks() / (ticks_per_us_ == 0 ? 1u : ticks_per_us_); }
  hal::Status delay_us(uint32_t us) override {
    const uint64_t end = now_us() + us;
    while (now_us() < end) {
    }
    return hal::kOkStatus;
  }

 private:
  // Written by the SysTick interrupt: always accessed as volatile (a volatile member would
  // make the constructor run at start-up instead of being constant-initialised).
  volatile uint32_t& wraps() { return *static_cast<volatile uint32_t*>(&wraps_); }

  uint32_t ticks_per_us_;
  uint32_t wraps_ = 0;
};

}  // namespace fxr::boards

#endif  // FXR_BOARDS_CORTEX_M_HPP
