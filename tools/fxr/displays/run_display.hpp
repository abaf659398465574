// Where `fxr run` sends its frames: a simulated panel (driver + emulator, the glass is known),
// a real SPI panel on spidev + libgpiod, or a GUD USB display. The run loop renders into
// display(), calls present() once per frame and, when that fails, recover() before the next
// frame (SPI: nothing to do, the next frame goes out whole; GUD: wait for the replug).
#ifndef FXR_TOOLS_RUN_DISPLAY_HPP
#define FXR_TOOLS_RUN_DISPLAY_HPP

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "fxr/hal/display.hpp"
#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/status.hpp"
#include "options/run_config.hpp"

namespace fxr::host_sim {
class SimulatedDisplay;
}

namespace fxr::tools {

using host_sim::Status;

class RunDisplay {
 public:
  RunDisplay() = default;
  RunDisplay(const RunDisplay&) = delete;
  RunDisplay& operator=(const RunDisplay&) = delete;
  virtual ~RunDisplay() = default;

  virtual hal::Display& display() = 0;
  /// Send what changed since the last present; the message names the device and the fix.
  virtual Status present() = 0;
  /// After a failed present(): make the next one possible (and whole). An error ends the run.
  virtual Status recover(std::ostream& err) = 0;
  /// What the glass shows (simulated panels only).
  virtual std::optional<host_sim::Image> glass() const { return std::nullopt; }
  /// The simulated display behind a simulated panel (null for real ones): the run streams
  /// bands to it and times them on the band pipeline.
  virtual host_sim::SimulatedDisplay* simulated() { return nullptr; }
  /// "simulated st7789-240x240", "st7789-240x240 on /dev/spidev0.0", "GUD display 1d50:614d".
  virtual std::string name() const = 0;
  /// One or more lines of link figures (bytes, transfers per frame), without a final newline.
  virtual std::string summary_text() const = 0;
};

/// Knobs the tests turn; the defaults are the command's.
struct RunDisplayTuning {
  uint32_t reconnect_timeout_ms = 60'000;  ///< GUD: how long to wait for a replug
  uint32_t reconnect_poll_ms = 250;
  bool coalesce_spi = true;  ///< SPI: join small transfers into bufsiz messages
};

/// The full module name for `name`: "st7789" -> "st7789-240x240" (the first module of that
/// driver), a full name stays. Empty when unknown.
std::string resolve_panel_name(const std::string& name);

/// A simulated panel (no --spi): errors list the known names.
Status make_simulated_display(const std::string& panel, const DisplaySettings& settings,
                              bool full_frames, std::unique_ptr<RunDisplay>* out);

/// A real panel on settings.spi (+ dc, reset, backlight lines). Errors name the device, line
/// and fix. Unavailable (an error saying so) when built without libgpiod.
Status make_spi_panel_display(const std::string& panel, const DisplaySettings& settings,
                              bool full_frames, const RunDisplayTuning& tuning,
                              std::unique_ptr<RunDisplay>* out);

/// The first GUD USB display (or the one settings.usb selects). Unavailable (an error saying
/// so) when built without libusb/liblz4.
Status make_gud_display(const DisplaySettings& settings, const RunDisplayTuning& tuning,
                        std::unique_ptr<RunDisplay>* out);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_RUN_DISPLAY_HPP
