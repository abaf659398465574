// hal/linux against emulated kernel interfaces: the real SpidevTransport, GpiodPins (libgpiod)
// and LinuxClock code issue their open()/ioctl() calls, umockdev routes them to the handlers
// below, and those play the kernel's part:
//   * /dev/spidev0.0: SPI_IOC_WR_MODE / _BITS_PER_WORD / _MAX_SPEED_HZ and SPI_IOC_MESSAGE(n),
//     with spidev's rule that a message's transfers together hold at most bufsiz bytes
//     (EMSGSIZE otherwise); bufsiz is also published in /sys/module/spidev/parameters. Every
//     transmitted byte goes to the ST7789 emulator with the D/C line's current level.
//   * /dev/gpiochip0 (GPIO uAPI v1, what libgpiod 1.6 uses): chip info, line info (with a
//     consumer for lines in use), line-handle requests answered with an fd on one of the
//     emulated /dev/gpiohandleN nodes, whose SET/GET_LINE_VALUES drive D/C, reset and backlight.
// Faults are injected by the test: EIO on the Nth SPI message, a line held by another consumer.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/gpio.h>
#include <linux/spi/spidev.h>
#include <sys/ioctl.h>
#include <time.h>
#include <umockdev.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "fxr/hal/damage_tracking_display.hpp"
#include "fxr/hal/dc_pin_bus.hpp"
#include "fxr/hal/linux/errno_text.hpp"
#include "fxr/hal/linux/gpiod_pins.hpp"
#include "fxr/hal/linux/linux_clock.hpp"
#include "fxr/hal/linux/resync_display.hpp"
#include "fxr/hal/linux/spidev_transport.hpp"
#include "fxr/host_sim/panels/emulator_catalog.hpp"
#include "fxr/host_sim/panels/panel_catalog.hpp"
#include "hal_test_support.hpp"

// ASSERT_HAL_OK with the backend's message.
#define ASSERT_LINUX_OK(expr, message)                                                  \
  do {                                                                                  \
    const ::fxr::hal::Status s_ = (expr);                                               \
    ASSERT_TRUE(s_.ok()) << #expr << " -> " << ::fxr::hal_test::status_text(s_) << ": " \
                         << (message);                                                  \
  } while (false)

namespace fxr {
namespace {

using hal::linux_backend::GpiodPins;
using hal::linux_backend::GpiodPinsConfig;
using hal::linux_backend::GpioLine;
using hal::linux_backend::LinuxClock;
using hal::linux_backend::ResyncDisplay;
using hal::linux_backend::SpidevConfig;
using hal::linux_backend::SpidevTransport;
using hal_test::compare_glass;
using hal_test::Comparison;
using hal_test::render_test_frame;
using hal_test::TestFrame;

constexpr size_t kBufsiz = 2048;  // not the default 4096: the transport must read sysfs
constexpr uint32_t kDcLine = 24;
constexpr uint32_t kResetLine = 25;
constexpr uint32_t kBacklightLine = 18;
constexpr uint32_t kChipLines = 58;
constexpr int kHandleNodes = 8;

uint64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1'000'000'000u + static_cast<uint64_t>(ts.tv_nsec);
}

// One SPI_IOC_MESSAGE as the emulated kernel saw it.
struct SpiMessage {
  hal::DcLevel dc;
  std::vector<uint32_t> lengths;
  int error;  // errno given back, 0 on success
};

// The emulated hardware. Handlers run on umockdev's worker thread while the client blocks.
struct Rig {
  std::mutex mutex;
  host_sim::PanelEmulator* emulator = nullptr;
  hal::DcLevel dc = hal::DcLevel::kCommand;
  std::vector<SpiMessage> messages;
  std::vector<std::pair<uint32_t, int>> line_sets;  // (line, value), in order
  uint8_t mode = 0;
  uint8_t bits = 8;
  uint32_t speed_hz = 0;
  int64_t fail_message = -1;  // index of the SPI message that fails with fail_errno
  int fail_errno = EIO;
  std::map<uint32_t, std::string> held_by_others;  // line -> consumer
  std::map<uint32_t, std::string> requested;       // line -> our consumer label
  int next_handle = 0;
  uint32_t handle_line[kHandleNodes] = {};

