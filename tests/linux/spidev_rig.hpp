// The emulated kernel side of the SPI panel tests, shared by the backend tests
// (spidev_gpio_test.cpp) and the `fxr run` tests (run_spi_test.cpp): umockdev provides
// /dev/spidev0.0, /dev/gpiochip0 (and the line-handle nodes it hands out) with ioctl handlers
// that play the kernel's part:
//   * /dev/spidev0.0: SPI_IOC_WR_MODE / _BITS_PER_WORD / _MAX_SPEED_HZ and SPI_IOC_MESSAGE(n),
//     with spidev's rule that a message's transfers together hold at most bufsiz bytes
//     (EMSGSIZE otherwise); bufsiz is also published in /sys/module/spidev/parameters. Every
//     transmitted byte goes to the attached panel emulator with the D/C line's current level.
//   * /dev/gpiochip0 (GPIO uAPI v1, what libgpiod 1.6 uses): chip info, line info (with a
//     consumer for lines in use), line-handle requests answered with an fd on one of the
//     emulated /dev/gpiohandleN nodes, whose SET/GET_LINE_VALUES drive D/C, reset and backlight.
// Fault hooks (all cleared by reset_state()), shared by the backend tests and the fault
// injection test (spi_fault_injection_test.cpp, its own executable: one testbed per process):
// an errno on the Nth SPI message, one byte short on the Nth, a kernel bufsiz below the
// published one, EIO on the Nth line value change, a line request refused with an errno, a
// line held by another consumer.
#ifndef FXR_TESTS_LINUX_SPIDEV_RIG_HPP
#define FXR_TESTS_LINUX_SPIDEV_RIG_HPP

#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/gpio.h>
#include <linux/spi/spidev.h>
#include <sys/ioctl.h>
#include <time.h>
#include <umockdev.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "fxr/hal/bus.hpp"
#include "fxr/hal/linux/gpiod_pins.hpp"
#include "fxr/hal/linux/spidev_transport.hpp"
#include "fxr/host_sim/panels/panel_emulator.hpp"
#include "shared_testbed.hpp"

namespace fxr::linux_test {

using hal::linux_backend::GpiodPinsConfig;
using hal::linux_backend::GpioLine;
using hal::linux_backend::SpidevConfig;

inline constexpr size_t kBufsiz = 2048;  // not the default 4096: the transport must read sysfs
inline constexpr uint32_t kDcLine = 24;
inline constexpr uint32_t kResetLine = 25;
inline constexpr uint32_t kBacklightLine = 18;
inline constexpr uint32_t kChipLines = 58;
inline constexpr int kHandleNodes = 8;

inline uint64_t monotonic_ns() {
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
  // Fault hooks.
  int64_t fail_message = -1;  // index of the SPI message that fails with fail_errno
  int fail_errno = EIO;
  int64_t short_message = -1;              // index of the SPI message that moves one byte less
  size_t kernel_bufsiz = kBufsiz;          // what the emulated kernel accepts per message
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
    kernel_bufsiz = kBufsiz;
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

inline Rig& rig() {
  static Rig* r = new Rig;  // outlives the testbed's worker thread
  return *r;
}

inline void copy_name(char* dst, size_t size, const std::string& s) {
  std::memset(dst, 0, size);
  std::memcpy(dst, s.data(), std::min(s.size(), size - 1));
}

inline UMockdevIoctlData* resolve(UMockdevIoctlData* data, size_t offset, size_t len) {
  return umockdev_ioctl_data_resolve(data, offset, len, nullptr);
}

inline gboolean handle_spidev(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer) {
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
    if (total > r.kernel_bufsiz) {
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
    if (index == r.short_message && n == 1 && msg.lengths[0] > 1) {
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

inline gboolean handle_gpiochip(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer) {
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

inline gboolean handle_line_handle(UMockdevIoctlBase*, UMockdevIoctlClient* client,
                                   gpointer node_ptr) {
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

inline void handle_vanished(UMockdevIoctlBase*, UMockdevIoctlClient*, gpointer node_ptr) {
  // The client closed its line handle: the line is free again.
  Rig& r = rig();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.requested.erase(r.handle_line[GPOINTER_TO_INT(node_ptr)]);
}

// Adds the spidev, GPIO chip and line-handle nodes with their handlers to the process's
// testbed; returns what failed (empty: all there).
inline std::string add_spi_devices() {
  std::string errors;
  add_device(
      "P: /devices/platform/soc/fe204000.spi/spi_master/spi0/spi0.0/spidev/spidev0.0\n"
      "N: spidev0.0\n"
      "E: SUBSYSTEM=spidev\n"
      "E: DEVNAME=/dev/spidev0.0\n"
      "A: dev=153:0\\n\n",
      &errors);
  add_device(
      "P: /devices/platform/soc/fe200000.gpio/gpiochip0\n"
      "N: gpiochip0\n"
      "E: SUBSYSTEM=gpio\n"
      "E: DEVNAME=/dev/gpiochip0\n"
      "A: dev=254:0\\n\n",
      &errors);
  for (int i = 0; i < kHandleNodes; ++i) {
    add_device("P: /devices/virtual/fxr-gpiohandle/gpiohandle" + std::to_string(i) +
                   "\nN: gpiohandle" + std::to_string(i) +
                   "\nE: SUBSYSTEM=fxr-gpiohandle\nA: dev=240:" + std::to_string(i) + "\\n\n",
               &errors);
  }
  attach_handler("/dev/spidev0.0", G_CALLBACK(handle_spidev), nullptr, nullptr, &errors);
  attach_handler("/dev/gpiochip0", G_CALLBACK(handle_gpiochip), nullptr, nullptr, &errors);
  for (int i = 0; i < kHandleNodes; ++i) {
    attach_handler("/dev/gpiohandle" + std::to_string(i), G_CALLBACK(handle_line_handle),
                   G_CALLBACK(handle_vanished), GINT_TO_POINTER(i), &errors);
  }
  // spidev's module parameter, as /sys/module/spidev/parameters/bufsiz.
  gchar* root = umockdev_testbed_get_root_dir(shared_testbed());
  const std::filesystem::path params = std::filesystem::path(root) / "sys/module/spidev/parameters";
  g_free(root);
  std::error_code ec;
  std::filesystem::create_directories(params, ec);
  std::ofstream(params / "bufsiz") << kBufsiz << "\n";
  return errors;
}

// add_spi_devices(), once per process (umockdev's worker keeps serving the nodes).
inline const std::string& spi_device_errors() {
  static const std::string* errors = new std::string(add_spi_devices());
  return *errors;
}

inline GpiodPinsConfig default_pins() {
  GpiodPinsConfig c;
  c.dc = GpioLine{"gpiochip0", kDcLine};
  c.reset = GpioLine{"gpiochip0", kResetLine};
  c.backlight = GpioLine{"/dev/gpiochip0", kBacklightLine};
  return c;
}

inline SpidevConfig default_spi() {
  SpidevConfig c;
  c.path = "/dev/spidev0.0";
  c.mode = 3;
  c.speed_hz = 62'500'000;
  return c;
}

class LinuxSpi : public testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(spi_device_errors().empty()) << spi_device_errors();
    rig().reset_state();
  }
  void TearDown() override {
    std::lock_guard<std::mutex> lock(rig().mutex);
    rig().emulator = nullptr;
  }
};

}  // namespace fxr::linux_test

#endif  // FXR_TESTS_LINUX_SPIDEV_RIG_HPP
