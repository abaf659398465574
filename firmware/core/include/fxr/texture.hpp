// Textures (contract rule 13): texels read from flash, addressed in fixed-point texel
// coordinates, filtered and combined with the shaded colour in integers only.
//
// A texture is read-only bytes the caller owns (typically a constexpr array in flash):
// rows top to bottom, row_bytes apart, texel (0, 0) the top-left one. Coordinates are in
// texels, Q16.16 (TexCoord): texel (i, j) covers [i, i + 1) x [j, j + 1), its centre at
// (i + 1/2, j + 1/2), so a normalised coordinate u in [0, 1] is u * width.
//
//  * Nearest: texel (wrap(floor(U)), wrap(floor(V))).
//  * Bilinear: U' = U - 1/2, i0 = floor(U'), weight a = the first 12 fraction bits of U'
//    (a / 4096, truncated), the same for V; the four texels wrap(i0), wrap(i0 + 1) are
//    weighted (4096 - a)(4096 - b), a (4096 - b), (4096 - a) b and a b (sum 2^24), and each
//    channel is the weighted sum in Q8.8 (round(sum / 2^16), ties up): 12 bits so that the
//    weights' truncation moves a channel by at most 2 * 255 / 4096 = 0.125 LSB.
//  * Wrap modes on the integer texel index, with size the width or height:
//    repeat i mod size; clamp to edge clamp(i, 0, size - 1); mirrored repeat
//    (size - 1) - mirror((i mod 2 size) - size), mirror(a) = a >= 0 ? a : -(1 + a).
//  * Texel formats: RGB565, ARGB1555 and ARGB4444 (16 bits, little-endian), RGB888,
//    RGBA8888, Gray8, and 8- and 4-bit palette indices (4-bit: two texels a byte, the
//    even-numbered texel in the high nibble) into a palette of 256 or 16 RGBA8888 entries.
//    Narrow channels widen as the pixel formats decode, round(c * 255 / (2^n - 1)) (4 bits:
//    c * 17; 1-bit alpha: 0 or 255); formats without alpha have alpha 255.
//  * Combine, with the filtered texel T and the shaded colour C in Q8.8 (0..65280, i.e. 8-bit
//    channels times 256 before rounding): modulate round(T C / (255 * 2^16)); replace
//    round(T / 256); decal round((T A + C (65280 - A)) / (255 * 2^16)), A the texel's alpha,
//    so an opaque texel replaces. Ties up. Every product and sum stays below 2^32.
#ifndef FXR_TEXTURE_HPP
#define FXR_TEXTURE_HPP

#include <stdint.h>

#include "fxr/pixel_formats.hpp"

namespace fxr {

enum class TexelFormat : uint8_t {
  kRgb565,
  kArgb1555,
  kArgb4444,
  kRgb888,
  kRgba8888,
  kGray8,
  kIndex8,  ///< palette of 256 RGBA8888 entries
  kIndex4,  ///< palette of 16 RGBA8888 entries
};

/// Bits of one texel in `format`.
constexpr uint32_t texel_bits(TexelFormat format) {
  switch (format) {
    case TexelFormat::kRgb565:
    case TexelFormat::kArgb1555:
    case TexelFormat::kArgb4444:
      return 16;
    case TexelFormat::kRgb888:
      return 24;
    case TexelFormat::kRgba8888:
      return 32;
    case TexelFormat::kGray8:
    case TexelFormat::kIndex8:
      return 8;
    case TexelFormat::kIndex4:
      return 4;
  }
  return 0;
}

/// Entries a palette format's palette must hold (0: the format has none).
constexpr uint32_t palette_entries(TexelFormat format) {
  return format == TexelFormat::kIndex8 ? 256u : format == TexelFormat::kIndex4 ? 16u : 0u;
}

/// Largest texture side.
constexpr uint32_t kMaxTextureSide = 1024;

/// A texture in memory the caller owns (see the top of the file).
struct Texture {
  const uint8_t* texels = nullptr;
  const uint8_t* palette = nullptr;  ///< palette formats: palette_entries() * 4 bytes, RGBA
  uint32_t row_bytes = 0;            ///< at least (width * texel_bits + 7) / 8
  uint16_t width = 0;                ///< 1..kMaxTextureSide
  uint16_t height = 0;               ///< 1..kMaxTextureSide
  TexelFormat format = TexelFormat::kRgb565;

