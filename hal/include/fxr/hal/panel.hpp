// A panel driver: one controller's reset and init sequence, address window, orientation,
// colour order, inversion, sleep, display on/off and backlight. Drivers live in hal/panels/
// (PanelSt7789, PanelIli9341, ...); this is the interface they share and the state every one
// of them keeps.
//
// Public calls validate and keep the options; a driver implements the private do_* hooks
// (non-virtual interface), so every driver checks rectangles and state the same way.
// Costs: init() is tens of bus writes plus the datasheet delays; write_rect() is a handful of
// bus writes for the window plus the pixel bytes (one write per row, or a single one when the
// rows are contiguous); nothing runs per pixel except where a panel must repack (SSD0323 at
// 90/270 degrees).
#ifndef FXR_HAL_PANEL_HPP
#define FXR_HAL_PANEL_HPP

#include <stdint.h>

#include "fxr/hal/bus.hpp"
#include "fxr/hal/clock.hpp"
#include "fxr/hal/geometry.hpp"
#include "fxr/hal/pins.hpp"
#include "fxr/hal/pixel_format.hpp"
#include "fxr/hal/status.hpp"

namespace fxr::hal {

/// What a driver talks through. `bus` and `clock` are required; `pins` may be null (then no
/// pin is wired: software reset, backlight calls do nothing).
struct PanelIo {
  Bus* bus = nullptr;
  Pins* pins = nullptr;
  Clock* clock = nullptr;
};

/// Where the glass sits in the controller's RAM, in native addressing (no mirroring, no row/
/// column exchange). Rotated offsets are derived from these by the mirrored-axis rule
/// (mipidsi): mirroring X gives offset_x' = ram_width - (width + offset_x), likewise Y, and
/// exchanging rows and columns swaps the two.
struct PanelGeometry {
  uint16_t ram_width = 0;   ///< RAM columns
  uint16_t ram_height = 0;  ///< RAM rows
  uint16_t width = 0;       ///< visible columns at rotation 0
  uint16_t height = 0;      ///< visible rows at rotation 0
  uint16_t offset_x = 0;    ///< first visible RAM column
  uint16_t offset_y = 0;    ///< first visible RAM row

  constexpr bool valid() const {
    return width > 0 && height > 0 && offset_x + width <= ram_width &&
           offset_y + height <= ram_height;
  }
};

struct PanelOptions {
  Rotation rotation = Rotation::k0;
  ColourOrder colour_order = ColourOrder::kRgb;  ///< the glass's filter order (see geometry.hpp)
  bool invert = false;                ///< send "inversion on" (most IPS LCD modules need it)
  bool backlight_active_low = false;  ///< the backlight is on when its pin is low
};

class Panel {
 public:
  Panel(const Panel&) = delete;
  Panel& operator=(const Panel&) = delete;
  Panel(Panel&&) = delete;
  Panel& operator=(Panel&&) = delete;

  /// Reset (hardware when Pin::kReset is wired, else software), the init sequence with its
  /// datasheet delays, orientation, colour order, inversion, display on, backlight on.
  /// The glass content is undefined until the first write_rect() covering it.
  Status init();

  /// Change the orientation; width() and height() follow. Sent at once after init().
  Status set_rotation(Rotation rotation);
  Status set_colour_order(ColourOrder order);
  Status set_inversion(bool invert);
  /// Sleep in (true) / out (false), keeping the datasheet's minimum times between the two.
  Status set_sleep(bool asleep);
  Status set_display_on(bool on);
  Status set_backlight(bool on);

  /// Send the pixels of `rect` (rotated display coordinates): row r starts at
  /// `pixels + r * stride` with the rect's first pixel (Gray4: in the high nibble), in
  /// pixel_format(). The rect must lie inside the display and honour alignment(); an empty
  /// rect sends nothing. Errors: kNotInitialized, kOutOfRange, kInvalidArgument, bus errors.
  Status write_rect(const Rect& rect, const uint8_t* pixels, uint32_t stride);

  int32_t width() const {
    return swaps_axes(options_.rotation) ? geometry_.height : geometry_.width;
  }
  int32_t height() const {
    return swaps_axes(options_.rotation) ? geometry_.width : geometry_.height;
  }
  PixelFormat pixel_format() const { return format_; }
  const PanelGeometry& geometry() const { return geometry_; }
  const PanelOptions& options() const { return options_; }
  Rotation rotation() const { return options_.rotation; }
  bool initialized() const { return initialized_; }
  const char* name() const { return name_; }
  RectAlignment alignment() const;

  /// Bytes one write_rect() spends on addressing besides the pixels (DCS: CASET 1+4, RASET
  /// 1+4, RAMWR 1 = 11). Damage tracking weighs merging rectangles with it.
  virtual uint32_t window_overhead_bytes() const = 0;

 protected:
  Panel(const char* name, PixelFormat format, PanelIo io, const PanelGeometry& geometry,
        const PanelOptions& options);
  ~Panel() = default;

  Bus& bus() { return *io_.bus; }
  Clock& clock() { return *io_.clock; }
  bool has_pin(Pin pin) const { return io_.pins != nullptr && io_.pins->has(pin); }
  Status set_pin(Pin pin, Level level) { return io_.pins->set(pin, level); }
  /// Reset line low for `low_us`, then high and wait `wait_ms`. Only if Pin::kReset is wired.
  Status pulse_reset(uint32_t low_us, uint32_t wait_ms);
  Status command(uint8_t cmd) { return write_command(*io_.bus, cmd); }
  Status command(uint8_t cmd, const uint8_t* params, uint32_t count) {
    return write_command(*io_.bus, cmd, params, count);
  }

 private:
  virtual Status do_init() = 0;
  /// Send rotation and colour order (options() already holds the new values).
  virtual Status do_apply_orientation() = 0;
  virtual Status do_set_inversion(bool invert) = 0;
  virtual Status do_set_sleep(bool asleep) = 0;
  virtual Status do_set_display_on(bool on) = 0;
  /// `rect` is non-empty, inside, aligned; `pixels` and `stride` are checked.
  virtual Status do_write_rect(const Rect& rect, const uint8_t* pixels, uint32_t stride) = 0;

  const char* name_;
  PixelFormat format_;
  PanelIo io_;
  PanelGeometry geometry_;
  PanelOptions options_;
  bool initialized_ = false;
};

}  // namespace fxr::hal

#endif  // FXR_HAL_PANEL_HPP
