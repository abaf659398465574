// A simulated SPI link: a hal::Bus that hands every byte to a panel emulator with its D/C level
// and arrival time, counts bytes, transfers and D/C changes, and advances the simulated clock
// by the SCK time (bytes * 8 / f_SCK, plus an optional gap per transfer), so the clock after a
// frame says what that frame costs on the wire.
//
// Transfers: a write() of n bytes is ceil(n / max_transfer_bytes) SPI transfers, as spidev
// (bufsiz, 4096 by default) or a DMA limit would cut it.
#ifndef FXR_HOST_SIM_PANELS_SIM_SPI_LINK_HPP
#define FXR_HOST_SIM_PANELS_SIM_SPI_LINK_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fxr/hal/bus.hpp"
#include "fxr/host_sim/panels/panel_emulator.hpp"
#include "fxr/host_sim/panels/sim_clock.hpp"

namespace fxr::host_sim {

struct LinkCounters {
  uint64_t bytes = 0;
  uint64_t command_bytes = 0;  ///< sent with D/C low
  uint64_t data_bytes = 0;     ///< sent with D/C high
  uint64_t writes = 0;         ///< Bus::write() calls
  uint64_t transfers = 0;      ///< SPI transfers (writes cut at max_transfer_bytes)
  uint64_t dc_changes = 0;
  uint64_t busy_ns = 0;  ///< SCK time plus transfer gaps

  LinkCounters operator-(const LinkCounters& o) const {
    return LinkCounters{bytes - o.bytes,           command_bytes - o.command_bytes,
                        data_bytes - o.data_bytes, writes - o.writes,
                        transfers - o.transfers,   dc_changes - o.dc_changes,
                        busy_ns - o.busy_ns};
  }
};

struct RecordedByte {
  hal::DcLevel dc;
  uint8_t value;
};

class SimSpiLink final : public hal::Bus {
 public:
  SimSpiLink(SimClock& clock, uint64_t sck_hz, size_t max_transfer_bytes = 4096,
             uint64_t transfer_gap_ns = 0);

  /// The emulator receiving the bytes (may be null: bytes are only counted).
  void attach(PanelEmulator* emulator) { emulator_ = emulator; }
  hal::Status write(hal::DcLevel dc, const uint8_t* bytes, size_t count) override;

  const LinkCounters& counters() const { return counters_; }
  uint64_t sck_hz() const { return sck_hz_; }
  size_t max_transfer_bytes() const { return max_transfer_; }

  /// Fail the write that would carry byte number `index` (counting from 0 over the link's
  /// life) with kIoError and `errno_value`; nothing of that write is sent. For error paths.
  void fail_at_byte(uint64_t index, int32_t errno_value = 5 /* EIO */) {
    fail_at_ = index;
    fail_errno_ = errno_value;
    fail_armed_ = true;
  }

  /// Keep every byte (off by default; tests of exact streams).
  void set_recording(bool on) { recording_on_ = on; }
  const std::vector<RecordedByte>& recording() const { return recording_; }
  void clear_recording() { recording_.clear(); }

 private:
  SimClock* clock_;
  PanelEmulator* emulator_ = nullptr;
  uint64_t sck_hz_;
  size_t max_transfer_;
  uint64_t gap_ns_;
  LinkCounters counters_;
  bool dc_known_ = false;
  hal::DcLevel dc_ = hal::DcLevel::kCommand;
  bool fail_armed_ = false;
  uint64_t fail_at_ = 0;
  int32_t fail_errno_ = 0;
  bool recording_on_ = false;
  std::vector<RecordedByte> recording_;
};

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_PANELS_SIM_SPI_LINK_HPP
