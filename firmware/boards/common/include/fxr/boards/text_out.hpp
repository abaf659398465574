// A tiny text writer for the bare-metal boards: strings, hexadecimal and decimal numbers
// through one character sink (a UART or a semihosting line buffer), and the figures of the
// boards' report lines (" ticks <t> fragments <f>"). Freestanding, no 64-bit divide helper.
#ifndef FXR_BOARDS_TEXT_OUT_HPP
#define FXR_BOARDS_TEXT_OUT_HPP

#include <stdint.h>

namespace fxr::boards {

/// Text out through one character sink (UART or semihosting buffer).
template <class PutChar>
struct TextOut {
  PutChar put;
  void str(const char* s) {
    while (*s != '\0') {
      put(*s++);
    }
  }
  void hex32(uint32_t v) {
    str("0x");
    for (int shift = 28; shift >= 0; shift -= 4) {
      const uint32_t d = (v >> shift) & 0xFu;
      put(static_cast<char>(d < 10u ? '0' + d : 'a' + (d - 10u)));
    }
  }
  void hex64(uint64_t v) {
    str("0x");
    for (int shift = 60; shift >= 0; shift -= 4) {
      const auto d = static_cast<uint32_t>(v >> shift) & 0xFu;
      put(static_cast<char>(d < 10u ? '0' + d : 'a' + (d - 10u)));
    }
  }
  /// One figure of a report line: `label` (" ticks ") and `value`; chains, so that a line
  /// ends in out.figure(" ticks ", t).figure(" fragments ", f).str("\n").
  TextOut& figure(const char* label, uint64_t value) {
    str(label);
    dec(value);
    return *this;
  }
  void dec(uint64_t v) {
    char digits[20];
    int n = 0;
    do {
      // Divide by 10 without a 64-bit divide helper: v < 2^64, digits one at a time.
      uint64_t q = (v >> 1) + (v >> 2);
      q += q >> 4;
      q += q >> 8;
      q += q >> 16;
      q += q >> 32;
      q >>= 3;
      uint64_t r = v - q * 10u;
      if (r >= 10u) {
        q += 1u;
        r -= 10u;
      }
      digits[n++] = static_cast<char>('0' + r);
      v = q;
    } while (v != 0u);
    while (n > 0) {
      put(digits[--n]);
    }
  }
};

}  // namespace fxr::boards

#endif  // FXR_BOARDS_TEXT_OUT_HPP
