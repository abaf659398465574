// The vertex stage's shortcuts (transform.hpp, clipping.hpp, lighting.hpp) against the
// general code they stand in for: each must give the same integers on every input, the
// extremes and the saturating cases included, so frames stay byte-identical (contract rule 9).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>

#include "fxr/clipping.hpp"
#include "fxr/lighting.hpp"
#include "fxr/mesh_pipeline.hpp"
#include "fxr/transform.hpp"
#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

using fxr::ClipVertex;
using fxr::Mat4;
using fxr::Unit3;
using fxr::Vec3;
using fxr::Vec4;
using fxr::Viewport;

constexpr int32_t kI32Min = std::numeric_limits<int32_t>::min();
constexpr int32_t kI32Max = std::numeric_limits<int32_t>::max();

/// Any int32: every magnitude, the extremes now and then.
int32_t random_i32(Rng& rng) {
  switch (rng.uniform(0, 15)) {
    case 0:
      return kI32Min;
    case 1:
      return kI32Max;
    case 2:
      return static_cast<int32_t>(rng.uniform(-2, 2));
    default:
      return static_cast<int32_t>(rng.log_uniform(31, true));
  }
}

/// A matrix element of at most `bits` magnitude bits (Q16.16: 20 bits is |e| < 16; 24 bits
/// makes products with large coordinates saturate).
int32_t random_element(Rng& rng, int bits) {
  return static_cast<int32_t>(rng.log_uniform(bits, true));
}

Mat4 random_affine(Rng& rng, int bits) {
  Mat4 m{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      m.m[r][c] = random_element(rng, bits);
    }
  }
  m.m[3][3] = rng.percent(80) ? fxr::kOneQ16 : random_i32(rng);
  return m;
}

// --- model-view transform ---------------------------------------------------------------------

TEST(VertexStage, RowRoundingEqualsShiftRoundThenSaturate) {
  Rng rng(900);
  const int64_t edges[] = {0,
                           1,
                           -1,
                           32767,
                           32768,
                           -32768,
                           -32769,
                           (int64_t{1} << 47) - 32769,
                           (int64_t{1} << 47) - 32768,
                           -(int64_t{1} << 47) - 32768,
                           -(int64_t{1} << 47) - 32769,
                           (int64_t{1} << 62) - 1,
                           -(int64_t{1} << 62) + 1};
  for (const int64_t acc : edges) {
    const int32_t want = fxr::saturate_to<int32_t>(fxr::shift_round(acc, 16));
    ASSERT_EQ(fxr::detail::round_q16_saturated_by_words(acc), want) << "acc " << acc;
    ASSERT_EQ(fxr::round_q16_saturated(acc), want) << "acc " << acc;
  }
  for (int i = 0; i < 100000; ++i) {
    const int64_t acc = rng.log_uniform(61, true);
    const int32_t want = fxr::saturate_to<int32_t>(fxr::shift_round(acc, 16));
    ASSERT_EQ(fxr::detail::round_q16_saturated_by_words(acc), want) << "acc " << acc;
    ASSERT_EQ(fxr::round_q16_saturated(acc), want) << "acc " << acc;
  }
}

TEST(VertexStage, AffineTransformEqualsTheGeneralProduct) {
  Rng rng(901);
  int saturated = 0;
  for (int i = 0; i < 20000; ++i) {
    // Up to 2^24 raw elements (|e| < 256) keeps each row's sum inside int64 for any int32
    // coordinates; above 2^20 the results saturate often.
    const Mat4 m = random_affine(rng, i % 2 == 0 ? 20 : 24);
    const Vec3 p{random_i32(rng), random_i32(rng), random_i32(rng)};
    ASSERT_TRUE(fxr::mat4_is_affine(m));
    const Vec4 want = fxr::mat4_transform_point(m, p);
    const Vec4 got = fxr::affine_transform_point(m, p);
    saturated += want.x == kI32Max || want.x == kI32Min ? 1 : 0;
    ASSERT_EQ(got.x, want.x) << "case " << i;
    ASSERT_EQ(got.y, want.y) << "case " << i;
    ASSERT_EQ(got.z, want.z) << "case " << i;
    ASSERT_EQ(got.w, want.w) << "case " << i << " m33 " << m.m[3][3];
  }
  EXPECT_GT(saturated, 100) << "the saturating cases were not exercised";
}

TEST(VertexStage, ModelViewMatricesAreAffineProjectionsAreNot) {
  const Mat4 view =
      fxr::mat4_look_at(Vec3{1 << 16, 2 << 16, 3 << 16}, Vec3{0, 0, 0}, Vec3{0, fxr::kOneQ16, 0});
  const Mat4 model =
      fxr::mat4_mul(fxr::mat4_translate(Vec3{-5000, 7000, 123}),
                    fxr::mat4_mul(fxr::mat4_scale(Vec3{90000, 90000, 90000}),
                                  fxr::mat4_mul(fxr::mat4_rotate_y(fxr::Angle{0x12345678u}),
                                                fxr::mat4_rotate_x(fxr::Angle{0x0FEDCBA9u}))));
  const Mat4 mv = fxr::mat4_mul(view, model);
  EXPECT_TRUE(fxr::mat4_is_affine(mv));
  EXPECT_EQ(mv.m[3][3], fxr::kOneQ16);
  const Mat4 proj =
      fxr::mat4_perspective(fxr::Angle{0x2AAAAAAAu}, 320, 240, fxr::Q16_16::from_raw(6554),
                            fxr::Q16_16::from_raw(10 << 16));
  EXPECT_FALSE(fxr::mat4_is_affine(proj));
  Mat4 almost = mv;
  almost.m[3][1] = 1;
  EXPECT_FALSE(fxr::mat4_is_affine(almost));
}

