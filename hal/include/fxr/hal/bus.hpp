// The bus a panel driver talks through: MIPI-DBI type C style traffic, a command byte with
// D/C low, then parameter and pixel bytes with D/C high (the SSD0323 also sends parameters
// with D/C low; its driver simply writes them at DcLevel::kCommand).
//
// Why a virtual interface: a driver makes one bus call per command or per block of pixel
// bytes, never per pixel, so the indirect call costs nothing measurable, and one driver
// binary then serves spidev, a bare-metal SPI peripheral and the host emulator alike.
// Implementations: host_sim's SimSpiLink, DcPinBus (a raw SPI transport plus a D/C pin,
// for spidev + libgpiod and for MCU peripherals), or your own.
#ifndef FXR_HAL_BUS_HPP
#define FXR_HAL_BUS_HPP

#include <stddef.h>
#include <stdint.h>

#include "fxr/hal/status.hpp"

namespace fxr::hal {

/// The SPI clock of a panel link when none is given (spidev, the simulated link, `fxr run
/// --speed`): 62.5 MHz.
inline constexpr uint32_t kDefaultSpiClockHz = 62'500'000;

/// Level of the D/C line while bytes are sent.
enum class DcLevel : uint8_t { kCommand = 0, kData = 1 };

class Bus {
 public:
  /// Send `count` bytes with D/C held at `dc`. An implementation may split them into several
  /// transfers (spidev's bufsiz, a DMA limit); D/C stays put for all of them and the bytes
  /// go out in order. `count` may be 0 (nothing is sent). A failure is kIoError/kTimeout with
  /// the backend's errno; bytes before the failure may have gone out.
  virtual Status write(DcLevel dc, const uint8_t* bytes, size_t count) = 0;

 protected:
  Bus() = default;
  Bus(const Bus&) = default;
  Bus& operator=(const Bus&) = default;
  Bus(Bus&&) = default;
  Bus& operator=(Bus&&) = default;
  ~Bus() = default;  // not deleted through this interface
};

/// A command byte (D/C low) and its parameters (D/C high): two bus writes, one if no params.
inline Status write_command(Bus& bus, uint8_t command, const uint8_t* params = nullptr,
                            size_t count = 0) {
  FXR_HAL_TRY(bus.write(DcLevel::kCommand, &command, 1));
  if (count == 0) {
    return kOkStatus;
  }
  return bus.write(DcLevel::kData, params, count);
}

}  // namespace fxr::hal

#endif  // FXR_HAL_BUS_HPP
