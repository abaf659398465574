// What the real displays (spidev panels, GUD) share: bands go into the device's HAL display
// (its frame buffer, damage tracked), present() flushes what changed, and a failed flush is
// reported, recovered from and sent again whole; the host clock splits render and send time.
#ifndef FXR_TOOLS_DEVICE_DISPLAY_HPP
#define FXR_TOOLS_DEVICE_DISPLAY_HPP

#include <ostream>
#include <string>

#include "displays/host_timing.hpp"
#include "displays/run_display.hpp"
#include "fxr/hal/display.hpp"

namespace fxr::tools {

class DeviceRunDisplay : public RunDisplay {
 public:
  int32_t width() const final;
  int32_t height() const final;
  FormatId format() const final;
  void begin_frame() final { clock_.start(); }
  Result take_band(const Band& band) final;
  Result present(std::ostream& err) final;
  std::string figures_text(uint32_t frames, uint64_t fragments_per_frame) const final;

 protected:
  /// The device's HAL display: bands go in, flush() sends them.
  virtual hal::Display& display() = 0;
  virtual const hal::Display& display() const = 0;
  /// Send what changed since the last flush; the message names the device and the fix.
  virtual Result flush() = 0;
  /// After a failed flush(): make the next one possible (and whole). An error ends the run.
  virtual Result recover(std::ostream& err) = 0;
  /// One or more lines of link figures (bytes, transfers per frame), without a final newline.
  virtual std::string summary_text() const = 0;

 private:
  Stopwatch clock_;
  double render_seconds_ = 0;
  double send_seconds_ = 0;
  uint32_t failures_ = 0;  ///< failed flushes in a row
};

}  // namespace fxr::tools

#endif  // FXR_TOOLS_DEVICE_DISPLAY_HPP