/// transform_normal's products as the loop over rows it replaced.
Unit3 transform_normal_by_rows(const Mat4& m, const Unit3& n) {
  int64_t out[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    out[i] = int64_t{m.m[i][0]} * n.x + int64_t{m.m[i][1]} * n.y + int64_t{m.m[i][2]} * n.z;
  }
  return fxr::normalize_raw(out[0], out[1], out[2]);
}

TEST(VertexStage, NormalTransformEqualsTheRowLoop) {
  Rng rng(902);
  for (int i = 0; i < 5000; ++i) {
    Mat4 m{};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        m.m[r][c] = random_i32(rng);
      }
    }
    const Unit3 n{static_cast<int32_t>(rng.log_uniform(30, true)),
                  static_cast<int32_t>(rng.log_uniform(30, true)),
                  static_cast<int32_t>(rng.log_uniform(30, true))};
    const Unit3 want = transform_normal_by_rows(m, n);
    const Unit3 got = fxr::transform_normal(m, n);
    ASSERT_EQ(got.x, want.x) << "case " << i;
    ASSERT_EQ(got.y, want.y) << "case " << i;
    ASSERT_EQ(got.z, want.z) << "case " << i;
  }
}

// --- outcodes ---------------------------------------------------------------------------------

/// The outcode as one plane_distance sign per plane plus the view volume's sides (the
/// definition clip_outcode's direct compares must match).
uint16_t outcode_by_planes(const ClipVertex& v, const Viewport& vp) {
  uint32_t code = 0;
  for (int p = 0; p < fxr::kClipPlaneCount; ++p) {
    code |= fxr::plane_distance(v, vp, p) < 0 ? 1u << p : 0u;
  }
  const int64_t w = v.w;
  code |= int64_t{v.x} < -w ? uint32_t{fxr::kOutsideLeft} : 0u;
  code |= int64_t{v.x} > w ? uint32_t{fxr::kOutsideRight} : 0u;
  code |= int64_t{v.y} < -w ? uint32_t{fxr::kOutsideBottom} : 0u;
  code |= int64_t{v.y} > w ? uint32_t{fxr::kOutsideTop} : 0u;
  return static_cast<uint16_t>(code);
}

TEST(VertexStage, OutcodeEqualsThePlaneDistances) {
  Rng rng(903);
  const Viewport viewports[] = {fxr::make_viewport(320, 240), fxr::make_viewport(240, 240),
                                fxr::make_viewport(1, 4079), fxr::make_viewport(4080, 17),
                                Viewport{100, 100, kI32Max, kI32Min}};
  uint32_t seen = 0;
  int inside = 0;  // clip_outcode's early return
  for (int i = 0; i < 40000; ++i) {
    const Viewport& vp = viewports[i % 5];
    ClipVertex v{};
    v.w = random_i32(rng);
    // Near the planes as often as anywhere: coordinates around +-w and +-g w.
    auto coordinate = [&](int32_t guard) {
      const int64_t gw = fxr::shift_round(int64_t{guard} * v.w, 16);
      const int64_t around[] = {v.w, -int64_t{v.w}, gw, -gw};
      const int64_t c = around[rng.uniform(0, 3)] + rng.uniform(-2, 2);
      return rng.percent(50) || c < kI32Min || c > kI32Max ? random_i32(rng)
                                                           : static_cast<int32_t>(c);
    };
    v.x = coordinate(vp.guard_x);
    v.y = coordinate(vp.guard_y);
    v.z = coordinate(0);  // around +-w: near and far
    const uint16_t want = outcode_by_planes(v, vp);
    const uint16_t got = fxr::clip_outcode(v, vp);
    seen |= want;
    inside += want == 0 ? 1 : 0;
    ASSERT_EQ(got, want) << "case " << i << " x " << v.x << " y " << v.y << " z " << v.z << " w "
                         << v.w << " guard " << vp.guard_x << "," << vp.guard_y;
  }
  EXPECT_EQ(seen, 0x3FFu) << "some plane never tested as outside";
  EXPECT_GT(inside, 1000) << "too few vertices inside the view volume";
}

// --- lighting ---------------------------------------------------------------------------------

/// x^n by squaring with every product rounded, 1.0 times the first factor included (the
/// definition pow_unit's skipped first product must match).
int64_t pow_unit_all_products(int64_t x, uint32_t n) {
  int64_t result = fxr::kOneQ30;
  int64_t base = x;
  while (n != 0) {
    if ((n & 1u) != 0) {
      result = fxr::shift_round(result * base, 30);
    }
    n >>= 1;
    if (n != 0) {
      base = fxr::shift_round(base * base, 30);
    }
  }
  return result;
}

