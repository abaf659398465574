// A render target: the whole frame, or one horizontal band of it (contract rule 8).
//
// The caller owns every buffer. A band covers frame rows [band_y0, band_y0 + band_rows);
// its colour planes and depth buffer hold only those rows, row 0 being frame row band_y0.
// Rendering every band of a frame in turn, at any band height, gives the same bytes as
// rendering the frame whole: every value the core computes for a pixel depends only on the
// pixel's window position and the triangle, never on the band.
#ifndef FXR_RENDER_TARGET_HPP
#define FXR_RENDER_TARGET_HPP

#include <stdint.h>

#include "fxr/pixel_formats.hpp"
#include "fxr/profile.hpp"

namespace fxr {

/// Largest frame side of any target (the 64-bit profile's); the 32-bit profile's is smaller
/// (Profile<S>::kMaxFrameSide, valid_in_profile). The screen must lie inside the guard band
/// (see triangle_setup.hpp).
constexpr int32_t kMaxFrameSide = Profile<kProfile64>::kMaxFrameSide;

template <class Format, class Depth>
struct RenderTarget {
  using format_type = Format;
  using depth_type = Depth;

  int32_t frame_width = 0;
  int32_t frame_height = 0;
  int32_t band_y0 = 0;
  int32_t band_rows = 0;
  uint8_t* plane[3] = {nullptr, nullptr, nullptr};
  uint32_t plane_stride[3] = {0, 0, 0};         ///< bytes from one row to the next
  typename Depth::value_type* depth = nullptr;  ///< band_rows * frame_width values
  int32_t band_end() const { return band_y0 + band_rows; }

  /// Plane starts of band row `row` (0-based inside the band).
  PlaneRows rows_at(int32_t row) const {
    PlaneRows r{};
    for (int p = 0; p < 3; ++p) {
      r.row[p] =
          plane[p] == nullptr ? nullptr : plane[p] + static_cast<uint32_t>(row) * plane_stride[p];
    }
    return r;
  }

