// Fault injection through the emulated kernel interfaces of the SPI panel path: the real
// SpidevTransport and GpiodPins (libgpiod) against the spidev and GPIO chardev emulations of
// spidev_gpio_test.cpp (copied here with more faults; one umockdev testbed per process, so
// this is its own executable), feeding the ST7789 emulator. Faults at every step of a frame:
// EIO on each SPI message of a flush, a short transfer on each, a failed D/C line change at
// each, and line requests refused at open. After each, the stack reports the fault naming
// the device, and the next frame (sent whole) is complete on the emulated glass.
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
  int64_t short_message = -1;              // index of the SPI message that moves one byte less
  int64_t line_set_calls = 0;              // GPIOHANDLE_SET_LINE_VALUES calls so far
  int64_t fail_line_set = -1;              // index of the SET_LINE_VALUES call that fails with EIO
  std::map<uint32_t, int> refuse_request;  // line -> errno for GPIO_GET_LINEHANDLE_IOCTL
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
    short_message = -1;
    line_set_calls = 0;
    fail_line_set = -1;
    refuse_request.clear();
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
    // A short transfer: the controller clocked out all but the last byte.
    const bool short_transfer = index == r.short_message && n == 1 && msg.lengths[0] > 1;
    if (short_transfer) {
      msg.lengths[0] -= 1;
      total -= 1;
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
      if (auto refused = r.refuse_request.find(line); refused != r.refuse_request.end()) {
        umockdev_ioctl_client_complete(client, -1, refused->second);
        return TRUE;
      }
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
      if (r.line_set_calls++ == r.fail_line_set) {
        umockdev_ioctl_client_complete(client, -1, EIO);  // the line's value did not change
        return TRUE;
      }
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

class SpiFaults : public testing::Test {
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