TEST(VertexStage, PowerEqualsTheFullProductChain) {
  Rng rng(904);
  for (int i = 0; i < 20000; ++i) {
    // Dot products of unit vectors: [0, 1] plus the few LSB above 1 that rounding gives.
    const int64_t x =
        rng.percent(10) ? fxr::kOneQ30 + rng.uniform(-3, 3) : rng.log_uniform(30, false);
    const uint32_t n =
        static_cast<uint32_t>(rng.percent(50) ? rng.uniform(0, 64) : rng.uniform(0, 65535));
    ASSERT_EQ(fxr::pow_unit(x, n), pow_unit_all_products(x, n)) << "x " << x << " n " << n;
  }
}

Unit3 random_unit(Rng& rng) {
  for (;;) {
    const Unit3 u = fxr::normalize_raw(rng.log_uniform(30, true), rng.log_uniform(30, true),
                                       rng.log_uniform(30, true));
    if (u.x != 0 || u.y != 0 || u.z != 0) {
      return u;
    }
  }
}

/// A coefficient or intensity in [0, 2] (Q16.16), sometimes exactly 0 or 1.
int32_t random_coefficient(Rng& rng) {
  switch (rng.uniform(0, 7)) {
    case 0:
      return 0;
    case 1:
      return fxr::kOneQ16;
    default:
      return static_cast<int32_t>(rng.uniform(0, int64_t{2} * fxr::kOneQ16));
  }
}

TEST(VertexStage, CachedLightingEqualsUncached) {
  Rng rng(905);
  int lit_channels = 0;
  for (int i = 0; i < 4000; ++i) {
    // make_lighting_cache reads lights[i] for i < light_count and i < kLights; GCC -O3
    // unrolls that loop kLights times without knowing count <= 3 (-Warray-bounds on a
    // 3-light array): the array holds kLights lights, the first 3 random, count of them used.
    fxr::Light lights[fxr::LightingCache::kLights];
    constexpr int kRandomLights = 3;
    const uint32_t count = static_cast<uint32_t>(rng.uniform(0, kRandomLights));
    for (int light = 0; light < kRandomLights; ++light) {
      fxr::Light& l = lights[light];
      l.type = static_cast<fxr::LightType>(rng.uniform(0, 2));
      l.to_light = random_unit(rng);
      l.position = Vec3{static_cast<int32_t>(rng.log_uniform(22, true)),
                        static_cast<int32_t>(rng.log_uniform(22, true)),
                        static_cast<int32_t>(rng.log_uniform(22, true))};
      l.spot_direction = random_unit(rng);
      l.spot_cos_cutoff = static_cast<int32_t>(rng.uniform(-fxr::kOneQ30, fxr::kOneQ30));
      l.spot_falloff = static_cast<uint16_t>(rng.uniform(0, 40));
      for (int32_t& c : l.intensity) {
        c = random_coefficient(rng);
      }
    }
    fxr::LightingModel model;
    model.lights = &lights[0];
    model.light_count = count;
    model.specular = rng.coin() ? fxr::SpecularModel::kBlinn : fxr::SpecularModel::kPhong;
    model.viewer_at_infinity = rng.percent(70);
    for (int32_t& c : model.ambient_intensity) {
      c = random_coefficient(rng);
    }
    fxr::Material mat;
    for (int c = 0; c < 3; ++c) {
      mat.ambient[c] = random_coefficient(rng);
      mat.diffuse[c] = random_coefficient(rng);
      mat.specular[c] = random_coefficient(rng);
    }
    mat.shininess =
        static_cast<uint16_t>(rng.percent(50) ? rng.uniform(0, 128) : rng.uniform(0, 65535));
    const fxr::LightingCache cache = fxr::make_lighting_cache(model, &mat);
    const fxr::LightingCache half_only = fxr::make_lighting_cache(model);
    for (int k = 0; k < 8; ++k) {
      const Vec3 p{static_cast<int32_t>(rng.log_uniform(22, true)),
                   static_cast<int32_t>(rng.log_uniform(22, true)),
                   static_cast<int32_t>(rng.log_uniform(22, true))};
      const Unit3 n = random_unit(rng);
      fxr::ChannelQ8_8 want[3];
      fxr::ChannelQ8_8 got[3];
      fxr::ChannelQ8_8 got_half[3];
      fxr::light_vertex(model, mat, p, n, &want[0]);
      fxr::light_vertex(model, mat, p, n, &got[0], &cache);
      fxr::light_vertex(model, mat, p, n, &got_half[0], &half_only);
      for (int c = 0; c < 3; ++c) {
        lit_channels += want[c] != 0 ? 1 : 0;
        ASSERT_EQ(got[c], want[c]) << "case " << i << "." << k << " channel " << c;
        ASSERT_EQ(got_half[c], want[c]) << "case " << i << "." << k << " channel " << c;
      }
    }
  }
  EXPECT_GT(lit_channels, 40000) << "too few lit vertices to compare";
}

