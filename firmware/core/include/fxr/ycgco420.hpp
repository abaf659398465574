// YCgCo 4:2:0 (H.273 MatrixCoefficients 8, full range): a row-streaming encoder.
//
// Chroma of a 2x2 block is Round(sum / count) + 128 over the block's exact per-pixel
// values 2G - R - B (in quarters) and R - B (in halves), so it is one exact integer formula;
// at an odd right or bottom edge a block has 1 or 2 pixels. The encoder takes RGB888 rows in
// frame order from any band height (it keeps the one pending odd row in a caller-owned
// buffer), so band rendering gives the same planes as a whole frame.
#ifndef FXR_YCGCO420_HPP
#define FXR_YCGCO420_HPP

#include <stdint.h>

#include "fxr/ycgco.hpp"

namespace fxr {

/// Planes of a 4:2:0 frame: Y is width x height, Cg and Co are ceil(w/2) x ceil(h/2).
struct Ycgco420Planes {
  uint8_t* y;
  uint8_t* cg;
  uint8_t* co;
  uint32_t y_stride;
  uint32_t c_stride;
};

/// Round(n / d) with H.273's rounding (half away from zero), d > 0.
constexpr int32_t round_sym_div(int32_t n, int32_t d) {
  return n < 0 ? -((-n + d / 2) / d) : (n + d / 2) / d;
}

/// Chroma of up to four RGB888 pixels (pointers may repeat nothing: count says how many).
inline void ycgco420_block(const uint8_t* const px[4], int count, uint8_t* cg, uint8_t* co) {
  int32_t sum_cg = 0;  // in quarters: 2G - R - B per pixel, |sum| <= 4 * 510
  int32_t sum_co = 0;  // in halves: R - B per pixel
  for (int i = 0; i < count; ++i) {
    sum_cg += 2 * int32_t{px[i][1]} - px[i][0] - px[i][2];
    sum_co += int32_t{px[i][0]} - px[i][2];
  }
  *cg = clip_u8(round_sym_div(sum_cg, 4 * count) + 128);
  *co = clip_u8(round_sym_div(sum_co, 2 * count) + 128);
}

/// Streams RGB888 rows of a width x height frame into 4:2:0 planes.
class Ycgco420Encoder {
 public:
  /// `pending` must hold 3 * width bytes; it keeps an even row until its pair arrives.
  Ycgco420Encoder(Ycgco420Planes planes, int32_t width, int32_t height, uint8_t* pending)
      : planes_(planes), width_(width), height_(height), pending_(pending) {}

  /// Feed frame row `y` (rows must come in order 0, 1, 2, ...). Returns false on misuse.
  bool push_row(int32_t y, const uint8_t* rgb) {
    if (y != next_row_ || y >= height_) {
      return false;
    }
    uint8_t* yrow = planes_.y + static_cast<uint32_t>(y) * planes_.y_stride;
    for (int32_t x = 0; x < width_; ++x) {
      const uint8_t* p = rgb + 3 * x;
      yrow[x] = ycgco_luma(p[0], p[1], p[2]);
    }
    const bool last = y + 1 == height_;
    if ((y & 1) == 0 && !last) {
      for (int32_t i = 0; i < 3 * width_; ++i) {
        pending_[i] = rgb[i];
      }
    } else {
      const uint8_t* upper = (y & 1) == 0 ? rgb : pending_;
      const uint8_t* lower = (y & 1) == 0 ? nullptr : rgb;
      emit_chroma_row(y >> 1, upper, lower);
    }
    ++next_row_;
    return true;
  }

 private:
  void emit_chroma_row(int32_t cy, const uint8_t* upper, const uint8_t* lower) {
    uint8_t* cg = planes_.cg + static_cast<uint32_t>(cy) * planes_.c_stride;
    uint8_t* co = planes_.co + static_cast<uint32_t>(cy) * planes_.c_stride;
    for (int32_t cx = 0; 2 * cx < width_; ++cx) {
      const uint8_t* px[4] = {nullptr, nullptr, nullptr, nullptr};
      int n = 0;
      const int32_t x = 2 * cx;
      px[n++] = upper + 3 * x;
      if (x + 1 < width_) px[n++] = upper + 3 * (x + 1);
      if (lower != nullptr) {
        px[n++] = lower + 3 * x;
        if (x + 1 < width_) px[n++] = lower + 3 * (x + 1);
      }
      ycgco420_block(px, n, cg + cx, co + cx);
    }
  }

  Ycgco420Planes planes_;
  int32_t width_;
  int32_t height_;
  uint8_t* pending_;
  int32_t next_row_ = 0;
};

}  // namespace fxr

#endif  // FXR_YCGCO420_HPP
