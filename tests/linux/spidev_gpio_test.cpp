// hal/linux against emulated kernel interfaces: the real SpidevTransport, GpiodPins (libgpiod)
// and LinuxClock code (the stack of spi_panel_stack.hpp) issue their open()/ioctl() calls,
// umockdev routes them to the handlers of spidev_rig.hpp, which play the kernel's part and
// feed the ST7789 emulator.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "fxr/hal/linux/errno_text.hpp"
#include "fxr/hal/linux/gpiod_pins.hpp"
#include "fxr/hal/linux/spidev_transport.hpp"
#include "hal_test_support.hpp"
#include "spi_panel_stack.hpp"
#include "spidev_rig.hpp"

namespace fxr {
namespace {

using namespace linux_test;  // NOLINT(google-build-using-namespace): the rig's names
using hal::linux_backend::GpiodPins;
using hal::linux_backend::SpidevTransport;
using hal_test::Comparison;
using hal_test::render_test_frame;
using hal_test::TestFrame;

TEST_F(LinuxSpi, FrameArrivesIntactThroughSpidevAndGpiod) {
  SpiStack s;
  ASSERT_NO_FATAL_FAILURE(build_stack(&s));
  EXPECT_EQ(s.spi.max_transfer_bytes(), kBufsiz) << "bufsiz not read from sysfs";
  {
    std::lock_guard<std::mutex> lock(rig().mutex);
    EXPECT_EQ(rig().mode, 3);
    EXPECT_EQ(rig().bits, 8);
    EXPECT_EQ(rig().speed_hz, 62'500'000u);
  }

  const TestFrame first = render_test_frame(hal::PixelFormat::kRgb565, 240, 240, 11);
  ASSERT_HAL_OK(s.display->write_rect(hal::Rect{0, 0, 240, 240}, first.bytes.data(), first.stride));
  ASSERT_LINUX_OK(s.display->flush(), s.spi.last_error());
  Comparison cmp = glass_vs(s, first, "linux-first");
  EXPECT_GT(cmp.compared, 0u);
  EXPECT_EQ(cmp.mismatched, 0u) << cmp.first_mismatch;

  // A second frame differing in a few places goes out as damage rectangles.
  TestFrame second = first;
  for (int32_t y = 100; y < 140; ++y) {
    for (int32_t x = 30; x < 90; ++x) {
      second.set_raw(x, y, second.raw(x, y) ^ 0xFFFFu);
    }
  }
  second.set_raw(239, 239, 0x1234);
  ASSERT_HAL_OK(
      s.display->write_rect(hal::Rect{0, 0, 240, 240}, second.bytes.data(), second.stride));
  ASSERT_LINUX_OK(s.display->flush(), s.spi.last_error());
  EXPECT_FALSE(s.tracking->last_flush().full_frame);
  cmp = glass_vs(s, second, "linux-second");
  EXPECT_EQ(cmp.mismatched, 0u) << cmp.first_mismatch;

  std::lock_guard<std::mutex> lock(rig().mutex);
  Rig& r = rig();
  EXPECT_EQ(s.emulator->error_count(), 0u) << s.emulator->error_report();
  // Transfers never exceed bufsiz; every byte the transport sent reached the panel.
  uint64_t bytes = 0;
  for (const SpiMessage& m : r.messages) {
    EXPECT_EQ(m.error, 0);
    ASSERT_EQ(m.lengths.size(), 1u);
    EXPECT_LE(m.lengths[0], kBufsiz);
    EXPECT_GE(m.lengths[0], 1u);
    bytes += m.lengths[0];
  }
  EXPECT_EQ(bytes, s.spi.bytes_sent());
  EXPECT_EQ(bytes, s.emulator->bytes_received());
  EXPECT_GE(bytes, 2u * 240u * 240u);
  // D/C: low for exactly the one-byte DCS commands, high for parameters and pixels, and the
  // line is written only when the level changes.
  size_t commands = 0;
  for (size_t i = 0; i < r.messages.size(); ++i) {
    if (r.messages[i].dc == hal::DcLevel::kCommand) {
      EXPECT_EQ(r.messages[i].lengths[0], 1u) << "message " << i;
      ++commands;
    }
  }
  EXPECT_GT(commands, 6u);
  int last_dc = -1;
  uint32_t dc_writes = 0;
  for (const auto& [line, value] : r.line_sets) {
    if (line != kDcLine) {
      continue;
    }
    // The first write is the request's idle level, the second the bus's first (DcPinBus does
    // not know the idle level); from then on only changes.
    if (dc_writes > 1) {
      EXPECT_NE(value, last_dc) << "D/C written without a change (write " << dc_writes << ")";
    }
    last_dc = value;
    ++dc_writes;
  }
  EXPECT_EQ(dc_writes, s.bus->dc_changes() + 1u);
  EXPECT_EQ(s.pins.sets(hal::Pin::kDc), s.bus->dc_changes());
  uint32_t level_changes = 1;  // the bus's first write sets the line
  for (size_t i = 1; i < r.messages.size(); ++i) {
    level_changes += r.messages[i].dc != r.messages[i - 1].dc ? 1u : 0u;
  }
  EXPECT_EQ(s.bus->dc_changes(), level_changes);
  // A reset pulse (the emulator checked its length) and the backlight switched on by init.
  EXPECT_GE(s.pins.sets(hal::Pin::kReset), 2u);
  EXPECT_TRUE(s.emulator->backlight_on());
}

TEST_F(LinuxSpi, EioInMidFrameIsReportedAndTheNextFrameGoesOutWhole) {
  SpiStack s;
  ASSERT_NO_FATAL_FAILURE(build_stack(&s));
  const TestFrame first = render_test_frame(hal::PixelFormat::kRgb565, 240, 240, 21);
  ASSERT_HAL_OK(s.display->write_rect(hal::Rect{0, 0, 240, 240}, first.bytes.data(), first.stride));
  ASSERT_LINUX_OK(s.display->flush(), s.spi.last_error());

  const TestFrame second = render_test_frame(hal::PixelFormat::kRgb565, 240, 240, 22);
  {
    std::lock_guard<std::mutex> lock(rig().mutex);
    rig().fail_message = static_cast<int64_t>(rig().messages.size()) + 20;  // inside RAMWR
    rig().fail_errno = EIO;
  }
  ASSERT_HAL_OK(
      s.display->write_rect(hal::Rect{0, 0, 240, 240}, second.bytes.data(), second.stride));
  const hal::Status failed = s.display->flush();
  EXPECT_EQ(failed.code, hal::StatusCode::kIoError);
  EXPECT_EQ(failed.detail, EIO);
  EXPECT_NE(s.spi.last_error().find("/dev/spidev0.0"), std::string::npos) << s.spi.last_error();
  EXPECT_NE(s.spi.last_error().find("EIO"), std::string::npos) << s.spi.last_error();
  EXPECT_NE(s.spi.last_error().find("next frame is sent whole"), std::string::npos);
  EXPECT_EQ(s.display->failed_flushes(), 1u);

  // The next frame: one small change, but the whole frame goes out, and the glass is right.
  TestFrame third = second;
  third.set_raw(5, 5, 0xF800);
  ASSERT_HAL_OK(s.display->write_rect(hal::Rect{0, 0, 240, 240}, third.bytes.data(), third.stride));
  ASSERT_LINUX_OK(s.display->flush(), s.spi.last_error());
  EXPECT_TRUE(s.tracking->last_flush().full_frame);
  const Comparison cmp = glass_vs(s, third, "linux-after-eio");
  EXPECT_EQ(cmp.mismatched, 0u) << cmp.first_mismatch;
  std::lock_guard<std::mutex> lock(rig().mutex);
  EXPECT_EQ(s.emulator->error_count(), 0u) << s.emulator->error_report();
}

TEST_F(LinuxSpi, MissingSpidevNamesTheFix) {
  SpidevTransport spi;
  SpidevConfig c = default_spi();
  c.path = "/dev/spidev7.3";
  const hal::Status s = spi.open(c);
  EXPECT_EQ(s.code, hal::StatusCode::kIoError);
  EXPECT_EQ(s.detail, ENOENT);
  EXPECT_NE(spi.last_error().find("/dev/spidev7.3"), std::string::npos) << spi.last_error();
  EXPECT_NE(spi.last_error().find("enable SPI"), std::string::npos) << spi.last_error();
  EXPECT_FALSE(spi.is_open());
}

TEST_F(LinuxSpi, RefusedSettingsAndOversizedTransfers) {
  SpidevTransport spi;
  SpidevConfig c = default_spi();
  c.bits_per_word = 9;  // the emulated controller takes 8 only
  hal::Status s = spi.open(c);
  EXPECT_EQ(s.detail, EINVAL);
  EXPECT_NE(spi.last_error().find("9 bits per word"), std::string::npos) << spi.last_error();
  EXPECT_FALSE(spi.is_open());

  c = default_spi();
  c.speed_hz = 0;
  EXPECT_EQ(spi.open(c).code, hal::StatusCode::kInvalidArgument);

  // A bufsiz configured larger than the kernel's: the kernel's EMSGSIZE is explained.
  c = default_spi();
  c.bufsiz = 4 * kBufsiz;
  ASSERT_LINUX_OK(spi.open(c), spi.last_error());
  std::vector<uint8_t> big(2 * kBufsiz, 0x55);
  s = spi.transfer(big.data(), big.size());
  EXPECT_EQ(s.code, hal::StatusCode::kIoError);
  EXPECT_EQ(s.detail, EMSGSIZE);
  EXPECT_NE(spi.last_error().find("bufsiz"), std::string::npos) << spi.last_error();
  // Beyond the transport's own limit: refused before any ioctl.
  std::vector<uint8_t> huge(4 * kBufsiz + 2, 0);
  EXPECT_EQ(spi.transfer(huge.data(), huge.size()).code, hal::StatusCode::kInvalidArgument);
}

TEST_F(LinuxSpi, GpioLineInUseNamesTheHolder) {
  {
    std::lock_guard<std::mutex> lock(rig().mutex);
    rig().held_by_others[kBacklightLine] = "pwm-backlight";
  }
  GpiodPins pins;
  const hal::Status s = pins.open(default_pins());
  EXPECT_EQ(s.code, hal::StatusCode::kBusy);
  EXPECT_EQ(s.detail, EBUSY);
  EXPECT_NE(pins.last_error().find("gpiochip0:18"), std::string::npos) << pins.last_error();
  EXPECT_NE(pins.last_error().find("backlight"), std::string::npos) << pins.last_error();
  EXPECT_NE(pins.last_error().find("in use by 'pwm-backlight'"), std::string::npos)
      << pins.last_error();
  EXPECT_FALSE(pins.has(hal::Pin::kDc));  // nothing stays requested
}

TEST_F(LinuxSpi, GpioErrorsForMissingChipAndLine) {
  GpiodPins pins;
  GpiodPinsConfig c = default_pins();
  c.dc = GpioLine{"gpiochip5", kDcLine};
  hal::Status s = pins.open(c);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(pins.last_error().find("/dev/gpiochip5"), std::string::npos) << pins.last_error();
  EXPECT_NE(pins.last_error().find("gpiodetect"), std::string::npos) << pins.last_error();

  c = default_pins();
  c.reset = GpioLine{"gpiochip0", 99};
  s = pins.open(c);
  EXPECT_EQ(s.code, hal::StatusCode::kInvalidArgument);
  EXPECT_NE(pins.last_error().find("gpiochip0:99"), std::string::npos) << pins.last_error();
  EXPECT_NE(pins.last_error().find("of 58"), std::string::npos) << pins.last_error();
}

// Pure functions: no emulation needed.
TEST(LinuxMessages, ParseGpioLine) {
  GpioLine line;
  std::string error;
  ASSERT_TRUE(hal::linux_backend::parse_gpio_line("gpiochip0:24", &line, &error));
  EXPECT_EQ(line.chip, "gpiochip0");
  EXPECT_EQ(line.offset, 24u);
  EXPECT_EQ(line.chip_path(), "/dev/gpiochip0");
  ASSERT_TRUE(hal::linux_backend::parse_gpio_line("/dev/gpiochip4:7", &line, &error));
  EXPECT_EQ(line.chip_path(), "/dev/gpiochip4");
  for (const char* bad : {"gpiochip0", "gpiochip0:", ":3", "gpiochip0:x1", "gpiochip0:-1"}) {
    EXPECT_FALSE(hal::linux_backend::parse_gpio_line(bad, &line, &error)) << bad;
    EXPECT_FALSE(error.empty());
  }
}

TEST(LinuxMessages, ErrorsNameTheFix) {
  using hal::linux_backend::describe_gpio_error;
  using hal::linux_backend::describe_spidev_error;
  EXPECT_NE(describe_spidev_error("/dev/spidev0.0", "open", EACCES).find("group"),
            std::string::npos);
  EXPECT_NE(describe_spidev_error("/dev/spidev0.0", "open", ENOENT).find("dtparam=spi=on"),
            std::string::npos);
  EXPECT_NE(describe_spidev_error("/dev/spidev0.0", "x", EMSGSIZE).find("bufsiz"),
            std::string::npos);
  const GpioLine l{"gpiochip0", 24};
  EXPECT_NE(describe_gpio_error(l, "D/C", "request", EACCES).find("gpio $USER"), std::string::npos);
  EXPECT_NE(describe_gpio_error(l, "D/C", "request", EBUSY).find("another user"),
            std::string::npos);
  EXPECT_EQ(hal::linux_backend::errno_text(EIO), std::string(std::strerror(EIO)) + " (EIO)");
}

}  // namespace
}  // namespace fxr
