// Lighting of single vertices: the core's light_vertex (fixed point, lighting.hpp) against a
// double-precision evaluation of the model of docs/contract.md rule 11, per channel c:
//   I_c = k_a,c I_a,c + sum_i s_i I_i,c (k_d,c max(0, L.N) + k_s,c max(0, R.V)^n)   (Phong)
//   or max(0, N.H)^n with H = (L + V) / |L + V|                                   (Blinn),
// specular only where L.N > 0, s_i = 1 or max(0, -L.D)^falloff inside a spot's cone and 0
// outside, clamped to [0, 1], times 255. The double side takes the core's quantized inputs
// (the same Q16.16 / Q1.30 numbers), so the difference is the fixed-point arithmetic alone.
// The error is reported in LSB of 8 bits and bounded just above the measured maximum.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "fxr/core.hpp"

namespace {

// Measured over the random sweep below (printed by the test): max 0.0086 LSB, mean 0.0025;
// the output's own Q8.8 rounding alone is up to 1/512 = 0.00195 LSB.
constexpr double kMaxErrorLsb = 0.01;
constexpr int kSamples = 20000;

using V3 = std::array<double, 3>;

double q16(int32_t raw) { return raw / 65536.0; }
double q30(int32_t raw) { return raw / 1073741824.0; }
V3 vec(const fxr::Vec3& v) { return {q16(v.x), q16(v.y), q16(v.z)}; }
V3 unit(const fxr::Unit3& v) { return {q30(v.x), q30(v.y), q30(v.z)}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 normalized(const V3& v) {
  const double len = std::sqrt(dot(v, v));
  return {v[0] / len, v[1] / len, v[2] / len};
}

/// The lighting model (contract rule 11) in double on the core's inputs; 0..255 per channel.
std::array<double, 3> light_double(const fxr::LightingModel& model, const fxr::Material& m,
                                   const fxr::Vec3& p_fixed, const fxr::Unit3& n_fixed,
                                   double* closest_discontinuity) {
  const V3 p = vec(p_fixed);
  const V3 n = unit(n_fixed);
  const V3 v = model.viewer_at_infinity ? V3{0, 0, 1} : normalized({-p[0], -p[1], -p[2]});
  std::array<double, 3> sum{};
  for (int c = 0; c < 3; ++c) {
    sum[c] = q16(m.ambient[c]) * q16(model.ambient_intensity[c]);
  }
  *closest_discontinuity = 1;
  for (uint32_t i = 0; i < model.light_count; ++i) {
    const fxr::Light& light = model.lights[i];
    const V3 l = light.type == fxr::LightType::kDirectional
                     ? unit(light.to_light)
                     : normalized({q16(light.position.x) - p[0], q16(light.position.y) - p[1],
                                   q16(light.position.z) - p[2]});
    double spot = 1;
    if (light.type == fxr::LightType::kSpot) {
      const double cos_angle = -dot(l, unit(light.spot_direction));
      const double cutoff = q30(light.spot_cos_cutoff);
      *closest_discontinuity = std::min(*closest_discontinuity, std::fabs(cos_angle - cutoff));
      spot = cos_angle < cutoff ? 0 : std::pow(std::max(0.0, cos_angle), light.spot_falloff);
    }
    const double ndotl = dot(n, l);
    *closest_discontinuity = std::min(*closest_discontinuity, std::fabs(ndotl));
    if (ndotl <= 0 || spot == 0) {
      continue;
    }
    double base = 0;
    if (model.specular == fxr::SpecularModel::kBlinn) {
      base = dot(n, normalized({l[0] + v[0], l[1] + v[1], l[2] + v[2]}));
    } else {
      const V3 r{2 * ndotl * n[0] - l[0], 2 * ndotl * n[1] - l[1], 2 * ndotl * n[2] - l[2]};
      base = dot(r, v);
    }
    const double spec = base > 0 ? std::pow(base, m.shininess) : 0;
    for (int c = 0; c < 3; ++c) {
      sum[c] +=
          spot * q16(light.intensity[c]) * (q16(m.diffuse[c]) * ndotl + q16(m.specular[c]) * spec);
    }
  }
  for (double& s : sum) {
    s = std::clamp(s, 0.0, 1.0) * 255;
  }
  return sum;
}

fxr::Unit3 to_unit(const V3& v) {
  const V3 u = normalized(v);
  return {static_cast<int32_t>(std::lround(u[0] * 1073741824.0)),
          static_cast<int32_t>(std::lround(u[1] * 1073741824.0)),
          static_cast<int32_t>(std::lround(u[2] * 1073741824.0))};
}

int32_t to_q16(double v) { return static_cast<int32_t>(std::lround(v * 65536.0)); }

double max_error(const fxr::LightingModel& model, const fxr::Material& m, const fxr::Vec3& p,
                 const fxr::Unit3& n, double* discontinuity) {
  fxr::ChannelQ8_8 out[3];
  fxr::light_vertex(model, m, p, n, out);
  const std::array<double, 3> want = light_double(model, m, p, n, discontinuity);
  double e = 0;
  for (int c = 0; c < 3; ++c) {
    e = std::max(e, std::fabs(out[c] / 256.0 - want[c]));
  }
  return e;
}

TEST(VertexLighting, ExactCasesOfEachTerm) {
  fxr::Light light;  // directional, towards +z, white
  fxr::LightingModel model;
  model.lights = &light;
  model.light_count = 1;
  fxr::Material m;
  const fxr::Vec3 p{0, 0, -3 * fxr::kOneQ16};
  const fxr::Unit3 n{0, 0, fxr::kOneQ30};
  fxr::ChannelQ8_8 out[3];
  // Ambient only: 0.5 * 1 -> 127.5.
  m.ambient[0] = m.ambient[1] = m.ambient[2] = fxr::kOneQ16 / 2;
  model.light_count = 0;
  fxr::light_vertex(model, m, p, n, out);
  EXPECT_EQ(out[0], 127 * 256 + 128);
  // Diffuse only, L.N = 1: k_d = 0.25 -> 63.75.
  m = fxr::Material{};
  m.diffuse[1] = fxr::kOneQ16 / 4;
  model.light_count = 1;
  fxr::light_vertex(model, m, p, n, out);
  EXPECT_EQ(out[0], 0);
  EXPECT_EQ(out[1], 63 * 256 + 192);
  // Specular with L = N = V: R.V = N.H = 1 for both models, any shininess.
  m = fxr::Material{};
  m.specular[2] = fxr::kOneQ16;
  m.shininess = 256;
  for (const auto model_kind : {fxr::SpecularModel::kPhong, fxr::SpecularModel::kBlinn}) {
    model.specular = model_kind;
    fxr::light_vertex(model, m, p, n, out);
    EXPECT_EQ(out[2], 255 * 256);
  }
  // A light behind the surface adds nothing, not even specular.
  light.to_light = fxr::Unit3{0, 0, -fxr::kOneQ30};
  fxr::light_vertex(model, m, p, n, out);
  EXPECT_EQ(out[2], 0);
}

TEST(VertexLighting, RandomVerticesAgainstDoubleWithinTheBound) {
  std::mt19937_64 rng(20261214);  // NOLINT(cert-msc32-c,cert-msc51-cpp): reproducible
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_real_distribution<double> unit01(0, 1);
  auto direction = [&] {
    V3 v;
    do {
      v = {u(rng), u(rng), u(rng)};
    } while (dot(v, v) < 0.01 || dot(v, v) > 1);
    return v;
  };
  const uint16_t shininess[] = {0, 1, 2, 5, 16, 64, 128, 256};
  const char* type_names[] = {"directional", "point", "spot"};
  double worst = 0;
  double sum = 0;
  int compared = 0;
  int skipped = 0;
  std::array<double, 3> worst_by_type{};
  std::array<double, 2> worst_by_model{};
  double worst_at_256 = 0;
  for (int i = 0; i < kSamples; ++i) {
    fxr::Light lights[3];
    const int count = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < count; ++k) {
      fxr::Light& l = lights[k];
      l.type = static_cast<fxr::LightType>(rng() % 3);
      l.to_light = to_unit(direction());
      l.position = fxr::Vec3{to_q16(4 * u(rng)), to_q16(4 * u(rng)), to_q16(4 * u(rng))};
      l.spot_direction = to_unit(direction());
      l.spot_cos_cutoff = static_cast<int32_t>(std::lround(
          std::cos((5 + 80 * unit01(rng)) * 3.14159265358979323846 / 180) * 1073741824.0));
      l.spot_falloff = static_cast<uint16_t>(rng() % 9);
      for (int c = 0; c < 3; ++c) {
        l.intensity[c] = to_q16(unit01(rng));
      }
    }
    fxr::LightingModel model;
    model.lights = lights;
    model.light_count = static_cast<uint32_t>(count);
    model.specular = (rng() & 1) != 0 ? fxr::SpecularModel::kBlinn : fxr::SpecularModel::kPhong;
    model.viewer_at_infinity = (rng() & 1) != 0;
    fxr::Material m;
    for (int c = 0; c < 3; ++c) {
      model.ambient_intensity[c] = to_q16(unit01(rng));
      m.ambient[c] = to_q16(0.3 * unit01(rng));
      m.diffuse[c] = to_q16(unit01(rng));
      m.specular[c] = to_q16(unit01(rng));
    }
    m.shininess = shininess[rng() % 8];
    const fxr::Vec3 p{to_q16(2 * u(rng)), to_q16(2 * u(rng)), to_q16(-0.5 - 5 * unit01(rng))};
    const fxr::Unit3 n = to_unit(direction());
    double discontinuity = 1;
    const double e = max_error(model, m, p, n, &discontinuity);
    if (discontinuity < 1e-6) {
      ++skipped;  // L.N or a cone edge within 1e-6 of its threshold: either side is right
      continue;
    }
    ++compared;
    sum += e;
    worst = std::max(worst, e);
    for (int k = 0; k < count; ++k) {
      auto& w = worst_by_type[static_cast<size_t>(lights[k].type)];
      w = std::max(w, e);
    }
    auto& wm = worst_by_model[model.specular == fxr::SpecularModel::kBlinn ? 1 : 0];
    wm = std::max(wm, e);
    if (m.shininess == 256) {
      worst_at_256 = std::max(worst_at_256, e);
    }
  }
  std::cout << "[golden] light_vertex vs double over " << compared << " random vertices ("
            << skipped << " at a threshold skipped): max " << worst << " LSB, mean "
            << sum / compared << " LSB; scenes with a " << type_names[0] << " light "
            << worst_by_type[0] << ", " << type_names[1] << " " << worst_by_type[1] << ", "
            << type_names[2] << " " << worst_by_type[2] << "; Phong " << worst_by_model[0]
            << ", Blinn " << worst_by_model[1] << "; shininess 256 " << worst_at_256 << "\n";
  EXPECT_GT(compared, kSamples * 9 / 10);
  EXPECT_LE(worst, kMaxErrorLsb);
  EXPECT_GT(worst, 0.0);  // the Q8.8 output alone rounds
}

}  // namespace
