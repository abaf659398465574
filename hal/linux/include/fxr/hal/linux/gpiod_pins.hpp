// Pins on GPIO character-device lines through libgpiod: D/C, reset, backlight and (rarely)
// chip select, each named "gpiochip0:24" (chip name or /dev path, line offset). libgpiod 1.6
// (Debian 12) or 2.x, chosen at configure time (hal/linux/CMakeLists.txt).
//
// All lines are requested as outputs at open() with their idle levels: reset high (not in
// reset), D/C low, backlight low (off until the panel's init switches it on), CS high. Each
// set() is one ioctl. Failures carry the errno in Status::detail and a message in
// last_error() naming the line and the fix (no such chip, permission, line in use - and by
// whom, offset out of range).
#ifndef FXR_HAL_LINUX_GPIOD_PINS_HPP
#define FXR_HAL_LINUX_GPIOD_PINS_HPP

#include <cstdint>
#include <memory>
#include <string>

#include "fxr/hal/pins.hpp"

namespace fxr::hal::linux_backend {

struct GpioLine {
  std::string chip;  ///< "gpiochip0" or a path "/dev/gpiochip0"; empty = not wired
  uint32_t offset = 0;

  bool wired() const { return !chip.empty(); }
  /// The chip's device path ("/dev/gpiochip0").
  std::string chip_path() const;
  /// "gpiochip0:24".
  std::string text() const;
};

/// Parse "gpiochip0:24" or "/dev/gpiochip0:24". False (and `error` says why) when malformed.
bool parse_gpio_line(const std::string& text, GpioLine* line, std::string* error);

struct GpiodPinsConfig {
  GpioLine dc;
  GpioLine reset;
  GpioLine backlight;
  GpioLine cs;
  std::string consumer = "fxr";  ///< the name other programs see (gpioinfo)
};

/// "GPIO gpiochip0:24 (D/C): <what>: <strerror> (ENAME). <fix>".
std::string describe_gpio_error(const GpioLine& line, const char* role, const std::string& what,
                                int err, const std::string& holder = std::string());

/// libgpiod version the backend was built against ("1.6.3").
const char* gpiod_library_version();

class GpiodPins final : public Pins {
 public:
  GpiodPins();
  GpiodPins(const GpiodPins&) = delete;
  GpiodPins& operator=(const GpiodPins&) = delete;
  GpiodPins(GpiodPins&&) = delete;
  GpiodPins& operator=(GpiodPins&&) = delete;
  ~GpiodPins();

  /// Request every wired line. On failure no line stays requested.
  Status open(const GpiodPinsConfig& config);
  void close();

  bool has(Pin pin) const override;
  Status set(Pin pin, Level level) override;

  const std::string& last_error() const { return last_error_; }
  /// Forget the last failure, so a caller can tell whether the next call failed here.
  void clear_error() { last_error_.clear(); }
  /// Successful set() calls so far, per pin.
  uint32_t sets(Pin pin) const { return sets_[static_cast<int>(pin)]; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string last_error_;
  uint32_t sets_[4] = {};
};

}  // namespace fxr::hal::linux_backend

#endif  // FXR_HAL_LINUX_GPIOD_PINS_HPP