  bool valid() const {
    // texel_bits is 0 for a value outside TexelFormat: such a texture is invalid.
    return texels != nullptr && texel_bits(format) != 0 && width >= 1 && height >= 1 &&
           width <= kMaxTextureSide && height <= kMaxTextureSide &&
           row_bytes >= (width * texel_bits(format) + 7) / 8 &&
           (palette_entries(format) == 0 || palette != nullptr);
  }
};

/// A texture and its mipmap levels: levels[0] the texture (sides powers of two), level k
/// max(1, width >> k) x max(1, height >> k), at most log2(max side) + 1 levels.
struct MipmappedTexture {
  const Texture* levels = nullptr;
  uint32_t level_count = 0;

  bool valid() const {
    if (levels == nullptr || level_count == 0 || !levels[0].valid()) {
      return false;
    }
    const uint32_t w = levels[0].width;
    const uint32_t h = levels[0].height;
    if ((w & (w - 1)) != 0 || (h & (h - 1)) != 0) {
      return false;
    }
    // Powers of two: log2 of the larger side is its count of trailing zeros.
    const auto max_levels = static_cast<uint32_t>(__builtin_ctz(w > h ? w : h)) + 1;
    if (level_count > max_levels) {
      return false;
    }
    for (uint32_t k = 0; k < level_count; ++k) {
      const uint32_t wk = w >> k == 0 ? 1 : w >> k;
      const uint32_t hk = h >> k == 0 ? 1 : h >> k;
      if (!levels[k].valid() || levels[k].width != wk || levels[k].height != hk) {
        return false;
      }
    }
    return true;
  }
};

enum class TextureFilter : uint8_t { kNearest, kBilinear };
enum class TextureWrap : uint8_t { kRepeat, kClampToEdge, kMirroredRepeat };
enum class TextureCombine : uint8_t { kModulate, kReplace, kDecal };

/// How a draw samples its texture.
struct TextureSampler {
  TextureFilter filter = TextureFilter::kNearest;
  TextureWrap wrap_u = TextureWrap::kRepeat;
  TextureWrap wrap_v = TextureWrap::kRepeat;
  TextureCombine combine = TextureCombine::kModulate;
};

/// Texel coordinate in texels, Q16.16 (|value| < 2^31: at most 32768 texels from 0).
using TexCoord = int32_t;
constexpr int kTexCoordFracBits = 16;

/// One texel, each channel 0..255.
struct Texel {
  uint32_t r;
  uint32_t g;
  uint32_t b;
  uint32_t a;
};

namespace detail {

// round(c 255 / 31) and round(c 255 / 63) (expand_channel, the pixel formats' decoding) as
// one multiply and shift each, no divide: checked for every code below.
constexpr uint32_t widen5(uint32_t c) { return (c * 527 + 23) >> 6; }
constexpr uint32_t widen6(uint32_t c) { return (c * 259 + 33) >> 6; }

constexpr bool widening_is_the_rounded_quotient() {
  for (uint32_t c = 0; c < 64; ++c) {
    if ((c < 32 && widen5(c) != expand_channel<5>(c)) || widen6(c) != expand_channel<6>(c)) {
      return false;
    }
  }
  return true;
}
static_assert(widening_is_the_rounded_quotient(), "widen5/widen6 must be round(c * 255 / max)");

inline Texel palette_texel(const uint8_t* palette, uint32_t index) {
  const uint8_t* p = palette + 4 * index;
  return Texel{p[0], p[1], p[2], p[3]};
}

/// a mod m in [0, m) for m > 0.
constexpr int32_t positive_mod(int32_t a, int32_t m) {
  const int32_t r = a % m;
  return r < 0 ? r + m : r;
}

}  // namespace detail

/// The texel at column i, row j (0 <= i < width, 0 <= j < height) of a texture in format F
/// (t.format == F): the fetch with its format known at compile time.
template <TexelFormat F>
inline Texel fetch_texel_as(const Texture& t, uint32_t i, uint32_t j) {
  const uint8_t* row = t.texels + j * t.row_bytes;
  if constexpr (F == TexelFormat::kRgb565) {
    const uint32_t p = row[2 * i] | (uint32_t{row[2 * i + 1]} << 8);
    return Texel{detail::widen5(p >> 11), detail::widen6((p >> 5) & 63u), detail::widen5(p & 31u),
                 255};
  } else if constexpr (F == TexelFormat::kArgb1555) {
    const uint32_t p = row[2 * i] | (uint32_t{row[2 * i + 1]} << 8);
    return Texel{detail::widen5((p >> 10) & 31u), detail::widen5((p >> 5) & 31u),
                 detail::widen5(p & 31u), (p >> 15) != 0 ? 255u : 0u};
  } else if constexpr (F == TexelFormat::kArgb4444) {
    const uint32_t p = row[2 * i] | (uint32_t{row[2 * i + 1]} << 8);
    return Texel{((p >> 8) & 15u) * 17, ((p >> 4) & 15u) * 17, (p & 15u) * 17, (p >> 12) * 17};
  } else if constexpr (F == TexelFormat::kRgb888) {
    return Texel{row[3 * i], row[3 * i + 1], row[3 * i + 2], 255};
  } else if constexpr (F == TexelFormat::kRgba8888) {
    return Texel{row[4 * i], row[4 * i + 1], row[4 * i + 2], row[4 * i + 3]};
  } else if constexpr (F == TexelFormat::kGray8) {
    return Texel{row[i], row[i], row[i], 255};
  } else if constexpr (F == TexelFormat::kIndex8) {
    return detail::palette_texel(t.palette, row[i]);
  } else {
    static_assert(F == TexelFormat::kIndex4, "every texel format is fetched");
    const uint32_t byte = row[i >> 1];
    return detail::palette_texel(t.palette, (i & 1u) == 0 ? byte >> 4 : byte & 15u);
  }
}

/// A texel format as a type, for with_texel_format's callers.
template <TexelFormat F>
struct TexelFormatTag {
  static constexpr TexelFormat kFormat = F;
};

/// f(TexelFormatTag<format>{}): code instantiated per texel format, chosen once.
template <class F>
inline auto with_texel_format(TexelFormat format, F&& f) {
  switch (format) {
    case TexelFormat::kArgb1555:
      return f(TexelFormatTag<TexelFormat::kArgb1555>{});
    case TexelFormat::kArgb4444:
      return f(TexelFormatTag<TexelFormat::kArgb4444>{});
    case TexelFormat::kRgb888:
      return f(TexelFormatTag<TexelFormat::kRgb888>{});
    case TexelFormat::kRgba8888:
      return f(TexelFormatTag<TexelFormat::kRgba8888>{});
    case TexelFormat::kGray8:
      return f(TexelFormatTag<TexelFormat::kGray8>{});
    case TexelFormat::kIndex8:
      return f(TexelFormatTag<TexelFormat::kIndex8>{});
    case TexelFormat::kIndex4:
      return f(TexelFormatTag<TexelFormat::kIndex4>{});
    case TexelFormat::kRgb565:
      break;
  }
  return f(TexelFormatTag<TexelFormat::kRgb565>{});  // and any value outside the enum
}

/// The texel at column i, row j (0 <= i < width, 0 <= j < height).
inline Texel fetch_texel(const Texture& t, uint32_t i, uint32_t j) {
  return with_texel_format(
      t.format, [&](auto tag) { return fetch_texel_as<decltype(tag)::kFormat>(t, i, j); });
}

/// The wrap mode applied to texel index i for a side of `size` texels (1..1024).
constexpr uint32_t wrap_texel_index(int32_t i, int32_t size, TextureWrap mode) {
  switch (mode) {
    case TextureWrap::kRepeat:
      // A power-of-two side takes the mask (two's complement gives the floor modulus).
      return (size & (size - 1)) == 0 ? static_cast<uint32_t>(i) & static_cast<uint32_t>(size - 1)
                                      : static_cast<uint32_t>(detail::positive_mod(i, size));
    case TextureWrap::kClampToEdge:
      return static_cast<uint32_t>(i < 0 ? 0 : i >= size ? size - 1 : i);
    case TextureWrap::kMirroredRepeat: {
      const int32_t a = detail::positive_mod(i, 2 * size) - size;
      return static_cast<uint32_t>((size - 1) - (a >= 0 ? a : -(1 + a)));
    }
  }
  return 0;
}

/// A filtered texel: each channel in Q8.8, 0..65280 (255.0).
struct FilteredTexel {
  uint32_t r;
  uint32_t g;
  uint32_t b;
  uint32_t a;
};

/// The filtered texel at texel coordinate (u, v) (Q16.16), by the sampler's filter and wrap.
inline FilteredTexel sample_texture(const Texture& t, const TextureSampler& s, TexCoord u,
                                    TexCoord v) {
  const int32_t w = t.width;
  const int32_t h = t.height;
  if (s.filter == TextureFilter::kNearest) {
    // Arithmetic shift: floor for negative coordinates too.
    const Texel n = fetch_texel(t, wrap_texel_index(u >> kTexCoordFracBits, w, s.wrap_u),
                                wrap_texel_index(v >> kTexCoordFracBits, h, s.wrap_v));
    return FilteredTexel{n.r << 8, n.g << 8, n.b << 8, n.a << 8};
  }
  constexpr int kWeightBits = 12;
  constexpr uint32_t kOne = 1u << kWeightBits;
  // Half a texel back, in int64 so a coordinate near -2^31 does not wrap; the index stays
  // within int32 (|u| < 2^31, so the index is in [-2^15 - 1, 2^15)).
  const int64_t us = int64_t{u} - (int64_t{1} << (kTexCoordFracBits - 1));
  const int64_t vs = int64_t{v} - (int64_t{1} << (kTexCoordFracBits - 1));
  const auto i0 = static_cast<int32_t>(us >> kTexCoordFracBits);
  const auto j0 = static_cast<int32_t>(vs >> kTexCoordFracBits);
  const auto a = static_cast<uint32_t>((us >> (kTexCoordFracBits - kWeightBits)) & (kOne - 1));
  const auto b = static_cast<uint32_t>((vs >> (kTexCoordFracBits - kWeightBits)) & (kOne - 1));
  const uint32_t x0 = wrap_texel_index(i0, w, s.wrap_u);
  const uint32_t x1 = wrap_texel_index(i0 + 1, w, s.wrap_u);
  const uint32_t y0 = wrap_texel_index(j0, h, s.wrap_v);
  const uint32_t y1 = wrap_texel_index(j0 + 1, h, s.wrap_v);
  const Texel t00 = fetch_texel(t, x0, y0);
  const Texel t10 = fetch_texel(t, x1, y0);
  const Texel t01 = fetch_texel(t, x0, y1);
  const Texel t11 = fetch_texel(t, x1, y1);
  // Weights sum to 2^24; a weighted channel sum is at most 255 * 2^24, plus the rounding
  // 2^15, below 2^32.
  const uint32_t w00 = (kOne - a) * (kOne - b);
  const uint32_t w10 = a * (kOne - b);
  const uint32_t w01 = (kOne - a) * b;
  const uint32_t w11 = a * b;
  const auto mix = [&](uint32_t c00, uint32_t c10, uint32_t c01, uint32_t c11) {
    return (w00 * c00 + w10 * c10 + w01 * c01 + w11 * c11 + (1u << 15)) >> 16;
  };
  return FilteredTexel{mix(t00.r, t10.r, t01.r, t11.r), mix(t00.g, t10.g, t01.g, t11.g),
                       mix(t00.b, t10.b, t01.b, t11.b), mix(t00.a, t10.a, t01.a, t11.a)};
}

namespace detail {

constexpr uint32_t kCombineFull = 65280;                // 255.0 in Q8.8
constexpr uint32_t kCombineDivisor = 255u << 16;        // the product of two Q8.8 in 8-bit units
constexpr uint32_t kCombineHalf = kCombineDivisor / 2;  // ties up: (n + half) / divisor

}  // namespace detail

/// One channel of combine_texel's replace: the texel channel T (Q8.8) as 8 bits, rounded.
constexpr uint32_t replace_channel(uint32_t t) { return (t + 128) >> 8; }

/// One channel of combine_texel's modulate: round(T C / (255 2^16)) for the texel channel T
/// and the shaded channel C (Q8.8, 0..65280 each).
constexpr uint32_t modulate_channel(uint32_t t, uint32_t c) {
  // T C <= 65280^2 = 4,261,478,400; + half < 2^32.
  return (t * c + detail::kCombineHalf) / detail::kCombineDivisor;
}

/// One channel of combine_texel's decal: round((T A + C (65280 - A)) / (255 2^16)) with A the
/// texel's alpha (Q8.8).
constexpr uint32_t decal_channel(uint32_t t, uint32_t a, uint32_t c) {
  // T A + C (65280 - A) <= 65280^2, as above.
  return (t * a + c * (detail::kCombineFull - a) + detail::kCombineHalf) / detail::kCombineDivisor;
}

/// The texel combined with the shaded colour `shaded` (Q8.8, 0..65280 each), as 8-bit
/// channels in `rgb`.
inline void combine_texel(TextureCombine mode, const FilteredTexel& t, const uint32_t shaded[3],
                          uint32_t rgb[3]) {
  const uint32_t tc[3] = {t.r, t.g, t.b};
  for (int c = 0; c < 3; ++c) {
    // An if chain, not a switch: every path writes the channel (a value outside the enum
    // modulates), which the optimiser can see.
    if (mode == TextureCombine::kReplace) {
      rgb[c] = replace_channel(tc[c]);
    } else if (mode == TextureCombine::kDecal) {
      rgb[c] = decal_channel(tc[c], t.a, shaded[c]);
    } else {
      rgb[c] = modulate_channel(tc[c], shaded[c]);
    }
  }
}

}  // namespace fxr

#endif  // FXR_TEXTURE_HPP
