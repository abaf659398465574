// The golden set as the MPS2 firmware gets it: the generated constexpr tables
// (`fxr_golden firmware-source`, firmware/boards/frame_report/golden_frames.hpp) rendered on the
// host by the freestanding band loop (fxr/app/compiled_scene.hpp) in 16-row bands, as the banded
// firmware does. Every frame must hash to its profile's manifest (manifest.txt, manifest32.txt), so
// a board that prints other hashes differs in its compiler or CPU, not in its data.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "fxr/app/compiled_scene.hpp"
#include "fxr/app/frame_hash.hpp"
#include "golden_frames.hpp"
#include "golden_set.hpp"

namespace {

/// The profile's manifest (64 or 32) and the compiled golden frames, which must list the
/// same number of frames; nullptr, with the failure recorded, when they do not.
const fxr::app::CompiledFrame* profile_frames(int profile, std::vector<fxr::golden::Entry>* entries,
                                              uint32_t* count) {
  std::string error;
  if (!fxr::golden::read_manifest(
          fxr::golden::golden_dir() + "/" + fxr::golden::manifest_file(profile), entries, &error)) {
    ADD_FAILURE() << error;
    return nullptr;
  }
  const fxr::app::CompiledFrame* frames = fxr::boards::golden_frames(count);
  if (*count != entries->size()) {
    ADD_FAILURE() << *count << " compiled frames, " << entries->size() << " in "
                  << fxr::golden::manifest_file(profile);
    return nullptr;
  }
  return frames;
}

/// A compiled frame's band and vertex-stage buffers for bands of `rows` rows (RGB888 + D16),
/// owned here; `buffers` points into them.
struct OwnedFrameBuffers {
  OwnedFrameBuffers(const fxr::app::CompiledFrame& f, int32_t rows)
      : colour(static_cast<size_t>(fxr::FormatRgb888::row_bytes(f.width, 0)) * rows),
        depth(static_cast<size_t>(f.width) * rows),
        shaded(f.vertex_count) {
    buffers.band = fxr::BandBuffers<fxr::FormatRgb888, fxr::DepthD16>::single_plane(
        colour.data(), fxr::FormatRgb888::row_bytes(f.width, 0), depth.data(), rows);
    buffers.shaded = shaded.data();
    buffers.shaded_capacity = f.vertex_count;
  }
  OwnedFrameBuffers(const OwnedFrameBuffers&) = delete;
  OwnedFrameBuffers& operator=(const OwnedFrameBuffers&) = delete;

