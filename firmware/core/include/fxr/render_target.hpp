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

namespace fxr {

/// Largest frame side. The screen must lie inside the guard band (see triangle_setup.hpp).
constexpr int32_t kMaxFrameSide = 2048;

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

namespace detail {

/// Copy n bytes (distinct rows) in fixed-size blocks, which the compiler turns into
/// loads and stores (16-byte vector moves on x86-64, word moves on a microcontroller, byte
/// moves where unaligned words are not allowed; never a libc call at -O2 on x86-64), then
/// the tail.
inline void copy_bytes_wordwise(uint8_t* dst, const uint8_t* src, uint32_t n) {
  uint32_t i = 0;
  for (; i + 64 <= n; i += 64) {  // 64 bytes per iteration: the loop overhead once
    __builtin_memcpy(dst + i, src + i, 64);
  }
  for (; i + 8 <= n; i += 8) {
    __builtin_memcpy(dst + i, src + i, 8);
  }
  for (; i < n; ++i) {
    dst[i] = src[i];
  }
}

/// Set n values to v, four 16-bit or two 32-bit values per 8-byte word, 32 bytes per
/// fixed-size copy (two 16-byte vector stores on x86-64 and aarch64, word stores on a
/// microcontroller; never a libc call), then the tail.
template <typename T>
void fill_values_wordwise(T* dst, uint32_t n, T v) {
  static_assert(8 % sizeof(T) == 0, "value size must divide 8");
  constexpr uint32_t kPerWord = 8 / sizeof(T);
  T pattern[kPerWord];
  for (uint32_t k = 0; k < kPerWord; ++k) {
    pattern[k] = v;
  }
  uint64_t w;
  __builtin_memcpy(&w, pattern, 8);
  const uint64_t block[4] = {w, w, w, w};
  uint32_t i = 0;
  for (; i + 8 * kPerWord <= n; i += 8 * kPerWord) {  // two blocks per iteration
    __builtin_memcpy(dst + i, block, 32);
    __builtin_memcpy(dst + i + 4 * kPerWord, block, 32);
  }
  for (; i + kPerWord <= n; i += kPerWord) {
    __builtin_memcpy(dst + i, &w, 8);
  }
  for (; i < n; ++i) {
    dst[i] = v;
  }
}

/// Rows after which a format's cleared band repeats: 8 (the dither matrix's period) unless
/// the format declares kRowInvariant (every row of one colour holds the same bytes).
template <class...>
struct make_void {
  using type = void;
};
template <class Format, class = void>
struct clear_period {
  static constexpr int32_t value = 8;
};
template <class Format>
struct clear_period<Format, typename make_void<decltype(Format::kRowInvariant)>::type> {
  static constexpr int32_t value = Format::kRowInvariant ? 1 : 8;
};

}  // namespace detail

/// Fill the band with one colour (through the format, so dithering applies by position)
/// and set every depth value to `depth_clear` (the far value kMax by default).
/// How: a pixel's bytes depend on its window row only through the 8x8 dither matrix
/// (wy & 7), so the band's first 8 rows (1 for a format without dithering,
/// clear_period) are stored pixel by pixel through the format and every later row is a
/// copy of the row that many above it, in 8-byte words; depth is filled with 8-byte words
/// holding 4 (D16) or 2 (D24) values. Cost: 8 rows (or 1) of per-pixel stores, then about
/// one load and one store per 8 bytes (16 on 64-bit hosts).
template <class Format, class Depth>
void clear_target(const RenderTarget<Format, Depth>& t, Rgb8 colour,
                  uint32_t depth_clear = Depth::kMax) {
  if (!t.valid()) {
    return;
  }
  constexpr int32_t kPeriod = detail::clear_period<Format>::value;
  for (int32_t row = 0; row < t.band_rows; ++row) {
    const PlaneRows rows = t.rows_at(row);
    if (row >= kPeriod) {
      const PlaneRows above = t.rows_at(row - kPeriod);
      for (int p = 0; p < Format::kPlanes; ++p) {
        detail::copy_bytes_wordwise(rows.row[p], above.row[p], Format::row_bytes(t.frame_width, p));
      }
      continue;
    }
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
  if constexpr (Depth::kEnabled) {
    detail::fill_values_wordwise(
        t.depth, static_cast<uint32_t>(t.band_rows) * static_cast<uint32_t>(t.frame_width),
        static_cast<typename Depth::value_type>(depth_clear));
  }
}

}  // namespace fxr

#endif  // FXR_RENDER_TARGET_HPP
