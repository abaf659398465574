// A second Cortex-M core as the worker of fxr/dual_band_driver.hpp: a mailbox in RAM that
// both cores see (on the MPS2 AN521 the SSE-200's shared SRAM; on an RP2040 / RP2350 their
// striped SRAM). Core 0 posts a job and a sequence number, core 1 (serve()) runs it and
// posts the number back. No caches are assumed between the cores (none of these parts
// caches its SRAM): DMB orders the job before its number and the job's writes before the
// answer; SEV after each number wakes a core waiting in WFE. Armv6-M and later.
//
// Freestanding: no heap, no libc, no exceptions.
#ifndef FXR_BOARDS_MAILBOX_WORKER_HPP
#define FXR_BOARDS_MAILBOX_WORKER_HPP

#include <stdint.h>

#include "fxr/dual_band_driver.hpp"

namespace fxr::boards {

inline void data_memory_barrier() { __asm__ volatile("dmb" ::: "memory"); }
inline void data_sync_barrier() { __asm__ volatile("dsb" ::: "memory"); }
inline void send_event() { __asm__ volatile("sev" ::: "memory"); }
inline void wait_for_event() { __asm__ volatile("wfe" ::: "memory"); }

/// One mailbox between core 0 (start, wait) and core 1 (serve). Zero-initialised (.bss)
/// before core 1 is released.
class MailboxWorker {
 public:
  /// Core 0: core 1 begins job.run(job.context). One job at a time: wait() before the next.
  void start(const BandJob& job) {
    job_ = job;
    data_memory_barrier();  // the job, and all the caller wrote for it, before its number
    shared(posted_) = shared(posted_) + 1u;
    data_sync_barrier();
    send_event();
  }

  /// Core 0: until core 1 has run the last job; what it wrote is visible after this.
  [[gnu::noinline]] void wait() {
    const uint32_t posted = shared(posted_);
    while (shared(done_) != posted) {
      wait_for_event();
    }
    data_memory_barrier();
  }

  /// Core 1, for ever: run each job posted. `now()` reads core 1's clock: the ticks spent in
  /// jobs add up in busy_ticks() (read by core 0 after wait()).
  template <class Now>
  [[noreturn, gnu::noinline]] void serve(Now now) {
    uint32_t seen = 0;
    for (;;) {
      while (shared(posted_) == seen) {
        wait_for_event();
      }
      data_memory_barrier();  // the job after its number
      ++seen;
      const BandJob job = job_;
      const uint64_t t0 = now();
      job.run(job.context);
      busy_ticks_ += now() - t0;
      data_memory_barrier();  // the job's writes before the answer
      shared(done_) = seen;
      data_sync_barrier();
      send_event();
    }
  }

  /// Core 1's ticks in jobs so far (core 0: after wait()).
  uint64_t busy_ticks() const { return busy_ticks_; }
  /// Jobs posted so far (core 0).
  uint32_t jobs() { return shared(posted_); }

 private:
  // Written by one core and polled by the other: always accessed as volatile (a volatile
  // member would make the constructor run at start-up instead of being zero-initialised).
  static volatile uint32_t& shared(uint32_t& word) {
    return *static_cast<volatile uint32_t*>(&word);
  }

  BandJob job_;
  uint32_t posted_ = 0;
  uint32_t done_ = 0;
  uint64_t busy_ticks_ = 0;
};

}  // namespace fxr::boards

#endif  // FXR_BOARDS_MAILBOX_WORKER_HPP
