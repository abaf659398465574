// Vectors and 4x4 matrices for the vertex stage, in fixed point.
//
// Formats (the vertex stage's numeric ranges):
//   Vec3 / Vec4   positions in Q16.16: model, world, view and clip space within +-32768 units
//   Mat4          elements in Q16.16, column vectors (v' = M v), row-major storage
//   Unit3         directions and normals of length 1 in Q1.30
// Products are formed exactly in 64 bits and rounded once per output element (nearest,
// ties toward +infinity). Bound: a matrix row times a vector sums four products each
// < 2^62 in magnitude only if both factors are near 2^31; in the stated ranges (|element|
// < 2^20 raw, i.e. < 16, and |coordinate| < 2^31) the sum stays < 2^53.
#ifndef FXR_VEC_MATH_HPP
#define FXR_VEC_MATH_HPP

#include <stdint.h>

#include "fxr/code_size.hpp"
#include "fxr/fixed.hpp"
#include "fxr/wide_math.hpp"

namespace fxr {

struct Vec3 {
  int32_t x;  ///< Q16.16
  int32_t y;
  int32_t z;
};

struct Vec4 {
  int32_t x;  ///< Q16.16
  int32_t y;
  int32_t z;
  int32_t w;
};

/// A unit vector, Q1.30 components.
struct Unit3 {
  int32_t x;
  int32_t y;
  int32_t z;
};

struct Mat4 {
  int32_t m[4][4];  ///< Q16.16, m[row][column]
};

constexpr int32_t kOneQ16 = 1 << 16;
constexpr int32_t kOneQ30 = 1 << 30;

constexpr Mat4 mat4_identity() {
  Mat4 r{};
  for (int i = 0; i < 4; ++i) {
    r.m[i][i] = kOneQ16;
  }
  return r;
}

/// a * b, each element rounded once.
constexpr Mat4 mat4_mul(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      int64_t acc = 0;
      for (int k = 0; k < 4; ++k) {
        acc += mul_i32(a.m[i][k], b.m[k][j]);
      }
      r.m[i][j] = saturate_to<int32_t>(shift_round(acc, 16));
    }
  }
  return r;
}

/// M * (x, y, z, 1).
constexpr Vec4 mat4_transform_point(const Mat4& m, const Vec3& p) {
  int32_t out[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i) {
    const int64_t acc = mul_i32(m.m[i][0], p.x) + mul_i32(m.m[i][1], p.y) +
                        mul_i32(m.m[i][2], p.z) + int64_t{m.m[i][3]} * kOneQ16;
    out[i] = saturate_to<int32_t>(shift_round(acc, 16));
  }
  return Vec4{out[0], out[1], out[2], out[3]};
}

/// The upper 3x3 of M times a direction (Q16.16 in, Q16.16 out).
constexpr Vec3 mat4_transform_dir(const Mat4& m, const Vec3& d) {
  int32_t out[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    const int64_t acc = mul_i32(m.m[i][0], d.x) + mul_i32(m.m[i][1], d.y) + mul_i32(m.m[i][2], d.z);
    out[i] = saturate_to<int32_t>(shift_round(acc, 16));
  }
  return Vec3{out[0], out[1], out[2]};
}

/// Dot product of two unit vectors, Q1.30 (|result| <= 1 up to rounding).
constexpr int32_t dot_unit(const Unit3& a, const Unit3& b) {
  const int64_t acc = mul_i32(a.x, b.x) + mul_i32(a.y, b.y) + mul_i32(a.z, b.z);
  return saturate_to<int32_t>(shift_round(acc, 30));
}

