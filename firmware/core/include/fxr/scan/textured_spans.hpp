// Fast path: the spans of an affine textured triangle (draw_triangle_textured) sampled
// nearest from a texture of power-of-two sides up to 256 that repeats on both axes, with
// depth test LESS and writes on an unclamped depth plane (or no depth). Every varying is then
// needed only modulo 2^32, so the five ramps (the colour's r, g, b in Q8.16 and the texel
// coordinates U, V in Q16.24) are 32-bit words stepped by one add a pixel, each span start two
// multiply-adds from its row and column, and the rows come from the unclamped loop's stepped
// column bounds (row_walk.hpp). Any other textured triangle takes scan_triangle's general
// loop with VaryingShading; both give the same bytes (the texture tests draw each case both
// ways).
//
// Why modulo 2^32 is enough: a varying's value at a pixel is c + ddx ix + ddy iy in units of
// 2^-8 of the raw varying (the plane's kVaryingFracBits), the raw value its rounding
// floor((value + 2^7) / 2^8). A nearest texel of a side 2^k <= 2^8 needs floor(raw / 2^16)
// modulo 2^k, i.e. bits 24..31 of value + 2^7: the word's top byte. A colour channel's value
// lies in (-2^25, 2^25) (Q8.8 vertex colours below 2^16, the plane within 2^12 + 1 units of
// the exact plane between them), so the word is the value itself, clamped as the shader does.
//
// Namespace fxr::scan: internal to the core (see scan_conversion.hpp).
#ifndef FXR_SCAN_TEXTURED_SPANS_HPP
#define FXR_SCAN_TEXTURED_SPANS_HPP

#include <stdint.h>

#include "fxr/depth_buffer.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/render_target.hpp"
#include "fxr/scan/column_bounds.hpp"
#include "fxr/scan/fast_span.hpp"
#include "fxr/scan/row_walk.hpp"
#include "fxr/scan/span_fills.hpp"
#include "fxr/scan/span_shading.hpp"
#include "fxr/texture.hpp"
#include "fxr/triangle_setup.hpp"

namespace fxr {

namespace scan {

/// The varyings of an affine textured draw, in their order: colour r, g, b (Q8.8), texel
/// coordinates U, V (Q16.16).
constexpr int kTexturedVaryings = 5;

/// A varying plane at a span start modulo 2^32: value(l, iy) = c + ddx l + ddy iy with c
/// biased by 2^7, so the raw varying is the value shifted right by kVaryingFracBits.
struct VaryingRamp {
  uint32_t c;
  uint32_t ddx;
  uint32_t ddy;
  template <int S>
  [[gnu::always_inline]] void begin(const AttributePlane& p, int32_t x0, int32_t y0) {
    SpanStartRamp ramp;  // c biased by 2^15 for a Q.16 value; this one by 2^7
    ramp.begin<S>(p, x0, y0);
    c = static_cast<uint32_t>(ramp.c - (int64_t{1} << 15) + (int64_t{1} << (kVaryingFracBits - 1)));
    ddx = static_cast<uint32_t>(ramp.ddx);
    ddy = static_cast<uint32_t>(ramp.ddy);
  }
  [[gnu::always_inline]] uint32_t at(uint32_t l, uint32_t iy) const {
    return c + ddx * l + ddy * iy;
  }
};

/// How the textured fast path fetches a texel: RGB565 with no switch, or any format through
/// fetch_texel's switch on the texture's format.
enum class TexturedFetch { kRgb565, kAnyFormat };

/// Span fill of the textured fast path (walk_rows' Span).
template <TexturedFetch kFetch, class Format, class Depth>
struct TexturedSpans : RowFreeSpans {
  using DepthInt = typename conditional_int<(Depth::kMax <= 0xFFFFu)>::type;
  static constexpr bool kRowUnused = false;
  const RenderTarget<Format, Depth>& target;
  Texture texture;  ///< by value: a texel fetch then reads its fields with no indirection
  TextureCombine combine;
  uint32_t u_mask;  ///< width - 1
  uint32_t v_mask;  ///< height - 1
  VaryingRamp ramp[kTexturedVaryings];
  DepthInt zc;  ///< depth as ChannelSpans keeps it: Q.16, biased by 2^15
  DepthInt zdx;
  DepthInt zdy;