TEST(VertexStage, NarrowLightTermsEqualTheWideOnes) {
  // light_vertex with a material's cache forms the lit terms from 32 x 32-bit products when
  // the cache's narrow_terms holds (|k_d|, |k_s| < 2^27): the same integers as the 64-bit
  // terms of the uncached call, on both sides of that limit. Coefficients up to 2^29 and
  // intensities up to 2^17 keep the reference's own 64-bit sums from overflowing.
  Rng rng(4127);
  int narrow = 0;
  int wide = 0;
  int lit_channels = 0;
  auto coefficient = [&rng]() {
    return static_cast<int32_t>(rng.percent(20) ? rng.uniform(-(1 << 27) - 2, (1 << 27) + 2)
                                                : rng.log_uniform(29, true));
  };
  for (int i = 0; i < 3000; ++i) {
    fxr::Light lights[fxr::LightingCache::kLights];
    const uint32_t count = static_cast<uint32_t>(rng.uniform(1, 2));
    for (uint32_t light = 0; light < count; ++light) {
      fxr::Light& l = lights[light];
      l.type = static_cast<fxr::LightType>(rng.uniform(0, 2));
      l.to_light = random_unit(rng);
      l.position = Vec3{static_cast<int32_t>(rng.log_uniform(22, true)),
                        static_cast<int32_t>(rng.log_uniform(22, true)),
                        static_cast<int32_t>(rng.log_uniform(22, true))};
      l.spot_direction = random_unit(rng);
      l.spot_cos_cutoff = static_cast<int32_t>(rng.uniform(-fxr::kOneQ30, fxr::kOneQ30));
      l.spot_falloff = static_cast<uint16_t>(rng.uniform(0, 8));
      for (int32_t& c : l.intensity) {
        c = static_cast<int32_t>(rng.log_uniform(17, true));
      }
    }
    fxr::LightingModel model;
    model.lights = &lights[0];
    model.light_count = count;
    model.specular = rng.coin() ? fxr::SpecularModel::kBlinn : fxr::SpecularModel::kPhong;
    model.viewer_at_infinity = rng.percent(70);
    fxr::Material mat;
    for (int c = 0; c < 3; ++c) {
      mat.ambient[c] = random_coefficient(rng);
      mat.diffuse[c] = coefficient();
      mat.specular[c] = coefficient();
    }
    mat.shininess = static_cast<uint16_t>(rng.uniform(0, 64));
    const fxr::LightingCache cache = fxr::make_lighting_cache(model, &mat);
    bool in_limit = true;
    for (int c = 0; c < 3; ++c) {
      for (const int32_t k : {mat.diffuse[c], mat.specular[c]}) {
        in_limit = in_limit && k > -fxr::kNarrowTermLimit && k < fxr::kNarrowTermLimit;
      }
    }
    ASSERT_EQ(cache.narrow_terms, fxr::kFastPaths && in_limit) << "case " << i;
    (in_limit ? narrow : wide) += 1;
    for (int k = 0; k < 4; ++k) {
      const Vec3 p{static_cast<int32_t>(rng.log_uniform(22, true)),
                   static_cast<int32_t>(rng.log_uniform(22, true)),
                   static_cast<int32_t>(rng.log_uniform(22, true))};
      const Unit3 n = random_unit(rng);
      fxr::ChannelQ8_8 want[3];
      fxr::ChannelQ8_8 got[3];
      fxr::light_vertex(model, mat, p, n, &want[0]);
      fxr::light_vertex<true>(model, mat, p, n, &got[0], &cache);  // the narrow terms here too
      for (int c = 0; c < 3; ++c) {
        lit_channels += want[c] != 0 && want[c] != fxr::kChannelFull ? 1 : 0;
        ASSERT_EQ(got[c], want[c]) << "case " << i << "." << k << " channel " << c;
      }
    }
  }
  EXPECT_GT(narrow, 500) << "too few materials within the narrow limit";
  EXPECT_GT(wide, 500) << "too few materials beyond it";
  EXPECT_GT(lit_channels, 1000) << "too few channels strictly between 0 and full";
}

// --- normalization ----------------------------------------------------------------------------

/// normalize_raw as the plain 64-bit arithmetic states it (the reference for the 32-bit
/// squares and the reciprocal quotients).
Unit3 normalize_by_64_bit_steps(int64_t x, int64_t y, int64_t z) {
  const uint64_t mx = fxr::abs_u64(x) | fxr::abs_u64(y) | fxr::abs_u64(z);
  if (mx == 0) {
    return Unit3{0, 0, 0};
  }
  const int shift = 30 - fxr::bit_width_u64(mx);
  auto scale = [shift](int64_t v) {
    return shift >= 0 ? v * (int64_t{1} << shift) : fxr::shift_round(v, -shift);
  };
  const int64_t s[3] = {scale(x), scale(y), scale(z)};
  const uint64_t len2 = static_cast<uint64_t>(s[0] * s[0]) + static_cast<uint64_t>(s[1] * s[1]) +
                        static_cast<uint64_t>(s[2] * s[2]);
  const int64_t len = static_cast<int64_t>(fxr::isqrt_round(len2));
  if (len == 0) {
    return Unit3{0, 0, 0};
  }
  return Unit3{static_cast<int32_t>(fxr::mul_div_round(s[0], fxr::kOneQ30, len)),
               static_cast<int32_t>(fxr::mul_div_round(s[1], fxr::kOneQ30, len)),
               static_cast<int32_t>(fxr::mul_div_round(s[2], fxr::kOneQ30, len))};
}

