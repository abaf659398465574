// Band bins (fxr/band_bins.hpp): the exact bins of a small hand-made mesh, a triangle over
// every band, clipped, rejected and out-of-range triangles, the fallback when the caller's
// RAM is short, agreement with misses_rows (the band loop's own skip) for random triangles,
// and a random mesh with clipping drawn band by band from its bins: the same bytes and
// counts as draw_shaded_mesh's walk of the whole mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

constexpr int kS = fxr::kDefaultSubpixelBits;
constexpr int32_t kOne = 1 << kS;    // a pixel in subpixels
constexpr int32_t kHalf = kOne / 2;  // a pixel centre's offset

/// A vertex stage output with only what the binning reads: outcode and snapped y.
fxr::ShadedVertex at_y(int32_t y, uint16_t outcode = 0) {
  fxr::ShadedVertex v{};
  v.outcode = outcode;
  v.screen.y = y;
  return v;
}

/// Row r's pixel centre.
constexpr int32_t centre(int32_t r) { return r * kOne + kHalf; }

/// Storage for the bins; `range_capacity` > 0 lends the ranges scratch too.
struct Bins {
  std::vector<uint16_t> entries;
  std::vector<uint32_t> offsets;
  std::vector<uint16_t> ranges;
  fxr::BandBinStorage storage;
  Bins(uint32_t entry_capacity, uint32_t offset_capacity, uint32_t range_capacity = 0)
      : entries(entry_capacity + 1, 0xEEEE),
        offsets(offset_capacity + 1, 0xEEEEEEEE),
        ranges(range_capacity < 1024 ? 1024 : range_capacity + 1, 0xEEEE) {
    storage.entries = entries.data();
    storage.entry_capacity = entry_capacity;
    storage.offsets = offsets.data();
    storage.offset_capacity = offset_capacity;
    if (range_capacity > 0) {
      storage.ranges = ranges.data();
      storage.range_capacity = range_capacity;
    }
  }
};

/// Band b's triangles.
std::vector<uint16_t> band(const fxr::MeshBands& m, int32_t b) {
  return std::vector<uint16_t>(m.entries + m.offsets[b], m.entries + m.offsets[b + 1]);
}

using V = std::vector<uint16_t>;

// A 64-row frame in bands of 16 rows, and a mesh of 8 triangles over 12 vertices.
class SmallMesh : public ::testing::Test {
 protected:
  std::vector<fxr::ShadedVertex> shaded = {
      at_y(centre(2)),                             // 0
      at_y(centre(10)),                            // 1
      at_y(centre(15)),                            // 2: band 0's last row
      at_y(centre(16)),                            // 3: band 1's first row
      at_y(centre(40)),                            // 4
      at_y(centre(63)),                            // 5: the last row
      at_y(-50 * kOne),                            // 6: above the frame
      at_y(100 * kOne),                            // 7: below it
      at_y(centre(15) + 1),                        // 8: just below row 15's centre
      at_y(centre(16) - 1),                        // 9: just above row 16's centre
      at_y(0, fxr::kClipNear),                     // 10: to be clipped
      at_y(0, fxr::kClipFar | fxr::kOutsideLeft),  // 11: clipped, outside left
  };
  std::vector<uint16_t> indices = {
      0, 1, 2,     // t0: rows 2..15: band 0
      1, 2, 3,     // t1: rows 10..16: bands 0, 1
      0, 4, 5,     // t2: rows 2..63: every band
      6, 7, 4,     // t3: beyond the frame above and below: every band
      8, 9, 8,     // t4: between the centres of rows 15 and 16: no band's centre
      4, 10, 5,    // t5: clipped: every band
      10, 11, 10,  // t6: beyond the near or the far plane: no plane common to all three,
                   //     so not rejected but clipped: every band
      0, 1, 12,    // t7: index out of range: no band
  };
  fxr::MeshView mesh() const {
    fxr::MeshView m;
    m.vertex_count = static_cast<uint32_t>(shaded.size());
    m.indices = indices.data();
    m.triangle_count = static_cast<uint32_t>(indices.size() / 3);
    return m;
  }
};

