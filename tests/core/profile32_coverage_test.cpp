// The 32-bit profile's coverage (docs/contract.md rules 3 and 12), exhaustively: every edge
// whose two endpoints lie on the S = 4 grid inside a 4x4-pixel window (64 x 64 points, so
// 4096 x 4095 directed edges), tested at every pixel centre of the window against the
// top-left rule evaluated exactly here, in int64 and from its definition. Each edge goes
// through the profile's own code: its 32-bit edge function (make_profile_edge<4>) and the
// 32-bit column bound the scan steps on a 32-bit core (ColumnBound<int32_t>::begin, whose
// narrow form takes no range test) or the rows a horizontal edge leaves
// (narrow_rows_to_edge), and the stepped Q.32 bound of 32-bit cores with a divide
// (NarrowFixedBound) on the window's rows and on every row of the largest frame. Then the int32
// bounds of triangle_setup.hpp at their extremes: edges between the guard band's corners, evaluated
// at the frame's corners.
#include <gtest/gtest.h>
#include <stdint.h>

#include <string>

#include "fxr/profile.hpp"
#include "fxr/scan/column_bounds.hpp"
#include "fxr/triangle_setup.hpp"

namespace {

constexpr int S = fxr::kProfile32;
constexpr int kWindowPx = 4;
constexpr int kGrid = kWindowPx << S;  // 64 grid positions a side

/// The top-left rule from its definition, for the directed edge p -> q with the interior on
/// the side where the cross product (q - p) x (c - p) is positive: a centre on the line is
/// inside only for a top edge (horizontal, interior below: dx > 0 with y down) or a left
/// edge (interior to the right, i.e. the product grows with x: dy < 0).
bool exact_inside(int64_t px, int64_t py, int64_t qx, int64_t qy, int64_t cx, int64_t cy) {
  const int64_t dx = qx - px;
  const int64_t dy = qy - py;
  const int64_t cross = dx * (cy - py) - dy * (cx - px);
  const bool top_left = dy < 0 || (dy == 0 && dx > 0);
  return cross > 0 || (cross == 0 && top_left);
}

int64_t centre(int i) { return (int64_t{i} << S) + (1 << (S - 1)); }

struct Mismatches {
  uint64_t edge_value = 0;  // E - bias >= 0 disagrees with the exact rule
  uint64_t row_bound = 0;   // the scan's column bound or row range disagrees
  uint64_t centres = 0;     // centres tested
  uint64_t rows = 0;        // (edge, row) pairs tested through the bounds
};

/// Every centre of the window against edge p -> q, through the edge function and the
/// scan's per-row solve.
void check_edge(int px, int py, int qx, int qy, Mismatches* m) {
  const fxr::EdgeFunction e = fxr::detail::make_profile_edge<S>(px, py, qx, qy);
  bool inside[kWindowPx][kWindowPx];
  for (int j = 0; j < kWindowPx; ++j) {
    for (int i = 0; i < kWindowPx; ++i) {
      inside[j][i] = exact_inside(px, py, qx, qy, centre(i), centre(j));
      const int64_t value = e.a * centre(i) + e.b * centre(j) + e.c - e.bias;
      m->edge_value += (value >= 0) != inside[j][i] ? 1u : 0u;
      ++m->centres;
    }
  }
  if (e.a == 0) {
    // A horizontal edge: the rows it leaves, over the window's rows.
    int32_t first = 0;
    int32_t last = kWindowPx - 1;
    const int64_t e0 = e.b * centre(0) + e.c - e.bias;
    const bool any = fxr::scan::narrow_rows_to_edge(e0, e.b * (1 << S), &first, &last);
    for (int j = 0; j < kWindowPx; ++j) {
      const bool scan_inside = any && j >= first && j <= last;
      m->row_bound += scan_inside != inside[j][0] ? 1u : 0u;
      ++m->rows;
    }
    return;
  }
  // The stepped Q.32 bound of 32-bit cores with a divide, begun on row 0 and stepped down.
  fxr::scan::NarrowFixedBound fixed;
  fixed.begin<S>(e, centre(0), 0);
  for (int j = 0; j < kWindowPx; ++j) {
    fxr::scan::ColumnBound<int32_t> bound;
    bound.begin<S>(e, centre(j), 0);
    for (int i = 0; i < kWindowPx; ++i) {
      // A left edge (a > 0) admits columns >= -q, a right edge (a < 0) columns <= q.
      const bool scan_inside = e.a > 0 ? i >= -bound.value() : i <= bound.value();
      const bool fixed_inside = e.a > 0 ? i >= -fixed.value() : i <= fixed.value();
      m->row_bound += scan_inside != inside[j][i] ? 1u : 0u;
      m->row_bound += fixed_inside != inside[j][i] ? 1u : 0u;
    }
    fixed.next_row();
    ++m->rows;
  }
}

/// floor(n / d) for d > 0, by the definition.
int64_t floor_quotient(int64_t n, int64_t d) {
  const int64_t q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}

TEST(Profile32Coverage, EveryEdgeOfTheGridInAFourPixelWindow) {
  Mismatches m;
  uint64_t edges = 0;
  for (int p = 0; p < kGrid * kGrid; ++p) {
    for (int q = 0; q < kGrid * kGrid; ++q) {
      if (p != q) {
        check_edge(p % kGrid, p / kGrid, q % kGrid, q / kGrid, &m);
        ++edges;
      }
    }
  }
  EXPECT_EQ(edges, uint64_t{4096} * 4095u);
  EXPECT_EQ(m.centres, edges * 16u);
  EXPECT_EQ(m.edge_value, 0u) << "edge-function mismatches in " << m.centres << " centres";
  EXPECT_EQ(m.row_bound, 0u) << "column-bound mismatches in " << m.rows << " edge rows";
}

/// The largest magnitudes the bounds allow: vertices at the guard band's corners, centres
/// at the frame's corners (the largest frame, 1016 px). The 32-bit profile's edge values
/// there must equal the exact int64 ones (and, under UBSan, not overflow on the way).
TEST(Profile32Coverage, EdgeValuesAtTheGuardBandExtremesAreExactInInt32) {
  constexpr int32_t lo = -(fxr::Profile<S>::kGuardBandPx << S);
  constexpr int32_t hi = (fxr::Profile<S>::kGuardBandPx << S) - 1;
  constexpr int32_t side = fxr::Profile<S>::kMaxFrameSide;
  static_assert(side * (1 << S) < (1 << 14), "frame centres below 2^14 subpixels");
  const int32_t coords[] = {lo, lo + 1, -1, 0, 1, hi - 1, hi};
  const int frame_px[] = {0, 1, side / 2, side - 2, side - 1};
  uint64_t checked = 0;
  uint64_t wrong = 0;
  int64_t largest = 0;
  for (int32_t px : coords) {
    for (int32_t py : coords) {
      for (int32_t qx : coords) {
        for (int32_t qy : coords) {
          if (px == qx && py == qy) {
            continue;
          }
          const fxr::EdgeFunction e = fxr::detail::make_profile_edge<S>(px, py, qx, qy);
          for (int i : frame_px) {
            for (int j : frame_px) {
              const int64_t exact =
                  int64_t{qx - px} * (centre(j) - py) - int64_t{qy - py} * (centre(i) - px);
              // The narrow evaluation, as the 32-bit scan does it.
              const int32_t narrow = static_cast<int32_t>(e.a) * static_cast<int32_t>(centre(i)) +
                                     static_cast<int32_t>(e.b) * static_cast<int32_t>(centre(j)) +
                                     static_cast<int32_t>(e.c);
              wrong += narrow != exact ? 1u : 0u;
              largest = exact > largest ? exact : -exact > largest ? -exact : largest;
              ++checked;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(wrong, 0u) << "of " << checked << " edge values";
  // |E| is twice the area of the triangle (p, q, centre), all three in the guard band's
  // square of side 2^15: at most 2^30, and these corners come within 1 % of it.
  EXPECT_LE(largest, int64_t{1} << 30);
  EXPECT_GT(largest, (int64_t{1} << 30) / 100 * 99) << "the extremes should come near the bound";
}

/// ceil_fraction_2_32 (NarrowFixedBound's fractions) against the 64-bit ceiling division for
/// every divisor of the scan's domain 1 <= d < 2^19 at both ends of r (0 and d - 1), and at
/// random remainders: its two-digit form below 2^16 and its three-digit form above.
TEST(Profile32Coverage, CeilFractionIsTheCeilingDivision) {
  uint64_t state = 0x2545F4914F6CDD1Du;
  uint64_t checked = 0;
  auto check = [&checked](uint32_t r, uint32_t d) {
    const uint64_t want = ((uint64_t{r} << 32) + d - 1) / d;
    ASSERT_EQ(fxr::scan::ceil_fraction_2_32(r, d), want) << "r " << r << " d " << d;
    ++checked;
  };
  for (uint32_t d = 1; d < (uint32_t{1} << 19); ++d) {
    check(0, d);
    check(d - 1, d);
    state = state * 6364136223846793005u + 1442695040888963407u;
    check(static_cast<uint32_t>((state >> 33) % d), d);
  }
  EXPECT_EQ(checked, uint64_t{3} * ((uint64_t{1} << 19) - 1));
}

/// NarrowFixedBound on every row of the largest frame and the step past it, for edges between
/// any two points of the guard band (its corners often): the bound equals floor((E - bias) /
/// d) on each row, as column_bounds.hpp proves (k + 1 <= 1017 < 2^32 / d, |q| <= 2^26 + 1).
TEST(Profile32Coverage, NarrowFixedBoundIsTheFloorDivisionOnEveryRowOfTheLargestFrame) {
  constexpr int32_t lo = -(fxr::Profile<S>::kGuardBandPx << S);
  constexpr int32_t hi = (fxr::Profile<S>::kGuardBandPx << S) - 1;
  constexpr int kRows = fxr::Profile<S>::kMaxFrameSide + 1;
  uint64_t state = 0x9E3779B97F4A7C15u;
  auto coordinate = [&]() {
    state = state * 6364136223846793005u + 1442695040888963407u;
    const auto u = static_cast<uint32_t>(state >> 33);
    switch (u % 8) {
      case 0:
        return lo;
      case 1:
        return hi;
      case 2:
        return static_cast<int32_t>(u % 64) - 32;  // a short edge
      default:
        return lo + static_cast<int32_t>(u % static_cast<uint32_t>(hi - lo + 1));
    }
  };
  uint64_t checked = 0;
  uint64_t wrong = 0;
  std::string first;
  for (int trial = 0; trial < 20000; ++trial) {
    const int32_t px = coordinate();
    const int32_t py = coordinate();
    const int32_t qx = coordinate();
    const int32_t qy = coordinate();
    const fxr::EdgeFunction e = fxr::detail::make_profile_edge<S>(px, py, qx, qy);
    if (e.a == 0) {
      continue;  // a horizontal edge is no column bound
    }
    fxr::scan::NarrowFixedBound bound;
    bound.begin<S>(e, centre(0), 0);
    const int64_t d = (e.a > 0 ? e.a : -e.a) << S;
    for (int j = 0; j < kRows; ++j) {
      // E - bias at column 0's centre of row j.
      const int64_t value = e.a * centre(0) + e.b * centre(j) + e.c - e.bias;
      const int64_t expected = floor_quotient(value, d);
      if (bound.value() != expected && wrong++ == 0) {
        first = "edge (" + std::to_string(px) + ", " + std::to_string(py) + ") -> (" +
                std::to_string(qx) + ", " + std::to_string(qy) + ") row " + std::to_string(j) +
                ": " + std::to_string(bound.value()) + " instead of " + std::to_string(expected);
      }
      ++checked;
      bound.next_row();
    }
  }
  EXPECT_EQ(wrong, 0u) << wrong << " of " << checked << " bounds wrong, first: " << first;
  EXPECT_GT(checked, uint64_t{15000} * kRows);
}

TEST(Profile32Coverage, ProfileLimits) {
  EXPECT_TRUE(fxr::Profile<4>::kNarrow);
  EXPECT_FALSE(fxr::Profile<5>::kNarrow);
  EXPECT_EQ(fxr::Profile<4>::kGuardBandPx, 1024);
  EXPECT_EQ(fxr::Profile<4>::kMaxFrameSide, 1016);
  EXPECT_EQ(fxr::Profile<8>::kGuardBandPx, 2048);
  EXPECT_EQ(fxr::Profile<8>::kClipEdgePx, 2040);
  EXPECT_EQ(fxr::profile_bits<4>(), 32);
  EXPECT_EQ(fxr::profile_bits<8>(), 64);
}

}  // namespace