  /// True when sizes are in range, the band lies in the frame and every buffer is there.
  bool valid() const {
    if (frame_width <= 0 || frame_height <= 0 || frame_width > kMaxFrameSide ||
        frame_height > kMaxFrameSide || band_y0 < 0 || band_rows <= 0 ||
        band_y0 + band_rows > frame_height) {
      return false;
    }
    for (int p = 0; p < Format::kPlanes; ++p) {
      if (plane[p] == nullptr || plane_stride[p] < Format::row_bytes(frame_width, p)) {
        return false;
      }
    }
    return !Depth::kEnabled || depth != nullptr;
  }
};

/// valid(), and a frame within the largest side of the profile of S subpixel bits: what a
/// draw in that profile requires of its target.
template <int S, class Format, class Depth>
bool valid_in_profile(const RenderTarget<Format, Depth>& t) {
  if constexpr (Profile<S>::kMaxFrameSide < kMaxFrameSide) {
    if (t.frame_width > Profile<S>::kMaxFrameSide || t.frame_height > Profile<S>::kMaxFrameSide) {
      return false;
    }
  }
  return t.valid();
}

namespace detail {

/// 32 bytes as eight words, the unit of copy_forward between word-aligned addresses (one
/// load- and one store-multiple on Cortex-M3/M4/M7, 16-byte vector moves on x86-64 and
/// aarch64). may_alias: it moves the bytes of colour and depth buffers.
struct __attribute__((may_alias)) WordBlock {
  uint32_t w[8];
};

/// Copy n bytes from src to dst in increasing address order, 32 bytes at a time (whole
/// words when both are word-aligned), then the tail byte by byte; never a libc call. dst
/// may also lie 32 or more bytes after src: the copy then repeats the first dst - src
/// bytes of src, which is how clear_target replicates its first rows and depth values.
inline void copy_forward(uint8_t* dst, const uint8_t* src, uint32_t n) {
  uint32_t i = 0;
  if (((reinterpret_cast<uintptr_t>(dst) | reinterpret_cast<uintptr_t>(src)) & 3u) == 0) {
    // Through void*: both addresses were just checked to be word-aligned.
    WordBlock* d = static_cast<WordBlock*>(static_cast<void*>(dst));
    const WordBlock* s = static_cast<const WordBlock*>(static_cast<const void*>(src));
    for (; i + 32 <= n; i += 32) {
#if defined(__ARM_ARCH_7M__) || defined(__ARM_ARCH_7EM__)
      // One load- and one store-multiple of eight words (gcc splits the block copy into
      // single-word moves). r7 stays out of the list: it may be the frame pointer.
      __asm__ volatile(
          "ldmia %1!, {r4, r5, r6, r8, r9, r10, r11, r12}\n\t"
          "stmia %0!, {r4, r5, r6, r8, r9, r10, r11, r12}"
          : "+r"(d), "+r"(s)
          :
          : "r4", "r5", "r6", "r8", "r9", "r10", "r11", "r12", "memory");
#else
      *d++ = *s++;  // two distinct blocks: dst - src is 0 or at least 32
#endif
    }
  } else {
    for (; i + 32 <= n; i += 32) {
      __builtin_memcpy(dst + i, src + i, 32);
    }
  }
  for (; i < n; ++i) {
    dst[i] = src[i];
  }
}

/// The 32 bytes at `block` stored again and again over the n bytes from block + 32 (the
/// last copy cut short): what copy_forward(block + 32, block, n) leaves, with stores only.
/// The block is loaded once, into eight registers on Cortex-M3/M4/M7 (then one
/// store-multiple per 32 bytes) or two vector registers on 64-bit hosts.
inline void repeat_block(uint8_t* block, uint32_t n) {
  uint8_t* const dst = block + 32;
  uint32_t i = 0;
  if ((reinterpret_cast<uintptr_t>(block) & 3u) == 0) {
    // Through void*: the address was just checked to be word-aligned.
    WordBlock* d = static_cast<WordBlock*>(static_cast<void*>(dst));
#if defined(__ARM_ARCH_7M__) || defined(__ARM_ARCH_7EM__)
    uint32_t blocks = n / 32;
    if (blocks != 0) {
      // r7 stays out of the list: it may be the frame pointer.
      __asm__ volatile(
          "ldmia %2, {r4, r5, r6, r8, r9, r10, r11, r12}\n"
          "1:\n\t"
          "stmia %0!, {r4, r5, r6, r8, r9, r10, r11, r12}\n\t"
          "subs %1, %1, #1\n\t"
          "bne 1b"
          : "+r"(d), "+r"(blocks)
          : "r"(block)
          : "r4", "r5", "r6", "r8", "r9", "r10", "r11", "r12", "cc", "memory");
    }
    i = n & ~31u;
#else
    const WordBlock b = *static_cast<const WordBlock*>(static_cast<const void*>(block));
    WordBlock* const end = d + n / 32;
#if UINTPTR_MAX > 0xFFFFFFFFu
#pragma GCC unroll 16  // 64-bit hosts: 512 bytes a loop step, 37 instructions (measured)
#else
#pragma GCC unroll 8
#endif
    for (; d != end; ++d) {
      *d = b;
    }
    i = n & ~31u;
#endif
  } else {
    uint8_t b[32];
    __builtin_memcpy(&b[0], block, 32);
    for (; i + 32 <= n; i += 32) {
      __builtin_memcpy(dst + i, &b[0], 32);
    }
  }
  for (; i < n; ++i) {
    dst[i] = block[i & 31u];
  }
}

/// True when the n bytes at p (n >= 32) are their first 32 bytes repeated: compared 32 bits
/// at a time, and only once per plane and clear (a row's bytes).
inline bool repeats_first_block(const uint8_t* p, uint32_t n) {
  uint32_t i = 32;
  if ((reinterpret_cast<uintptr_t>(p) & 3u) == 0) {
    // A word-aligned plane (the usual case): word loads through the may_alias block. The
    // 4-byte copies below are a library call each on ARMv6-M, which has no unaligned loads
    // and to whose compiler the alignment is unknown.
    const WordBlock* blocks = static_cast<const WordBlock*>(static_cast<const void*>(p));
    for (; i + 4 <= n; i += 4) {
      if (blocks[i / 32].w[(i / 4) % 8] != blocks[0].w[(i / 4) % 8]) {
        return false;
      }
    }
  }
  for (; i + 4 <= n; i += 4) {
    uint32_t a = 0;
    uint32_t b = 0;
    __builtin_memcpy(&a, p + i, 4);
    __builtin_memcpy(&b, p + i - 32, 4);
    if (a != b) {
      return false;
    }
  }
  for (; i < n; ++i) {
    if (p[i] != p[i - 32]) {
      return false;
    }
  }
  return true;
}

/// Set n values to v: the first 32 bytes value by value, the rest by repeat_block.
template <typename T>
void fill_values(T* dst, uint32_t n, T v) {
  constexpr uint32_t kFirst = 32 / sizeof(T);
  const uint32_t first = n < kFirst ? n : kFirst;
  for (uint32_t i = 0; i < first; ++i) {
    dst[i] = v;
  }
  if (n > kFirst) {
    repeat_block(static_cast<uint8_t*>(static_cast<void*>(dst)),
                 (n - kFirst) * static_cast<uint32_t>(sizeof(T)));
  }
}

/// Rows after which a format's cleared band repeats: 8 (the dither matrix's period) unless
/// the format is row-invariant.
template <class Format>
struct clear_period {
  static constexpr int32_t value = row_invariant<Format>::value ? 1 : 8;
};

}  // namespace detail

/// Fill the band with one colour (through the format, so dithering applies by position)
/// and set every depth value to `depth_clear` (the far value kMax by default).
/// How: a pixel's bytes depend on its window row only through the 8x8 dither matrix
/// (wy & 7), so the band's first 8 rows (1 for a format without dithering,
/// clear_period) are stored pixel by pixel through the format and every later row is a
/// copy of the row that many above it: where rows are adjacent (stride = row bytes) one
/// forward copy of the whole rest of the plane from those rows, else row by row. Where
/// that row is one 32-byte block repeated (one colour in RGB565, XRGB8888, grey levels,
/// row bytes a multiple of 32), the plane is that block stored again and again, as is
/// depth's first 32 bytes. Cost: 8 rows (or 1) of per-pixel stores, then per 32 aligned
/// bytes one store-multiple (a repeated block) or one load- and one store-multiple (a
/// copy) on Cortex-M3/M4/M7, two 16-byte vector stores (and loads) on 64-bit hosts, word
/// moves elsewhere.
template <class Format, class Depth>
void clear_target(const RenderTarget<Format, Depth>& t, Rgb8 colour,
                  uint32_t depth_clear = Depth::kMax) {
  if (!t.valid()) {
    return;
  }
  constexpr int32_t kPeriod = detail::clear_period<Format>::value;
  const int32_t stored = t.band_rows < kPeriod ? t.band_rows : kPeriod;
  for (int32_t row = 0; row < stored; ++row) {
    const PlaneRows rows = t.rows_at(row);
    const int32_t wy = t.band_y0 + row;
    for (int32_t x = 0; x < t.frame_width; ++x) {
      Format::store(rows, x, wy, colour.r, colour.g, colour.b);
    }
    // Formats that pack several pixels a byte (Gray4) share the row's last byte with a
    // padding pixel when the width is odd: clear it too, so the bytes never depend on what
    // the buffer held before.
    if (Format::row_bytes(t.frame_width + 1, 0) == Format::row_bytes(t.frame_width, 0)) {
      Format::store(rows, t.frame_width, wy, colour.r, colour.g, colour.b);
    }
  }
  if (t.band_rows > kPeriod) {
    const uint32_t copied_rows = static_cast<uint32_t>(t.band_rows - kPeriod);
    for (int p = 0; p < Format::kPlanes; ++p) {
      const uint32_t bytes = Format::row_bytes(t.frame_width, p);
      uint8_t* const first = t.plane[p];
      if (t.plane_stride[p] == bytes && kPeriod * bytes >= 32) {
        // One colour in a format of 1, 2 or 4 bytes a pixel, rows of whole 32-byte blocks:
        // the stored row is one block repeated, and so is the plane (stores only).
        if (kPeriod == 1 && bytes % 32 == 0 && detail::repeats_first_block(first, bytes)) {
          detail::repeat_block(first, (copied_rows + 1) * bytes - 32);
        } else {
          detail::copy_forward(first + kPeriod * bytes, first, copied_rows * bytes);
        }
        continue;
      }
      for (uint32_t row = kPeriod; row < static_cast<uint32_t>(t.band_rows); ++row) {
        detail::copy_forward(first + row * t.plane_stride[p],
                             first + (row - kPeriod) * t.plane_stride[p], bytes);
      }
    }
  }
  if constexpr (Depth::kEnabled) {
    detail::fill_values(t.depth,
                        static_cast<uint32_t>(t.band_rows) * static_cast<uint32_t>(t.frame_width),
                        static_cast<typename Depth::value_type>(depth_clear));
  }
}

}  // namespace fxr

#endif  // FXR_RENDER_TARGET_HPP
