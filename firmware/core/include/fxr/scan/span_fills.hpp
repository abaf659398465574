// Fast path: the span fills of the unclamped triangle loop (unclamped_triangle.hpp), what
// walk_rows (row_walk.hpp) hands each row's span to. Every plane's value at a span start
// is c + ddx l + ddy iy (SpanStartRamp), kept modulo 2^32 or 2^64: a covered pixel's value
// lies in [0, 2^32) when setup found the triangle needs no clamping, so a span start is two
// multiply-adds and a pixel one add per ramp.
//   - PackedSpans (64-bit hosts, D16 or no depth): two attributes in one 64-bit word
//     (PackedRamp), so the pixel loop needs half the adds and registers;
//   - ChannelSpans (32-bit cores, or D24): one 32-bit ramp per channel, each span start
//     formed from its row (span_start_scaled_low: 32-bit products only).
// The layout choices below say what they measured.
//
// Namespace fxr::scan: internal to the core: used by the mesh pipeline and the tests; not
// a stable user API (the draw calls of fxr/scan_conversion.hpp are).
#ifndef FXR_SCAN_SPAN_FILLS_HPP
#define FXR_SCAN_SPAN_FILLS_HPP

#include <stdint.h>

#include "fxr/depth_buffer.hpp"
#include "fxr/render_target.hpp"
#include "fxr/scan/codegen_hints.hpp"
#include "fxr/scan/fast_span.hpp"
#include "fxr/triangle_setup.hpp"

