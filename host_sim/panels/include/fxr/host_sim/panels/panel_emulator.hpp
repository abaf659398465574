// The base of the panel emulators: a controller model fed with the bytes and pin changes that
// reach the panel, which shows what the glass would show and reports protocol mistakes.
//
// The emulators are written from each controller's documented behaviour
// (docs/displays.md), never from the drivers, so a driver's mistake is not mirrored by its
// emulator. Every byte that reaches the panel has an offset (0, 1, 2 ... in arrival order,
// whatever its D/C level); each protocol error names the offset of the byte that broke the
// rule.
//
// Rules every emulator checks (the controller-specific ones are in each emulator's header):
//   * the reset pulse lasts at least 20 us (the kernel's mipi_dbi_hw_reset);
//   * no byte arrives while the reset line is low.
#ifndef FXR_HOST_SIM_PANELS_PANEL_EMULATOR_HPP
#define FXR_HOST_SIM_PANELS_PANEL_EMULATOR_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/hal/bus.hpp"
#include "fxr/hal/pins.hpp"
#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/result.hpp"

namespace fxr::host_sim {

enum class ProtocolErrorKind {
  kUnknownCommand,          ///< an opcode this controller does not have
  kMissingParameters,       ///< the next command (or data) came before all parameters
  kUnexpectedData,          ///< data bytes no command asked for
  kPixelsBeforeWindow,      ///< pixel data before both window commands since reset
  kWindowOutsideRam,        ///< a window reaching outside the RAM, or start after end
  kTooSoon,                 ///< a command inside a datasheet delay
  kBytesDuringReset,        ///< bytes while the reset line is low
  kResetPulseTooShort,      ///< reset low for less than the minimum
  kUnsupportedPixelFormat,  ///< a pixel format this controller (or interface) cannot take
  kIncompletePixel,         ///< a pixel stream ended in the middle of a pixel
  kLocked,                  ///< a command the controller's command lock refuses
};

const char* protocol_error_kind_name(ProtocolErrorKind kind);

struct ProtocolError {
  ProtocolErrorKind kind;
  uint64_t offset;      ///< of the byte that broke the rule
  std::string message;  ///< what happened and what the controller needs
};

/// The reset pulse minimum every emulator checks (the kernel pulses 20 us).
constexpr uint64_t kMinResetPulseNs = 20'000;

class PanelEmulator {
 public:
  PanelEmulator(const PanelEmulator&) = delete;
  PanelEmulator& operator=(const PanelEmulator&) = delete;
  PanelEmulator(PanelEmulator&&) = delete;
  PanelEmulator& operator=(PanelEmulator&&) = delete;
  virtual ~PanelEmulator() = default;

  /// Bytes as they reach the panel, with the D/C level and the time the first one arrived.
  void receive(hal::DcLevel dc, const uint8_t* bytes, size_t count, uint64_t time_ns);
  /// A pin change (reset and backlight matter; D/C and CS come with the bytes).
  void set_pin(hal::Pin pin, hal::Level level, uint64_t time_ns);

  virtual const char* controller() const = 0;
  /// Visible glass size at its native orientation.
  virtual int32_t glass_width() const = 0;
  virtual int32_t glass_height() const = 0;
  /// What the glass shows now: RGB (or grey for a grey panel), 8 bits per sample; black where
  /// it is dark (reset, asleep, display off, backlight off) or not visible (round panels).
  virtual Image glass() const = 0;
  /// False for pixels of the rectangle that are not on the glass (corners of a round panel).
  virtual bool visible(int32_t /*gx*/, int32_t /*gy*/) const { return true; }

  /// Glass as a PNG, PPM or PGM file (by extension).
  Result write_glass(const std::string& path) const;

  /// When the backlight pin is wired, the glass is dark until it goes high.
  void set_backlight_wired(bool wired) { backlight_wired_ = wired; }
  bool backlight_on() const { return !backlight_wired_ || backlight_high_; }

  const std::vector<ProtocolError>& errors() const { return errors_; }
  /// Errors beyond the first kMaxErrors are counted, not kept.
  uint64_t error_count() const { return error_count_; }
  /// One line per kept error: "offset 1234: TooSoon: ...".
  std::string error_report() const;
  void clear_errors() {
    errors_.clear();
    error_count_ = 0;
  }
  uint64_t bytes_received() const { return offset_; }

  static constexpr size_t kMaxErrors = 64;

 protected:
  PanelEmulator() = default;

  virtual void on_byte(hal::DcLevel dc, uint8_t byte, uint64_t offset, uint64_t time_ns) = 0;
  /// The reset line went high again after a low pulse: the controller's reset state.
  virtual void on_reset(uint64_t time_ns) = 0;

  void report(ProtocolErrorKind kind, uint64_t offset, std::string message);
  bool in_reset() const { return reset_low_; }

 private:
  uint64_t offset_ = 0;
  bool reset_low_ = false;
  uint64_t reset_low_since_ns_ = 0;
  bool reset_bytes_reported_ = false;
  bool backlight_wired_ = false;
  bool backlight_high_ = false;
  std::vector<ProtocolError> errors_;
  uint64_t error_count_ = 0;
};

/// Colour filter and mounting facts of one module: where the visible glass sits in the
/// controller's RAM and how the module shows it.
struct GlassSpec {
  int32_t width = 0;         ///< visible columns, native orientation
  int32_t height = 0;        ///< visible rows
  int32_t ram_x = 0;         ///< first visible RAM column
  int32_t ram_y = 0;         ///< first visible RAM row
  bool mirror_x = false;     ///< the glass shows RAM columns right to left
  bool mirror_y = false;     ///< ... RAM rows bottom to top
  bool bgr_filters = false;  ///< filters in B-G-R order: the controller's swap bit must be set
  bool inverted = false;     ///< IPS glass: shows inverted unless inversion is switched on
  bool round = false;        ///< only the inscribed circle is glass
};

/// 6-bit and 5-bit channels to 8 bits by repeating their high bits (v6 << 2 | v6 >> 4), so the
/// top bits of a glass sample are exactly the value the controller holds.
constexpr uint8_t expand6(uint32_t v) { return static_cast<uint8_t>((v << 2) | (v >> 4)); }
constexpr uint8_t expand5(uint32_t v) { return static_cast<uint8_t>((v << 3) | (v >> 2)); }

/// True for the pixels whose centre lies in the circle inscribed in w x h.
bool inside_inscribed_circle(int32_t gx, int32_t gy, int32_t w, int32_t h);

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_PANELS_PANEL_EMULATOR_HPP
