// The RAM address counter the SSD13xx OLED controllers share (SSD1351, SSD0323): after each
// write it moves along the row, or down the column in vertical address mode, and wraps
// inside the column x row window set by 0x15 and 0x75. Private to the emulators.
#ifndef FXR_HOST_SIM_PANELS_OLED_ADDRESS_HPP
#define FXR_HOST_SIM_PANELS_OLED_ADDRESS_HPP

#include <cstdint>

namespace fxr::host_sim {

/// Advance (col, row) past one write in the window [col_start, col_end] x [row_start, row_end].
inline void advance_oled_address(bool vertical, uint8_t col_start, uint8_t col_end,
                                 uint8_t row_start, uint8_t row_end, uint32_t* col, uint32_t* row) {
  if (!vertical) {
    if (++*col > col_end) {
      *col = col_start;
      if (++*row > row_end) {
        *row = row_start;
      }
    }
  } else if (++*row > row_end) {
    *row = row_start;
    if (++*col > col_end) {
      *col = col_start;
    }
  }
}

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_PANELS_OLED_ADDRESS_HPP