  std::vector<uint8_t> colour;
  std::vector<uint16_t> depth;
  std::vector<fxr::ShadedVertex> shaded;
  fxr::app::CompiledFrameBuffers<fxr::FormatRgb888, fxr::DepthD16> buffers;
};

/// Every compiled frame in 16-row bands in the profile of S subpixel bits against that
/// profile's manifest.
template <int S>
void check_profile(int profile) {
  std::vector<fxr::golden::Entry> entries;
  uint32_t count = 0;
  const fxr::app::CompiledFrame* frames = profile_frames(profile, &entries, &count);
  ASSERT_NE(frames, nullptr);
  for (uint32_t i = 0; i < count; ++i) {
    const fxr::app::CompiledFrame& f = frames[i];
    EXPECT_EQ(std::string(f.name), entries[i].name);
    EXPECT_EQ(f.width, entries[i].width);
    EXPECT_EQ(f.height, entries[i].height);
    OwnedFrameBuffers owned(f, 16);
    fxr::app::CompiledFrameBuffers<fxr::FormatRgb888, fxr::DepthD16>& buffers = owned.buffers;
    fxr::app::HashingSink<fxr::app::FrameHash64> sink{};
    fxr::RasterStats stats;
    ASSERT_TRUE(fxr::app::render_compiled_frame<S>(f, buffers, sink, &stats)) << f.name;
    EXPECT_EQ(fxr::golden::hex64(sink.hash.value), fxr::golden::hex64(entries[i].hash))
        << f.name << " in the " << profile << "-bit profile";
    // Too small a vertex buffer is refused, not overrun.
    buffers.shaded_capacity = f.vertex_count - 1;
    EXPECT_FALSE(fxr::app::render_compiled_frame<S>(f, buffers, sink)) << f.name;
  }
}

TEST(CompiledGoldenFrames, HashesEqualTheManifest) { check_profile<fxr::kProfile64>(64); }

TEST(CompiledGoldenFrames, HashesEqualTheManifestInThe32BitProfile) {
  check_profile<fxr::kProfile32>(32);
}

/// The entries the band bins of `f` take in bands of `rows` rows (bin_mesh_triangles) in
/// the profile of S subpixel bits.
template <int S>
uint32_t bins_needed(const fxr::app::CompiledFrame& f, int32_t rows) {
  const fxr::Viewport vp = fxr::make_viewport<S>(f.width, f.height);
  std::vector<fxr::ShadedVertex> shaded(f.vertex_count);
  std::vector<uint16_t> entries(1u << 20);
  std::vector<uint32_t> offsets(4096);
  fxr::BandBinStorage storage{entries.data(), 1u << 20, offsets.data(), 4096};
  uint32_t needed = 0;
  uint32_t v = 0;
  for (uint32_t o = 0; o < f.object_count; ++o) {
    const fxr::app::CompiledObject& obj = f.objects[o];
    fxr::place_vertices<S>(obj.mesh, obj.draw, vp, shaded.data() + v);
    needed += fxr::bin_mesh_triangles<S>(obj.mesh, shaded.data() + v, f.height, rows, &storage)
                  .entry_count();
    v += obj.mesh.vertex_count;
  }
  return needed;
}

/// `f` in bands of `rows` through render_compiled_frame, with band bins of `entry_capacity`
/// entries (none when 0): its hash and counts.
template <int S>
std::pair<uint64_t, fxr::RasterStats> render_with_bins(const fxr::app::CompiledFrame& f,
                                                       int32_t rows, uint32_t entry_capacity) {
  OwnedFrameBuffers owned(f, rows);
  fxr::app::CompiledFrameBuffers<fxr::FormatRgb888, fxr::DepthD16>& buffers = owned.buffers;
  std::vector<uint16_t> entries(entry_capacity + 1, 0xEEEE);
  std::vector<uint32_t> offsets(4096);
  std::vector<uint16_t> ranges(65536);
  if (entry_capacity > 0) {
    buffers.bins.entries = entries.data();
    buffers.bins.entry_capacity = entry_capacity;
    buffers.bins.offsets = offsets.data();
    buffers.bins.offset_capacity = static_cast<uint32_t>(offsets.size());
    buffers.bins.ranges = ranges.data();
    buffers.bins.range_capacity = static_cast<uint32_t>(ranges.size());
  }
  fxr::app::HashingSink<fxr::app::FrameHash64> sink{};
  fxr::RasterStats stats;
  EXPECT_TRUE(fxr::app::render_compiled_frame<S>(f, buffers, sink, &stats)) << f.name;
  EXPECT_EQ(entries[entry_capacity], 0xEEEE) << f.name;  // nothing written past the RAM lent
  return {sink.hash.value, stats};
}

void expect_same_counts(const fxr::RasterStats& a, const fxr::RasterStats& b,
                        const std::string& what) {
  EXPECT_EQ(a.drawn, b.drawn) << what;
  EXPECT_EQ(a.culled, b.culled) << what;
  EXPECT_EQ(a.degenerate, b.degenerate) << what;
  EXPECT_EQ(a.outside_guard_band, b.outside_guard_band) << what;
  EXPECT_EQ(a.outside_target, b.outside_target) << what;
  EXPECT_EQ(a.fragments, b.fragments) << what;
  EXPECT_EQ(a.written, b.written) << what;
}

/// The band bins (fxr/band_bins.hpp) at several band heights with just enough RAM, and the
/// fallback when it is one entry short: the profile's manifest's bytes and the unbinned
/// counts.
template <int S>
void check_bins(int profile) {
  std::vector<fxr::golden::Entry> entries;
  uint32_t count = 0;
  const fxr::app::CompiledFrame* frames = profile_frames(profile, &entries, &count);
  ASSERT_NE(frames, nullptr);
  for (uint32_t i = 0; i < count; ++i) {
    const fxr::app::CompiledFrame& f = frames[i];
    const std::string manifest = fxr::golden::hex64(entries[i].hash);
    for (const int32_t rows : {1, 7, 16, 61}) {
      const std::string what = std::string(f.name) + " rows " + std::to_string(rows);
      const uint32_t needed = bins_needed<S>(f, rows);
      ASSERT_GT(needed, 1u) << what;
      const auto walk = render_with_bins<S>(f, rows, 0);
      const auto fits = render_with_bins<S>(f, rows, needed);
      const auto short_by_one = render_with_bins<S>(f, rows, needed - 1);
      EXPECT_EQ(fxr::golden::hex64(walk.first), manifest) << what;
      EXPECT_EQ(fxr::golden::hex64(fits.first), manifest) << what;
      EXPECT_EQ(fxr::golden::hex64(short_by_one.first), manifest) << what;
      expect_same_counts(fits.second, walk.second, what);
      expect_same_counts(short_by_one.second, walk.second, what);
    }
  }
}

TEST(CompiledGoldenFrames, BandBinsKeepTheBytesAndCounts) { check_bins<fxr::kProfile64>(64); }

TEST(CompiledGoldenFrames, BandBinsKeepTheBytesAndCountsInThe32BitProfile) {
  check_bins<fxr::kProfile32>(32);
}

}  // namespace
