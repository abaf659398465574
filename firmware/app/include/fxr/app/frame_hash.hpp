// FNV-1a over a frame's bytes in row order (rows unpadded), in its 32- and 64-bit forms:
// FrameHash is what the demo firmware prints per frame, FrameHash64 the hash of the
// golden-frame manifest (tests/golden/manifest.txt), which the host tests and the MPS2
// firmware compute over the same RGB888 frame. Freestanding.
#ifndef FXR_APP_FRAME_HASH_HPP
#define FXR_APP_FRAME_HASH_HPP

#include <stdint.h>

#include "fxr/render_target.hpp"

namespace fxr::app {

/// FNV-1a with `Word` state: each byte is XORed into the state, which is then multiplied by
/// the prime modulo 2^bits (unsigned wrap-around, as FNV-1a wants).
template <class Word, Word kOffsetBasis, Word kPrime>
struct Fnv1a {
  Word value = kOffsetBasis;
  void add(const uint8_t* bytes, uint32_t count) {
    for (uint32_t i = 0; i < count; ++i) {
      value = static_cast<Word>((value ^ bytes[i]) * kPrime);
    }
  }
  /// The band's rows in order, each Format::row_bytes of the frame width (no padding),
  /// plane by plane: for a one-plane format, the band's share of the frame's bytes.
  template <class Format, class Depth>
  void add_band(const RenderTarget<Format, Depth>& band) {
    for (int p = 0; p < Format::kPlanes; ++p) {
      const uint32_t row_bytes = Format::row_bytes(band.frame_width, p);
      for (int32_t r = 0; r < band.band_rows; ++r) {
        add(band.plane[p] + static_cast<uint32_t>(r) * band.plane_stride[p], row_bytes);
      }
    }
  }
};

/// A band sink (render_bands) that hashes each finished band (add_band) and never stops.
template <class Hash>
struct HashingSink {
  Hash hash;
  template <class Format, class Depth>
  bool operator()(const RenderTarget<Format, Depth>& band) {
    hash.add_band(band);
    return true;
  }
};

/// FNV-1a 32: prime 2^24 + 2^8 + 0x93.
using FrameHash = Fnv1a<uint32_t, 2166136261u, 16777619u>;
/// FNV-1a 64: prime 2^40 + 2^8 + 0xb3.
using FrameHash64 = Fnv1a<uint64_t, 14695981039346656037ull, 1099511628211ull>;

}  // namespace fxr::app

#endif  // FXR_APP_FRAME_HASH_HPP
