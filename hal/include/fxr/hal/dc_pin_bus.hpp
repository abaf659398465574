// A Bus built from a raw SPI transport and a D/C pin: the shape of both Linux (spidev for the
// bytes, a libgpiod line for D/C) and most MCUs (an SPI peripheral and a GPIO).
//
// D/C is driven only when it changes (libgpiod: one ioctl per change, never per byte), and
// long writes are cut into transfers of at most SpiTransport::max_transfer_bytes(), rounded
// down to an even count so a 16-bit pixel never straddles two transfers (the kernel's
// mipi_dbi does the same; chip select may drop between them, panels accept it).
#ifndef FXR_HAL_DC_PIN_BUS_HPP
#define FXR_HAL_DC_PIN_BUS_HPP

#include <stddef.h>
#include <stdint.h>

#include "fxr/hal/bus.hpp"
#include "fxr/hal/pins.hpp"

namespace fxr::hal {

/// Bytes out on MOSI, nothing else (chip select is the transport's own, or see DcPinBus).
class SpiTransport {
 public:
  /// One transfer of `count` (>= 1, <= max_transfer_bytes()) bytes. Errors: kIoError + errno.
  virtual Status transfer(const uint8_t* bytes, size_t count) = 0;
  /// Largest transfer the transport takes (spidev: its bufsiz, 4096 by default); >= 2.
  virtual size_t max_transfer_bytes() const = 0;

 protected:
  SpiTransport() = default;
  SpiTransport(const SpiTransport&) = default;
  SpiTransport& operator=(const SpiTransport&) = default;
  SpiTransport(SpiTransport&&) = default;
  SpiTransport& operator=(SpiTransport&&) = default;
  ~SpiTransport() = default;
};

class DcPinBus final : public Bus {
 public:
  /// `pins` must have Pin::kDc. When it also has Pin::kCs, CS is driven low around each
  /// write() (a transport that owns CS leaves Pin::kCs unwired).
  DcPinBus(SpiTransport& transport, Pins& pins) : transport_(&transport), pins_(&pins) {}

  Status write(DcLevel dc, const uint8_t* bytes, size_t count) override;

  /// D/C changes so far (each one a pin write).
  uint32_t dc_changes() const { return dc_changes_; }

 private:
  SpiTransport* transport_;
  Pins* pins_;
  bool dc_known_ = false;
  DcLevel dc_ = DcLevel::kCommand;
  uint32_t dc_changes_ = 0;
};

}  // namespace fxr::hal

#endif  // FXR_HAL_DC_PIN_BUS_HPP