TEST(VertexStage, WordRoundedShiftEqualsTheShift) {
  // shift_round_to_word (normalize_raw's scaling on 32-bit cores) against shift_round, for
  // every k in 1..31 over its domain |v| < 2^(30 + k): its ends, ties and random values.
  Rng rng(907);
  int64_t checked = 0;
  auto check = [&checked](int64_t v, int k) {
    ASSERT_EQ(fxr::detail::shift_round_to_word(v, k), static_cast<int32_t>(fxr::shift_round(v, k)))
        << "v " << v << " k " << k;
    ++checked;
  };
  for (int k = 1; k <= 31; ++k) {
    const int64_t limit = (int64_t{1} << (30 + k)) - 1;
    const int64_t half = int64_t{1} << (k - 1);
    for (const int64_t v : {int64_t{0}, int64_t{1}, int64_t{-1}, limit, -limit, half, -half,
                            half - 1, -half - 1, limit - half, -limit + half}) {
      check(v, k);
    }
    for (int i = 0; i < 4000; ++i) {
      const int64_t v = rng.percent(20)
                            ? (rng.uniform(-(int64_t{1} << 30), (int64_t{1} << 30) - 1) | 1) * half
                            : std::clamp(rng.log_uniform(30 + k, true), -limit, limit);
      check(v, k);
    }
  }
  EXPECT_EQ(checked, int64_t{31} * (11 + 4000));
}

TEST(VertexStage, LengthQuotientEqualsTheRoundedDivide) {
  Rng rng(906);
  auto check = [](int32_t s, uint32_t d) {
    const fxr::detail::InvariantDivisor inv = fxr::detail::prepare_divisor(d);
    const int64_t want = fxr::mul_div_round(s, fxr::kOneQ30, d);
    ASSERT_EQ(fxr::detail::div_q30_by_length(s, inv), want) << "s " << s << " d " << d;
  };
  // The extremes of the domain (2^29 <= d < 2^32, |s| <= min(d, 2^30)) and ties, which
  // need d >= 2^31: s 2^30 = (k + 1/2) d for d = 2^31, s odd, and d = 3 2^30, s = 3 odd.
  const uint32_t edges_d[] = {uint32_t{1} << 29,
                              (uint32_t{1} << 29) + 1,
                              (uint32_t{1} << 30) - 1,
                              uint32_t{1} << 30,
                              (uint32_t{1} << 31) - 1,
                              uint32_t{1} << 31,
                              3u << 30,
                              0xFFFFFFFFu};
  for (const uint32_t d : edges_d) {
    const int32_t top = static_cast<int32_t>(d < fxr::kOneQ30 ? d : uint32_t{fxr::kOneQ30});
    for (const int32_t s : {0, 1, -1, 3, -3, 5, 9, -9, top, -top, top - 1, -(top - 1)}) {
      check(s, d);
    }
  }
  for (int i = 0; i < 200000; ++i) {
    const uint32_t d = static_cast<uint32_t>(
        rng.uniform(int64_t{1} << 29, rng.percent(80) ? (int64_t{1} << 31) : 0xFFFFFFFFll));
    const int64_t top = d < fxr::kOneQ30 ? int64_t{d} : fxr::kOneQ30;
    const int32_t s = static_cast<int32_t>(rng.percent(20) ? rng.uniform(-top, top)
                                                           : rng.log_uniform(30, true) % (top + 1));
    check(s, d);
  }
}

TEST(VertexStage, NormalizationEqualsThe64BitSteps) {
  Rng rng(907);
  int checked = 0;
  for (int i = 0; i < 100000; ++i) {
    // Every width from tiny to the int64 range (the callers pass Q16.16 vectors, Q46 sums
    // of the normal matrix, Q32.32 cross products), one component dominant now and then.
    const int bits = static_cast<int>(rng.uniform(1, 62));
    int64_t c[3] = {rng.log_uniform(bits, true), rng.log_uniform(bits, true),
                    rng.log_uniform(bits, true)};
    if (rng.percent(10)) {
      c[rng.uniform(0, 2)] = rng.percent(50) ? (int64_t{1} << bits) - 1 : -(int64_t{1} << bits) + 1;
    }
    const Unit3 want = normalize_by_64_bit_steps(c[0], c[1], c[2]);
    for (const Unit3& got : {fxr::normalize_raw(c[0], c[1], c[2]),
                             fxr::detail::normalize_raw_by<false>(c[0], c[1], c[2]),
                             fxr::detail::normalize_raw_by<true>(c[0], c[1], c[2])}) {
      ASSERT_EQ(got.x, want.x) << "case " << i << " (" << c[0] << ", " << c[1] << ", " << c[2]
                               << ")";
      ASSERT_EQ(got.y, want.y) << "case " << i;
      ASSERT_EQ(got.z, want.z) << "case " << i;
    }
    checked += want.x != 0 || want.y != 0 || want.z != 0 ? 1 : 0;
  }
  EXPECT_GT(checked, 90000) << "too few non-zero vectors";
}

// --- projection ---------------------------------------------------------------------------------