TEST_F(SmallMesh, ExactBins) {
  // Without the ranges scratch, with it, and with it one triangle short (not used).
  for (const uint32_t ranges : {0u, 8u, 7u}) {
    Bins bins(64, 8, ranges);
    const fxr::MeshBands m =
        fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 64, 16, &bins.storage);
    ASSERT_TRUE(m.binned());
    EXPECT_EQ(band(m, 0), (V{0, 1, 2, 3, 5, 6})) << ranges;
    EXPECT_EQ(band(m, 1), (V{1, 2, 3, 5, 6})) << ranges;
    EXPECT_EQ(band(m, 2), (V{2, 3, 5, 6})) << ranges;
    EXPECT_EQ(band(m, 3), (V{2, 3, 5, 6})) << ranges;
    EXPECT_EQ(bins.ranges[0], ranges == 8 ? 0x0000 : 0xEEEE);  // t0: band 0 to band 0
    EXPECT_EQ(bins.ranges[4], ranges == 8 ? 0x00FF : 0xEEEE);  // t4: no band
    EXPECT_EQ(bins.ranges[8], 0xEEEE);                         // nothing past the scratch
  }
  Bins bins(64, 8);
  const fxr::MeshBands m =
      fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 64, 16, &bins.storage);
  ASSERT_TRUE(m.binned());
  EXPECT_EQ(m.band_count(), 4);
  EXPECT_EQ(band(m, 0), (V{0, 1, 2, 3, 5, 6}));
  EXPECT_EQ(band(m, 1), (V{1, 2, 3, 5, 6}));
  EXPECT_EQ(band(m, 2), (V{2, 3, 5, 6}));
  EXPECT_EQ(band(m, 3), (V{2, 3, 5, 6}));
  EXPECT_EQ(m.entry_count(), 19u);
  EXPECT_EQ(m.offsets[0], 0u);
  // The storage moved past what the mesh took.
  EXPECT_EQ(bins.storage.entries, bins.entries.data() + 19);
  EXPECT_EQ(bins.storage.entry_capacity, 64u - 19u);
  EXPECT_EQ(bins.storage.offsets, bins.offsets.data() + 5);
  EXPECT_EQ(bins.storage.offset_capacity, 3u);
  EXPECT_EQ(bins.entries[19], 0xEEEE);  // nothing written past the bins
}

TEST_F(SmallMesh, TriangleBetweenTwoCentresOfOneBand) {
  // t4 lies between the centres of rows 15 and 16: in 32-row bands both rows are in band 0,
  // whose first centre is above it and last below, so misses_rows keeps it there.
  Bins bins(64, 8);
  const fxr::MeshBands m =
      fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 64, 32, &bins.storage);
  ASSERT_TRUE(m.binned());
  EXPECT_EQ(band(m, 0), (V{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(band(m, 1), (V{2, 3, 5, 6}));
}

TEST_F(SmallMesh, PartialLastBand) {
  // 61 rows in bands of 16: the last band holds rows 48..60; t2's bottom vertex lies on
  // row 63, below the frame, and still reaches that band.
  Bins bins(64, 8);
  const fxr::MeshBands m =
      fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 61, 16, &bins.storage);
  ASSERT_TRUE(m.binned());
  EXPECT_EQ(band(m, 3), (V{2, 3, 5, 6}));
  // A triangle wholly below the frame's last row (rows 62..63) is in no band.
  shaded[0] = at_y(centre(62));
  shaded[1] = at_y(centre(63));
  indices = {0, 1, 1};
  Bins more(64, 8);
  const fxr::MeshBands below =
      fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 61, 16, &more.storage);
  ASSERT_TRUE(below.binned());
  EXPECT_EQ(below.entry_count(), 0u);
}

TEST_F(SmallMesh, ExactFitAndOverflow) {
  {
    Bins exact(19, 5);
    EXPECT_TRUE(
        fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 64, 16, &exact.storage).binned());
    EXPECT_EQ(exact.storage.entry_capacity, 0u);
    EXPECT_EQ(exact.storage.offset_capacity, 0u);
  }
  {
    Bins short_entries(18, 5);
    const fxr::MeshBands m =
        fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 64, 16, &short_entries.storage);
    EXPECT_FALSE(m.binned());
    EXPECT_EQ(m.entry_count(), 0u);
    EXPECT_EQ(short_entries.storage.entries, short_entries.entries.data());  // nothing taken
    EXPECT_EQ(short_entries.storage.entry_capacity, 18u);
    EXPECT_EQ(short_entries.storage.offset_capacity, 5u);
    EXPECT_EQ(short_entries.entries[0], 0xEEEE);  // nor written
  }
  {
    Bins short_offsets(64, 4);
    EXPECT_FALSE(fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 64, 16, &short_offsets.storage)
                     .binned());
    EXPECT_EQ(short_offsets.offsets[0], 0xEEEEEEEEu);
  }
  {
    fxr::BandBinStorage none;
    EXPECT_FALSE(fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 64, 16, &none).binned());
  }
}