namespace fxr {

namespace scan {

/// A plane on the direct path, evaluated at the start of a row's span: at_v0 +
/// round((ddx * X + ddy * (Y - y0) - ddx * x0) / 2^S) + 1/2 (biased so rounding the pixel is
/// a shift) for the span's first column l on row iy, X = l 2^S + 2^(S-1), Y = iy 2^S +
/// 2^(S-1). The two products are whole multiples of 2^S, ddx l 2^S and ddy iy 2^S, so they
/// leave the floor division and everything else folds into one constant:
///   value(l, iy) = c + ddx l + ddy iy,  c = at_v0 + 2^15 + floor(k / 2^S),
///   k = (ddx + ddy) 2^(S-1) - ddx x0 - ddy y0 + 2^(S-1),
/// the same integer as evaluate_attribute, and an empty row costs nothing. With |gradient| <
/// 2^40, coordinates in the guard band and columns and rows < 2^11, each term is < 2^60.
/// The span fills keep colour and D16 depth modulo 2^32 or 2^64 (a covered pixel's value
/// lies in [0, 2^32)), so a span start is two multiply-adds (ChannelSpans, PackedRamp).
///
/// No member initializers: begin() sets every member, and zeroing the four ramps of each
/// triangle first is a memset on a microcontroller.
struct SpanStartRamp {
  int64_t c;    ///< the value at column 0 of row 0, biased by 1/2, Q.16
  int64_t ddx;  ///< per column, Q.16
  int64_t ddy;  ///< per row, Q.16
  template <int S>
  [[gnu::always_inline]] void begin(const AttributePlane& p, int32_t x0, int32_t y0) {
    const int64_t half = int64_t{1} << (S - 1);
    const int64_t k = (p.ddx + p.ddy) * half - p.ddx * x0 - p.ddy * y0 + half;
    c = p.at_v0 + (int64_t{1} << 15) + (k >> S);  // >> is floor (arithmetic shift)
    ddx = p.ddx;
    ddy = p.ddy;
  }
};

/// SpanStartRamp's c for plane p times 2^8, modulo 2^32 (what ChannelSpans keeps), in
/// 32-bit arithmetic: c 2^8 mod 2^32 needs c mod 2^24, and with k = h 2^32 + l (0 <= l <
/// 2^32), floor(k / 2^S) = h 2^(32-S) + floor(l / 2^S), so for S <= 8 it needs only k mod
/// 2^32: every product of k is taken modulo 2^32 (one 32-bit multiply on a 32-bit core,
/// where the 64-bit terms cost three each).
template <int S>
[[gnu::always_inline]] inline uint32_t span_start_scaled_low(const AttributePlane& p, int32_t x0,
                                                             int32_t y0) {
  static_assert(S >= 1 && S <= 8, "floor(k / 2^S) mod 2^24 must depend on k mod 2^32 only");
  const uint32_t half = uint32_t{1} << (S - 1);
  const uint32_t ddx = static_cast<uint32_t>(p.ddx);
  const uint32_t ddy = static_cast<uint32_t>(p.ddy);
  const uint32_t k = (ddx + ddy) * half - ddx * static_cast<uint32_t>(x0) -
                     ddy * static_cast<uint32_t>(y0) + half;  // k mod 2^32
  const uint32_t c = static_cast<uint32_t>(p.at_v0) + (uint32_t{1} << 15) + (k >> S);
  return c << 8;
}

/// Two attributes of the unclamped path in one 64-bit word, hi 2^40 + lo 2^k, for 64-bit
/// hosts: the word is affine in the pixel position like each value, so stepping it is
/// exact modulo 2^64, and where both values are in range (hi < 2^24, lo 2^k < 2^40: a
/// covered pixel's biased colour or D16 depth) it holds them side by side. Then one add
/// steps two attributes and the pixel loop needs half the registers.
struct PackedRamp {
  uint64_t c;
  uint64_t ddx;
  uint64_t ddy;
  static PackedRamp pack(const SpanStartRamp& hi, const SpanStartRamp& lo, int lo_shift) {
    auto word = [lo_shift](int64_t h, int64_t l) {
      return (static_cast<uint64_t>(h) << 40) + (static_cast<uint64_t>(l) << lo_shift);
    };
    return PackedRamp{word(hi.c, lo.c), word(hi.ddx, lo.ddx), word(hi.ddy, lo.ddy)};
  }
};

/// The plane starts of band row `band_row` of a valid target (no plane is null, so no test
/// per plane as in RenderTarget::rows_at).
template <class Format, class Depth>
[[gnu::always_inline]] inline PlaneRows valid_rows_at(const RenderTarget<Format, Depth>& target,
                                                      uint32_t band_row) {
  PlaneRows rows{};
#pragma GCC unroll 3
  for (int p = 0; p < Format::kPlanes; ++p) {
    rows.row[p] = target.plane[p] + band_row * target.plane_stride[p];
  }
  return rows;
}

/// Span fill of the unclamped path on 64-bit hosts (D16 or no depth): red and green in one
/// PackedRamp (r 2^40 + g 2^8), blue and depth in the other (b 2^40 + z). A channel is the
/// top byte of its lane: r = word >> 56, g = low half >> 24; z is the low half >> 16.
template <class Format, class Depth, bool kColourRamps>
struct PackedSpans {
  /// fill() uses the row only for the format's store: unused where the store ignores it.
  static constexpr bool kRowUnused = row_invariant<Format>::value;
  const RenderTarget<Format, Depth>& target;
  PackedRamp rg;
  PackedRamp bz;
  /// Row iy's plane and depth rows and both words at column 0 (c + ddy iy), stepped row by
  /// row; a span start adds ddx lo. Every sum is exact modulo 2^64, like the words.
  struct Cursor {
    PlaneRows rows;
    typename Depth::value_type* depth_row;
    uint64_t a;
    uint64_t b;
  };
  /// What next_row adds to a cursor, copied from the target and the ramps, and the words'
  /// steps along a row (walk_rows keeps them in one place, see keep_in_memory: on x86 the
  /// pixel loop then adds its steps from memory, and the two registers they took keep the
  /// row loop's values).
  struct Steps {
    intptr_t plane[Format::kPlanes];
    intptr_t depth;  ///< in bytes: on x86 one add from memory, no scaling
    uint64_t a;
    uint64_t b;
    uint64_t da;  ///< per column
    uint64_t db;
  };
  [[gnu::always_inline]] Cursor first_row(int64_t iy) const {
    const uint32_t band_row = static_cast<uint32_t>(iy - target.band_y0);
    Cursor c;
    c.rows = valid_rows_at(target, band_row);
    c.depth_row = Depth::kEnabled
                      ? target.depth + band_row * static_cast<uint32_t>(target.frame_width)
                      : nullptr;
    c.a = kColourRamps ? rg.c + rg.ddy * static_cast<uint64_t>(iy) : rg.c;
    c.b = bz.c + bz.ddy * static_cast<uint64_t>(iy);
    return c;
  }
  [[gnu::always_inline]] Steps row_steps() const {
    Steps s;  // NOLINT(cppcoreguidelines-pro-type-member-init): every member is set below
#pragma GCC unroll 3
    for (int p = 0; p < Format::kPlanes; ++p) {
      s.plane[p] = static_cast<intptr_t>(target.plane_stride[p]);
    }
    s.depth = static_cast<intptr_t>(sizeof(typename Depth::value_type)) * target.frame_width;
    s.a = rg.ddy;
    s.b = bz.ddy;
    s.da = rg.ddx;
    s.db = bz.ddx;
    return s;
  }
  [[gnu::always_inline]] void next_row(Cursor& c, const Steps& s) const {
#pragma GCC unroll 3
    for (int p = 0; p < Format::kPlanes; ++p) {
      c.rows.row[p] += s.plane[p];
    }
    if constexpr (Depth::kEnabled) {
      c.depth_row = reinterpret_cast<typename Depth::value_type*>(
          reinterpret_cast<uint8_t*>(c.depth_row) + s.depth);
    }
    if constexpr (kColourRamps) {
      c.a += s.a;
    }
    c.b += s.b;
  }
  /// Fills the span [lo, hi] of the cursor's row iy, lo <= hi (walk_rows calls it only for
  /// a span that is not empty: the pixel loops test at their end, not before the first
  /// pixel); adds the pixels it hides to `hidden`.
  [[gnu::always_inline]] void fill(const Cursor& c, const Steps& s, int32_t lo, int32_t hi,
                                   int64_t iy, uint32_t& hidden) const {
    const auto y = static_cast<int32_t>(iy);
    const PlaneRows& rows = c.rows;
    uint64_t a = kColourRamps ? c.a + s.da * static_cast<uint64_t>(lo) : c.a;
    uint64_t b = c.b + s.db * static_cast<uint64_t>(lo);
    if constexpr (Depth::kEnabled) {
      typename Depth::value_type* depth_row = c.depth_row;
      int32_t ix = lo;
      do {
        const uint32_t zi = static_cast<uint32_t>(b) >> 16;
        // Expected to pass, so the written pixel's path falls through (measured: GCC laid
        // it out as the branch target otherwise, one jump more a pixel).
        if (__builtin_expect(zi < depth_row[ix], 1)) {
          depth_row[ix] = static_cast<typename Depth::value_type>(zi);
          Format::store(rows, ix, y, static_cast<uint32_t>(a >> 56), static_cast<uint32_t>(a) >> 24,
                        static_cast<uint32_t>(b >> 56));
        } else {
          ++hidden;  // most pixels of a mesh pass: the count is off their path
        }
        a += s.da;
        b += s.db;
      } while (++ix <= hi);
    } else {
      int32_t ix = lo;
      do {
        Format::store(rows, ix, y, static_cast<uint32_t>(a >> 56), static_cast<uint32_t>(a) >> 24,
                      static_cast<uint32_t>(b >> 56));
        a += s.da;
        b += s.db;
      } while (++ix <= hi);
    }
  }
};

/// What a span fill that forms each span from its row and column keeps from row to row:
/// nothing (walk_rows' Cursor and Steps are empty).
struct RowFreeSpans {
  struct Cursor {};
  struct Steps {};
  [[gnu::always_inline]] Cursor first_row(int64_t /*iy*/) const { return Cursor{}; }
  [[gnu::always_inline]] Steps row_steps() const { return Steps{}; }
  [[gnu::always_inline]] void next_row(Cursor& /*c*/, const Steps& /*s*/) const {}
};

/// Span fill of the unclamped path where a 64-bit add costs two (32-bit cores) or depth
/// does not fit a lane (D24): each channel its own uint32_t ramp, scaled by 2^8 so the
/// channel is the top byte (one shift, no mask), and depth its own DepthInt ramp.
/// kOpaqueRow: each span start multiplies by its row as an opaque value (see fill).
template <class Format, class Depth, bool kColourRamps, bool kOpaqueRow = false>
struct ChannelSpans : RowFreeSpans {
  using DepthInt = typename conditional_int<(Depth::kMax <= 0xFFFFu)>::type;
  static constexpr bool kRowUnused = false;  ///< fill() forms each span from its row
  const RenderTarget<Format, Depth>& target;
  uint32_t c[3];  ///< modulo 2^32, as every term of a colour start
  uint32_t ddx[3];
  uint32_t ddy[3];
  DepthInt zc;
  DepthInt zdx;
  DepthInt zdy;
  // No state per row (RowFreeSpans): each span start is formed from its row and column (on
  // 32-bit cores two multiply-accumulates a channel; a stepped cursor would carry four more
  // values from row to row, and this path has not been measured with one).
  /// Fills row iy's span [lo, hi]; adds the pixels it hides to `hidden`.
  [[gnu::always_inline]] void fill(const Cursor& /*c*/, const Steps& /*s*/, int32_t lo, int32_t hi,
                                   int64_t iy, uint32_t& hidden) const {
    const uint32_t band_row = static_cast<uint32_t>(iy - target.band_y0);
    const auto y = static_cast<int32_t>(iy);
    const PlaneRows rows = valid_rows_at(target, band_row);
    const uint32_t ulo = static_cast<uint32_t>(lo);
    uint32_t uiy = static_cast<uint32_t>(iy);
    if constexpr (kOpaqueRow) {
      // The row as an opaque value: GCC otherwise strength-reduces each ddy * iy into a sum
      // stepped every row, four more values the M4's 32-bit profile loop (NarrowFixedBound)
      // spills and reloads on every row, spans or not: measured 2.3 % fewer instructions a
      // frame there, and 0.5 % more in the 64-bit profile's loop (ColumnBound<int32_t>).
      keep_as_value(uiy);
    }
    uint32_t r = c[0];
    uint32_t g = c[1];
    uint32_t b = c[2];
    if constexpr (kColourRamps) {
      r += ddx[0] * ulo + ddy[0] * uiy;
      g += ddx[1] * ulo + ddy[1] * uiy;
      b += ddx[2] * ulo + ddy[2] * uiy;
    }
    const uint32_t dr = kColourRamps ? ddx[0] : 0;
    const uint32_t dg = kColourRamps ? ddx[1] : 0;
    const uint32_t db = kColourRamps ? ddx[2] : 0;
    if constexpr (Depth::kEnabled) {
      typename Depth::value_type* depth_row =
          target.depth + band_row * static_cast<uint32_t>(target.frame_width);
      DepthInt z = zc + zdx * static_cast<DepthInt>(ulo) + zdy * static_cast<DepthInt>(uiy);
      const DepthInt dz = zdx;
      for (int32_t ix = lo; ix <= hi; ++ix) {
        const uint32_t zi = static_cast<uint32_t>(z >> 16);
        if (zi < depth_row[ix]) {
          depth_row[ix] = static_cast<typename Depth::value_type>(zi);
          Format::store(rows, ix, y, r >> 24, g >> 24, b >> 24);
        } else {
          ++hidden;  // as in PackedSpans::fill
        }
        z += dz;
        r += dr;
        g += dg;
        b += db;
      }
    } else {
      for (int32_t ix = lo; ix <= hi; ++ix) {
        Format::store(rows, ix, y, r >> 24, g >> 24, b >> 24);
        r += dr;
        g += dg;
        b += db;
      }
    }
  }
};

}  // namespace scan
}  // namespace fxr

#endif  // FXR_SCAN_SPAN_FILLS_HPP
