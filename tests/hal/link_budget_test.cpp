// The link figures: the textbook formula fps = f_SCK / (W * H * c), the table values of
// docs/displays.md §11, and what the simulated link measures for a full frame.
#include <gtest/gtest.h>

#include <memory>

#include "fxr/host_sim/panels/link_budget.hpp"
#include "fxr/host_sim/panels/simulated_display.hpp"
#include "hal_test_support.hpp"

namespace fxr::hal_test {
namespace {

TEST(LinkBudget, St7789FullFramesAt62_5MHzAreAbout68Fps) {
  const double fps = host_sim::full_frame_fps(62'500'000, 240, 240, 16);
  EXPECT_DOUBLE_EQ(fps, 62'500'000.0 / (240.0 * 240.0 * 16.0));  // 67.817...
  EXPECT_NEAR(fps, 68.0, 0.5);
  EXPECT_NEAR(fps, 67.8, 0.05);
}

TEST(LinkBudget, MatchesTheFactSheetTable) {
  EXPECT_NEAR(host_sim::full_frame_fps(10'000'000, 128, 128, 16), 38.1, 0.05);
  EXPECT_NEAR(host_sim::full_frame_fps(31'250'000, 160, 128, 24), 63.6, 0.05);
  EXPECT_NEAR(host_sim::full_frame_fps(62'500'000, 240, 240, 24), 45.2, 0.05);
  EXPECT_NEAR(host_sim::full_frame_fps(40'000'000, 320, 240, 24), 21.7, 0.05);
  EXPECT_NEAR(host_sim::full_frame_fps(80'000'000, 480, 320, 16), 32.6, 0.05);
  EXPECT_NEAR(host_sim::full_frame_fps(73'500'000, 320, 240, 16), 59.81, 0.005);  // fbcp
  EXPECT_EQ(host_sim::full_frame_bytes(240, 240, hal::PixelFormat::kRgb565, 11), 115'211u);
  EXPECT_EQ(host_sim::full_frame_bytes(480, 320, hal::PixelFormat::kRgb666, 0), 460'800u);
  EXPECT_EQ(host_sim::full_frame_bytes(128, 64, hal::PixelFormat::kGray4, 6), 4102u);
  EXPECT_EQ(host_sim::transfer_ns(62'500'000, 1), 128u);
}

TEST(LinkBudget, SimulatedLinkMeasuresAFullFrame) {
  host_sim::SimulatedDisplayConfig config;  // st7789-240x240 at 62.5 MHz, 4096-byte transfers
  config.damage_tracking = false;
  std::unique_ptr<host_sim::SimulatedDisplay> sim;
  ASSERT_TRUE(host_sim::SimulatedDisplay::create(config, &sim).ok());
  ASSERT_TRUE(sim->init().ok());
  const TestFrame f = render_test_frame(hal::PixelFormat::kRgb565, 240, 240, 5);
  ASSERT_HAL_OK(sim->display().write_rect(hal::Rect{0, 0, 240, 240}, f.bytes.data(), f.stride));
  const uint64_t t0 = sim->clock().now_ns();
  ASSERT_TRUE(sim->present().ok());
  const uint64_t elapsed = sim->clock().now_ns() - t0;
  const host_sim::FrameLink& frame = sim->last_frame();
  EXPECT_EQ(frame.link.bytes, 115'211u);  // pixels + CASET/RASET/RAMWR
  EXPECT_EQ(frame.link.command_bytes, 3u);
  EXPECT_EQ(frame.link.transfers, 5u + 29u);  // 5 command/parameter writes, 29 x 4 KiB
  EXPECT_EQ(frame.link.dc_changes, 5u);       // D/C is still low from init's DISPON
  EXPECT_EQ(elapsed, frame.link.busy_ns);     // the clock moved by the SCK time only
  EXPECT_NEAR(static_cast<double>(elapsed) / 1e6, 115'211.0 * 8 / 62.5e6 * 1e3, 1e-3);  // 14.747 ms
  EXPECT_LT(elapsed, 16'666'667u);  // fits in a 60 Hz refresh
  EXPECT_NEAR(frame.link_fps, 67.81, 0.01);
  const host_sim::LinkSummary s = sim->summary();
  EXPECT_EQ(s.full_frame_bytes, 115'211u);
  EXPECT_NEAR(s.full_frame_link_fps, 67.81, 0.01);
  EXPECT_NEAR(s.pixel_only_fps, 67.82, 0.01);
  std::printf("[ link     ] %s\n", sim->summary_text().c_str());
}

}  // namespace
}  // namespace fxr::hal_test