namespace detail {

/// round(s 2^30 / inv.d), ties away from zero, for |s| <= inv.d <= 2^32 - 1 and inv.d >= 2^29
/// (normalize_raw's components over their length): the dividend |s| 2^30 is below d 2^32, so
/// the quotient (<= 2^30) fits one 32-bit reciprocal step of the prepared divisor, inlined,
/// instead of div_round_pos_invariant's general 64-bit quotient. The remainder of the
/// normalized division is r 2^shift, so the rounding test r >= d - r reads the same on it.
[[gnu::always_inline]] constexpr int32_t div_q30_by_length(int32_t s, const InvariantDivisor& inv) {
  const uint32_t mag = s < 0 ? 0u - static_cast<uint32_t>(s) : static_cast<uint32_t>(s);
  // d >= 2^29 gives shift <= 2: |s| 2^(30 + shift) <= 2^62, and its high word < dn. Its
  // words as 32-bit shifts by at most 2 and 32 (a 64-bit shift by a variable amount costs
  // more): mag >> (2 - shift), and mag << (30 + shift) modulo 2^32 in two steps (the second
  // by 1..3, so no shift by 32).
  const uint32_t n_high = mag >> (2 - inv.shift);
  const uint32_t n_low = (mag << 29) << (1 + inv.shift);
  uint32_t r = 0;
  uint32_t q = divide_by_invariant_narrow(n_high, n_low, inv, &r);
  q += r >= inv.dn - r ? 1u : 0u;  // q <= 2^30
  return s < 0 ? -static_cast<int32_t>(q) : static_cast<int32_t>(q);
}

/// static_cast<int32_t>(shift_round(v, k)) for 1 <= k <= 31 and |v| < 2^(30 + k) (the
/// result then fits int32, and |v| < 2^62), from 32-bit words where a 64-bit shift by a
/// variable amount is several instructions: v + 2^(k-1) is one add with carry, and the
/// result is bits k .. k + 31 of the sum, the low word's top 32 - k and the high word's
/// low k.
constexpr int32_t shift_round_to_word(int64_t v, int k) {
  const uint64_t sum = static_cast<uint64_t>(v) + (uint32_t{1} << (k - 1));
  const auto low = static_cast<uint32_t>(sum);
  const auto high = static_cast<uint32_t>(sum >> 32);
  return static_cast<int32_t>((low >> k) | (high << (32 - k)));
}

/// normalize_raw with the quotients as 64-bit divides (kInParts false) or as reciprocal
/// steps of the prepared length (true, where detail::kDivideInParts): the same integers.
template <bool kInParts>
constexpr Unit3 normalize_raw_by(int64_t x, int64_t y, int64_t z) {
  const uint64_t mx = abs_u64(x) | abs_u64(y) | abs_u64(z);
  if (mx == 0) {
    return Unit3{0, 0, 0};
  }
  const int shift = 30 - bit_width_u64(mx);  // after it, every |component| <= 2^30
  // The scaled components fit int32 (rounding down a shift can reach 2^30, not beyond), so
  // the squares are 32x32->64 products (one SMULL each on 32-bit cores).
  auto scale = [shift](int64_t v) {
    if constexpr (kFastPaths && sizeof(void*) < 8) {
      if (shift < 0 && shift >= -31) {
        return shift_round_to_word(v, -shift);  // |v| < 2^(30 - shift)
      }
    }
    return static_cast<int32_t>(shift >= 0 ? v * (int64_t{1} << shift) : shift_round(v, -shift));
  };
  const int32_t sx = scale(x);
  const int32_t sy = scale(y);
  const int32_t sz = scale(z);
  // Each square <= 2^60, the sum < 2^62.
  const uint64_t len2 = static_cast<uint64_t>(mul_i32(sx, sx)) +
                        static_cast<uint64_t>(mul_i32(sy, sy)) +
                        static_cast<uint64_t>(mul_i32(sz, sz));
  const int64_t len = static_cast<int64_t>(isqrt_round(len2));
  if (len == 0) {
    return Unit3{0, 0, 0};
  }
  // |s| <= 2^30, so s * 2^30 <= 2^60: mul_div_round's value with one divide each. In
  // parts, len (2^29 <= len < 2^31, and len >= |s|) is prepared once for all three, each
  // quotient one 32-bit reciprocal step.
  if constexpr (kInParts) {
    const InvariantDivisor inv = prepare_divisor(static_cast<uint32_t>(len));
    return Unit3{div_q30_by_length(sx, inv), div_q30_by_length(sy, inv),
                 div_q30_by_length(sz, inv)};
  } else {
    return Unit3{static_cast<int32_t>(div_round_pos(int64_t{sx} * kOneQ30, len)),
                 static_cast<int32_t>(div_round_pos(int64_t{sy} * kOneQ30, len)),
                 static_cast<int32_t>(div_round_pos(int64_t{sz} * kOneQ30, len))};
  }
}

}  // namespace detail

/// v / |v| as Q1.30 from any raw vector (components in any common fixed format).
/// The vector is first scaled up by a power of two so the largest component has 30
/// significant bits; then |v| = isqrt(sum of squares) (< 2^31.8) has relative error
/// < 2^-30. A zero vector gives (0, 0, 0).
constexpr Unit3 normalize_raw(int64_t x, int64_t y, int64_t z) {
  constexpr bool kInParts = detail::kDivideInParts || detail::kStepsOnArmV6M;
  return detail::normalize_raw_by<kInParts>(x, y, z);
}

constexpr Unit3 normalize(const Vec3& v) { return normalize_raw(v.x, v.y, v.z); }

/// Q16.16 vector from a Q1.30 unit vector (rounded).
constexpr Vec3 to_vec3(const Unit3& u) {
  return Vec3{static_cast<int32_t>(shift_round(u.x, 14)),
              static_cast<int32_t>(shift_round(u.y, 14)),
              static_cast<int32_t>(shift_round(u.z, 14))};
}

constexpr Vec3 vec3_sub(const Vec3& a, const Vec3& b) {
  return Vec3{a.x - b.x, a.y - b.y, a.z - b.z};
}

/// Cross product of Q16.16 vectors as raw 64-bit components (Q32.32).
struct Cross64 {
  int64_t x;
  int64_t y;
  int64_t z;
};
constexpr Cross64 cross_raw(const Vec3& a, const Vec3& b) {
  return Cross64{mul_i32(a.y, b.z) - mul_i32(a.z, b.y), mul_i32(a.z, b.x) - mul_i32(a.x, b.z),
                 mul_i32(a.x, b.y) - mul_i32(a.y, b.x)};
}

}  // namespace fxr

#endif  // FXR_VEC_MATH_HPP
