// Emulator of the Solomon SSD0323 (128x64 visible, 4-bit grey OLED) as docs/displays.md §5b
// describes it (the QEMU model's facts, made strict):
//   * D/C low: opcodes *and their parameters*; D/C high: GDDRAM bytes only, written at the
//     window pointer (there is no write-RAM opcode).
//   * GDDRAM 64 byte columns x 80 rows, two pixels per byte, high nibble = left pixel; the
//     glass shows rows 0..63. 0x15 sets byte columns (0..63), 0x75 rows (0..79), start and
//     end; the pointer advances along the row (wrapping to the start column and the next row,
//     rows wrapping to the start row), or, with remap bit 0x04, down the column first.
//   * Remap 0xA0 between RAM and glass: 0x01 column swap (byte column c shows at 63 - c),
//     0x02 nibble swap (the high nibble shows right), 0x10 COM swap (row r shows at 63 - r).
//     0x40 (COM split) does not change the picture. Start line / offset are not modelled.
//   * 0xA4 normal, 0xA5 all on, 0xA6 all off, 0xA7 inverse; 0xAE off (reset state), 0xAF on.
// Protocol checks: unknown opcode, data while an opcode waits for parameters, data before
// both window commands since reset, a window outside the GDDRAM or start after end (at the
// window command), reset pulse and bytes in reset.
#ifndef FXR_HOST_SIM_PANELS_SSD0323_EMULATOR_HPP
#define FXR_HOST_SIM_PANELS_SSD0323_EMULATOR_HPP

#include <cstdint>
#include <vector>

#include "fxr/host_sim/panels/panel_emulator.hpp"

namespace fxr::host_sim {

class Ssd0323Emulator final : public PanelEmulator {
 public:
  explicit Ssd0323Emulator(GlassSpec glass);

  const char* controller() const override { return "SSD0323"; }
  int32_t glass_width() const override { return glass_.width; }
  int32_t glass_height() const override { return glass_.height; }
  /// Grey, one channel: level * 17.
  Image glass() const override;

  uint8_t remap() const { return remap_; }
  uint8_t ram_byte(int32_t byte_column, int32_t row) const {
    return ram_[static_cast<size_t>(row) * 64u + static_cast<size_t>(byte_column)];
  }

 private:
  enum class Window { kUnset, kValid, kInvalid };

  void on_byte(hal::DcLevel dc, uint8_t byte, uint64_t offset, uint64_t time_ns) override;
  void on_reset(uint64_t time_ns) override;
  void execute(uint64_t offset);
  void data_byte(uint8_t byte, uint64_t offset);

  GlassSpec glass_;
  std::vector<uint8_t> ram_;
  uint8_t command_ = 0;
  uint64_t command_offset_ = 0;
  uint8_t params_[8] = {};
  uint8_t want_ = 0;
  uint8_t have_ = 0;
  bool pending_ = false;

  uint8_t remap_ = 0;
  uint8_t mode_ = 0xA4;
  bool display_on_ = false;
  uint8_t col_start_ = 0, col_end_ = 63, row_start_ = 0, row_end_ = 79;
  bool col_seen_ = false;
  bool row_seen_ = false;
  Window window_ = Window::kUnset;
  bool data_reported_ = false;
  uint32_t col_ = 0, row_ = 0;
};

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_PANELS_SSD0323_EMULATOR_HPP
