// The golden set as the MPS2 firmware gets it: the generated constexpr tables
// (`fxr_golden firmware-source`, firmware/boards/frame_report/golden_frames.hpp) rendered on the
// host by the freestanding band loop (fxr/app/compiled_scene.hpp) in 16-row bands, as the banded
// firmware does. Every frame must hash to its profile's manifest (manifest.txt, manifest32.txt), so
// a board that prints other hashes differs in its compiler or CPU, not in its data.
#include <gtest/gtest.h>

#include "fxr/app/compiled_scene.hpp"
#include "fxr/app/frame_hash.hpp"
#include "golden_frames.hpp"
#include "golden_set.hpp"

namespace {

/// Every compiled frame in 16-row bands in the profile of S subpixel bits against that
/// profile's manifest.
template <int S>
void check_profile(int profile) {
  std::vector<fxr::golden::Entry> entries;
  std::string error;
  ASSERT_TRUE(fxr::golden::read_manifest(
      fxr::golden::golden_dir() + "/" + fxr::golden::manifest_file(profile), &entries, &error))
      << error;
  uint32_t count = 0;
  const fxr::app::CompiledFrame* frames = fxr::boards::golden_frames(&count);
  ASSERT_EQ(count, entries.size());
  for (uint32_t i = 0; i < count; ++i) {
    const fxr::app::CompiledFrame& f = frames[i];
    EXPECT_EQ(std::string(f.name), entries[i].name);
    EXPECT_EQ(f.width, entries[i].width);
    EXPECT_EQ(f.height, entries[i].height);
    const int32_t rows = 16;
    const uint32_t stride = fxr::FormatRgb888::row_bytes(f.width, 0);
    std::vector<uint8_t> colour(static_cast<size_t>(stride) * rows);
    std::vector<uint16_t> depth(static_cast<size_t>(f.width) * rows);
    std::vector<fxr::ShadedVertex> shaded(f.vertex_count);
    fxr::app::CompiledFrameBuffers<fxr::FormatRgb888, fxr::DepthD16> buffers;
    buffers.band = fxr::BandBuffers<fxr::FormatRgb888, fxr::DepthD16>::single_plane(
        colour.data(), stride, depth.data(), rows);
    buffers.shaded = shaded.data();
    buffers.shaded_capacity = f.vertex_count;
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

}  // namespace
