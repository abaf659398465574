// Output pins beside the bus: reset, backlight, D/C and chip select where the bus does not
// own them. Levels are electrical (kLow = 0 V); the reset line is active low on every panel
// here. A panel with its backlight switched by an active-low transistor says so in
// PanelOptions::backlight_active_low.
#ifndef FXR_HAL_PINS_HPP
#define FXR_HAL_PINS_HPP

#include <stdint.h>

#include "fxr/hal/status.hpp"

namespace fxr::hal {

enum class Pin : uint8_t { kReset, kBacklight, kDc, kCs };
enum class Level : uint8_t { kLow = 0, kHigh = 1 };

constexpr Level level_of(bool high) { return high ? Level::kHigh : Level::kLow; }

class Pins {
 public:
  /// True when `pin` is wired. A driver without a reset pin resets in software; without a
  /// backlight pin, backlight calls succeed and do nothing.
  virtual bool has(Pin pin) const = 0;
  /// Drive `pin`. kNotSupported when it is not wired; a backend failure is kIoError + errno.
  /// Each call may be a system call (libgpiod: one ioctl), so drivers never call it per pixel.
  virtual Status set(Pin pin, Level level) = 0;

 protected:
  Pins() = default;
  Pins(const Pins&) = default;
  Pins& operator=(const Pins&) = default;
  Pins(Pins&&) = default;
  Pins& operator=(Pins&&) = default;
  ~Pins() = default;
};

/// No pins wired at all (reset in software, backlight always on, D/C and CS owned by the bus).
class NoPins final : public Pins {
 public:
  bool has(Pin /*pin*/) const override { return false; }
  Status set(Pin /*pin*/, Level /*level*/) override {
    return Status::error(StatusCode::kNotSupported);
  }
};

}  // namespace fxr::hal

#endif  // FXR_HAL_PINS_HPP