TEST_F(SmallMesh, OneBandPerRow) {
  // Bands of one row: t0 (rows 2..15) in bands 2..15.
  Bins bins(512, 65, 8);
  const fxr::MeshBands m = fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 64, 1, &bins.storage);
  ASSERT_TRUE(m.binned());
  for (int32_t b = 0; b < 64; ++b) {
    const V got = band(m, b);
    const bool has_t0 = !got.empty() && got[0] == 0;
    EXPECT_EQ(has_t0, b >= 2 && b <= 15) << "band " << b;
  }
  EXPECT_EQ(band(m, 63), (V{2, 3, 5, 6}));
}

TEST_F(SmallMesh, MoreBandsThanTheRangesHold) {
  // 300 bands of one row: a range's bytes cannot hold them, so the scratch is not used.
  shaded[5] = at_y(centre(299));
  Bins with(2000, 301, 8);
  Bins without(2000, 301);
  const fxr::MeshBands a =
      fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 300, 1, &with.storage);
  const fxr::MeshBands b =
      fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 300, 1, &without.storage);
  ASSERT_TRUE(a.binned());
  ASSERT_TRUE(b.binned());
  EXPECT_EQ(with.ranges[0], 0xEEEE);
  for (int32_t k = 0; k < 300; ++k) {
    EXPECT_EQ(band(a, k), band(b, k)) << k;
  }
  EXPECT_EQ(band(a, 99), (V{2, 3, 5, 6}));  // t3 ends on row 99
  EXPECT_EQ(band(a, 299), (V{2, 5, 6}));
}

/// The bins agree with misses_rows, the test draw_shaded_mesh's band loop makes, for
/// random unclipped triangles, frame heights and band heights (partial last bands).
TEST(BandBins, AgreeWithMissesRows) {
  Rng rng(77);
  for (int round = 0; round < 200; ++round) {
    const int32_t height = static_cast<int32_t>(rng.uniform(1, 300));
    const int32_t rows = static_cast<int32_t>(rng.uniform(1, height + 3));
    std::vector<fxr::ShadedVertex> shaded;
    std::vector<uint16_t> indices;
    for (int t = 0; t < 60; ++t) {
      for (int k = 0; k < 3; ++k) {
        // Mostly near the frame, some on centres, a few far outside.
        int32_t y =
            static_cast<int32_t>(rng.uniform(int64_t{-3} * kOne, int64_t{height + 3} * kOne));
        if (rng.percent(20)) {
          y = centre(static_cast<int32_t>(rng.uniform(-1, height))) +
              static_cast<int32_t>(rng.uniform(-1, 1));
        } else if (rng.percent(5)) {
          y = static_cast<int32_t>(rng.uniform(int64_t{-2000} * kOne, int64_t{2000} * kOne));
        } else if (rng.percent(30)) {  // a flat band of a triangle
          y = shaded.empty() ? y
                             : shaded.back().screen.y + static_cast<int32_t>(rng.uniform(-9, 9));
        }
        shaded.push_back(at_y(y));
        indices.push_back(static_cast<uint16_t>(shaded.size() - 1));
      }
    }
    fxr::MeshView mesh;
    mesh.vertex_count = static_cast<uint32_t>(shaded.size());
    mesh.indices = indices.data();
    mesh.triangle_count = 60;
    Bins bins(60 * 301, 302, round % 2 == 0 ? 60 : 0);
    const fxr::MeshBands m =
        fxr::bin_mesh_triangles<kS>(mesh, shaded.data(), height, rows, &bins.storage);
    ASSERT_TRUE(m.binned());
    for (int32_t b = 0; b < m.band_count(); ++b) {
      const int32_t y0 = b * rows;
      const int32_t end = std::min(y0 + rows, height);
      V expected;
      for (uint16_t t = 0; t < 60; ++t) {
        if (!fxr::pipeline::misses_rows(
                shaded[size_t{3} * t].screen.y, shaded[size_t{3} * t + 1].screen.y,
                shaded[size_t{3} * t + 2].screen.y, centre(y0), centre(end - 1))) {
          expected.push_back(t);
        }
      }
      ASSERT_EQ(band(m, b), expected) << "height " << height << " rows " << rows << " band " << b;
    }
  }
}

/// Two meshes share one storage: the second takes what the first left.
TEST_F(SmallMesh, TwoMeshesShareTheStorage) {
  Bins bins(64, 16);
  const fxr::MeshBands first =
      fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 64, 16, &bins.storage);
  const fxr::MeshBands second =
      fxr::bin_mesh_triangles<kS>(mesh(), shaded.data(), 64, 16, &bins.storage);
  ASSERT_TRUE(first.binned());
  ASSERT_TRUE(second.binned());
  EXPECT_EQ(second.entries, first.entries + 19);
  EXPECT_EQ(second.offsets, first.offsets + 5);
  for (int32_t b = 0; b < 4; ++b) {
    EXPECT_EQ(band(first, b), band(second, b));
  }
}

