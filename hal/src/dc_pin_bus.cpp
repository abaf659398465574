#include "fxr/hal/dc_pin_bus.hpp"

namespace fxr::hal {

Status DcPinBus::write(DcLevel dc, const uint8_t* bytes, size_t count) {
  if (count == 0) {
    return kOkStatus;
  }
  if (bytes == nullptr) {
    return Status::error(StatusCode::kInvalidArgument);
  }
  if (!dc_known_ || dc != dc_) {
    FXR_HAL_TRY(pins_->set(Pin::kDc, dc == DcLevel::kData ? Level::kHigh : Level::kLow));
    dc_known_ = true;
    dc_ = dc;
    ++dc_changes_;
  }
  size_t chunk = transport_->max_transfer_bytes() & ~size_t{1};
  if (chunk < 2) {
    return Status::error(StatusCode::kInvalidArgument);
  }
  const bool drive_cs = pins_->has(Pin::kCs);
  if (drive_cs) {
    FXR_HAL_TRY(pins_->set(Pin::kCs, Level::kLow));
  }
  Status result = kOkStatus;
  for (size_t done = 0; done < count && result.ok();) {
    const size_t n = count - done < chunk ? count - done : chunk;
    result = transport_->transfer(bytes + done, n);
    done += n;
  }
  if (drive_cs) {
    const Status released = pins_->set(Pin::kCs, Level::kHigh);
    if (result.ok()) {
      result = released;
    }
  }
  return result;
}

}  // namespace fxr::hal
