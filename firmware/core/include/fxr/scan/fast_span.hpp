// Fast path: one span of affine colour (Gouraud, flat) without clamping. scan_triangle's
// general pixel loop rounds and clamps every channel and depth at every pixel
// (round_q16_clamped) and tests the depth function. When both ends of a span round inside
// [0, max], every pixel between them does too (the values are affine along the span), so
// scan_span_fast steps 32-bit biased ramps (UnclampedRamp) instead: per pixel one depth
// compare, the format store and four adds, with the same bytes. It refuses (writing
// nothing) any span that would need clamping, so the general loop stays the reference.
//
// Namespace fxr::scan: internal to the core: used by the mesh pipeline and the tests; not
// a stable user API (the draw calls of fxr/scan_conversion.hpp are).
#ifndef FXR_SCAN_FAST_SPAN_HPP
#define FXR_SCAN_FAST_SPAN_HPP

#include <stdint.h>

#include "fxr/depth_buffer.hpp"
#include "fxr/render_target.hpp"
#include "fxr/triangle_setup.hpp"

namespace fxr {

namespace scan {

/// uint32_t when true, uint64_t otherwise (no <type_traits> in a freestanding build).
template <bool kNarrow>
struct conditional_int {
  using type = uint32_t;
};
template <>
struct conditional_int<false> {
  using type = uint64_t;
};

/// A Q.16 value stepped along a span of n pixels, rounded (ties up) to [0, max] at each
/// pixel. When both ends of the span round inside [0, max] without clamping, so does every
/// pixel between them (the value is affine along the span), and the value biased by 1/2
/// fits `Int`: the pixel's integer is then one shift of the biased value, exactly what
/// round_q16_clamped gives. `Int` is uint32_t when (max + 1) * 2^16 <= 2^32.
template <typename Int>
struct UnclampedRamp {
  Int biased;
  Int step;
  /// False when the span needs the clamped path (or a gradient is too steep to check).
  static bool make(int64_t start, int64_t gradient, int32_t n, uint32_t max, UnclampedRamp* out) {
    constexpr int64_t kSteep = int64_t{1} << 40;  // n < 2^12: n * gradient < 2^52
    if (gradient <= -kSteep || gradient >= kSteep) {
      return false;
    }
    const int64_t limit = (int64_t{max} + 1) << 16;  // biased values in [0, limit)
    const int64_t first = start + (int64_t{1} << 15);
    const int64_t last = first + int64_t{n - 1} * gradient;
    if (first < 0 || first >= limit || last < 0 || last >= limit) {
      return false;
    }
    out->biased = static_cast<Int>(first);
    out->step = static_cast<Int>(gradient);  // modular: exact while the value stays in range
    return true;
  }
  uint32_t value() const { return static_cast<uint32_t>(biased >> 16); }
  void advance() { biased += step; }
};

/// The span loop of affine colour (Gouraud, flat) with depth test LESS (or no depth) when
/// no value needs clamping: per pixel one depth compare, the format store and four adds.
/// Returns false (having written nothing) when the span must take the general loop.
template <class Shading, class Format, class Depth>
bool scan_span_fast(const RasterState& state, const Shading& shading, const AttributePlane& zp,
                    int64_t z, const PlaneRows& rows, typename Depth::value_type* depth_row,
                    int32_t iy, int32_t lo, int32_t hi, uint32_t* written) {
  using Ramp = UnclampedRamp<uint32_t>;
  const int32_t n = hi - lo + 1;
  Ramp r{};
  Ramp g{};
  Ramp b{};
  if (!Ramp::make(shading.start(0), shading.gradient(0), n, 255, &r) ||
      !Ramp::make(shading.start(1), shading.gradient(1), n, 255, &g) ||
      !Ramp::make(shading.start(2), shading.gradient(2), n, 255, &b)) {
    return false;
  }
  uint32_t count = 0;
  if constexpr (Depth::kEnabled) {
    static_assert(Depth::kMax <= 0xFFFFu || sizeof(typename Depth::value_type) == 4,
                  "depth ramp type");
    using DepthInt = typename conditional_int<(Depth::kMax <= 0xFFFFu)>::type;
    UnclampedRamp<DepthInt> zr{};
    if (state.depth_func != DepthFunc::kLess || !state.depth_write ||
        !UnclampedRamp<DepthInt>::make(z, zp.ddx, n, Depth::kMax, &zr)) {
      return false;
    }
    for (int32_t ix = lo; ix <= hi; ++ix) {
      const uint32_t zi = zr.value();
      if (zi < depth_row[ix]) {
        depth_row[ix] = static_cast<typename Depth::value_type>(zi);
        Format::store(rows, ix, iy, r.value(), g.value(), b.value());
        ++count;
      }
      zr.advance();
      r.advance();
      g.advance();
      b.advance();
    }
  } else {
    static_cast<void>(state);
    static_cast<void>(zp);
    static_cast<void>(z);
    static_cast<void>(depth_row);
    for (int32_t ix = lo; ix <= hi; ++ix) {
      Format::store(rows, ix, iy, r.value(), g.value(), b.value());
      r.advance();
      g.advance();
      b.advance();
    }
    count = static_cast<uint32_t>(n);
  }
  *written += count;
  return true;
}

}  // namespace scan
}  // namespace fxr

#endif  // FXR_SCAN_FAST_SPAN_HPP