// ---------------------------------------------------------------------------------------------
// Drawing from the bins.

constexpr int32_t kWidth = 53;
constexpr int32_t kHeight = 71;

/// A random mesh in clip space (identity matrices, w = 1): x, y over the frame and a little
/// beyond (trivial rejects), z partly beyond the near and far planes (clipping).
struct RandomMesh {
  std::vector<fxr::Vec3> positions;
  std::vector<fxr::Unit3> normals;
  std::vector<uint16_t> indices;
  fxr::MeshView view() const {
    fxr::MeshView m;
    m.positions = positions.data();
    m.normals = normals.data();
    m.vertex_count = static_cast<uint32_t>(positions.size());
    m.indices = indices.data();
    m.triangle_count = static_cast<uint32_t>(indices.size() / 3);
    return m;
  }
};

RandomMesh random_mesh(uint64_t seed) {
  Rng rng(seed);
  RandomMesh m;
  for (int i = 0; i < 120; ++i) {
    const int32_t x = static_cast<int32_t>(rng.uniform(-110000, 110000));  // Q16.16: +-1.68
    const int32_t y = static_cast<int32_t>(rng.uniform(-110000, 110000));
    const int32_t z = static_cast<int32_t>(rng.uniform(-72000, 72000));
    m.positions.push_back(fxr::Vec3{x, y, z});
    m.normals.push_back(fxr::Unit3{0, 0, 1 << 30});
  }
  for (int t = 0; t < 200; ++t) {
    // Near neighbours mostly, so the triangles are of every size.
    const int32_t a = static_cast<int32_t>(rng.uniform(0, 119));
    const int32_t spread = rng.percent(70) ? 6 : 119;
    for (int32_t i : {a, static_cast<int32_t>(rng.uniform(0, spread)),
                      static_cast<int32_t>(rng.uniform(0, spread))}) {
      m.indices.push_back(static_cast<uint16_t>((a + i) % 120));
    }
  }
  m.indices.push_back(0);  // and one index out of range
  m.indices.push_back(1);
  m.indices.push_back(500);
  return m;
}

struct Drawn {
  std::vector<uint8_t> colour;
  std::vector<uint16_t> depth;
  fxr::RasterStats stats;
};

/// The frame band by band: from the bins when `bins` (capacity `entries`), else the walk.
Drawn draw(const RandomMesh& rm, const fxr::MeshDraw& d, int32_t rows, bool use_bins,
           uint32_t entries = 100000, bool* binned = nullptr) {
  const fxr::MeshView mesh = rm.view();
  const fxr::Viewport vp = fxr::make_viewport(kWidth, kHeight);
  std::vector<fxr::ShadedVertex> shaded(mesh.vertex_count);
  fxr::place_vertices<kS>(mesh, d, vp, shaded.data());
  Bins bins(entries, 200, mesh.triangle_count);
  fxr::MeshBands m;
  if (use_bins) {
    m = fxr::bin_mesh_triangles<kS>(mesh, shaded.data(), kHeight, rows, &bins.storage);
  }
  if (binned != nullptr) {
    *binned = m.binned();
  }
  Drawn out;
  for (int32_t y0 = 0; y0 < kHeight; y0 += rows) {
    Surface<fxr::FormatRgb888, fxr::DepthD16> s(kWidth, kHeight, y0, std::min(rows, kHeight - y0));
    fxr::clear_target(s.target(), fxr::Rgb8{9, 8, 7});
    if (use_bins) {
      fxr::draw_binned_mesh<kS>(s.target(), fxr::RasterState{}, mesh, d, vp, shaded.data(), m,
                                &out.stats);
    } else {
      fxr::draw_shaded_mesh<kS>(s.target(), fxr::RasterState{}, mesh, d, vp, shaded.data(),
                                &out.stats);
    }
    out.colour.insert(out.colour.end(), s.plane(0).begin(), s.plane(0).end());
    out.depth.insert(out.depth.end(), s.depth().begin(), s.depth().end());
  }
  return out;
}