  /// The pixel's colour from its varyings' words (see the top of the file): the combine's
  /// branch once a pixel, each mode's three channels straight.
  [[gnu::always_inline]] void shade(const uint32_t (&w)[kTexturedVaryings], uint32_t rgb[3]) const {
    const uint32_t i = (w[3] >> 24) & u_mask;
    const uint32_t j = (w[4] >> 24) & v_mask;
    const Texel n = kFetch == TexturedFetch::kRgb565
                        ? fetch_texel_as<TexelFormat::kRgb565>(texture, i, j)
                        : fetch_texel(texture, i, j);
    if (combine == TextureCombine::kReplace) {
      rgb[0] = n.r;  // replace_channel(n << 8) == n
      rgb[1] = n.g;
      rgb[2] = n.b;
      return;
    }
    uint32_t shaded[3];
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) {
      const int32_t q8_8 = static_cast<int32_t>(w[c]) >> kVaryingFracBits;  // floor
      shaded[c] = q8_8 < 0 ? 0u : q8_8 > int32_t{kChannelFull} ? kChannelFull : uint32_t(q8_8);
    }
    const uint32_t t[3] = {n.r << 8, n.g << 8, n.b << 8};
    if (combine == TextureCombine::kDecal) {
#pragma GCC unroll 3
      for (int c = 0; c < 3; ++c) {
        rgb[c] = decal_channel(t[c], n.a << 8, shaded[c]);
      }
    } else {
#pragma GCC unroll 3
      for (int c = 0; c < 3; ++c) {
        rgb[c] = modulate_channel(t[c], shaded[c]);
      }
    }
  }

