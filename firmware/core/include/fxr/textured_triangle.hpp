// Textured triangles (contract rule 13): the texel coordinates and the shaded colour are
// varyings of draw_triangle_varying, interpolated affinely in screen space or, perspective-
// correctly, as a q and a q with q = w_min / w; each pixel samples the texture
// (fxr/texture.hpp) and combines the texel with the colour.
#ifndef FXR_TEXTURED_TRIANGLE_HPP
#define FXR_TEXTURED_TRIANGLE_HPP

#include <stdint.h>

#include "fxr/code_size.hpp"
#include "fxr/scan/textured_spans.hpp"
#include "fxr/scan_conversion.hpp"
#include "fxr/texture.hpp"
#include "fxr/wide_math.hpp"

namespace fxr {

/// A vertex's texture data: texel coordinates (Q16.16 texels) and its perspective weight
/// q = w_min / w in Q1.30 (perspective_q30), read only by a perspective-correct draw.
struct TexturedVertex {
  TexCoord u = 0;
  TexCoord v = 0;
  int32_t q = int32_t{1} << 30;
};

/// q_i = round(w_min 2^30 / w_i) for the three w > 0 of a triangle (any common unit): each
/// in (0, 2^30], 2^30 at the vertex nearest the eye.
inline void perspective_q30(const int64_t w[3], int32_t q[3]) {
  int64_t w_min = w[0];
  for (int i = 1; i < 3; ++i) {
    w_min = w[i] < w_min ? w[i] : w_min;
  }
  for (int i = 0; i < 3; ++i) {
    q[i] = static_cast<int32_t>(mul_div_round(w_min, int64_t{1} << 30, w[i]));
  }
}

namespace detail {

/// What a draw with an invalid texture returns: nothing drawn, counted as outside the target.
inline TriangleResult refuse_texture(RasterStats* stats) {
  if (stats != nullptr) {
    ++stats->outside_target;
  }
  return TriangleResult::kOutsideTarget;
}

}  // namespace detail

namespace scan {

/// Per-pixel colour of a textured triangle. Varyings r, g, b (Q8.8) and u, v (Q16.16
/// texels); perspective: each weighted by q, and q as the sixth, divided back first.
template <bool kPerspective>
struct TextureShader {
  static constexpr int kVaryings = kPerspective ? 6 : 5;
  const Texture& texture;
  const TextureSampler& sampler;
  void operator()(const int64_t (&v)[kVaryings], uint32_t rgb[3]) const {
    int64_t a[5];
    if constexpr (kPerspective) {
      divide_back(v, a);
    } else {
      for (int i = 0; i < 5; ++i) {
        a[i] = v[i];
      }
    }
    uint32_t shaded[3];
    for (int c = 0; c < 3; ++c) {
      shaded[c] = a[c] < 0 ? 0u : a[c] > kChannelFull ? kChannelFull : static_cast<uint32_t>(a[c]);
    }
    // The pixel's coordinate lies between the vertices' up to rounding; saturating keeps
    // it a TexCoord whatever the rounding did at the ends of the range.
    const FilteredTexel t =
        sample_texture(texture, sampler, saturate_to<int32_t>(a[3]), saturate_to<int32_t>(a[4]));
    combine_texel(sampler.combine, t, shaded, rgb);
  }

