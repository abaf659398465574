// The band driver on two cores (fxr/dual_band_driver.hpp) with a host thread as the second
// core (fxr/host_sim/thread_band_worker.hpp): every golden frame, as the MPS2 firmware gets
// it (the generated tables), and demo frames, at several band heights, must be byte for byte
// what render_compiled_frame / render_demo_frame give on one thread, with the same counts.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/app/compiled_scene.hpp"
#include "fxr/app/frame_hash.hpp"
#include "fxr/app/two_core_frames.hpp"
#include "fxr/host_sim/thread_band_worker.hpp"
#include "golden_frames.hpp"
#include "golden_set.hpp"

namespace {

/// Keeps the bands' bytes in order (one plane) and the rows each band started at.
struct FrameSink {
  std::vector<uint8_t> bytes;
  std::vector<int32_t> band_starts;
  int32_t stop_after = -1;  ///< bands to take before returning false (-1: never)

  template <class Format, class Depth>
  bool operator()(const fxr::RenderTarget<Format, Depth>& band) {
    static_assert(Format::kPlanes == 1, "one-plane formats");
    const uint32_t row_bytes = Format::row_bytes(band.frame_width, 0);
    for (int32_t r = 0; r < band.band_rows; ++r) {
      const uint8_t* row = band.plane[0] + static_cast<uint32_t>(r) * band.plane_stride[0];
      bytes.insert(bytes.end(), row, row + row_bytes);
    }
    band_starts.push_back(band.band_y0);
    return stop_after < 0 || static_cast<int32_t>(band_starts.size()) < stop_after;
  }
};

/// "" when equal, else where and how they differ.
std::string compare_bytes(const std::vector<uint8_t>& one, const std::vector<uint8_t>& two) {
  if (one.size() != two.size()) {
    return "sizes " + std::to_string(one.size()) + " (one core) and " + std::to_string(two.size()) +
           " (two cores)";
  }
  size_t differ = 0;
  size_t first = one.size();
  for (size_t i = 0; i < one.size(); ++i) {
    if (one[i] != two[i]) {
      first = differ++ == 0 ? i : first;
    }
  }
  if (differ == 0) {
    return "";
  }
  return std::to_string(differ) + " of " + std::to_string(one.size()) +
         " bytes differ, the first at byte " + std::to_string(first) + ": " +
         std::to_string(one[first]) + " (one core) against " + std::to_string(two[first]);
}

fxr::RasterStats sum(const fxr::RasterStats& a, const fxr::RasterStats& b) {
  fxr::RasterStats s;
  s.drawn = a.drawn + b.drawn;
  s.culled = a.culled + b.culled;
  s.degenerate = a.degenerate + b.degenerate;
  s.outside_guard_band = a.outside_guard_band + b.outside_guard_band;
  s.outside_target = a.outside_target + b.outside_target;
  s.fragments = a.fragments + b.fragments;
  s.written = a.written + b.written;
  return s;
}

void expect_same_counts(const fxr::RasterStats& one, const fxr::RasterStats& two,
                        const std::string& what) {
  EXPECT_EQ(one.drawn, two.drawn) << what;
  EXPECT_EQ(one.culled, two.culled) << what;
  EXPECT_EQ(one.degenerate, two.degenerate) << what;
  EXPECT_EQ(one.outside_guard_band, two.outside_guard_band) << what;
  EXPECT_EQ(one.outside_target, two.outside_target) << what;
  EXPECT_EQ(one.fragments, two.fragments) << what;
  EXPECT_EQ(one.written, two.written) << what;
}

using Format = fxr::FormatRgb888;
using Depth = fxr::DepthD16;

/// One core's and two cores' buffers for a compiled frame in bands of `rows`.
struct CompiledBuffers {
  std::vector<uint8_t> colour0, colour1;
  std::vector<uint16_t> depth0, depth1;
  std::vector<fxr::ShadedVertex> shaded;
  fxr::app::CompiledFrameBuffers<Format, Depth> buffers;
  fxr::BandBuffers<Format, Depth> band1;

