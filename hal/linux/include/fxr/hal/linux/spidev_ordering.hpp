// Keeping the panel's view in order while SpidevTransport coalesces transfers: bytes held back
// must reach the wire before the next pin change (D/C, reset, backlight, chip select) and
// before any delay (a command's settling time starts when its bytes have gone out). These
// wrappers send the held bytes first, then pass the call on. With coalescing off they only
// pass calls on.
#ifndef FXR_HAL_LINUX_SPIDEV_ORDERING_HPP
#define FXR_HAL_LINUX_SPIDEV_ORDERING_HPP

#include <cstdint>

#include "fxr/hal/clock.hpp"
#include "fxr/hal/linux/spidev_transport.hpp"
#include "fxr/hal/pins.hpp"

namespace fxr::hal::linux_backend {

class SpidevOrderedPins final : public Pins {
 public:
  SpidevOrderedPins(Pins& inner, SpidevTransport& spi) : inner_(&inner), spi_(&spi) {}
  bool has(Pin pin) const override { return inner_->has(pin); }
  Status set(Pin pin, Level level) override {
    FXR_HAL_TRY(spi_->flush_pending());
    return inner_->set(pin, level);
  }

 private:
  Pins* inner_;
  SpidevTransport* spi_;
};

class SpidevOrderedClock final : public Clock {
 public:
  SpidevOrderedClock(Clock& inner, SpidevTransport& spi) : inner_(&inner), spi_(&spi) {}
  uint64_t now_us() override { return inner_->now_us(); }
  Status delay_us(uint32_t us) override {
    FXR_HAL_TRY(spi_->flush_pending());
    return inner_->delay_us(us);
  }

 private:
  Clock* inner_;
  SpidevTransport* spi_;
};

}  // namespace fxr::hal::linux_backend

#endif  // FXR_HAL_LINUX_SPIDEV_ORDERING_HPP