TEST(VertexStage, DivideByWEqualsTheRoundedDivide) {
  Rng rng(908);
  auto check = [](int64_t n, int64_t d) {
    const int64_t want = fxr::div_round_half_even(n, d);
    ASSERT_EQ(fxr::detail::div_round_half_even_by_w<true>(n, d), want) << "n " << n << " d " << d;
    ASSERT_EQ(fxr::detail::div_round_half_even_by_w<false>(n, d), want) << "n " << n << " d " << d;
  };
  // The narrow path's edge (|n| >> 32 just below and at d), ties of both parities, the
  // extremes of w and of the numerators.
  for (const int64_t d : {int64_t{1}, int64_t{2}, int64_t{3}, int64_t{65536}, int64_t{kI32Max},
                          int64_t{kI32Max} - 1, int64_t{1} << 30}) {
    for (const int64_t n :
         {int64_t{0}, int64_t{1}, d / 2, d / 2 + 1, d + d / 2, 3 * d + d / 2, d * 4 + 2,
          (d << 32) - 1, d << 32, (d << 32) + d / 2, (int64_t{1} << 62) - 1}) {
      check(n, d);
      check(-n, d);
    }
  }
  for (int i = 0; i < 200000; ++i) {
    const int64_t d = rng.percent(90) ? rng.log_uniform(31, false) | 1 : rng.uniform(1, 4);
    int64_t n = rng.log_uniform(62, true);
    if (rng.percent(30)) {  // a tie: (k + 1/2) d for even d
      const int64_t even = d & ~int64_t{1};
      n = even == 0 ? n : (rng.uniform(0, int64_t{1} << 30) * even + even / 2) * (n < 0 ? -1 : 1);
      check(n, even == 0 ? 2 : even);
      continue;
    }
    check(n, d);
  }
}

// The 32-bit profile's projection: one reciprocal of w (clipping.hpp, the bounds proved there).

TEST(VertexStage, NarrowReciprocalStaysWithinItsBound) {
  // 2^63 (1 - 2^-28.9) < R wn < 2^63 for every normalized wn (measured over all 2^31 of them:
  // 2^-29.15); here every 97th one and both ends.
  const long double kBound = std::ldexp(1.0L, -28) / std::pow(2.0L, 0.9L);
  long double worst = 0;
  auto check = [&](uint64_t wn) {
    const uint32_t r = fxr::detail::reciprocal_normalized(static_cast<uint32_t>(wn));
    const uint64_t p = uint64_t{r} * wn;  // r < 2^32 and wn < 2^32: exact in uint64
    const uint64_t top = uint64_t{1} << 63;
    ASSERT_LT(p, top) << "wn " << wn;
    const long double deficit = static_cast<long double>(top - p);
    worst = std::max(worst, deficit / std::ldexp(1.0L, 63));
    ASSERT_LT(deficit / std::ldexp(1.0L, 63), kBound) << "wn " << wn;
  };
  for (uint64_t wn = uint64_t{1} << 31; wn < (uint64_t{1} << 32); wn += 97) {
    check(wn);
  }
  for (const uint64_t wn : {uint64_t{1} << 31, (uint64_t{1} << 31) + 1, (uint64_t{1} << 32) - 1,
                            (uint64_t{1} << 32) - 65536, (uint64_t{3} << 30)}) {
    check(wn);
  }
  EXPECT_GT(worst, kBound / 4);  // the bound is not loose by more than a factor 4
}

TEST(VertexStage, RoundedShiftLowWordIsTheShiftsLowWord) {
  // shift_round_half_up_low_word: the low 32 bits of shift_round_half_up for |p| < 2^62 and
  // every shift 1..62 (the projection's 62 - s - b lies in 16..57, its depth's 33 - s in
  // 2..32), at the word boundaries, ties and the extremes of p included.
  Rng rng(6221);
  constexpr int64_t kLimit = (int64_t{1} << 62) - 1;
  int64_t checked = 0;
  auto check = [&checked](int64_t p, int sh) {
    const auto want = static_cast<uint32_t>(fxr::detail::shift_round_half_up(p, sh));
    ASSERT_EQ(fxr::detail::shift_round_half_up_low_word(p, sh), want) << "p " << p << " sh " << sh;
    ++checked;
  };
  for (int sh = 1; sh <= 62; ++sh) {
    const int64_t half = int64_t{1} << (sh - 1);
    for (const int64_t p : {int64_t{0}, int64_t{1}, int64_t{-1}, kLimit, -kLimit, half, -half,
                            half - 1, -half - 1, 3 * half, -3 * half}) {
      check(std::clamp(p, -kLimit, kLimit), sh);
    }
    for (int i = 0; i < 4000; ++i) {
      int64_t p = rng.log_uniform(62, true);
      p = std::clamp(p, -kLimit, kLimit);
      if (rng.percent(20)) {  // an odd multiple of the half: a tie
        p = (rng.uniform(-(int64_t{1} << (62 - sh)) + 1, (int64_t{1} << (62 - sh)) - 1) | 1) * half;
      }
      check(p, sh);
    }
  }
  EXPECT_EQ(checked, int64_t{62} * (11 + 4000));
}

