// Model, view and projection matrices of the vertex stage (contract rule 10), in Q16.16.
//
// Conventions: right-handed world and view space; the camera looks down -z in view space
// with +y up; clip space as OpenGL's: -w <= x, y, z <= w inside the view volume, window
// depth z_w = (z / w + 1) / 2 in [0, 1] (near = 0, far = 1).
#ifndef FXR_TRANSFORM_HPP
#define FXR_TRANSFORM_HPP

#include <stdint.h>

#include "fxr/trig.hpp"
#include "fxr/vec_math.hpp"

namespace fxr {

constexpr int32_t q30_to_q16(int32_t v) { return static_cast<int32_t>(shift_round(v, 14)); }

constexpr Mat4 mat4_translate(const Vec3& t) {
  Mat4 r = mat4_identity();
  r.m[0][3] = t.x;
  r.m[1][3] = t.y;
  r.m[2][3] = t.z;
  return r;
}

constexpr Mat4 mat4_scale(const Vec3& s) {
  Mat4 r{};
  r.m[0][0] = s.x;
  r.m[1][1] = s.y;
  r.m[2][2] = s.z;
  r.m[3][3] = kOneQ16;
  return r;
}

/// Rotation by `a` about the x axis (counter-clockwise looking down the axis at the origin).
constexpr Mat4 mat4_rotate_x(Angle a) {
  const int32_t c = q30_to_q16(fixed_cos(a).raw());
  const int32_t s = q30_to_q16(fixed_sin(a).raw());
  Mat4 r = mat4_identity();
  r.m[1][1] = c;
  r.m[1][2] = -s;
  r.m[2][1] = s;
  r.m[2][2] = c;
  return r;
}

constexpr Mat4 mat4_rotate_y(Angle a) {
  const int32_t c = q30_to_q16(fixed_cos(a).raw());
  const int32_t s = q30_to_q16(fixed_sin(a).raw());
  Mat4 r = mat4_identity();
  r.m[0][0] = c;
  r.m[0][2] = s;
  r.m[2][0] = -s;
  r.m[2][2] = c;
  return r;
}

constexpr Mat4 mat4_rotate_z(Angle a) {
  const int32_t c = q30_to_q16(fixed_cos(a).raw());
  const int32_t s = q30_to_q16(fixed_sin(a).raw());
  Mat4 r = mat4_identity();
  r.m[0][0] = c;
  r.m[0][1] = -s;
  r.m[1][0] = s;
  r.m[1][1] = c;
  return r;
}

/// The view matrix of a camera at `eye` looking at `center` with `up` (gluLookAt).
constexpr Mat4 mat4_look_at(const Vec3& eye, const Vec3& center, const Vec3& up) {
  const Unit3 f = normalize(vec3_sub(center, eye));
  const Vec3 f16 = to_vec3(f);
  const Cross64 sc = cross_raw(f16, up);
  const Unit3 s = normalize_raw(sc.x, sc.y, sc.z);
  const Cross64 uc = cross_raw(to_vec3(s), f16);
  const Unit3 u = normalize_raw(uc.x, uc.y, uc.z);
  Mat4 r = mat4_identity();
  const int32_t rows[3][3] = {{s.x, s.y, s.z}, {u.x, u.y, u.z}, {-f.x, -f.y, -f.z}};
  for (int i = 0; i < 3; ++i) {
    int64_t t = 0;
    for (int j = 0; j < 3; ++j) {
      r.m[i][j] = q30_to_q16(rows[i][j]);
    }
    // -R * eye, from the Q1.30 rows for precision: Q30 * Q16 -> Q46 -> Q16.
    t = -(mul_i32(rows[i][0], eye.x) + mul_i32(rows[i][1], eye.y) + mul_i32(rows[i][2], eye.z));
    r.m[i][3] = saturate_to<int32_t>(shift_round(t, 30));
  }
  return r;
}

/// Perspective projection (gluPerspective): vertical field of view `fovy`, aspect = width
/// / height given as the integers of the viewport, near and far > 0 in Q16.16.
constexpr Mat4 mat4_perspective(Angle fovy, int32_t width, int32_t height, Q16_16 near_plane,
                                Q16_16 far_plane) {
  const Angle half = fovy / 2;
  const int64_t c = fixed_cos(half).raw();
  const int64_t s = fixed_sin(half).raw();
  // f = cot(fovy / 2) in Q16.16; fovy in (0, 180) degrees keeps s > 0.
  const int64_t f = s == 0 ? INT32_MAX : mul_div_round(c, kOneQ16, s);
  const int64_t n = near_plane.raw();
  const int64_t fa = far_plane.raw();
  Mat4 r{};
  r.m[0][0] = saturate_to<int32_t>(mul_div_round(f, height, width));
  r.m[1][1] = saturate_to<int32_t>(f);
  r.m[2][2] = saturate_to<int32_t>(div_round((fa + n) * kOneQ16, n - fa));
  r.m[2][3] = saturate_to<int32_t>(div_round(2 * fa * n, n - fa));
  r.m[3][2] = -kOneQ16;
  return r;
}

/// Orthographic projection (glOrtho) of the box [left, right] x [bottom, top] x [-near, -far].
constexpr Mat4 mat4_orthographic(Q16_16 left, Q16_16 right, Q16_16 bottom, Q16_16 top,
                                 Q16_16 near_plane, Q16_16 far_plane) {
  const int64_t l = left.raw();
  const int64_t rr = right.raw();
  const int64_t b = bottom.raw();
  const int64_t t = top.raw();
  const int64_t n = near_plane.raw();
  const int64_t f = far_plane.raw();
  Mat4 m = mat4_identity();
  m.m[0][0] = saturate_to<int32_t>(div_round(2 * int64_t{kOneQ16} * kOneQ16, rr - l));
  m.m[1][1] = saturate_to<int32_t>(div_round(2 * int64_t{kOneQ16} * kOneQ16, t - b));
  m.m[2][2] = saturate_to<int32_t>(div_round(-2 * int64_t{kOneQ16} * kOneQ16, f - n));
  m.m[0][3] = saturate_to<int32_t>(div_round(-(rr + l) * kOneQ16, rr - l));
  m.m[1][3] = saturate_to<int32_t>(div_round(-(t + b) * kOneQ16, t - b));
  m.m[2][3] = saturate_to<int32_t>(div_round(-(f + n) * kOneQ16, f - n));
  return m;
}

namespace detail {

/// saturate_to<int32_t>(shift_round(acc, 16)) for |acc| < 2^62 from 32-bit words:
/// (acc + 2^15) >> 16 fits int32 exactly when the high word of acc + 2^15 is in
/// [-2^15, 2^15), one compare of a word instead of two of 64-bit values; otherwise that
/// word's sign picks the limit.
constexpr int32_t round_q16_saturated_by_words(int64_t acc) {
  const int64_t r = acc + (int64_t{1} << 15);
  const int32_t hi = static_cast<int32_t>(r >> 32);
  if (static_cast<uint32_t>(hi) + 0x8000u < 0x10000u) {
    return static_cast<int32_t>(r >> 16);
  }
  return hi < 0 ? INT32_MIN : INT32_MAX;
}

}  // namespace detail

/// A matrix row's sum rounded to Q16.16 and saturated: saturate_to<int32_t>(shift_round(acc,
/// 16)), the word form on 32-bit cores (where it is cheaper), the 64-bit compares elsewhere.
constexpr int32_t round_q16_saturated(int64_t acc) {
  if constexpr (sizeof(void*) < 8) {
    return detail::round_q16_saturated_by_words(acc);
  } else {
    return saturate_to<int32_t>(shift_round(acc, 16));
  }
}

/// Whether `m` has the zeros of a perspective projection (mat4_perspective, also off-centre
/// or with a shear of x and y by z): rows (a 0 b 0), (0 c d 0), (0 0 e f), (0 0 g 0).
constexpr bool mat4_is_perspective_shaped(const Mat4& m) {
  return m.m[0][1] == 0 && m.m[0][3] == 0 && m.m[1][0] == 0 && m.m[1][3] == 0 && m.m[2][0] == 0 &&
         m.m[2][1] == 0 && m.m[3][0] == 0 && m.m[3][1] == 0 && m.m[3][3] == 0;
}

/// mat4_transform_point for a perspective-shaped `m` (mat4_is_perspective_shaped): the
/// products with its zeros are left out, which changes no sum, so the result is the same
/// integer with 7 multiplies instead of 16.
constexpr Vec4 perspective_transform_point(const Mat4& m, const Vec3& p) {
  const int64_t x = mul_i32(m.m[0][0], p.x) + mul_i32(m.m[0][2], p.z);
  const int64_t y = mul_i32(m.m[1][1], p.y) + mul_i32(m.m[1][2], p.z);
  const int64_t z = mul_i32(m.m[2][2], p.z) + int64_t{m.m[2][3]} * kOneQ16;
  const int64_t w = mul_i32(m.m[3][2], p.z);
  return Vec4{round_q16_saturated(x), round_q16_saturated(y), round_q16_saturated(z),
              round_q16_saturated(w)};
}

/// Whether `m` is affine in its last row: (0 0 0 s). Model, view and model-view matrices
/// built from translations, rotations and scales are (mat4_mul keeps (0 0 0 1) exact).
constexpr bool mat4_is_affine(const Mat4& m) {
  return m.m[3][0] == 0 && m.m[3][1] == 0 && m.m[3][2] == 0;
}

/// mat4_transform_point for an affine `m` (mat4_is_affine): the same integers with 12
/// products instead of 16. The w row is only m33 * 2^16, which shift_round(., 16) maps
/// back to m33 exactly; the translation column's product with 1.0 is a shift.
constexpr Vec4 affine_transform_point(const Mat4& m, const Vec3& p) {
  // Each row: three products < 2^62 only at the format's extremes, the sum as in
  // mat4_transform_point (same terms, same order, so the same 64-bit value).
  const int64_t x = mul_i32(m.m[0][0], p.x) + mul_i32(m.m[0][1], p.y) + mul_i32(m.m[0][2], p.z) +
                    int64_t{m.m[0][3]} * kOneQ16;
  const int64_t y = mul_i32(m.m[1][0], p.x) + mul_i32(m.m[1][1], p.y) + mul_i32(m.m[1][2], p.z) +
                    int64_t{m.m[1][3]} * kOneQ16;
  const int64_t z = mul_i32(m.m[2][0], p.x) + mul_i32(m.m[2][1], p.y) + mul_i32(m.m[2][2], p.z) +
                    int64_t{m.m[2][3]} * kOneQ16;
  return Vec4{round_q16_saturated(x), round_q16_saturated(y), round_q16_saturated(z), m.m[3][3]};
}

/// The matrix that carries normals: the cofactor matrix of the upper 3x3 of `m` (the
/// inverse transpose times the determinant, with the determinant's sign folded in so a
/// mirroring transform keeps normals outward). Normals are normalized after it, so the
/// scale does not matter. Entries are Q32.32 products rounded to Q16.16.
constexpr Mat4 mat4_normal_matrix(const Mat4& m) {
  auto at = [&m](int r, int c) { return int64_t{m.m[r % 3][c % 3]}; };
  int64_t cof[3][3] = {};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      cof[r][c] = at(r + 1, c + 1) * at(r + 2, c + 2) - at(r + 1, c + 2) * at(r + 2, c + 1);
    }
  }
  // det = row 0 . cofactor row 0 (Q48; its sign is all we need).
  const int64_t det_sign_probe =
      shift_round(at(0, 0) * shift_round(cof[0][0], 16) + at(0, 1) * shift_round(cof[0][1], 16) +
                      at(0, 2) * shift_round(cof[0][2], 16),
                  16);
  const int64_t sign = det_sign_probe < 0 ? -1 : 1;
  Mat4 n = mat4_identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      n.m[r][c] = saturate_to<int32_t>(sign * shift_round(cof[r][c], 16));
    }
  }
  return n;
}

/// A normal (Q1.30 unit) through the normal matrix, renormalized.
constexpr Unit3 transform_normal(const Mat4& normal_matrix, const Unit3& n) {
  // Written out row by row (GCC kept the loop rolled on Cortex-M). Each product < 2^61,
  // each sum < 2^63.
  const Mat4& m = normal_matrix;
  return normalize_raw(mul_i32(m.m[0][0], n.x) + mul_i32(m.m[0][1], n.y) + mul_i32(m.m[0][2], n.z),
                       mul_i32(m.m[1][0], n.x) + mul_i32(m.m[1][1], n.y) + mul_i32(m.m[1][2], n.z),
                       mul_i32(m.m[2][0], n.x) + mul_i32(m.m[2][1], n.y) + mul_i32(m.m[2][2], n.z));
}

}  // namespace fxr

#endif  // FXR_TRANSFORM_HPP
