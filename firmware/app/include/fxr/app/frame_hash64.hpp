// FNV-1a, 64 bits, over a frame's bytes in row order (rows unpadded): the hash of the
// golden-frame manifest (tests/golden/manifest.txt), which the host tests and the MPS2
// firmware compute over the same RGB888 frame. Freestanding.
#ifndef FXR_APP_FRAME_HASH64_HPP
#define FXR_APP_FRAME_HASH64_HPP

#include <stdint.h>

namespace fxr::app {

struct FrameHash64 {
  static constexpr uint64_t kOffsetBasis = 14695981039346656037ull;
  static constexpr uint64_t kPrime = 1099511628211ull;  // 2^40 + 2^8 + 0xb3
  uint64_t value = kOffsetBasis;
  void add(const uint8_t* bytes, uint32_t count) {
    for (uint32_t i = 0; i < count; ++i) {
      value = (value ^ bytes[i]) * kPrime;  // wraps modulo 2^64, as FNV-1a wants
    }
  }
};

}  // namespace fxr::app

#endif  // FXR_APP_FRAME_HASH64_HPP