TEST(VertexStage, NarrowProjectionIsTheExactPositionWithinItsBound) {
  // |X - X*| <= 1/2 + A 2^-27.9 (A = |x N / w|, N the half side in subpixels), the same for
  // Y, and |z_w - z_w*| <= 1.83 units of Q1.30 for |z| <= w; X* the exact (x + w) N / w.
  constexpr int kS = fxr::kProfile32;
  const long double kRel = std::ldexp(1.0L, -27) / std::pow(2.0L, 0.9L);
  Rng rng(2718);
  long double worst_pos = 0;
  long double worst_depth = 0;
  int64_t differs_from_divide = 0;
  for (int i = 0; i < 400000; ++i) {
    const int32_t width =
        static_cast<int32_t>(rng.percent(20) ? rng.uniform(1, 16) : rng.uniform(1, 1016));
    const int32_t height = static_cast<int32_t>(rng.uniform(1, 1016));
    const Viewport vp = fxr::make_viewport<kS>(width, height);
    const int64_t w =
        rng.percent(10) ? rng.uniform(1, 64) : std::max<int64_t>(1, rng.log_uniform(31, false));
    const int64_t gxw = (int64_t{vp.guard_x} * w + (1 << 15)) >> 16;
    const int64_t gyw = (int64_t{vp.guard_y} * w + (1 << 15)) >> 16;
    auto within = [&rng](int64_t limit) {
      return std::clamp<int64_t>(rng.uniform(-limit, limit), kI32Min, kI32Max);
    };
    ClipVertex v{};
    v.w = static_cast<int32_t>(w);
    v.x = static_cast<int32_t>(rng.percent(5) ? random_i32(rng) : within(gxw));
    v.y = static_cast<int32_t>(rng.percent(5) ? random_i32(rng) : within(gyw));
    v.z = static_cast<int32_t>(within(w));
    const fxr::RasterVertex got = fxr::project_position<kS>(v, vp);
    const long double lw = static_cast<long double>(w);
    const long double nx = static_cast<long double>(width) * 8;
    const long double ny = static_cast<long double>(height) * 8;
    const long double ax = std::fabs(v.x * nx / lw);
    const long double ay = std::fabs(v.y * ny / lw);
    const long double want_x = nx + v.x * nx / lw;
    const long double want_y = ny - v.y * ny / lw;
    const long double want_z = std::ldexp(1.0L, 29) * (1 + v.z / lw);
    if (ax < std::ldexp(1.0L, 30) && ay < std::ldexp(1.0L, 30)) {  // the result fits int32
      const long double ex = std::fabs(got.x - want_x) - 0.5L;
      const long double ey = std::fabs(got.y - want_y) - 0.5L;
      ASSERT_LE(ex, ax * kRel + 1e-9L)
          << "case " << i << " x " << v.x << " w " << w << " n " << width;
      ASSERT_LE(ey, ay * kRel + 1e-9L)
          << "case " << i << " y " << v.y << " w " << w << " n " << height;
      if (ax < 24576 && ay < 24576) {
        worst_pos = std::max({worst_pos, ex, ey});
      }
    }
    const long double ez = std::fabs(got.z.raw() - want_z);
    ASSERT_LE(ez, 1.83L) << "case " << i << " z " << v.z << " w " << w;
    worst_depth = std::max(worst_depth, ez);
    // Against the 64-bit profile's exact divide at S = 4 (the rounding of a tie aside).
    const int64_t exact_x = fxr::div_round_half_even((int64_t{v.x} + w) * (int64_t{width} << 3), w);
    differs_from_divide += exact_x != got.x ? 1 : 0;
  }
  EXPECT_LT(worst_pos, 1e-4L);  // inside the guard band: below 1e-4 subpixels before snapping
  EXPECT_LT(differs_from_divide, 8000) << "of 400000 (ties, small w)";
  std::cout << "[narrow projection] position error beyond snapping "
            << static_cast<double>(worst_pos) << " subpixels, depth "
            << static_cast<double>(worst_depth) << " units of Q1.30; " << differs_from_divide
            << " of 400000 x differ from the exact divide\n";
}

// --- the mesh loop's early cull ---------------------------------------------------------------