  void reset_state() {
    std::lock_guard<std::mutex> lock(mutex);
    emulator = nullptr;
    dc = hal::DcLevel::kCommand;
    messages.clear();
    line_sets.clear();
    fail_message = -1;
    fail_errno = EIO;
    held_by_others.clear();
    requested.clear();
  }
  void drive_line(uint32_t line, int value) {
    line_sets.emplace_back(line, value);
    const hal::Level level = value != 0 ? hal::Level::kHigh : hal::Level::kLow;
    if (line == kDcLine) {
      dc = value != 0 ? hal::DcLevel::kData : hal::DcLevel::kCommand;
    } else if (line == kResetLine && emulator != nullptr) {
      emulator->set_pin(hal::Pin::kReset, level, monotonic_ns());
    } else if (line == kBacklightLine && emulator != nullptr) {
      emulator->set_pin(hal::Pin::kBacklight, level, monotonic_ns());
    }
  }
};

Rig& rig() {
  static Rig* r = new Rig;  // outlives the testbed's worker thread
  return *r;
}

void copy_name(char* dst, size_t size, const std::string& s) {
  std::memset(dst, 0, size);
  std::memcpy(dst, s.data(), std::min(s.size(), size - 1));
}

UMockdevIoctlData* resolve(UMockdevIoctlData* data, size_t offset, size_t len) {
  return umockdev_ioctl_data_resolve(data, offset, len, nullptr);
}

gboolean handle_spidev(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer) {
  Rig& r = rig();
  const unsigned long request = umockdev_ioctl_client_get_request(client);
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  std::lock_guard<std::mutex> lock(r.mutex);
  if (_IOC_TYPE(request) == SPI_IOC_MAGIC && _IOC_NR(request) == 0 &&
      _IOC_DIR(request) == _IOC_WRITE) {
    const size_t size = _IOC_SIZE(request);
    const size_t n = size / sizeof(spi_ioc_transfer);
    if (n == 0 || size % sizeof(spi_ioc_transfer) != 0) {
      umockdev_ioctl_client_complete(client, -1, EINVAL);
      return TRUE;
    }
    g_autoptr(UMockdevIoctlData) xfers = resolve(arg, 0, size);
    SpiMessage msg{r.dc, {}, 0};
    size_t total = 0;
    for (size_t i = 0; i < n; ++i) {  // lengths first: resolving rewrites the pointer fields
      spi_ioc_transfer t;
      std::memcpy(&t, xfers->data + i * sizeof t, sizeof t);
      msg.lengths.push_back(t.len);
      total += t.len;
    }
    const int64_t index = static_cast<int64_t>(r.messages.size());
    if (total > kBufsiz) {
      msg.error = EMSGSIZE;
    } else if (index == r.fail_message) {
      msg.error = r.fail_errno;
    }
    if (msg.error != 0) {
      r.messages.push_back(msg);
      umockdev_ioctl_client_complete(client, -1, msg.error);
      return TRUE;
    }
    for (size_t i = 0; i < n; ++i) {
      if (msg.lengths[i] == 0) {
        continue;
      }
      spi_ioc_transfer t;
      std::memcpy(&t, xfers->data + i * sizeof t, sizeof t);
      if (t.tx_buf == 0) {
        continue;  // zeros shifted out; nothing the test sends
      }
      g_autoptr(UMockdevIoctlData) tx = resolve(
          xfers, i * sizeof(spi_ioc_transfer) + offsetof(spi_ioc_transfer, tx_buf), msg.lengths[i]);
      if (r.emulator != nullptr) {
        r.emulator->receive(r.dc, tx->data, msg.lengths[i], monotonic_ns());
      }
    }
    r.messages.push_back(msg);
    umockdev_ioctl_client_complete(client, static_cast<glong>(total), 0);
    return TRUE;
  }
  switch (request) {
    case SPI_IOC_WR_MODE: {
      g_autoptr(UMockdevIoctlData) d = resolve(arg, 0, 1);
      r.mode = d->data[0];
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    case SPI_IOC_WR_BITS_PER_WORD: {
      g_autoptr(UMockdevIoctlData) d = resolve(arg, 0, 1);
      const uint8_t bits = d->data[0];
      if (bits != 8 && bits != 0) {
        umockdev_ioctl_client_complete(client, -1, EINVAL);  // a BCM2835: 8 bits only
        return TRUE;
      }
      r.bits = bits;
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    case SPI_IOC_WR_MAX_SPEED_HZ: {
      g_autoptr(UMockdevIoctlData) d = resolve(arg, 0, 4);
      uint32_t speed;
      std::memcpy(&speed, d->data, 4);
      if (speed == 0) {
        umockdev_ioctl_client_complete(client, -1, EINVAL);
        return TRUE;
      }
      r.speed_hz = speed;
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    default:
      umockdev_ioctl_client_complete(client, -1, ENOTTY);
      return TRUE;
  }
}

gboolean handle_gpiochip(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer) {
  Rig& r = rig();
  const unsigned long request = umockdev_ioctl_client_get_request(client);
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  std::lock_guard<std::mutex> lock(r.mutex);
  switch (request) {
    case GPIO_GET_CHIPINFO_IOCTL: {
      g_autoptr(UMockdevIoctlData) d = resolve(arg, 0, sizeof(gpiochip_info));
      gpiochip_info info;
      std::memset(&info, 0, sizeof info);
      copy_name(info.name, sizeof info.name, "gpiochip0");
      copy_name(info.label, sizeof info.label, "pinctrl-bcm2711");
      info.lines = kChipLines;
      std::memcpy(d->data, &info, sizeof info);
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    case GPIO_GET_LINEINFO_IOCTL: {
      g_autoptr(UMockdevIoctlData) d = resolve(arg, 0, sizeof(gpioline_info));
      gpioline_info info;
      std::memcpy(&info, d->data, sizeof info);
      if (info.line_offset >= kChipLines) {
        umockdev_ioctl_client_complete(client, -1, EINVAL);
        return TRUE;
      }
      const uint32_t offset = info.line_offset;
      std::memset(&info, 0, sizeof info);
      info.line_offset = offset;
      copy_name(info.name, sizeof info.name, "GPIO" + std::to_string(offset));
      if (auto other = r.held_by_others.find(offset); other != r.held_by_others.end()) {
        info.flags = GPIOLINE_FLAG_KERNEL;
        copy_name(info.consumer, sizeof info.consumer, other->second);
      } else if (auto mine = r.requested.find(offset); mine != r.requested.end()) {
        info.flags = GPIOLINE_FLAG_KERNEL | GPIOLINE_FLAG_IS_OUT;
        copy_name(info.consumer, sizeof info.consumer, mine->second);
      }
      std::memcpy(d->data, &info, sizeof info);
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    case GPIO_GET_LINEHANDLE_IOCTL: {
      g_autoptr(UMockdevIoctlData) d = resolve(arg, 0, sizeof(gpiohandle_request));
      gpiohandle_request req;
      std::memcpy(&req, d->data, sizeof req);
      if (req.lines != 1 || req.lineoffsets[0] >= kChipLines) {
        umockdev_ioctl_client_complete(client, -1, EINVAL);  // the backend asks one line each
        return TRUE;
      }
      const uint32_t line = req.lineoffsets[0];
      if (r.held_by_others.count(line) != 0 || r.requested.count(line) != 0) {
        umockdev_ioctl_client_complete(client, -1, EBUSY);
        return TRUE;
      }
      if ((req.flags & GPIOHANDLE_REQUEST_OUTPUT) == 0) {
        umockdev_ioctl_client_complete(client, -1, EINVAL);
        return TRUE;
      }
      const int node = r.next_handle++ % kHandleNodes;
      const std::string path = "/dev/gpiohandle" + std::to_string(node);
      const int fd = open(path.c_str(), O_RDWR | O_CLOEXEC);
      if (fd < 0) {
        umockdev_ioctl_client_complete(client, -1, EMFILE);
        return TRUE;
      }
      r.handle_line[node] = line;
      r.requested[line] =
          std::string(req.consumer_label, strnlen(req.consumer_label, sizeof req.consumer_label));
      r.drive_line(line, req.default_values[0]);
      req.fd = fd;
      std::memcpy(d->data, &req, sizeof req);
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    default:
      umockdev_ioctl_client_complete(client, -1, ENOTTY);
      return TRUE;
  }
}

gboolean handle_line_handle(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer node_ptr) {
  Rig& r = rig();
  const int node = GPOINTER_TO_INT(node_ptr);
  const unsigned long request = umockdev_ioctl_client_get_request(client);
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  std::lock_guard<std::mutex> lock(r.mutex);
  const uint32_t line = r.handle_line[node];
  switch (request) {
    case GPIOHANDLE_SET_LINE_VALUES_IOCTL: {
      g_autoptr(UMockdevIoctlData) d = resolve(arg, 0, sizeof(gpiohandle_data));
      r.drive_line(line, d->data[0]);
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    case GPIOHANDLE_GET_LINE_VALUES_IOCTL: {
      g_autoptr(UMockdevIoctlData) d = resolve(arg, 0, sizeof(gpiohandle_data));
      std::memset(d->data, 0, sizeof(gpiohandle_data));
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    default:
      umockdev_ioctl_client_complete(client, -1, ENOTTY);
      return TRUE;
  }
}

void handle_vanished(UMockdevIoctlBase*, UMockdevIoctlClient*, gpointer node_ptr) {
  // The client closed its line handle: the line is free again.
  Rig& r = rig();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.requested.erase(r.handle_line[GPOINTER_TO_INT(node_ptr)]);
}

class Testbed {
 public:
  static Testbed& get() {
    static Testbed* tb = new Testbed;  // one per process; umockdev's worker keeps running
    return *tb;
  }
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

 private:
  Testbed() {
    tb_ = umockdev_testbed_new();
    add("P: /devices/platform/soc/fe204000.spi/spi_master/spi0/spi0.0/spidev/spidev0.0\n"
        "N: spidev0.0\n"
        "E: SUBSYSTEM=spidev\n"
        "E: DEVNAME=/dev/spidev0.0\n"
        "A: dev=153:0\\n\n");
    add("P: /devices/platform/soc/fe200000.gpio/gpiochip0\n"
        "N: gpiochip0\n"
        "E: SUBSYSTEM=gpio\n"
        "E: DEVNAME=/dev/gpiochip0\n"
        "A: dev=254:0\\n\n");
    for (int i = 0; i < kHandleNodes; ++i) {
      add("P: /devices/virtual/fxr-gpiohandle/gpiohandle" + std::to_string(i) + "\nN: gpiohandle" +
          std::to_string(i) + "\nE: SUBSYSTEM=fxr-gpiohandle\nA: dev=240:" + std::to_string(i) +
          "\\n\n");
    }
    attach("/dev/spidev0.0", G_CALLBACK(handle_spidev), nullptr, nullptr);
    attach("/dev/gpiochip0", G_CALLBACK(handle_gpiochip), nullptr, nullptr);
    for (int i = 0; i < kHandleNodes; ++i) {
      attach("/dev/gpiohandle" + std::to_string(i), G_CALLBACK(handle_line_handle),
             G_CALLBACK(handle_vanished), GINT_TO_POINTER(i));
    }
    // spidev's module parameter, as /sys/module/spidev/parameters/bufsiz.
    gchar* root = umockdev_testbed_get_root_dir(tb_);
    const std::filesystem::path params =
        std::filesystem::path(root) / "sys/module/spidev/parameters";
    g_free(root);
    std::error_code ec;
    std::filesystem::create_directories(params, ec);
    std::ofstream(params / "bufsiz") << kBufsiz << "\n";
  }

  void add(const std::string& record) {
    GError* error = nullptr;
    if (!umockdev_testbed_add_from_string(tb_, record.c_str(), &error)) {
      error_ += std::string("add device: ") + (error != nullptr ? error->message : "?") + "\n";
      g_clear_error(&error);
    }
  }
  void attach(const std::string& node, GCallback ioctl_cb, GCallback vanished_cb, gpointer data) {
    UMockdevIoctlBase* handler =
        UMOCKDEV_IOCTL_BASE(g_object_new(UMOCKDEV_TYPE_IOCTL_BASE, nullptr));
    g_signal_connect(handler, "handle-ioctl", ioctl_cb, data);
    if (vanished_cb != nullptr) {
      g_signal_connect(handler, "client-vanished", vanished_cb, data);
    }
    GError* error = nullptr;
    if (!umockdev_testbed_attach_ioctl(tb_, node.c_str(), handler, &error)) {
      error_ += "attach " + node + ": " + (error != nullptr ? error->message : "?") + "\n";
      g_clear_error(&error);
    }
    handlers_.push_back(handler);
  }

  UMockdevTestbed* tb_ = nullptr;
  std::vector<UMockdevIoctlBase*> handlers_;
  std::string error_;
};

GpiodPinsConfig default_pins() {
  GpiodPinsConfig c;
  c.dc = GpioLine{"gpiochip0", kDcLine};
  c.reset = GpioLine{"gpiochip0", kResetLine};
  c.backlight = GpioLine{"/dev/gpiochip0", kBacklightLine};
  return c;
}

SpidevConfig default_spi() {
  SpidevConfig c;
  c.path = "/dev/spidev0.0";
  c.mode = 3;
  c.speed_hz = 62'500'000;
  return c;
}

class LinuxSpi : public testing::Test {
 protected:
  void SetUp() override {
    Testbed& tb = Testbed::get();
    ASSERT_TRUE(tb.ok()) << tb.error();
    rig().reset_state();
  }
  void TearDown() override {
    std::lock_guard<std::mutex> lock(rig().mutex);
    rig().emulator = nullptr;
  }
};

// The stack of `fxr run --display st7789-240x240 --spi /dev/spidev0.0 --dc gpiochip0:24
// --reset gpiochip0:25 --backlight gpiochip0:18 --speed 62500000 --rotate 90`.
struct SpiStack {
  std::unique_ptr<host_sim::PanelEmulator> emulator;
  SpidevTransport spi;
  GpiodPins pins;
  LinuxClock clock;
  std::unique_ptr<hal::DcPinBus> bus;
  std::unique_ptr<host_sim::PanelDriver> driver;
  std::vector<uint8_t> framebuffer;
  std::unique_ptr<hal::DamageTrackingDisplay> tracking;
  std::unique_ptr<ResyncDisplay> display;
  hal::Rotation rotation = hal::Rotation::k90;
};

void build_stack(SpiStack* s) {
  const host_sim::EmulatorModule* module = host_sim::find_emulator_module("st7789-240x240");
  ASSERT_NE(module, nullptr);
  s->emulator = host_sim::make_emulator(*module);
  s->emulator->set_backlight_wired(true);
  {
    std::lock_guard<std::mutex> lock(rig().mutex);
    rig().emulator = s->emulator.get();
  }
  ASSERT_LINUX_OK(s->spi.open(default_spi()), s->spi.last_error());
  ASSERT_LINUX_OK(s->pins.open(default_pins()), s->pins.last_error());
  s->bus = std::make_unique<hal::DcPinBus>(s->spi, s->pins);
  hal::PanelOptions options;
  ASSERT_TRUE(host_sim::default_panel_options("st7789-240x240", &options));
  options.rotation = s->rotation;
  s->driver = host_sim::make_panel_driver(
      "st7789-240x240", hal::PanelIo{s->bus.get(), &s->pins, &s->clock}, &options);
  ASSERT_NE(s->driver, nullptr);
  hal::Panel& panel = s->driver->panel();
  ASSERT_LINUX_OK(panel.init(), s->spi.last_error() + s->pins.last_error());
  s->framebuffer.assign(hal::DamageTrackingDisplay::required_bytes(panel), 0);
  s->tracking = std::make_unique<hal::DamageTrackingDisplay>(
      panel, s->framebuffer.data(), static_cast<uint32_t>(s->framebuffer.size()));
  s->display = std::make_unique<ResyncDisplay>(*s->tracking);
}

Comparison glass_vs(const SpiStack& s, const TestFrame& f, const std::string& label) {
  std::lock_guard<std::mutex> lock(rig().mutex);
  return compare_glass(*s.emulator, f, s.rotation, label);
}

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