  /// a_i = round(v_i 2^30 / q), ties away from zero, q = v[5] (0 when q <= 0). |a q| < 2^31
  /// and q <= 2^30 (Q1.30, up to rounding): each numerator < 2^61 and q < 2^32, so a 32-bit
  /// core prepares q once and takes the five quotients by multiplying with its reciprocal
  /// (the same quotients as dividing: div_round_pos_invariant).
  static void divide_back(const int64_t (&v)[6], int64_t a[5]) {
    const int64_t q = v[5];
    if (q <= 0) {
      for (int i = 0; i < 5; ++i) {
        a[i] = 0;
      }
      return;
    }
    if constexpr (detail::kDivideInParts) {
      if (q < (int64_t{1} << 32)) {
        const detail::InvariantDivisor inv = detail::prepare_divisor(static_cast<uint32_t>(q));
        for (int i = 0; i < 5; ++i) {
          a[i] = detail::div_round_pos_invariant(v[i] * (int64_t{1} << 30), inv);
        }
        return;
      }
    }
    for (int i = 0; i < 5; ++i) {
      a[i] = div_round_pos(v[i] * (int64_t{1} << 30), q);
    }
  }
};

}  // namespace scan

/// Draw one textured triangle: the vertices' colours (Gouraud, or v0's when state.shade is
/// flat) combined per pixel with the texture sampled at the interpolated texel coordinates
/// `tex` (given in the order of v0, v1, v2). `perspective`: interpolate colour and texel
/// coordinates perspective-correctly with the vertices' q; depth is affine either way.
/// Returns as draw_triangle does; an invalid texture draws nothing (kOutsideTarget).
/// Cost per pixel: 5 (6) 64-bit adds, 5 divides when perspective, the texel fetches
/// (1 nearest, 4 bilinear) and the combine; an affine draw sampled nearest from a repeating
/// power-of-two texture of sides up to 256 (with depth test LESS and writes, or no depth)
/// takes the fast path of fxr/scan/textured_spans.hpp instead: five 32-bit adds, the fetch
/// and the combine, the same bytes.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
TriangleResult draw_triangle_textured(const RenderTarget<Format, Depth>& target,
                                      const RasterState& state, const RasterVertex& v0,
                                      const RasterVertex& v1, const RasterVertex& v2,
                                      const TexturedVertex (&tex)[3], const Texture& texture,
                                      const TextureSampler& sampler, bool perspective,
                                      RasterStats* stats = nullptr) {
  if (!texture.valid()) {
    return detail::refuse_texture(stats);
  }
  const RasterVertex* v[3] = {&v0, &v1, &v2};
  const bool flat = state.shade == ShadeModel::kFlat;
  const auto channel = [&](int i, int c) -> int32_t {
    const RasterVertex& s = flat ? v0 : *v[i];
    return c == 0 ? s.r : c == 1 ? s.g : s.b;
  };
  if (perspective) {
    VertexVaryings<6> vv[3];
    for (int i = 0; i < 3; ++i) {
      const int64_t q = tex[i].q;
      // |a| < 2^31, 0 < q <= 2^30: a q / 2^30 fits int32.
      const auto weigh = [q](int32_t a) {
        return static_cast<int32_t>(shift_round(int64_t{a} * q, 30));
      };
      vv[i] = VertexVaryings<6>{{weigh(channel(i, 0)), weigh(channel(i, 1)), weigh(channel(i, 2)),
                                 weigh(tex[i].u), weigh(tex[i].v), tex[i].q}};
    }
    return draw_triangle_varying<S>(target, state, v0, v1, v2, vv[0], vv[1], vv[2],
                                    scan::TextureShader<true>{texture, sampler}, stats);
  }
  VertexVaryings<scan::kTexturedVaryings> vv[3];
  for (int i = 0; i < 3; ++i) {
    vv[i] = VertexVaryings<scan::kTexturedVaryings>{
        {channel(i, 0), channel(i, 1), channel(i, 2), tex[i].u, tex[i].v}};
  }
  TriangleSetup setup{};
  const TriangleResult result = scan::setup_for_target<S>(target, state, v0, v1, v2, &setup, stats);
  if (result != TriangleResult::kDrawn) {
    return result;
  }
  AttributePlane planes[scan::kTexturedVaryings];
  make_varying_planes<S>(setup, vv[0], vv[1], vv[2], planes);
  if constexpr (kFastPaths) {
    const int32_t coordinates[6] = {tex[0].u, tex[0].v, tex[1].u, tex[1].v, tex[2].u, tex[2].v};
    if (scan::textured_spans_apply<Depth>(state, setup, planes, texture, sampler, coordinates)) {
      scan::scan_textured_triangle<S>(target, setup, planes, texture, sampler.combine, stats);
      return result;
    }
  }
  const scan::TextureShader<false> shader{texture, sampler};
  scan::VaryingShading<S, scan::kTexturedVaryings, scan::TextureShader<false>> shading{
      {setup, planes}, shader};
  scan::scan_triangle<S>(target, state, setup, shading, stats);
  return result;
}

namespace detail {

/// floor(log2(n)) for n >= 1.
constexpr uint32_t log2_floor(uint32_t n) { return 31u - static_cast<uint32_t>(__builtin_clz(n)); }

}  // namespace detail

/// The mipmap level of a triangle (contract rule 13): with A_scr twice its snapped screen area
/// (subpixels^2) and A_tex twice its area in level-0 texels (from the texel coordinates floored
/// to 2^-8 texel, so in units of 2^-16 texel^2), the ratio R = texels per pixel^2 and
/// lambda = log2(R) / 2; level k >= 1 is taken while lambda >= k - 1/2, i.e. while
/// A_tex >= A_scr 2^(2k - 1 + 16 - 2S), up to the last level. Evaluated exactly as
/// floor(A_tex / 2^(2k - 1 + 16 - 2S)) >= A_scr (both integers). One level per triangle,
/// whatever its perspective: it depends on the vertices only, so bands agree.
template <int S>
uint32_t mip_level(const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                   const TexturedVertex (&tex)[3], uint32_t level_count) {
  // A triangle outside the guard band is refused by the draw; its level is never used, and
  // its differences (up to 2^32) would overflow the products below.
  if (!inside_guard_band<S>(v0) || !inside_guard_band<S>(v1) || !inside_guard_band<S>(v2)) {
    return 0;
  }
  // Subpixel differences below 2^20 in the guard band: products below 2^40.
  const int64_t ax = int64_t{v1.x} - v0.x;
  const int64_t ay = int64_t{v1.y} - v0.y;
  const int64_t bx = int64_t{v2.x} - v0.x;
  const int64_t by = int64_t{v2.y} - v0.y;
  const int64_t screen = ax * by - ay * bx;
  const int64_t a_scr = screen < 0 ? -screen : screen;
  // Texel coordinates floored to Q.8: differences below 2^24, products below 2^48.
  const auto q8 = [](TexCoord c) { return int64_t{c >> 8}; };
  const int64_t au = q8(tex[1].u) - q8(tex[0].u);
  const int64_t av = q8(tex[1].v) - q8(tex[0].v);
  const int64_t bu = q8(tex[2].u) - q8(tex[0].u);
  const int64_t bv = q8(tex[2].v) - q8(tex[0].v);
  const int64_t texel = au * bv - av * bu;
  const int64_t a_tex = texel < 0 ? -texel : texel;
  uint32_t level = 0;
  while (a_scr > 0 && level + 1 < level_count) {
    const int shift = 2 * static_cast<int>(level + 1) - 1 + 16 - 2 * S;  // 1..35 for S <= 8
    if ((a_tex >> shift) < a_scr) {
      break;
    }
    ++level;
  }
  return level;
}

/// draw_triangle_textured with mipmaps: the triangle's level (mip_level), its texel
/// coordinates scaled to that level, U_k = floor(U / 2^min(k, log2 width)) and the same for V
/// with the height, then drawn with that level as the texture.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
TriangleResult draw_triangle_mipmapped(const RenderTarget<Format, Depth>& target,
                                       const RasterState& state, const RasterVertex& v0,
                                       const RasterVertex& v1, const RasterVertex& v2,
                                       const TexturedVertex (&tex)[3],
                                       const MipmappedTexture& texture,
                                       const TextureSampler& sampler, bool perspective,
                                       RasterStats* stats = nullptr) {
  if (!texture.valid()) {
    return detail::refuse_texture(stats);
  }
  const uint32_t level = mip_level<S>(v0, v1, v2, tex, texture.level_count);
  const uint32_t lw = detail::log2_floor(texture.levels[0].width);
  const uint32_t lh = detail::log2_floor(texture.levels[0].height);
  const uint32_t su = level < lw ? level : lw;
  const uint32_t sv = level < lh ? level : lh;
  TexturedVertex scaled[3] = {tex[0], tex[1], tex[2]};
  for (TexturedVertex& t : scaled) {
    t.u >>= su;  // arithmetic: floor
    t.v >>= sv;
  }
  return draw_triangle_textured<S>(target, state, v0, v1, v2, scaled, texture.levels[level],
                                   sampler, perspective, stats);
}

}  // namespace fxr

#endif  // FXR_TEXTURED_TRIANGLE_HPP
