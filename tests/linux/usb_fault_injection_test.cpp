// Fault injection through the emulated USB stack: the GUD client (hal/usb) on real libusb
// against the emulated GUD display of gud_device_emulation.hpp and its fault hooks (one
// umockdev testbed per process, so this is its own executable). Faults at every step of a
// frame: the device unplugged at each URB of a flush, a halted bulk endpoint (STALL), a bulk
// transfer the device never completes (the host's timeout), a stalled SET_BUFFER. After each,
// the client reports what happened, and the next frame (after a replug where the device went
// away) arrives whole on the emulated device.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "fxr/hal/usb/gud_client.hpp"
#include "gud_device_emulation.hpp"

namespace fxr::hal::gud {
namespace {

using namespace emulation;  // NOLINT(google-build-using-namespace): the device's names

class GudFaults : public GudDeviceTest {};

int64_t urbs_so_far() {
  std::lock_guard<std::mutex> lock(gud().mutex);
  return gud().urbs;
}

void open_and_enable(GudClient* client) {
  ASSERT_TRUE(client->open().ok()) << client->last_error();
  ASSERT_TRUE(client->enable().ok()) << client->last_error();
}

// Unplugged at the k-th URB of a flush, for every k: the flush fails with ENODEV and says so,
// the client closes itself, and after the replug the next frame arrives whole.
TEST_F(GudFaults, UnplugAtEveryUrbOfAFrame) {
  for (const bool lz4 : {false, true}) {
    gud().reset();
    gud().lz4 = lz4;
    GudClient client;
    ASSERT_NO_FATAL_FAILURE(open_and_enable(&client));
    const std::vector<uint8_t> warmup = test_frame(1, true);
    const int64_t before = urbs_so_far();
    ASSERT_TRUE(client.flush(Rect{0, 0, kW, kH}, warmup.data(), kW * 2).ok())
        << client.last_error();
    const int64_t per_frame = urbs_so_far() - before;
    ASSERT_GE(per_frame, 2) << "a flush is at least SET_BUFFER and one bulk transfer";
    for (int64_t k = 0; k < per_frame; ++k) {
      const std::vector<uint8_t> f = test_frame(static_cast<uint32_t>(10 + k), true);
      {
        std::lock_guard<std::mutex> lock(gud().mutex);
        gud().unplug_at_urb = gud().urbs + k;
      }
      const Status s = client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2);
      EXPECT_EQ(s.detail, ENODEV) << "unplug at URB " << k << " of " << per_frame;
      EXPECT_NE(client.last_error().find("unplugged"), std::string::npos)
          << "URB " << k << ": " << client.last_error();
      EXPECT_FALSE(client.is_open()) << "URB " << k;
      // Replug: the device lost its state; open, enable and the whole frame.
      gud().reset();
      gud().lz4 = lz4;
      ASSERT_NO_FATAL_FAILURE(open_and_enable(&client));
      ASSERT_TRUE(client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2).ok())
          << "after unplug at URB " << k << ": " << client.last_error();
      EXPECT_TRUE(arrived_intact(f)) << "after unplug at URB " << k << ", lz4 " << lz4;
      std::lock_guard<std::mutex> lock(gud().mutex);
      EXPECT_TRUE(gud().error.empty()) << gud().error;
    }
  }
}

// A halted bulk endpoint once: the flush is retried and the frame arrives; twice: the flush
// reports the stall, and the next frame arrives whole.
TEST_F(GudFaults, BulkStallIsRetriedThenReported) {
  GudClient client;
  ASSERT_NO_FATAL_FAILURE(open_and_enable(&client));
  const std::vector<uint8_t> f = test_frame(21, true);
  {
    std::lock_guard<std::mutex> lock(gud().mutex);
    gud().stall_bulk = 1;
  }
  ASSERT_TRUE(client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2).ok()) << client.last_error();
  EXPECT_EQ(client.retried_flushes(), 1u);
  EXPECT_TRUE(arrived_intact(f));

  const std::vector<uint8_t> g = test_frame(22, false);
  {
    std::lock_guard<std::mutex> lock(gud().mutex);
    gud().stall_bulk = 2;
  }
  const Status s = client.flush(Rect{0, 0, kW, kH}, g.data(), kW * 2);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.detail, EPIPE) << client.last_error();
  EXPECT_NE(client.last_error().find("bulk"), std::string::npos) << client.last_error();
  EXPECT_TRUE(client.is_open()) << "a stall is not an unplug";
  ASSERT_TRUE(client.flush(Rect{0, 0, kW, kH}, g.data(), kW * 2).ok()) << client.last_error();
  EXPECT_TRUE(arrived_intact(g));
  std::lock_guard<std::mutex> lock(gud().mutex);
  EXPECT_TRUE(gud().error.empty()) << gud().error;
}

// A bulk transfer the device never completes: libusb times out and discards it (about 3 s),
// the client retries and the frame arrives.
TEST_F(GudFaults, BulkTimeoutIsDiscardedAndRetried) {
  GudClient client;
  ASSERT_NO_FATAL_FAILURE(open_and_enable(&client));
  const std::vector<uint8_t> f = test_frame(31, true);
  {
    std::lock_guard<std::mutex> lock(gud().mutex);
    gud().swallow_bulk = 1;
  }
  ASSERT_TRUE(client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2).ok()) << client.last_error();
  EXPECT_EQ(client.retried_flushes(), 1u);
  EXPECT_TRUE(arrived_intact(f));
  std::lock_guard<std::mutex> lock(gud().mutex);
  EXPECT_EQ(gud().swallowed, nullptr) << "the timed-out URB was never discarded";
  EXPECT_TRUE(gud().error.empty()) << gud().error;
}

// SET_BUFFER refused twice (BUSY): the error names the device's reason; the next frame
// arrives whole.
TEST_F(GudFaults, StalledSetBufferThenTheNextFrameArrives) {
  GudClient client;
  ASSERT_NO_FATAL_FAILURE(open_and_enable(&client));
  const std::vector<uint8_t> f = test_frame(41, true);
  {
    std::lock_guard<std::mutex> lock(gud().mutex);
    gud().stall_set_buffer = 2;
  }
  const Status s = client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2);
  EXPECT_EQ(s.detail, EBUSY) << client.last_error();
  EXPECT_NE(client.last_error().find("BUSY"), std::string::npos) << client.last_error();
  ASSERT_TRUE(client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2).ok()) << client.last_error();
  EXPECT_TRUE(arrived_intact(f));
}

}  // namespace
}  // namespace fxr::hal::gud
