// A MIPI DCS panel (ST7789, ILI9341, ST7735, GC9A01, ILI9488 and the generic panel-mipi-dbi
// one): everything but the model data is common.
//
// init():  reset (RESX low 20 us, then 120 ms; or SWRESET + 120 ms without a reset pin, the
//          kernel's values), the init sequence (the model's built-in records, or a user's
//          panel-mipi-dbi file), then COLMOD, MADCTL, INVON/INVOFF, NORON, DISPON and the
//          model's wait after it.
// Orientation: the model names the MADCTL orientation bits for rotation 0; the other three
//          come from dcs::madctl_rotate_cw(), and the window offsets from the RAM size by the
//          mirrored-axis rule (panel.hpp). Colour order is the BGR bit.
// write_rect(): CASET, RASET (16-bit big-endian, end inclusive, offsets added), RAMWR, then
//          the rows (one bus write when they are contiguous): 11 bytes of overhead.
// Sleep:   SLPIN/SLPOUT at least 120 ms apart (datasheet), waiting for the rest if needed.
#ifndef FXR_HAL_PANELS_DCS_PANEL_HPP
#define FXR_HAL_PANELS_DCS_PANEL_HPP

#include <stddef.h>
#include <stdint.h>

#include "fxr/hal/mipi_dbi_firmware.hpp"
#include "fxr/hal/panel.hpp"

namespace fxr::hal {

/// Everything that tells one DCS controller from another.
struct DcsModel {
  const char* name;
  PixelFormat format;
  uint8_t colmod;               ///< COLMOD parameter for `format`
  uint8_t madctl_rotation0;     ///< MY|MX|MV bits that show the image upright at rotation 0
  const uint8_t* init_records;  ///< built-in sequence, panel-mipi-dbi records without header:
  size_t init_records_size;     ///< vendor registers, gamma, SLPOUT and its wait
  uint16_t reset_wait_ms;       ///< after the reset line is released
  uint16_t swreset_wait_ms;     ///< after SWRESET when there is no reset pin
  uint16_t sleep_out_ms;        ///< after SLPOUT (set_sleep(false))
  uint16_t display_on_ms;       ///< after DISPON
};

/// Sleep in/out must be this far apart (DS-ST7789 8.2.12: 120 ms each way; reset enters sleep).
constexpr uint32_t kDcsSleepToggleMs = 120;
/// RESX low pulse (the kernel's mipi_dbi_hw_reset uses 20 us).
constexpr uint32_t kDcsResetPulseUs = 20;

class DcsPanel : public Panel {
 public:
  DcsPanel(const DcsPanel&) = delete;
  DcsPanel& operator=(const DcsPanel&) = delete;
  DcsPanel(DcsPanel&&) = delete;
  DcsPanel& operator=(DcsPanel&&) = delete;

  uint32_t window_overhead_bytes() const override { return 11; }

  /// Run this panel-mipi-dbi file's records instead of the built-in sequence (the file must
  /// outlive the panel). With `adopt_settings` the file also sets the options the driver
  /// sends after it, so the glass looks as it does under Linux: its last MADCTL gives the
  /// rotation, colour order and scan bits, its last INVON/INVOFF the inversion. Its COLMOD,
  /// if any, must select this driver's pixel format. Errors: kNotSupported with detail = the
  /// offending record's offset (a COLMOD for another format, a mirrored MADCTL that is no
  /// rotation of this model's).
  Status use_firmware(const MipiDbiFirmware& firmware, bool adopt_settings = true);
  /// Back to the built-in sequence.
  void use_builtin_init() { firmware_ = MipiDbiFirmware(); }

  /// MADCTL for the current rotation and colour order.
  uint8_t madctl() const;
  /// Added to CASET / RASET at the current rotation.
  uint16_t column_offset() const;
  uint16_t row_offset() const;
  const DcsModel& model() const { return *model_; }

 protected:
  DcsPanel(const DcsModel& model, PanelIo io, const PanelGeometry& geometry,
           const PanelOptions& options);
  ~DcsPanel() = default;

  /// The generic panel takes rotation 0 from its firmware file.
  bool rotation0_from_firmware_ = false;

 private:
  Status do_init() override;
  Status do_apply_orientation() override;
  Status do_set_inversion(bool invert) override;
  Status do_set_sleep(bool asleep) override;
  Status do_set_display_on(bool on) override;
  Status do_write_rect(const Rect& rect, const uint8_t* pixels, uint32_t stride) override;

  Status command1(uint8_t cmd, uint8_t param) { return command(cmd, &param, 1); }
  Status wait_for_sleep_change();
  void offsets(uint16_t* column, uint16_t* row) const;

  const DcsModel* model_;
  MipiDbiFirmware firmware_;
  uint8_t madctl_rotation0_;
  uint8_t madctl_extra_ = 0;  ///< ML/MH scan bits from a firmware file
  uint64_t last_sleep_change_us_ = 0;
};

}  // namespace fxr::hal

#endif  // FXR_HAL_PANELS_DCS_PANEL_HPP
