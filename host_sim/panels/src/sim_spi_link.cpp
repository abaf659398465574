#include "fxr/host_sim/panels/sim_spi_link.hpp"

#include "fxr/host_sim/panels/link_budget.hpp"

namespace fxr::host_sim {

SimSpiLink::SimSpiLink(SimClock& clock, uint64_t sck_hz, size_t max_transfer_bytes,
                       uint64_t transfer_gap_ns)
    : clock_(&clock),
      sck_hz_(sck_hz),
      max_transfer_(max_transfer_bytes == 0 ? SIZE_MAX : max_transfer_bytes),
      gap_ns_(transfer_gap_ns) {}

hal::Status SimSpiLink::write(hal::DcLevel dc, const uint8_t* bytes, size_t count) {
  if (count == 0) {
    return hal::kOkStatus;
  }
  if (bytes == nullptr) {
    return hal::Status::error(hal::StatusCode::kInvalidArgument);
  }
  if (fail_armed_ && fail_at_ < counters_.bytes + count) {
    fail_armed_ = false;
    return hal::Status::error(hal::StatusCode::kIoError, fail_errno_);
  }
  if (!dc_known_ || dc != dc_) {
    ++counters_.dc_changes;
    dc_known_ = true;
    dc_ = dc;
  }
  ++counters_.writes;
  for (size_t done = 0; done < count;) {
    const size_t n = count - done < max_transfer_ ? count - done : max_transfer_;
    if (emulator_ != nullptr) {
      emulator_->receive(dc, bytes + done, n, clock_->now_ns());
    }
    if (recording_on_) {
      for (size_t i = 0; i < n; ++i) {
        recording_.push_back(RecordedByte{dc, bytes[done + i]});
      }
    }
    const uint64_t ns = transfer_ns(sck_hz_, n) + gap_ns_;
    clock_->advance_ns(ns);
    counters_.busy_ns += ns;
    ++counters_.transfers;
    done += n;
  }
  counters_.bytes += count;
  (dc == hal::DcLevel::kCommand ? counters_.command_bytes : counters_.data_bytes) += count;
  return hal::kOkStatus;
}

}  // namespace fxr::host_sim