TEST(VertexStage, SnappedCullEqualsThe64BitArea) {
  Rng rng(909);
  constexpr int kS = fxr::kDefaultSubpixelBits;
  constexpr int32_t kLimit = fxr::kGuardBandPx << kS;
  // Coordinates at the guard band's edges (inside and just outside), small triangles and
  // anything in between, so zero, positive and negative areas all occur.
  auto coordinate = [&rng]() -> int32_t {
    switch (rng.uniform(0, 3)) {
      case 0:
        return static_cast<int32_t>(rng.percent(50) ? kLimit - 1 - rng.uniform(0, 2)
                                                    : -kLimit + rng.uniform(0, 2));
      case 1:
        return static_cast<int32_t>(rng.uniform(-4, 4));
      case 2:
        return static_cast<int32_t>(rng.percent(50) ? kLimit : -kLimit - 1);
      default:
        return static_cast<int32_t>(rng.uniform(-kLimit, kLimit - 1));
    }
  };
  int dropped = 0;
  int kept = 0;
  for (int i = 0; i < 200000; ++i) {
    fxr::RasterVertex v[3] = {};
    for (fxr::RasterVertex& p : v) {
      p.x = coordinate();
      p.y = coordinate();
    }
    if (rng.percent(10)) {
      v[2] = v[rng.uniform(0, 1)];  // a zero area
    }
    const auto cull = static_cast<fxr::CullMode>(rng.uniform(0, 2));
    bool inside = true;
    for (const fxr::RasterVertex& p : v) {
      inside = inside && p.x >= -kLimit && p.x < kLimit && p.y >= -kLimit && p.y < kLimit;
    }
    const int64_t area2 = (int64_t{v[1].x} - v[0].x) * (int64_t{v[2].y} - v[0].y) -
                          (int64_t{v[2].x} - v[0].x) * (int64_t{v[1].y} - v[0].y);
    const bool culled =
        (cull == fxr::CullMode::kCw && area2 > 0) || (cull == fxr::CullMode::kCcw && area2 < 0);
    const bool want = inside && (area2 == 0 || culled);
    fxr::RasterStats stats;
    int64_t got_area2 = -1;
    const bool got =
        fxr::pipeline::dropped_on_snapped<kS>(v[0], v[1], v[2], cull, &stats, &got_area2);
    ASSERT_EQ(got, want) << "case " << i << " area2 " << area2;
    // Kept inside the guard band: the area that lets setup skip the classification; else 0.
    if (!got) {
      ASSERT_EQ(got_area2, inside ? area2 : 0) << "case " << i << " inside " << inside;
    }
    ASSERT_EQ(stats.degenerate, want && area2 == 0 ? 1u : 0u) << "case " << i;
    ASSERT_EQ(stats.culled, want && area2 != 0 ? 1u : 0u) << "case " << i;
    if (inside) {  // the mesh loop's form, told the vertices lie inside: the same answer
      fxr::RasterStats known_stats;
      int64_t known_area2 = -1;
      ASSERT_EQ(fxr::pipeline::dropped_on_snapped<kS>(v[0], v[1], v[2], cull, &known_stats,
                                                      &known_area2, true),
                got)
          << "case " << i;
      ASSERT_TRUE(got || known_area2 == got_area2) << "case " << i << ": " << known_area2;
      ASSERT_EQ(known_stats.degenerate, stats.degenerate) << "case " << i;
      ASSERT_EQ(known_stats.culled, stats.culled) << "case " << i;
    }
    (want ? dropped : kept) += 1;
  }
  EXPECT_GT(dropped, 10000) << "kept " << kept;
  EXPECT_GT(kept, 20000) << "dropped " << dropped;
}

/// place_vertex's in_guard_band: true exactly when it projected the vertex (no must-clip
/// plane, w > 0) and the snapped position lies in [-2048, 2048) px on both axes. The guard
/// planes' rounding of g w leaves unclipped vertices that snap beyond the guard band (the
/// more, the smaller w), so the flag is not implied by the outcode.
TEST(VertexStage, InGuardBandIsTheSnappedPositionsTest) {
  constexpr int kS = 8;
  constexpr int64_t kLimit = int64_t{2048} << kS;
  const fxr::Viewport vp = fxr::make_viewport(320, 240);
  fxr::MeshDraw draw;  // identity model-view
  Rng rng(4711);
  int inside = 0;
  int snapped_outside = 0;
  int not_projected = 0;
  for (int i = 0; i < 20000; ++i) {
    const int32_t w_scale =
        static_cast<int32_t>(rng.percent(50) ? rng.uniform(1, 8) : rng.uniform(1, 1 << 17));
    draw.projection = fxr::mat4_identity();
    draw.projection.m[3][3] = w_scale;  // clip w = w_scale raw for every point
    // Clip x, y, z = the position: about the guard planes (|x| <= 12.75 w, |y| <= 16 w at
    // 320x240) and inside near and far (|z| <= w). Only x/w in about [11.8, 12.75] snaps
    // beyond the guard band's 2048 px.
    const int64_t w = w_scale;
    const int64_t guard_xw = (int64_t{vp.guard_x} * w + (1 << 15)) >> 16;  // the outcode's g w
    const int64_t x = rng.percent(30) ? guard_xw - rng.uniform(0, 1) : rng.uniform(-14 * w, 14 * w);
    const fxr::Vec3 position{static_cast<int32_t>(x),
                             static_cast<int32_t>(rng.uniform(-17 * w, 17 * w)),
                             static_cast<int32_t>(rng.uniform(-w, w))};
    const fxr::MeshView mesh{&position, nullptr, 1, nullptr, 0};
    const fxr::VertexStageSetup setup = fxr::make_vertex_stage(draw);
    fxr::ShadedVertex sv{};
    fxr::place_vertex<kS>(mesh, draw, vp, setup, 0, sv);
    const bool projected = (sv.outcode & fxr::kClipMustClip) == 0 && sv.clip.w > 0;
    const bool want = projected && sv.screen.x >= -kLimit && sv.screen.x < kLimit &&
                      sv.screen.y >= -kLimit && sv.screen.y < kLimit;
    ASSERT_EQ(sv.in_guard_band, want)
        << "case " << i << ": w " << sv.clip.w << " x " << sv.clip.x << " y " << sv.clip.y
        << " outcode 0x" << std::hex << sv.outcode << std::dec << " snapped " << sv.screen.x << ", "
        << sv.screen.y;
    (want ? inside : projected ? snapped_outside : not_projected) += 1;
  }
  // Every kind occurs, the unclipped vertex beyond the guard band too.
  EXPECT_GT(inside, 1000) << snapped_outside << " " << not_projected;
  EXPECT_GT(snapped_outside, 500) << inside << " " << not_projected;
  EXPECT_GT(not_projected, 1000) << inside << " " << snapped_outside;
}

}  // namespace
}  // namespace fxr_test