void expect_same(const Drawn& a, const Drawn& b, const char* what) {
  EXPECT_EQ(a.colour, b.colour) << what;
  EXPECT_EQ(a.depth, b.depth) << what;
  EXPECT_EQ(a.stats.drawn, b.stats.drawn) << what;
  EXPECT_EQ(a.stats.culled, b.stats.culled) << what;
  EXPECT_EQ(a.stats.degenerate, b.stats.degenerate) << what;
  EXPECT_EQ(a.stats.outside_guard_band, b.stats.outside_guard_band) << what;
  EXPECT_EQ(a.stats.outside_target, b.stats.outside_target) << what;
  EXPECT_EQ(a.stats.fragments, b.stats.fragments) << what;
  EXPECT_EQ(a.stats.written, b.stats.written) << what;
}

/// Triangles of the mesh to be clipped and trivially rejected.
void count_kinds(const RandomMesh& rm, uint32_t* clipped, uint32_t* rejected) {
  const fxr::MeshView mesh = rm.view();
  std::vector<fxr::ShadedVertex> shaded(mesh.vertex_count);
  fxr::place_vertices<kS>(mesh, fxr::MeshDraw{}, fxr::make_viewport(kWidth, kHeight),
                          shaded.data());
  *clipped = 0;
  *rejected = 0;
  for (uint32_t t = 0; t + 1 < mesh.triangle_count; ++t) {  // the last has an index out of range
    const uint16_t a = shaded[rm.indices[size_t{3} * t]].outcode;
    const uint16_t b = shaded[rm.indices[size_t{3} * t + 1]].outcode;
    const uint16_t c = shaded[rm.indices[size_t{3} * t + 2]].outcode;
    *rejected += (a & b & c) != 0 ? 1u : 0u;
    *clipped += (a & b & c) == 0 && ((a | b | c) & fxr::kClipMustClip) != 0 ? 1u : 0u;
  }
}

TEST(BandBinsDraw, SameBytesAndCountsAsTheWalk) {
  const fxr::ShadeModel shades[] = {fxr::ShadeModel::kGouraud, fxr::ShadeModel::kFlat};
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const RandomMesh rm = random_mesh(seed);
    uint32_t clipped = 0;
    uint32_t rejected = 0;
    count_kinds(rm, &clipped, &rejected);
    EXPECT_GT(clipped, 10u);  // the mesh has both kinds
    EXPECT_GT(rejected, 3u);
    for (const fxr::ShadeModel shade : shades) {
      for (const bool cull : {true, false}) {
        fxr::MeshDraw d;
        d.shade = shade;
        d.cull_back_faces = cull;
        for (const int32_t rows : {1, 4, 16, 23, 70}) {
          bool binned = false;
          const Drawn walk = draw(rm, d, rows, false);
          const Drawn bins = draw(rm, d, rows, true, 100000, &binned);
          EXPECT_TRUE(binned);
          expect_same(walk, bins, "binned");
          EXPECT_GT(walk.stats.drawn, 0u);
          // One entry short: every band walks the whole mesh, the same again.
          const Drawn fallback = draw(rm, d, rows, true, 0, &binned);
          EXPECT_FALSE(binned);
          expect_same(walk, fallback, "fallback");
        }
      }
    }
  }
}

TEST(BandBinsDraw, TargetOfOtherBandsWalksTheMesh) {
  // Bins for 16-row bands, drawn into bands of 10 rows: each band takes the walk.
  const RandomMesh rm = random_mesh(9);
  const fxr::MeshView mesh = rm.view();
  const fxr::MeshDraw d;
  const fxr::Viewport vp = fxr::make_viewport(kWidth, kHeight);
  std::vector<fxr::ShadedVertex> shaded(mesh.vertex_count);
  fxr::place_vertices<kS>(mesh, d, vp, shaded.data());
  Bins bins(100000, 200);
  const fxr::MeshBands m =
      fxr::bin_mesh_triangles<kS>(mesh, shaded.data(), kHeight, 16, &bins.storage);
  ASSERT_TRUE(m.binned());
  const Drawn walk = draw(rm, d, 10, false);
  Drawn other;
  for (int32_t y0 = 0; y0 < kHeight; y0 += 10) {
    Surface<fxr::FormatRgb888, fxr::DepthD16> s(kWidth, kHeight, y0, std::min(10, kHeight - y0));
    fxr::clear_target(s.target(), fxr::Rgb8{9, 8, 7});
    fxr::draw_binned_mesh<kS>(s.target(), fxr::RasterState{}, mesh, d, vp, shaded.data(), m,
                              &other.stats);
    other.colour.insert(other.colour.end(), s.plane(0).begin(), s.plane(0).end());
    other.depth.insert(other.depth.end(), s.depth().begin(), s.depth().end());
  }
  expect_same(walk, other, "other bands");
}

}  // namespace
}  // namespace fxr_test
