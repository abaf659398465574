// Homogeneous clipping (contract rule 10): triangles against the near and far planes and the
// guard-band planes, so no triangle handed to setup leaves the guard band, then projection
// and viewport mapping to snapped screen positions.
//
// Planes, as distances d >= 0 inside (clip coordinates, Q16.16):
//   near z + w,  far w - z,  guard x + g_x w, g_x w - x, y + g_y w, g_y w - y
// where g = (2 E - side) / side puts the guard band's edge at E = Profile<S>::kClipEdgePx
// from the frame's origin and its far corner (2040 px in the 64-bit profile, 1016 px in the
// 32-bit one), 8 px inside the raster core's guard band, a margin for the rounding of
// intersections.
//
// No cracks: an edge shared by two triangles is cut at the same point in both, because
// the intersection is always computed from the inside vertex towards the outside one,
// whatever the direction the triangle walks the edge.
#ifndef FXR_CLIPPING_HPP
#define FXR_CLIPPING_HPP

#include <stdint.h>

#include "fxr/code_size.hpp"
#include "fxr/profile.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/vec_math.hpp"
#include "fxr/wide_math.hpp"

namespace fxr {

/// A vertex in clip space with the attributes that are interpolated across a cut.
struct ClipVertex {
  int32_t x;  ///< Q16.16 clip coordinates
  int32_t y;
  int32_t z;
  int32_t w;
  int32_t r;  ///< Q8.8 colour
  int32_t g;
  int32_t b;
  Unit3 normal;  ///< view-space normal, Q1.30 (Phong shading)
  Vec3 view;     ///< view-space position, Q16.16 (Phong and flat shading)
};

enum ClipPlaneBit : uint16_t {
  kClipNear = 1u << 0,
  kClipFar = 1u << 1,
  kClipGuardLeft = 1u << 2,
  kClipGuardRight = 1u << 3,
  kClipGuardBottom = 1u << 4,
  kClipGuardTop = 1u << 5,
  kClipMustClip = 0x3Fu,   ///< the planes a triangle must be cut against
  kOutsideLeft = 1u << 6,  ///< outside the view frustum's side planes: for trivial rejects
  kOutsideRight = 1u << 7,
  kOutsideBottom = 1u << 8,
  kOutsideTop = 1u << 9,
};

constexpr int kClipPlaneCount = 6;
constexpr int kMaxClippedVertices = 3 + kClipPlaneCount;

/// The frame the clip space maps to.
struct Viewport {
  int32_t width;
  int32_t height;
  int32_t guard_x;  ///< g_x, Q16.16
  int32_t guard_y;  ///< g_y, Q16.16
};

/// The viewport of a width x height frame for the profile of S subpixel bits (the S the
/// mesh functions take: its guard band decides the clipper's planes).
template <int S = kProfile64>
constexpr Viewport make_viewport(int32_t width, int32_t height) {
  constexpr int64_t kTwiceEdge = 2 * int64_t{Profile<S>::kClipEdgePx};
  return Viewport{width, height, static_cast<int32_t>(((kTwiceEdge - width) << 16) / width),
                  static_cast<int32_t>(((kTwiceEdge - height) << 16) / height)};
}

/// Signed distance to plane `p` (0..5 in ClipPlaneBit order), Q16.16 in 64 bits.
constexpr int64_t plane_distance(const ClipVertex& v, const Viewport& vp, int p) {
  const int64_t gxw = shift_round(mul_i32(vp.guard_x, v.w), 16);
  const int64_t gyw = shift_round(mul_i32(vp.guard_y, v.w), 16);
  switch (p) {
    case 0:
      return int64_t{v.z} + v.w;
    case 1:
      return int64_t{v.w} - v.z;
    case 2:
      return int64_t{v.x} + gxw;
    case 3:
      return gxw - v.x;
    case 4:
      return int64_t{v.y} + gyw;
    default:
      return gyw - v.y;
  }
}

/// The planes a vertex is outside of (ClipPlaneBit mask): bit p is plane_distance(v, vp, p)
/// < 0, each distance's sign read off one 64-bit subtraction instead of a switch per plane
/// (the guard products formed once; w - z < 0 is z > w). Bounds, for any int32 inputs:
/// -w <= 2^31 (w = INT32_MIN too), |g w| <= 2^62 and after the shift <= 2^46, so every
/// difference is below 2^48, far from the int64 limits.
constexpr uint16_t clip_outcode(const ClipVertex& v, const Viewport& vp) {
  // Inside the view volume (most vertices): each of the six differences below is >= 0, and
  // where g >= 1 also g w >= w (w >= 0 there), so no guard plane can be crossed either.
  const int64_t inside = (int64_t{v.x} + v.w) | (int64_t{v.w} - v.x) | (int64_t{v.y} + v.w) |
                         (int64_t{v.w} - v.y) | (int64_t{v.z} + v.w) | (int64_t{v.w} - v.z);
  if (inside >= 0 && vp.guard_x >= (1 << 16) && vp.guard_y >= (1 << 16)) {
    return 0;
  }
  const int64_t gxw = shift_round(mul_i32(vp.guard_x, v.w), 16);
  const int64_t gyw = shift_round(mul_i32(vp.guard_y, v.w), 16);
  const int64_t minus_w = -int64_t{v.w};
  const int64_t x = v.x;
  const int64_t y = v.y;
  const int64_t z = v.z;
  const int64_t w = v.w;
  // a < b as the sign bit of a - b (no overflow: see the bounds above).
  auto below = [](int64_t a, int64_t b) {
    return static_cast<uint32_t>(static_cast<uint64_t>(a - b) >> 63);
  };
  const uint32_t code = below(z, minus_w) * kClipNear | below(w, z) * kClipFar |
                        below(x, -gxw) * kClipGuardLeft | below(gxw, x) * kClipGuardRight |
                        below(y, -gyw) * kClipGuardBottom | below(gyw, y) * kClipGuardTop |
                        below(x, minus_w) * kOutsideLeft | below(w, x) * kOutsideRight |
                        below(y, minus_w) * kOutsideBottom | below(w, y) * kOutsideTop;
  return static_cast<uint16_t>(code);
}

namespace detail {

constexpr int32_t lerp_q30(int32_t from, int32_t to, int64_t t) {
  // |to - from| < 2^32, t <= 2^30: the product < 2^62.
  return static_cast<int32_t>(from + shift_round((int64_t{to} - from) * t, 30));
}

constexpr ClipVertex intersect(const ClipVertex& in, const ClipVertex& out, int64_t d_in,
                               int64_t d_out) {
  // t = d_in / (d_in - d_out) in [0, 1], Q1.30; d_in >= 0 > d_out.
  const int64_t t = mul_div_round(d_in, int64_t{1} << 30, d_in - d_out);
  return ClipVertex{
      lerp_q30(in.x, out.x, t),
      lerp_q30(in.y, out.y, t),
      lerp_q30(in.z, out.z, t),
      lerp_q30(in.w, out.w, t),
      lerp_q30(in.r, out.r, t),
      lerp_q30(in.g, out.g, t),
      lerp_q30(in.b, out.b, t),
      Unit3{lerp_q30(in.normal.x, out.normal.x, t), lerp_q30(in.normal.y, out.normal.y, t),
            lerp_q30(in.normal.z, out.normal.z, t)},
      Vec3{lerp_q30(in.view.x, out.view.x, t), lerp_q30(in.view.y, out.view.y, t),
           lerp_q30(in.view.z, out.view.z, t)}};
}

}  // namespace detail

/// Sutherland-Hodgman clipping of a convex polygon against the planes in `planes`.
/// `poly` holds `count` vertices and room for kMaxClippedVertices; returns the new count
/// (0 when nothing is left).
inline int clip_polygon(ClipVertex* poly, int count, uint16_t planes, const Viewport& vp) {
  ClipVertex scratch[kMaxClippedVertices];
  for (int p = 0; p < kClipPlaneCount && count > 0; ++p) {
    if ((planes & (1u << p)) == 0) {
      continue;
    }
    int n = 0;
    for (int i = 0; i < count; ++i) {
      const ClipVertex& a = poly[i];
      const ClipVertex& b = poly[(i + 1) % count];
      const int64_t da = plane_distance(a, vp, p);
      const int64_t db = plane_distance(b, vp, p);
      if (da >= 0) {
        scratch[n++] = a;
      }
      if ((da >= 0) != (db >= 0) && n < kMaxClippedVertices) {
        scratch[n++] = da >= 0 ? detail::intersect(a, b, da, db) : detail::intersect(b, a, db, da);
      }
    }
    for (int i = 0; i < n; ++i) {
      poly[i] = scratch[i];
    }
    count = n;
  }
  return count < 3 ? 0 : count;
}

namespace detail {

/// div_round_half_even(n, d) for 0 < d < 2^31 and |n| < 2^63. In 32-bit parts (kInParts,
/// where 64-bit divides are library calls), a quotient below 2^32 (|n| >> 32 < d: every
/// vertex inside the guard band or the clip volume) is one narrow divide of the magnitude
/// (no 64-bit quotient, no call), rounded half to even and given the sign of n (ties to even
/// is symmetric); other quotients take the general divide.
template <bool kInParts = kDivideInParts>
constexpr int64_t div_round_half_even_by_w(int64_t n, int64_t d) {
  if constexpr (kInParts) {
    const uint64_t mag = abs_u64(n);
    const uint32_t ud = static_cast<uint32_t>(d);
    if ((mag >> 32) < ud) {
      uint32_t r = 0;
      uint64_t q = divide_u64_by_u32_narrow(mag, ud, &r);
      q += r > ud - r || (r == ud - r && (q & 1u) != 0) ? 1u : 0u;  // q <= 2^32
      return n < 0 ? -static_cast<int64_t>(q) : static_cast<int64_t>(q);
    }
  }
  return div_round_half_even(n, d);
}

/// R, about 2^63 / wn for a normalized 2^31 <= wn < 2^32: the 32-bit profile's one reciprocal
/// per vertex, from one 32/32 divide and one Newton step (no 64-bit divide, no 64/32 long
/// division). Bound: 2^63 (1 - 2^-28.9) < R wn < 2^63, so R < 2^32. Proof:
///
/// 1. h = floor(wn / 2^16) + 1 in [2^15 + 1, 2^16], so wn / 2^16 < h <= wn / 2^16 + 1, and
///    r0 = floor((2^32 - 1) / h) < 2^17. Then r0 wn < 2^48, and with wn >= (h - 1) 2^16 and
///    r0 > (2^32 - 1) / h - 1, d0 = 1 - r0 wn / 2^48 < 1/h + (h + 1) / 2^32 <= 1.26 2^-15.
/// 2. Newton: e = 2^48 - r0 wn = d0 2^48 (exact, 0 < e < 1.26 2^33, so e >> 3 < 2^31) and
///    R = r0 2^15 + floor(r0 floor(e / 8) / 2^30). Without the floors, R = r0 2^15 (1 + d0)
///    and R wn / 2^63 = (1 - d0)(1 + d0) = 1 - d0^2; the two floors take less than
///    r0 (7/8) / 2^30 + 1 < 1.0002 from R, less than 1.0002 2^-31 of R wn / 2^63 (wn < 2^32).
///    So 0 < 1 - R wn / 2^63 < 1.59 2^-30 + 0.51 2^-30 < 2^-28.9, and R <= r0 2^15 (1 + d0)
///    = 2^63 (1 - d0^2) / wn < 2^32: no step overflows 32 bits.
/// Measured over every wn (2^31 values): 1 - R wn / 2^63 < 2^-29.15, e < 2^33.32.
/// Cost: one 32/32 divide, two 32x32->64 multiplies and a few shifts and adds; cheaper than the
/// exact floor((2^63 - 1) / wn), a 64/32 long division of two 16-bit digits (two divides and
/// their corrections), on Cortex-M4 and on Cortex-M0 (where each divide is a library call).
constexpr uint32_t reciprocal_normalized(uint32_t wn) {
  const uint32_t h = (wn >> 16) + 1u;
  const uint32_t r0 = 0xFFFFFFFFu / h;
  const uint64_t e = (uint64_t{1} << 48) - uint64_t{r0} * wn;
  const uint32_t e8 = static_cast<uint32_t>(e >> 3);
  return (r0 << 15) + static_cast<uint32_t>((uint64_t{r0} * e8) >> 30);
}

/// floor(R s / 2^16) with s = the scale normalized to [2^14, 2^15), from 32-bit products only:
/// R = Rh 2^16 + Rl, so R s / 2^16 = Rh s + Rl s / 2^16 with both products below 2^31.
/// The result is below 2^31 (an int32 factor for SMULL) and at least 2^29 - 1.
constexpr int32_t scaled_reciprocal(uint32_t r, uint32_t s_norm) {
  return static_cast<int32_t>((r >> 16) * s_norm + (((r & 0xFFFFu) * s_norm) >> 16));
}

/// floor(p / 2^sh + 1/2) for 1 <= sh <= 62: round half up.
constexpr int64_t shift_round_half_up(int64_t p, int sh) { return ((p >> (sh - 1)) + 1) >> 1; }

/// The low 32 bits of shift_round_half_up(p, sh) for |p| < 2^62 and 1 <= sh <= 62, all the
/// projection's int32 results keep of it. It is floor((p + 2^(sh-1)) / 2^sh) (the floor of
/// a floor halved is the floor of the half), and for sh >= 33 the addend 2^(sh-1) has no
/// bit in the low word: then the high word alone, plus 2^(sh-33) (|high| < 2^30, so no
/// overflow), shifted by sh - 32 gives it, two 32-bit operations instead of a 64-bit shift
/// by a variable amount. Smaller shifts take the 64-bit form.
constexpr uint32_t shift_round_half_up_low_word(int64_t p, int sh) {
  if (sh >= 33) {
    const int32_t high = static_cast<int32_t>(p >> 32) + (int32_t{1} << (sh - 33));
    return static_cast<uint32_t>(high >> (sh - 32));
  }
  return static_cast<uint32_t>(shift_round_half_up(p, sh));
}

/// The 32-bit profile's projection (S = 4): one reciprocal of w, then products; no 64-bit
/// divide. Defined for w > 0, any int32 x, y, z and sides 1..4095 px.
///
/// With s = clz(w) (1..31) and wn = w 2^s, R = reciprocal_normalized(wn) gives
/// R 2^(s-63) = (1 - e_R) / w, 0 <= e_R < 2^-28.9. For the axis of side n, N = n 2^(S-1)
/// (8 <= N < 2^15, the half side in subpixels) has b significant bits; Nn = N 2^(15-b) lies
/// in [2^14, 2^15), and the axis' reciprocal K = floor(R Nn / 2^16) (scaled_reciprocal) in
/// [2^29 - 1, 2^31). So x N / w = x K 2^-(62-s-b) up to the errors below, and
/// X = N + round_half_up(x K 2^-(62-s-b)), Y = N + round_half_up(-y K' 2^-(62-s-b)), with
/// 62 - s - b in [16, 57] and |x K| < 2^62: no overflow for any input.
///
/// Error of the screen position before snapping, subpixels: with A = |x N / w| (the distance
/// from the frame's centre), x K 2^-(62-s-b) = (x N / w)(1 - e_R) - x t 2^-(62-s-b) for K's
/// floor t in [0, 1), and |x| 2^-(62-s-b) = A (wn / 2^32) (2^b / N) 2^-30 < A 2^-29. So the
/// error is below A (2^-28.9 + 2^-29) < A 2^-27.9. Inside the guard band A < 1024 * 16 + 8128
/// < 1.5 2^14, so the error is below 1.5 2^-13.9 < 1e-4 subpixels at S = 4; snapping then
/// adds at most 1/2 (ties round up, where the exact divide rounds them to even).
///
/// Window depth: z_w = 2^29 + round_half_up(z floor(R / 2) 2^-(33-s)) (33 - s in [2, 32]);
/// before rounding its error is below 2^29 e_R + |z| 2^(s-34) < 2^0.1 + 2^-2 < 1.33 units
/// of Q1.30 for |z| <= w (unclipped), 8.2e-5 D16 LSB (16384 units), and below 1.83 units,
/// 1.2e-4 D16 LSB, after rounding.
template <int S>
constexpr RasterVertex project_position_narrow(const ClipVertex& v, const Viewport& vp) {
  const uint32_t w = static_cast<uint32_t>(v.w);
  const int s = __builtin_clz(w);
  const uint32_t r = reciprocal_normalized(w << s);
  auto axis = [&](int32_t side, int32_t c, bool down) {
    const uint32_t n = static_cast<uint32_t>(side) << (S - 1);
    const int b = 32 - __builtin_clz(n);
    const int32_t k = scaled_reciprocal(r, n << (15 - b));
    const int64_t p = mul_i32(c, k);
    if constexpr (kFastPaths) {
      // The int32 of n + the rounded quotient: its low word is the sum of the low words.
      return static_cast<int32_t>(n + shift_round_half_up_low_word(down ? -p : p, 62 - s - b));
    }
    return static_cast<int32_t>(int64_t{n} + shift_round_half_up(down ? -p : p, 62 - s - b));
  };
  RasterVertex out{};
  out.x = axis(vp.width, v.x, false);
  out.y = axis(vp.height, v.y, true);
  const int64_t pz = mul_i32(v.z, static_cast<int32_t>(r >> 1));
  out.z = WindowDepth::from_raw(
      static_cast<int32_t>((int64_t{1} << 29) + shift_round_half_up(pz, 33 - s)));
  return out;
}

}  // namespace detail

/// Perspective divide and viewport mapping of the position alone: clip coordinates ->
/// snapped screen position (S subpixel bits, y down) and window depth, colour 0.
/// X = round_even((x / w + 1) * width / 2 * 2^S), Y = round_even((1 - y / w) * height / 2 *
/// 2^S), z_w = (z / w + 1) / 2. Requires w > 0. Bounds: |x + w| < 2^33 raw, width * 2^(S-1)
/// <= 2^18, so the numerators < 2^51. The 32-bit profile (S = 4) computes the same values
/// from one reciprocal of w instead (detail::project_position_narrow, its error bounds
/// there): within 1e-4 subpixels before snapping, ties rounded up.
template <int S>
constexpr RasterVertex project_position(const ClipVertex& v, const Viewport& vp) {
  if constexpr (Profile<S>::kNarrow) {
    return detail::project_position_narrow<S>(v, vp);
  }
  const int64_t w = v.w;
  RasterVertex out{};
  out.x = static_cast<int32_t>(
      detail::div_round_half_even_by_w((int64_t{v.x} + w) * (int64_t{vp.width} << (S - 1)), w));
  out.y = static_cast<int32_t>(
      detail::div_round_half_even_by_w((w - int64_t{v.y}) * (int64_t{vp.height} << (S - 1)), w));
  out.z = WindowDepth::from_raw(static_cast<int32_t>(
      detail::div_round_half_even_by_w((int64_t{v.z} + w) * (int64_t{1} << 29), w)));
  return out;
}

/// project_position with the vertex's colour, each Q8.8 channel clamped to [0, 0xFFFF].
template <int S>
constexpr RasterVertex project_to_screen(const ClipVertex& v, const Viewport& vp) {
  RasterVertex out = project_position<S>(v, vp);
  auto channel = [](int32_t c) {
    return static_cast<ChannelQ8_8>(c < 0 ? 0 : c > 0xFFFF ? 0xFFFF : c);
  };
  out.r = channel(v.r);
  out.g = channel(v.g);
  out.b = channel(v.b);
  return out;
}

}  // namespace fxr

#endif  // FXR_CLIPPING_HPP
