// Integer sine for the demo scene: a quarter-wave table and linear interpolation.
// Freestanding: no libc, no floating point; constexpr, so it costs only the 260-byte table.
//
// Angles are binary: 65536 units a turn (only the low 16 bits matter, so a uint32_t angle
// may wrap freely). Results are Q1.15: 32768 is 1.0. The table holds
// round(sin(i * 90deg / 64) * 32768) for i = 0..64 (computed once offline); between entries
// the value is interpolated linearly, which stays within 4 LSB (1.2e-4) of the true sine.
#ifndef FXR_APP_SINE_TABLE_HPP
#define FXR_APP_SINE_TABLE_HPP

#include <stdint.h>

namespace fxr::app {

constexpr uint32_t kAngleFullTurn = 65536;
constexpr uint32_t kAngleQuarterTurn = kAngleFullTurn / 4;
constexpr int32_t kSineOne = 32768;  ///< 1.0 in Q1.15

inline constexpr int32_t kQuarterSine[65] = {
    0,     804,   1608,  2411,  3212,  4011,  4808,  5602,  6393,  7180,  7962,  8740,  9512,
    10279, 11039, 11793, 12540, 13279, 14010, 14733, 15447, 16151, 16846, 17531, 18205, 18868,
    19520, 20160, 20788, 21403, 22006, 22595, 23170, 23732, 24279, 24812, 25330, 25833, 26320,
    26791, 27246, 27684, 28106, 28511, 28899, 29269, 29622, 29957, 30274, 30572, 30853, 31114,
    31357, 31581, 31786, 31972, 32138, 32286, 32413, 32522, 32610, 32679, 32729, 32758, 32768,
};

/// sin(angle) in Q1.15, in [-32768, 32768].
constexpr int32_t sin_q15(uint32_t angle) {
  const uint32_t a = angle & (kAngleFullTurn - 1u);
  const uint32_t quadrant = a / kAngleQuarterTurn;
  uint32_t offset = a % kAngleQuarterTurn;  // 0 .. 16383 into the quadrant
  if ((quadrant & 1u) != 0) {
    offset = kAngleQuarterTurn - offset;  // the second and fourth quadrants run backwards
  }
  const uint32_t index = offset >> 8u;  // 64 table steps of 256 units each
  const int32_t frac = static_cast<int32_t>(offset & 255u);
  int32_t v = kQuarterSine[index];
  if (index < 64u) {
    // The quarter wave rises, so the difference is >= 0 and the shift rounds to nearest.
    v += ((kQuarterSine[index + 1u] - v) * frac + 128) >> 8;
  }
  return quadrant >= 2u ? -v : v;
}

/// cos(angle) in Q1.15.
constexpr int32_t cos_q15(uint32_t angle) { return sin_q15(angle + kAngleQuarterTurn); }

}  // namespace fxr::app

#endif  // FXR_APP_SINE_TABLE_HPP
