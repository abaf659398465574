// Emulator of the Solomon SSD1351 (128x128 RGB OLED, 65k colours) behind 4-wire SPI:
// opcodes with D/C low, their parameters and the pixels after 0x5C with D/C high.
//
// Modelled from the command table (docs/displays.md §5a):
//   * RAM 128 x 128 of 16-bit cells, noise after power-on; 0x15 / 0x75 set the column and row
//     window (start, end), 0x5C restarts the pointer at the window's start; the pointer
//     advances along the row (remap bit 0 clear) or down the column (bit 0 set), wrapping
//     inside the window. Pixels are two bytes, high first, RGB565 field order A-B-C.
//   * Remap 0xA0: bit 1 column remap (SEG 0 shows column 127), bit 2 C-B-A order (swaps the
//     outer fields), bit 4 COM scan reversed, bits 7..6 depth (only 01 = 65k is modelled).
//     Mirroring is between RAM and glass, so it never moves the window.
//   * 0xA1 start line (the RAM row on the first scan line), 0xA2 display offset (further
//     vertical shift); 0xA4 all off, 0xA5 all on, 0xA6 normal, 0xA7 inverse; 0xAE sleep
//     (reset state), 0xAF on.
//   * Command lock 0xFD: 0x16 locks all commands but 0xFD, 0x12 unlocks; 0xB0 (reset state)
//     makes A2 B1 B3 BB BE C1 inaccessible, 0xB1 accessible.
// The module (GlassSpec): mirror_y says the glass's top row is the last COM (the Adafruit
// module, upright at remap 0x74), bgr_filters that the C-B-A bit must be set.
// Protocol checks: unknown opcode, missing parameters, unexpected data, locked commands,
// pixels before both windows since reset, a window outside 0..127 or start after end (at
// 0x5C), a depth other than 65k, a stream ending mid-pixel, reset pulse and bytes in reset.
#ifndef FXR_HOST_SIM_PANELS_SSD1351_EMULATOR_HPP
#define FXR_HOST_SIM_PANELS_SSD1351_EMULATOR_HPP

#include <cstdint>
#include <vector>

#include "fxr/host_sim/panels/panel_emulator.hpp"

namespace fxr::host_sim {

class Ssd1351Emulator final : public PanelEmulator {
 public:
  explicit Ssd1351Emulator(GlassSpec glass);

  const char* controller() const override { return "SSD1351"; }
  int32_t glass_width() const override { return glass_.width; }
  int32_t glass_height() const override { return glass_.height; }
  Image glass() const override;

  uint8_t remap() const { return remap_; }
  uint16_t ram_cell(int32_t column, int32_t row) const {
    return ram_[static_cast<size_t>(row) * 128u + static_cast<size_t>(column)];
  }

 private:
  enum class Expect { kNothing, kParams, kPixels, kVariable, kIgnore };

  void on_byte(hal::DcLevel dc, uint8_t byte, uint64_t offset, uint64_t time_ns) override;
  void on_reset(uint64_t time_ns) override;
  void reset_state();
  void begin_command(uint8_t cmd, uint64_t offset);
  void end_command(uint64_t offset);
  void execute(uint64_t offset);
  void pixel_byte(uint8_t byte, uint64_t offset);

  GlassSpec glass_;
  std::vector<uint16_t> ram_;
  Expect expect_ = Expect::kNothing;
  uint8_t command_ = 0;
  uint64_t command_offset_ = 0;
  uint8_t params_[64] = {};
  uint8_t want_ = 0;
  uint8_t have_ = 0;
  bool extra_reported_ = false;

  bool interface_locked_ = false;
  bool protected_locked_ = true;
  uint8_t remap_ = 0x40;
  uint8_t start_line_ = 0;
  uint8_t display_offset_ = 0;
  uint8_t mode_ = 0xA6;
  bool asleep_ = true;
  uint8_t col_start_ = 0, col_end_ = 127, row_start_ = 0, row_end_ = 127;
  bool col_seen_ = false;
  bool row_seen_ = false;
  bool window_reported_ = false;
  uint32_t col_ = 0, row_ = 0;
  uint8_t pixel_hi_ = 0;
  bool have_hi_ = false;
};

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_PANELS_SSD1351_EMULATOR_HPP