  CompiledBuffers(const fxr::app::CompiledFrame& f, int32_t rows)
      : colour0(static_cast<size_t>(Format::row_bytes(f.width, 0)) * rows, 0xA5),
        colour1(colour0.size(), 0x5A),
        depth0(static_cast<size_t>(f.width) * rows, 0x1234),
        depth1(depth0.size(), 0x4321),
        shaded(f.vertex_count) {
    const uint32_t stride = Format::row_bytes(f.width, 0);
    buffers.band =
        fxr::BandBuffers<Format, Depth>::single_plane(colour0.data(), stride, depth0.data(), rows);
    buffers.shaded = shaded.data();
    buffers.shaded_capacity = f.vertex_count;
    band1 =
        fxr::BandBuffers<Format, Depth>::single_plane(colour1.data(), stride, depth1.data(), rows);
  }
};

const std::array<int32_t, 7> kBandRows = {1, 3, 7, 16, 40, 240, 2048};

TEST(TwoCoreFrames, GoldenFramesEqualOneCore) {
  std::vector<fxr::golden::Entry> entries;
  std::string error;
  ASSERT_TRUE(
      fxr::golden::read_manifest(fxr::golden::golden_dir() + "/manifest.txt", &entries, &error))
      << error;
  uint32_t count = 0;
  const fxr::app::CompiledFrame* frames = fxr::boards::golden_frames(&count);
  ASSERT_EQ(count, entries.size());
  fxr::host_sim::ThreadBandWorker worker;
  uint64_t jobs = 0;
  for (uint32_t i = 0; i < count; ++i) {
    const fxr::app::CompiledFrame& f = frames[i];
    for (const int32_t rows : kBandRows) {
      const std::string what = std::string(f.name) + " in bands of " + std::to_string(rows) +
                               " rows (" + std::to_string(f.width) + "x" +
                               std::to_string(f.height) + ")";
      CompiledBuffers one(f, rows);
      FrameSink one_sink;
      fxr::RasterStats one_stats;
      ASSERT_TRUE(fxr::app::render_compiled_frame(f, one.buffers, one_sink, &one_stats)) << what;

      CompiledBuffers two(f, rows);
      FrameSink two_sink;
      fxr::RasterStats stats0;
      fxr::RasterStats stats1;
      ASSERT_TRUE(fxr::app::render_compiled_frame_two_cores(f, two.buffers, two.band1, two_sink,
                                                            worker, &stats0, &stats1))
          << what;
      EXPECT_EQ(compare_bytes(one_sink.bytes, two_sink.bytes), "") << what;
      EXPECT_EQ(one_sink.band_starts, two_sink.band_starts) << what;
      expect_same_counts(one_stats, sum(stats0, stats1), what);
      const int32_t band_rows = rows < f.height ? rows : f.height;
      const uint64_t bands = static_cast<uint64_t>((f.height + band_rows - 1) / band_rows);
      jobs += 1 + bands / 2;  // the vertex stage's half, then every odd band
      EXPECT_EQ(worker.jobs(), jobs) << what;
      if (rows == 16) {  // the banded firmware's bands: the manifest's hash
        fxr::app::FrameHash64 hash;
        hash.add(two_sink.bytes.data(), static_cast<uint32_t>(two_sink.bytes.size()));
        EXPECT_EQ(fxr::golden::hex64(hash.value), fxr::golden::hex64(entries[i].hash)) << what;
      }
    }
  }
}

TEST(TwoCoreFrames, DemoFramesEqualOneCore) {
  fxr::host_sim::ThreadBandWorker worker;
  using Gray = fxr::app::DemoOledFormat;
  using Rgb565 = fxr::FormatRgb565<fxr::ByteOrder::kBigEndian, true>;
  auto check = [&worker](auto format, int32_t width, int32_t height) {
    using F = decltype(format);
    for (uint32_t frame = 0; frame < 6; ++frame) {
      for (const int32_t rows : kBandRows) {
        const std::string what = "demo frame " + std::to_string(frame) + " " +
                                 std::to_string(width) + "x" + std::to_string(height) +
                                 " in bands of " + std::to_string(rows) + " rows";
        const int32_t band_rows = rows < height ? rows : height;
        const uint32_t stride = F::row_bytes(width, 0);
        std::vector<uint8_t> c0(static_cast<size_t>(stride) * band_rows, 0xA5);
        std::vector<uint8_t> c1(c0.size(), 0x5A);
        std::vector<uint16_t> d0(static_cast<size_t>(width) * band_rows, 7);
        std::vector<uint16_t> d1(d0.size(), 9);
        std::vector<fxr::RasterVertex> vertices(fxr::app::kDemoMaxVertices);
        fxr::app::DemoFrameBuffers<F> buffers;
        buffers.band = fxr::BandBuffers<F, fxr::app::DemoDepth>::single_plane(c0.data(), stride,
                                                                              d0.data(), band_rows);
        buffers.vertices = vertices.data();
        FrameSink one;
        fxr::RasterStats one_stats;
        ASSERT_TRUE(fxr::app::render_demo_frame(frame, width, height, buffers, one, &one_stats))
            << what;
        const auto band1 = fxr::BandBuffers<F, fxr::app::DemoDepth>::single_plane(
            c1.data(), stride, d1.data(), band_rows);
        FrameSink two;
        fxr::RasterStats stats0;
        fxr::RasterStats stats1;
        ASSERT_TRUE(fxr::app::render_demo_frame_two_cores(frame, width, height, buffers, band1, two,
                                                          worker, &stats0, &stats1))
            << what;
        EXPECT_EQ(compare_bytes(one.bytes, two.bytes), "") << what;
        expect_same_counts(one_stats, sum(stats0, stats1), what);
      }
    }
  };
  check(Gray{}, fxr::app::kOledWidth, fxr::app::kOledHeight);
  check(Rgb565{}, 240, 240);
}

TEST(TwoCoreFrames, StopsWhereOneCoreStops) {
  uint32_t count = 0;
  const fxr::app::CompiledFrame& f = fxr::boards::golden_frames(&count)[0];
  fxr::host_sim::ThreadBandWorker worker;
  for (const int32_t stop : {1, 2, 3}) {
    CompiledBuffers one(f, 16);
    FrameSink one_sink;
    one_sink.stop_after = stop;
    EXPECT_FALSE(fxr::app::render_compiled_frame(f, one.buffers, one_sink));
    CompiledBuffers two(f, 16);
    FrameSink two_sink;
    two_sink.stop_after = stop;
    EXPECT_FALSE(
        fxr::app::render_compiled_frame_two_cores(f, two.buffers, two.band1, two_sink, worker));
    EXPECT_EQ(one_sink.band_starts, two_sink.band_starts) << "stop after " << stop;
    EXPECT_EQ(compare_bytes(one_sink.bytes, two_sink.bytes), "") << "stop after " << stop;
  }
}

TEST(TwoCoreFrames, RefusesWhatOneCoreRefuses) {
  uint32_t count = 0;
  const fxr::app::CompiledFrame& f = fxr::boards::golden_frames(&count)[0];
  fxr::host_sim::ThreadBandWorker worker;
  CompiledBuffers two(f, 16);
  FrameSink sink;
  // Band heights that differ between the cores.
  fxr::BandBuffers<Format, Depth> other = two.band1;
  other.band_rows = 8;
  EXPECT_FALSE(fxr::app::render_compiled_frame_two_cores(f, two.buffers, other, sink, worker));
  EXPECT_TRUE(sink.band_starts.empty());
  // The second core's buffer missing: the first band is drawn and handed over, as
  // render_bands would, then the driver stops before the second.
  other = two.band1;
  other.plane[0] = nullptr;
  EXPECT_FALSE(fxr::app::render_compiled_frame_two_cores(f, two.buffers, other, sink, worker));
  EXPECT_EQ(sink.band_starts, std::vector<int32_t>{0});
  // Too small a vertex buffer.
  two.buffers.shaded_capacity = f.vertex_count - 1;
  EXPECT_FALSE(fxr::app::render_compiled_frame_two_cores(f, two.buffers, two.band1, sink, worker));
}

}  // namespace
