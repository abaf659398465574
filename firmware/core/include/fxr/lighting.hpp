// The Phong / Blinn lighting model (contract rule 11), per colour channel c:
//   I_c = k_a,c * I_a,c + sum over lights i of  s_i * I_i,c * (k_d,c * max(0, L.N)
//                                                            + k_s,c * max(0, R.V)^n)   (Phong)
//   or with max(0, N.H)^n, H = (L + V) / |L + V|                                     (Blinn)
// clamped to [0, 1]; the specular term only where L.N > 0. s_i is 1, or for a spot light
// max(0, -L.D)^falloff inside the cone (-L.D >= cos cutoff) and 0 outside. Lights carry no
// distance attenuation. All vectors are in view space.
//
// Formats: coefficients and intensities Q16.16 (0..1 typical, at most 16), unit vectors and
// dot products Q1.30, the sum of terms Q2.30 in 64 bits. Shininess n is an integer 0..65535
// (powers by repeated squaring, one rounding per multiply: relative error < n * 2^-30).
#ifndef FXR_LIGHTING_HPP
#define FXR_LIGHTING_HPP

#include <stdint.h>

#include "fxr/code_size.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/scan/codegen_hints.hpp"
#include "fxr/vec_math.hpp"

namespace fxr {

enum class LightType : uint8_t { kDirectional, kPoint, kSpot };
enum class SpecularModel : uint8_t { kPhong, kBlinn };

struct Light {
  LightType type = LightType::kDirectional;
  Unit3 to_light{0, 0, kOneQ30};         ///< directional: unit vector towards the light
  Vec3 position{0, 0, 0};                ///< point and spot: position, Q16.16
  Unit3 spot_direction{0, 0, -kOneQ30};  ///< spot: the direction the cone points
  int32_t spot_cos_cutoff = 0;           ///< spot: cos of the cone's half angle, Q1.30
  uint16_t spot_falloff = 0;             ///< spot: exponent of -L.D inside the cone
  int32_t intensity[3] = {kOneQ16, kOneQ16, kOneQ16};  ///< I_i per channel, Q16.16
};

struct Material {
  int32_t ambient[3] = {0, 0, 0};   ///< k_a per channel, Q16.16
  int32_t diffuse[3] = {0, 0, 0};   ///< k_d
  int32_t specular[3] = {0, 0, 0};  ///< k_s
  uint16_t shininess = 1;           ///< n
};

struct LightingModel {
  const Light* lights = nullptr;
  uint32_t light_count = 0;
  int32_t ambient_intensity[3] = {kOneQ16, kOneQ16, kOneQ16};  ///< I_a, Q16.16
  SpecularModel specular = SpecularModel::kBlinn;
  bool viewer_at_infinity = true;  ///< V = (0, 0, 1) instead of normalize(-P)
};

/// x^n for x in [0, 1] as Q1.30, by squaring (each product rounded to nearest): the
/// squares below n's lowest set bit first, whose power is then the result exactly (the
/// product 1.0 * base is base: skipped), then a square and, for a set bit, a product.
/// x is a cosine of unit vectors (dot_unit: at most 2^30 + 8 after rounding) and n < 2^16
/// (a shininess or spot falloff), so every base and result stays below
/// 2^30 (1 + 2^-27)^(2^16) < 2^30 (1 + 2^-10) < 2^31: each product is 32 x 32 -> 64 bits
/// (mul_i32: one SMULL, or 16-bit parts on ARMv6-M, instead of a 64 x 64-bit product).
constexpr int64_t pow_unit(int64_t x, uint32_t n) {
  if (n == 0) {
    return kOneQ30;
  }
  auto product = [](int64_t a, int64_t b) {
    return shift_round(mul_i32(static_cast<int32_t>(a), static_cast<int32_t>(b)), 30);
  };
  int64_t base = x;
  while ((n & 1u) == 0) {
    base = product(base, base);
    n >>= 1;
  }
  int64_t result = base;
  for (n >>= 1; n != 0; n >>= 1) {
    base = product(base, base);
    if ((n & 1u) != 0) {
      result = product(result, base);
    }
  }
  return result;
}

/// Q16.16 * Q16.16 -> Q16.16.
constexpr int64_t mul_q16(int64_t a, int64_t b) { return shift_round(a * b, 16); }

/// What stays the same for every vertex of a draw: Blinn's half vector H of a directional
/// light when the viewer is at infinity (L and V are then constants) and, given the
/// material, the ambient term k_a I_a. Computed once by make_lighting_cache, used by
/// light_vertex (the half vectors for the first kLights lights).
struct LightingCache {
  static constexpr uint32_t kLights = 8;
  Unit3 half[kLights] = {};
  bool has_half[kLights] = {};
  bool has_ambient = false;  ///< ambient holds the material's k_a I_a (Q2.30)
  /// The material's k_d and k_s are all below 2^27 in magnitude (2048.0): light_vertex may
  /// then form each light's terms from 32 x 32-bit products (the same integers).
  bool narrow_terms = false;
  int64_t ambient[3] = {0, 0, 0};
};

/// Magnitude bound of k_d and k_s for LightingCache::narrow_terms.
constexpr int32_t kNarrowTermLimit = int32_t{1} << 27;

/// k_a,c I_a,c in Q2.30, the start of light_vertex's sum.
constexpr int64_t ambient_term(const LightingModel& model, const Material& mat, int c) {
  return mul_q16(mat.ambient[c], model.ambient_intensity[c]) * (int64_t{1} << 14);
}

/// The cache for a draw with `model`; with `material` too, the ambient term (the cache is
/// then only for vertices of that material).
constexpr LightingCache make_lighting_cache(const LightingModel& model,
                                            const Material* material = nullptr) {
  LightingCache cache;
  if (material != nullptr) {
    for (int c = 0; c < 3; ++c) {
      cache.ambient[c] = ambient_term(model, *material, c);
    }
    cache.has_ambient = true;
    bool narrow = kFastPaths;  // without the fast paths light_vertex takes the 64-bit terms
    for (int c = 0; c < 3; ++c) {
      const int32_t d = material->diffuse[c];
      const int32_t k = material->specular[c];
      narrow = narrow && d > -kNarrowTermLimit && d < kNarrowTermLimit && k > -kNarrowTermLimit &&
               k < kNarrowTermLimit;
    }
    cache.narrow_terms = narrow;
  }
  if (model.specular != SpecularModel::kBlinn || !model.viewer_at_infinity) {
    return cache;
  }
  for (uint32_t i = 0; i < model.light_count && i < LightingCache::kLights; ++i) {
    const Light& light = model.lights[i];
    if (light.type == LightType::kDirectional) {
      const Unit3& l = light.to_light;
      // The same expression light_vertex evaluates, with V = (0, 0, 1).
      cache.half[i] = normalize_raw(int64_t{l.x}, int64_t{l.y}, int64_t{l.z} + kOneQ30);
      cache.has_half[i] = true;
    }
  }
  return cache;
}

/// The lit colour of a surface point P with unit normal N (view space), as Q8.8 channels
/// (0 .. 255.0) ready for the raster core. Cost per light: ~3 normalizations and a power
/// (one fewer with a cache from make_lighting_cache: the same values, computed once; a
/// cache with the ambient term must come from this material).
/// kNarrowTerms: with a cache whose narrow_terms holds, each light's terms from 32 x 32-bit
/// products (the same integers). By default on 32-bit cores with the fast paths, where a
/// product with an int64 takes three multiplies; on 64-bit hosts the int64 products are one
/// instruction each and the extra test cost more (measured: 8,300 instructions a torus-2304
/// frame on x86-64). The tests take it there too.
template <bool kNarrowTerms = kFastPaths&& UINTPTR_MAX <= 0xFFFFFFFFu>
inline void light_vertex(const LightingModel& model, const Material& mat, const Vec3& p,
                         const Unit3& n, ChannelQ8_8 out[3], const LightingCache* cache = nullptr) {
  int64_t sum[3];  // Q2.30
  if (cache != nullptr && cache->has_ambient) {
    sum[0] = cache->ambient[0];
    sum[1] = cache->ambient[1];
    sum[2] = cache->ambient[2];
  } else {
    for (int c = 0; c < 3; ++c) {
      sum[c] = ambient_term(model, mat, c);
    }
  }
  const Unit3 v = model.viewer_at_infinity
                      ? Unit3{0, 0, kOneQ30}
                      : normalize_raw(-int64_t{p.x}, -int64_t{p.y}, -int64_t{p.z});
  for (uint32_t i = 0; i < model.light_count; ++i) {
    const Light& light = model.lights[i];
    const Unit3 l =
        light.type == LightType::kDirectional
            ? light.to_light
            : normalize_raw(int64_t{light.position.x} - p.x, int64_t{light.position.y} - p.y,
                            int64_t{light.position.z} - p.z);
    int64_t spot = kOneQ30;
    if (light.type == LightType::kSpot) {
      const int64_t cos_angle = -int64_t{dot_unit(l, light.spot_direction)};
      spot = cos_angle < light.spot_cos_cutoff
                 ? 0
                 : pow_unit(cos_angle < 0 ? 0 : cos_angle, light.spot_falloff);
    }
    const int64_t ndotl = dot_unit(n, l);
    auto ndotl32 = static_cast<int32_t>(ndotl);  // a dot_unit: exact
    if constexpr (kNarrowTerms && UINTPTR_MAX <= 0xFFFFFFFFu) {
      // Held as a 32-bit word: GCC otherwise carries the dot on as the 64-bit sum shifted,
      // and lit_narrow's products with it become 64 x 64-bit ones.
      scan::keep_as_value(ndotl32);
    }
    if (ndotl <= 0 || spot == 0) {
      continue;
    }
    int64_t spec_base = 0;
    if (model.specular == SpecularModel::kBlinn) {
      const Unit3 h =
          cache != nullptr && i < LightingCache::kLights && cache->has_half[i]
              ? cache->half[i]
              : normalize_raw(int64_t{l.x} + v.x, int64_t{l.y} + v.y, int64_t{l.z} + v.z);
      spec_base = dot_unit(n, h);
    } else {
      // R = 2 (N.L) N - L, a unit vector when N and L are.
      const int64_t two_ndotl = 2 * ndotl;
      const Unit3 r{static_cast<int32_t>(shift_round(two_ndotl * n.x, 30) - l.x),
                    static_cast<int32_t>(shift_round(two_ndotl * n.y, 30) - l.y),
                    static_cast<int32_t>(shift_round(two_ndotl * n.z, 30) - l.z)};
      spec_base = dot_unit(r, v);
    }
    const int64_t spec = spec_base > 0 ? pow_unit(spec_base, mat.shininess) : 0;
    // k (Q16, <= 2^20) * dot (Q30) -> Q30 term < 2^35; to Q16 (< 2^21) times I_i
    // (< 2^20) -> Q16 < 2^25; times the spot factor (Q30) -> Q30 < 2^55.
    auto lit = [&](int c) {
      const int64_t term =
          shift_round(mat.diffuse[c] * ndotl, 16) + shift_round(mat.specular[c] * spec, 16);
      return shift_round(shift_round(term, 14) * light.intensity[c], 16);
    };
    // kNarrowTerms: lit's integers from 32 x 32-bit products where every factor fits int32
    // (lit_narrow).
    if constexpr (kNarrowTerms) {
      const auto spec32 = static_cast<int32_t>(spec);
      if (cache != nullptr && cache->has_ambient && cache->narrow_terms &&
          spec == int64_t{spec32}) {
        // One SMULL each on a 32-bit core, where the products with an int64 take three
        // multiplies: the dots fit (ndotl; spec when it is below 2^31, as pow_unit's result
        // on a unit cosine is), and with |k| < 2^27 (narrow_terms) |term| < 2 * 2^27 2^31 /
        // 2^16 + 2 = 2^43 + 2, so shift_round(term, 14) <= 2^29 + 1.
        auto lit_narrow = [&](int c) {
          const int64_t term = shift_round(mul_i32(mat.diffuse[c], ndotl32), 16) +
                               shift_round(mul_i32(mat.specular[c], spec32), 16);
          return shift_round(
              mul_i32(static_cast<int32_t>(shift_round(term, 14)), light.intensity[c]), 16);
        };
        // The channel loops as below, with lit_narrow.
        if (light.type == LightType::kSpot) {
#pragma GCC unroll 3
          for (int c = 0; c < 3; ++c) {
            sum[c] += shift_round(lit_narrow(c) * spot, 16);
          }
        } else {
#pragma GCC unroll 3
          for (int c = 0; c < 3; ++c) {
            sum[c] += lit_narrow(c) * (1 << 14);
          }
        }
        continue;
      }
    }
    // The channel loops unrolled (measured on x86-64: 19 instructions fewer a lit vertex).
    if (light.type == LightType::kSpot) {
#pragma GCC unroll 3
      for (int c = 0; c < 3; ++c) {
        sum[c] += shift_round(lit(c) * spot, 16);
      }
    } else {
      // No spot factor: 1.0 (2^30) times lit, shifted by 16, is lit * 2^14 exactly.
#pragma GCC unroll 3
      for (int c = 0; c < 3; ++c) {
        sum[c] += lit(c) * (1 << 14);
      }
    }
  }
#pragma GCC unroll 3
  for (int c = 0; c < 3; ++c) {
    const int64_t clamped = sum[c] < 0 ? 0 : sum[c] > kOneQ30 ? kOneQ30 : sum[c];
    // [0, 1] in Q1.30 -> 0 .. 255.0 in Q8.8: * 255 * 2^8 / 2^30.
    out[c] = static_cast<ChannelQ8_8>(shift_round(clamped * 255, 22));
  }
}

}  // namespace fxr

#endif  // FXR_LIGHTING_HPP
