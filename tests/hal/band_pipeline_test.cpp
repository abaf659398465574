// The band pipeline's timeline, by hand-computed schedules: with two band buffers rendering
// overlaps sending, so a link-bound run keeps the bus busy and shows the link's frame rate,
// a render-bound run shows the renderer's; one buffer gives the serial sum. Every time is
// integer nanoseconds, so the expectations are exact.
#include "fxr/host_sim/panels/band_pipeline.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace fxr::hal_test {
namespace {

using host_sim::BandPipeline;
using host_sim::BandTiming;
using host_sim::PipelineFigures;

/// `frames` frames of `bands` equal bands through a pipeline of `buffers` buffers.
PipelineFigures run_equal_bands(uint32_t buffers, int frames, int bands, uint64_t render_ns,
                                uint64_t link_ns) {
  BandPipeline p(buffers);
  for (int f = 0; f < frames; ++f) {
    for (int b = 0; b < bands; ++b) {
      static_cast<void>(p.add_band(render_ns, link_ns));
    }
    p.end_frame();
  }
  return p.figures();
}

TEST(BandPipeline, LinkBoundKeepsTheBusBusy) {
  // Render 1 us, send 3 us per band: after the first render the bus never waits, so
  // elapsed = 1 us + 10 * 3 us.
  const PipelineFigures f = run_equal_bands(2, 2, 5, 1000, 3000);
  EXPECT_EQ(f.frames, 2u);
  EXPECT_EQ(f.bands, 10u);
  EXPECT_EQ(f.render_ns, 10'000u);
  EXPECT_EQ(f.link_ns, 30'000u);
  EXPECT_EQ(f.elapsed_ns, 31'000u);
  EXPECT_DOUBLE_EQ(f.link_fps, 2e9 / 30'000);
  EXPECT_DOUBLE_EQ(f.render_fps, 2e9 / 10'000);
  EXPECT_DOUBLE_EQ(f.display_fps, 2e9 / 31'000);
  EXPECT_DOUBLE_EQ(f.bus_busy_percent, 100.0 * 30 / 31);
  EXPECT_GE(f.bus_busy_percent, 95.0);
  // display = min(render, link) up to the one render the bus waits for: 30/31 of it.
  EXPECT_GE(f.display_fps, 0.95 * f.link_fps) << f.display_fps << " vs link " << f.link_fps;
}

TEST(BandPipeline, RenderBoundShowsTheRenderRate) {
  // Render 3 us, send 1 us: the core never waits for a buffer; elapsed = 10 * 3 us + 1 us.
  const PipelineFigures f = run_equal_bands(2, 2, 5, 3000, 1000);
  EXPECT_EQ(f.elapsed_ns, 31'000u);
  EXPECT_DOUBLE_EQ(f.display_fps, 2e9 / 31'000);
  EXPECT_DOUBLE_EQ(f.render_fps, 2e9 / 30'000);
  EXPECT_DOUBLE_EQ(f.bus_busy_percent, 100.0 * 10 / 31);
  EXPECT_GE(f.display_fps, 0.95 * f.render_fps) << f.display_fps << " vs render " << f.render_fps;
}

TEST(BandPipeline, OneBufferIsTheSerialSum) {
  for (const auto& [r, l] : {std::pair<uint64_t, uint64_t>{1000, 3000}, {3000, 1000}}) {
    const PipelineFigures f = run_equal_bands(1, 2, 5, r, l);
    EXPECT_EQ(f.elapsed_ns, 10 * (r + l)) << "render " << r << " link " << l;
    EXPECT_DOUBLE_EQ(f.display_fps, 2e9 / static_cast<double>(10 * (r + l)));
  }
  // 0 buffers means 1.
  EXPECT_EQ(run_equal_bands(0, 1, 4, 5, 7).elapsed_ns, 48u);
  EXPECT_EQ(run_equal_bands(0, 1, 4, 5, 7).buffers, 1u);
}

TEST(BandPipeline, ARenderWaitsForItsBufferToBeSent) {
  // Render 1 ns, send 10 ns: band 2 reuses band 0's buffer, free only at 11 ns.
  BandPipeline two(2);
  const BandTiming b0 = two.add_band(1, 10);
  const BandTiming b1 = two.add_band(1, 10);
  const BandTiming b2 = two.add_band(1, 10);
  EXPECT_EQ(b0.render_start_ns, 0u);
  EXPECT_EQ(b0.send_start_ns, 1u);
  EXPECT_EQ(b0.send_end_ns, 11u);
  EXPECT_EQ(b1.render_start_ns, 1u);
  EXPECT_EQ(b1.send_start_ns, 11u);
  EXPECT_EQ(b1.send_end_ns, 21u);
  EXPECT_EQ(b2.render_start_ns, 11u);
  EXPECT_EQ(b2.render_end_ns, 12u);
  EXPECT_EQ(b2.send_start_ns, 21u);
  // Three buffers: band 2 starts at once, band 3 waits for band 0.
  BandPipeline three(3);
  static_cast<void>(three.add_band(1, 10));
  static_cast<void>(three.add_band(1, 10));
  EXPECT_EQ(three.add_band(1, 10).render_start_ns, 2u);
  EXPECT_EQ(three.add_band(1, 10).render_start_ns, 11u);
}

TEST(BandPipeline, UnevenBandsStayBetweenTheBounds) {
  // Damage tracking makes bands uneven: two buffers are never slower than the larger total
  // and never slower than one buffer; one buffer is exactly the sum.
  uint32_t s = 12345;
  auto next = [&s]() {
    s = s * 1103515245u + 12345u;
    return uint64_t{(s >> 8) % 5000u};
  };
  BandPipeline one(1);
  BandPipeline two(2);
  uint64_t render = 0;
  uint64_t link = 0;
  for (int k = 0; k < 200; ++k) {
    const uint64_t r = next();
    const uint64_t l = next();
    render += r;
    link += l;
    static_cast<void>(one.add_band(r, l));
    const BandTiming t = two.add_band(r, l);
    EXPECT_GE(t.send_start_ns, t.render_end_ns) << "band " << k;
  }
  const uint64_t serial = one.figures().elapsed_ns;
  const uint64_t overlapped = two.figures().elapsed_ns;
  EXPECT_EQ(serial, render + link);
  EXPECT_GE(overlapped, std::max(render, link));
  EXPECT_LT(overlapped, serial);
}

TEST(RenderCost, BandNanoseconds) {
  const host_sim::RenderCost defaults;
  EXPECT_EQ(defaults.band_ns(240 * 24, 1234, 56, 789),
            239'000u + 4u * 5760u + 440u * 1234u + 10'830u * 56u + 7'992u * 789u);
  const host_sim::RenderCost fixed{5'000'000, 0, 0, 0, 0};
  EXPECT_EQ(fixed.band_ns(240 * 24, 99'999, 99, 999), 5'000'000u);
  // The largest band of the largest costs stays far from overflow.
  const host_sim::RenderCost most{10'000'000, 10'000'000, 10'000'000, 10'000'000, 10'000'000};
  const uint64_t m = 0xffffffffu;
  EXPECT_EQ(most.band_ns(uint64_t{1} << 22, m, m, m),
            10'000'000u * (1u + (uint64_t{1} << 22) + 3 * m));
}

}  // namespace
}  // namespace fxr::hal_test
