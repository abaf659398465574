// Fault injection through the emulated kernel interfaces of the SPI panel path: the real
// SpidevTransport and GpiodPins (libgpiod) of spi_panel_stack.hpp against the spidev and GPIO
// chardev emulations of spidev_rig.hpp and its fault hooks (one umockdev testbed per process,
// so this is its own executable), feeding the ST7789 emulator. Faults at every step of a frame:
// EIO on each SPI message of a flush, a short transfer on each, a failed D/C line change at
// each, and line requests refused at open. After each, the stack reports the fault naming
// the device, and the next frame (sent whole) is complete on the emulated glass.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstdint>
#include <mutex>
#include <string>

#include "fxr/hal/linux/gpiod_pins.hpp"
#include "hal_test_support.hpp"
#include "spi_panel_stack.hpp"
#include "spidev_rig.hpp"

namespace fxr {
namespace {

using namespace linux_test;  // NOLINT(google-build-using-namespace): the rig's names
using hal::linux_backend::GpiodPins;
using hal_test::Comparison;
using hal_test::render_test_frame;
using hal_test::TestFrame;

class SpiFaults : public LinuxSpi {};

// One flush's SPI messages (a whole frame: the one after a failure is always whole).
int64_t messages_so_far() {
  std::lock_guard<std::mutex> lock(rig().mutex);
  return static_cast<int64_t>(rig().messages.size());
}

// After a fault the panel may have seen a command or a pixel cut short; the recovery frame's
// first command then ends it (a MissingParameters or IncompletePixel report at that byte). Anything
// else is a fault of the recovery itself.
void expect_only_cut_short_errors(const SpiStack& s, uint64_t recovery_start,
                                  const std::string& label) {
  std::lock_guard<std::mutex> lock(rig().mutex);
  for (const host_sim::ProtocolError& e : s.emulator->errors()) {
    const bool cut_short = (e.kind == host_sim::ProtocolErrorKind::kMissingParameters ||
                            e.kind == host_sim::ProtocolErrorKind::kIncompletePixel) &&
                           e.offset <= recovery_start;
    EXPECT_TRUE(cut_short) << label << ": offset " << e.offset << " (recovery frame from "
                           << recovery_start << "): " << e.message;
  }
}

uint64_t panel_bytes(const SpiStack& s) {
  std::lock_guard<std::mutex> lock(rig().mutex);
  return s.emulator->bytes_received();
}

enum class Fault { kEio, kShort, kDcLineSet };

const char* fault_name(Fault f) {
  return f == Fault::kEio ? "EIO" : f == Fault::kShort ? "short transfer" : "D/C line EIO";
}

// For every step k of a whole-frame flush: inject the fault at step k, check the report,
// then the next frame must be complete on the glass.
void fault_at_every_step(Fault fault, int64_t step_stride) {
  SpiStack s;
  ASSERT_NO_FATAL_FAILURE(build_stack(&s));
  const TestFrame warmup = render_test_frame(hal::PixelFormat::kRgb565, 240, 240, 1);
  ASSERT_HAL_OK(
      s.display->write_rect(hal::Rect{0, 0, 240, 240}, warmup.bytes.data(), warmup.stride));
  const int64_t m0 = messages_so_far();
  int64_t sets0 = 0;
  {
    std::lock_guard<std::mutex> lock(rig().mutex);
    sets0 = rig().line_set_calls;
  }
  ASSERT_LINUX_OK(s.display->flush(), s.spi.last_error());
  const int64_t messages = messages_so_far() - m0;
  int64_t sets = 0;
  {
    std::lock_guard<std::mutex> lock(rig().mutex);
    sets = rig().line_set_calls - sets0;
  }
  const int64_t steps = fault == Fault::kDcLineSet ? sets : messages;
  ASSERT_GE(steps, 2) << fault_name(fault);
  uint32_t failures = 0;
  for (int64_t k = 0; k < steps; k += step_stride) {
    const std::string label = std::string(fault_name(fault)) + " at step " + std::to_string(k) +
                              " of " + std::to_string(steps);
    const TestFrame bad =
        render_test_frame(hal::PixelFormat::kRgb565, 240, 240, static_cast<uint32_t>(100 + k));
    ASSERT_HAL_OK(s.display->write_rect(hal::Rect{0, 0, 240, 240}, bad.bytes.data(), bad.stride));
    s.tracking->invalidate();  // a whole frame, so step k means the same in every round
    {
      std::lock_guard<std::mutex> lock(rig().mutex);
      const int64_t now = static_cast<int64_t>(rig().messages.size());
      if (fault == Fault::kEio) {
        rig().fail_message = now + k;
      } else if (fault == Fault::kShort) {
        rig().short_message = now + k;
      } else {
        rig().fail_line_set = rig().line_set_calls + k;
      }
    }
    const hal::Status failed = s.display->flush();
    {
      std::lock_guard<std::mutex> lock(rig().mutex);
      rig().fail_message = -1;
      rig().short_message = -1;
      rig().fail_line_set = -1;
    }
    if (fault == Fault::kShort && failed.ok()) {
      // Only multi-byte messages can be short; a 1-byte command at step k moved whole.
      continue;
    }
    ++failures;
    EXPECT_EQ(failed.code, hal::StatusCode::kIoError) << label;
    EXPECT_EQ(failed.detail, EIO) << label;
    const std::string report =
        fault == Fault::kDcLineSet ? s.pins.last_error() : s.spi.last_error();
    const std::string where = fault == Fault::kDcLineSet ? "gpiochip0:24" : "/dev/spidev0.0";
    EXPECT_NE(report.find(where), std::string::npos) << label << ": " << report;
    if (fault == Fault::kShort) {
      EXPECT_NE(report.find("moved"), std::string::npos) << label << ": " << report;
    }

    const uint64_t recovery_start = panel_bytes(s);
    const TestFrame next =
        render_test_frame(hal::PixelFormat::kRgb565, 240, 240, static_cast<uint32_t>(200 + k));
    ASSERT_HAL_OK(s.display->write_rect(hal::Rect{0, 0, 240, 240}, next.bytes.data(), next.stride));
    ASSERT_LINUX_OK(s.display->flush(), label + ": " + s.spi.last_error() + s.pins.last_error());
    EXPECT_TRUE(s.tracking->last_flush().full_frame) << label;
    const Comparison cmp = glass_vs(s, next, "fault-" + std::to_string(k));
    EXPECT_EQ(cmp.mismatched, 0u) << label << ": " << cmp.first_mismatch;
    expect_only_cut_short_errors(s, recovery_start, label);
    std::lock_guard<std::mutex> lock(rig().mutex);
    s.emulator->clear_errors();
  }
  EXPECT_GE(failures, 1u) << fault_name(fault);
  EXPECT_EQ(s.display->failed_flushes(), failures) << fault_name(fault);
}

TEST_F(SpiFaults, EioAtEveryMessageOfAFrame) { fault_at_every_step(Fault::kEio, 1); }

TEST_F(SpiFaults, ShortTransferAtEveryMessageOfAFrame) { fault_at_every_step(Fault::kShort, 1); }

TEST_F(SpiFaults, DcLineFailureAtEveryChangeOfAFrame) { fault_at_every_step(Fault::kDcLineSet, 1); }

// Each line request refused at open (EIO, EPERM): the error names the line and its role,
// and opening again after the fault clears gives a working stack and a complete frame.
TEST_F(SpiFaults, GpioRequestFailuresAtOpenThenRecovery) {
  struct Case {
    uint32_t line;
    const char* role;
    int error;
  };
  const Case cases[] = {
      {kDcLine, "D/C", EIO}, {kResetLine, "reset", EPERM}, {kBacklightLine, "backlight", EIO}};
  for (const Case& c : cases) {
    {
      // The kernel frees a line when its handle is closed; the emulation does not see that
      // close (no client-vanished for the handle nodes), so every case starts from a free chip.
      std::lock_guard<std::mutex> lock(rig().mutex);
      rig().requested.clear();
      rig().refuse_request.clear();
      rig().refuse_request[c.line] = c.error;
    }
    {
      GpiodPins pins;
      const hal::Status s = pins.open(default_pins());
      EXPECT_FALSE(s.ok()) << c.role;
      EXPECT_EQ(s.detail, c.error) << c.role << ": " << pins.last_error();
      EXPECT_NE(pins.last_error().find("gpiochip0:" + std::to_string(c.line)), std::string::npos)
          << pins.last_error();
      EXPECT_NE(pins.last_error().find(c.role), std::string::npos) << pins.last_error();
      EXPECT_FALSE(pins.has(hal::Pin::kDc) || pins.has(hal::Pin::kReset) ||
                   pins.has(hal::Pin::kBacklight))
          << c.role << ": a line stayed requested";
    }
  }
  {
    std::lock_guard<std::mutex> lock(rig().mutex);
    rig().refuse_request.clear();
    rig().requested.clear();
  }
  SpiStack s;
  ASSERT_NO_FATAL_FAILURE(build_stack(&s));
  const TestFrame f = render_test_frame(hal::PixelFormat::kRgb565, 240, 240, 7);
  ASSERT_HAL_OK(s.display->write_rect(hal::Rect{0, 0, 240, 240}, f.bytes.data(), f.stride));
  ASSERT_LINUX_OK(s.display->flush(), s.spi.last_error());
  const Comparison cmp = glass_vs(s, f, "after-gpio-faults");
  EXPECT_EQ(cmp.mismatched, 0u) << cmp.first_mismatch;
}

}  // namespace
}  // namespace fxr