  /// Fills row iy's span [lo, hi]; adds the pixels the depth test hides to `hidden`.
  [[gnu::always_inline]] void fill(const Cursor& /*c*/, const Steps& /*s*/, int32_t lo, int32_t hi,
                                   int64_t iy, uint32_t& hidden) const {
    const uint32_t band_row = static_cast<uint32_t>(iy - target.band_y0);
    const auto y = static_cast<int32_t>(iy);
    const PlaneRows rows = valid_rows_at(target, band_row);
    const auto ulo = static_cast<uint32_t>(lo);
    const auto uiy = static_cast<uint32_t>(iy);
    uint32_t w[kTexturedVaryings];
#pragma GCC unroll 5
    for (int i = 0; i < kTexturedVaryings; ++i) {
      w[i] = ramp[i].at(ulo, uiy);
    }
    DepthInt z = 0;
    typename Depth::value_type* depth_row = nullptr;
    if constexpr (Depth::kEnabled) {
      depth_row = target.depth + band_row * static_cast<uint32_t>(target.frame_width);
      z = zc + zdx * static_cast<DepthInt>(ulo) + zdy * static_cast<DepthInt>(uiy);
    }
    for (int32_t ix = lo; ix <= hi; ++ix) {
      bool pass = true;
      if constexpr (Depth::kEnabled) {
        const auto zi = static_cast<uint32_t>(z >> 16);
        pass = zi < depth_row[ix];
        if (pass) {
          depth_row[ix] = static_cast<typename Depth::value_type>(zi);
        }
        z += zdx;
      }
      if (pass) {
        uint32_t rgb[3];
        shade(w, rgb);
        Format::store(rows, ix, y, rgb[0], rgb[1], rgb[2]);
      } else {
        ++hidden;
      }
#pragma GCC unroll 5
      for (int i = 0; i < kTexturedVaryings; ++i) {
        w[i] += ramp[i].ddx;
      }
    }
  }
};

/// The rows of a set-up triangle handed to `spans` through the stepped column bounds the
/// unclamped loop would take on this core and profile (unclamped_triangle.hpp says why each).
/// `within_columns`: the triangle's box lies in the frame's columns (no clip per row).
template <int S, class Spans>
void walk_spans(const TriangleSetup& t, int32_t row_first, int32_t row_last, int32_t col_first,
                int32_t col_last, bool within_columns, const Spans& spans, PixelCounts& counts) {
#if UINTPTR_MAX > 0xFFFFFFFFu
  if (!fixed_bounds_fit<S>(t, row_first, row_last)) {
    walk_triangle_rows<S, false, ColumnBound<int64_t>>(t, row_first, row_last, col_first, col_last,
                                                       spans, counts);
  } else if (within_columns) {
    walk_triangle_rows<S, false, FixedColumnBound, Spans, false>(t, row_first, row_last, col_first,
                                                                 col_last, spans, counts);
  } else {
    walk_triangle_rows<S, false, FixedColumnBound>(t, row_first, row_last, col_first, col_last,
                                                   spans, counts);
  }
#else
  if constexpr (Profile<S>::kNarrow && detail::kDivideInParts) {
    if (within_columns) {
      walk_triangle_rows<S, false, NarrowFixedBound, Spans, false>(
          t, row_first, row_last, col_first, col_last, spans, counts);
    } else {
      walk_triangle_rows<S, false, NarrowFixedBound>(t, row_first, row_last, col_first, col_last,
                                                     spans, counts);
    }
  } else {
    static_cast<void>(within_columns);
    walk_triangle_rows<S, true, ColumnBound<int32_t>>(t, row_first, row_last, col_first, col_last,
                                                      spans, counts);
  }
#endif
}

/// Whether the textured fast path takes an affine draw: nearest from a power-of-two texture
/// of sides up to 256 repeating on both axes; every varying plane direct (evaluated from v0,
/// as every plane of a triangle of ordinary size is) and the vertices' texel coordinates
/// below 2^30 in magnitude (so the general path's saturation of U and V never applies);
/// depth test LESS with writes on an unclamped depth plane, or no depth.
template <class Depth>
inline bool textured_spans_apply(const RasterState& state, const TriangleSetup& t,
                                 const AttributePlane (&planes)[kTexturedVaryings],
                                 const Texture& texture, const TextureSampler& sampler,
                                 const int32_t (&coordinates)[6]) {
  const uint32_t w = texture.width;
  const uint32_t h = texture.height;
  if (sampler.filter != TextureFilter::kNearest || sampler.wrap_u != TextureWrap::kRepeat ||
      sampler.wrap_v != TextureWrap::kRepeat || w > 256 || h > 256 || (w & (w - 1)) != 0 ||
      (h & (h - 1)) != 0) {
    return false;
  }
  if constexpr (Depth::kEnabled) {
    if (state.depth_func != DepthFunc::kLess || !state.depth_write || !t.z_unclamped) {
      return false;
    }
  }
  for (const AttributePlane& p : planes) {
    if (!p.direct) {
      return false;
    }
  }
  constexpr int32_t kLimit = int32_t{1} << 30;
  for (const int32_t c : coordinates) {
    if (c <= -kLimit || c >= kLimit) {
      return false;
    }
  }
  return true;
}

/// The textured fast path for a triangle textured_spans_apply took, fetching as kFetch says.
template <int S, TexturedFetch kFetch, class Format, class Depth>
void scan_textured_in_format(const RenderTarget<Format, Depth>& target, const TriangleSetup& t,
                             const AttributePlane (&planes)[kTexturedVaryings],
                             const Texture& texture, TextureCombine combine, RasterStats* stats) {
  const int32_t row_first = t.iy_min > target.band_y0 ? t.iy_min : target.band_y0;
  const int32_t row_last = t.iy_max < target.band_end() - 1 ? t.iy_max : target.band_end() - 1;
  const int32_t col_first = t.ix_min > 0 ? t.ix_min : 0;
  const int32_t col_last = t.ix_max < target.frame_width - 1 ? t.ix_max : target.frame_width - 1;
  if (row_first > row_last) {
    return;
  }
  using Spans = TexturedSpans<kFetch, Format, Depth>;
  using DepthInt = typename Spans::DepthInt;
  SpanStartRamp z{0, 0, 0};
  if constexpr (Depth::kEnabled) {
    z.begin<S>(t.z, t.x0, t.y0);
  }
  Spans spans{{},
              target,
              texture,
              combine,
              uint32_t{texture.width} - 1u,
              uint32_t{texture.height} - 1u,
              {},
              static_cast<DepthInt>(z.c),
              static_cast<DepthInt>(z.ddx),
              static_cast<DepthInt>(z.ddy)};
  for (int i = 0; i < kTexturedVaryings; ++i) {
    spans.ramp[i].template begin<S>(planes[i], t.x0, t.y0);
  }
  PixelCounts counts;
  walk_spans<S>(t, row_first, row_last, col_first, col_last,
                t.ix_min >= 0 && t.ix_max < target.frame_width, spans, counts);
  add_pixel_counts(stats, counts);
}

/// scan_textured_in_format: RGB565 textures (the format made for flash) with the fetch
/// instantiated for it, the other formats through fetch_texel's switch (one instantiation
/// for all seven: the host tools instantiate every draw for every target format and both
/// profiles, and a fetch per texel format multiplied their code eightfold).
template <int S, class Format, class Depth>
void scan_textured_triangle(const RenderTarget<Format, Depth>& target, const TriangleSetup& t,
                            const AttributePlane (&planes)[kTexturedVaryings],
                            const Texture& texture, TextureCombine combine, RasterStats* stats) {
  if (texture.format == TexelFormat::kRgb565) {
    scan_textured_in_format<S, TexturedFetch::kRgb565>(target, t, planes, texture, combine, stats);
  } else {
    scan_textured_in_format<S, TexturedFetch::kAnyFormat>(target, t, planes, texture, combine,
                                                          stats);
  }
}

}  // namespace scan
}  // namespace fxr

#endif  // FXR_SCAN_TEXTURED_SPANS_HPP
