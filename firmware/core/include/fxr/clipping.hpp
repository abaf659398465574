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
  const int64_t gxw = shift_round(int64_t{vp.guard_x} * v.w, 16);
  const int64_t gyw = shift_round(int64_t{vp.guard_y} * v.w, 16);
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
  const int64_t gxw = shift_round(int64_t{vp.guard_x} * v.w, 16);
  const int64_t gyw = shift_round(int64_t{vp.guard_y} * v.w, 16);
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

}  // namespace detail

/// Perspective divide and viewport mapping of the position alone: clip coordinates ->
/// snapped screen position (S subpixel bits, y down) and window depth, colour 0.
/// X = round_even((x / w + 1) * width / 2 * 2^S), Y = round_even((1 - y / w) * height / 2 *
/// 2^S), z_w = (z / w + 1) / 2. Requires w > 0. Bounds: |x + w| < 2^33 raw, width * 2^(S-1)
/// <= 2^18, so the numerators < 2^51.
template <int S>
constexpr RasterVertex project_position(const ClipVertex& v, const Viewport& vp) {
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
