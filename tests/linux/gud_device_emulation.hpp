// The emulated GUD display of the USB tests, shared by gud_usb_test.cpp and
// usb_fault_injection_test.cpp (its own executable: one umockdev testbed per process). umockdev
// provides the USB device in sysfs (descriptors) and /dev/bus/usb/001/002, whose usbfs ioctls
// handle_usb answers the way the kernel does (SUBMITURB queues a URB after running the device
// on it, REAPURBNDELAY hands completed URBs back). The device side follows gud-pico: a 240x240
// panel offering RGB565 and XRGB8888, LZ4 optional, one connector, one preferred mode; it
// STALLs what it refuses and reports why in GET_STATUS.
// Fault hooks (all cleared by reset()): malformed or truncated replies, stalled SET_BUFFERs,
// an unplug (at a SET_BUFFER, with an optional replug after a delay, or at the Nth URB),
// halted bulk transfers (EPIPE), and a bulk transfer never completed until the host discards it.
#ifndef FXR_TESTS_LINUX_GUD_DEVICE_EMULATION_HPP
#define FXR_TESTS_LINUX_GUD_DEVICE_EMULATION_HPP

#include <gtest/gtest.h>
#include <linux/usbdevice_fs.h>
#include <sys/ioctl.h>
#include <umockdev.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "fxr/hal/usb/gud_flush.hpp"
#include "fxr/hal/usb/gud_protocol.hpp"
#include "shared_testbed.hpp"

namespace fxr::hal::gud::emulation {

inline constexpr int32_t kW = 240, kH = 240;

struct GudDeviceEmulation {
  std::mutex mutex;
  // Configuration / faults.
  bool lz4 = true;
  int descriptor_len = 30;
  bool bad_magic = false;
  int connectors_len = 5;
  int stall_set_buffer = 0;  // stall this many SET_BUFFER requests
  bool unplugged = false;
  int unplug_at_set_buffer = 0;  // unplug right after accepting this SET_BUFFER (1-based)
  int replug_after_ms = -1;      // then come back, fresh, after this long (< 0: never)
  std::chrono::steady_clock::time_point replug_at;
  int replugs = 0;
  int64_t unplug_at_urb = -1;  // the device goes away when URB number N is submitted
  int stall_bulk = 0;          // fail this many bulk OUT URBs with EPIPE (a halted endpoint)
  int swallow_bulk = 0;        // never complete this many bulk OUT URBs (until discarded)
  int64_t urbs = 0;            // URBs submitted since reset()
  UMockdevIoctlData* swallowed = nullptr;  // the URB left pending, for DISCARDURB
  // State.
  uint8_t status = kStatusOk;
  bool controller_on = false, display_on = false, committed = false;
  uint8_t format = 0;
  bool have_buffer = false;
  SetBuffer pending;
  std::vector<uint8_t> fb = std::vector<uint8_t>(kW * kH * 2, 0);  // RGB565 little-endian
  int bulk_bands = 0, compressed_bands = 0, set_buffers = 0;
  std::string error;                    // the first protocol error the device saw
  std::deque<UMockdevIoctlData*> done;  // completed URBs waiting for REAPURBNDELAY

  void reset() {
    std::lock_guard<std::mutex> lock(mutex);
    lz4 = true;
    descriptor_len = 30;
    bad_magic = false;
    connectors_len = 5;
    stall_set_buffer = 0;
    unplugged = false;
    unplug_at_set_buffer = 0;
    replug_after_ms = -1;
    replugs = 0;
    unplug_at_urb = -1;
    stall_bulk = 0;
    swallow_bulk = 0;
    urbs = 0;
    power_on();
  }
  // A device just plugged in: nothing enabled, RAM cleared.
  void power_on() {
    status = kStatusOk;
    controller_on = display_on = committed = false;
    format = 0;
    have_buffer = false;
    fb.assign(fb.size(), 0);
    bulk_bands = compressed_bands = set_buffers = 0;
    error.clear();
  }
  void check_replug() {
    if (unplugged && replug_after_ms >= 0 && std::chrono::steady_clock::now() >= replug_at) {
      unplugged = false;
      replug_after_ms = -1;
      ++replugs;
      const int bands = bulk_bands;
      power_on();
      bulk_bands = bands;
    }
  }
  void protocol_error(const std::string& e) {
    if (error.empty()) {
      error = e;
    }
  }

  // A control request: returns the reply length (IN) or 0, or -EPIPE to stall.
  int control(const uint8_t* setup, uint8_t* data, int capacity) {
    const uint8_t type = setup[0], req = setup[1];
    const uint16_t value = static_cast<uint16_t>(setup[2] | setup[3] << 8);
    const uint16_t len = static_cast<uint16_t>(setup[6] | setup[7] << 8);
    if ((type & 0x7F) != 0x41) {
      protocol_error("not a vendor/interface request");
      return -EPIPE;
    }
    const bool in = (type & 0x80) != 0;
    auto reply = [&](const std::vector<uint8_t>& bytes) {
      const int n = std::min<int>({static_cast<int>(bytes.size()), len, capacity});
      if (n > 0) {
        std::memcpy(data, bytes.data(), static_cast<size_t>(n));
      }
      status = kStatusOk;
      return n;
    };
    auto refuse = [&](uint8_t why) {
      status = why;
      return -EPIPE;
    };
    if (in) {
      switch (req) {
        case kGetStatus:
          return reply({status});
        case kGetDescriptor: {
          std::vector<uint8_t> d(30, 0);
          const uint32_t fields[] = {bad_magic ? 0xDEADBEEFu : kMagic};
          std::memcpy(d.data(), fields, 4);
          d[4] = 1;
          d[9] = lz4 ? kCompressionLz4 : 0;
          const uint32_t sizes[4] = {kW, kW, kH, kH};
          std::memcpy(d.data() + 14, &sizes[0], 4);
          std::memcpy(d.data() + 18, &sizes[1], 4);
          std::memcpy(d.data() + 22, &sizes[2], 4);
          std::memcpy(d.data() + 26, &sizes[3], 4);
          d.resize(static_cast<size_t>(descriptor_len));
          return reply(d);
        }
        case kGetFormats:
          return reply({kRgb565, kXrgb8888});
        case kGetProperties:
          return reply({});
        case kGetConnectors: {
          std::vector<uint8_t> c = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
          c.resize(static_cast<size_t>(connectors_len));
          return reply(c);
        }
        case kGetConnectorModes: {
          if (value != 0) {
            return refuse(kStatusProtocolError);
          }
          DisplayMode m;
          m.clock_khz = 3456;
          m.hdisplay = m.hsync_start = m.hsync_end = m.htotal = kW;
          m.vdisplay = m.vsync_start = m.vsync_end = m.vtotal = kH;
          m.flags = kModeFlagPreferred;
          const auto b = encode_mode(m);
          return reply(std::vector<uint8_t>(b.begin(), b.end()));
        }
        default:
          return refuse(kStatusRequestNotSupported);
      }
    }
    switch (req) {
      case kSetStateCheck: {
        if (len < kStateHeaderSize || data[4] != kW || data[12] != kH || data[25] != 0 ||
            (data[24] != kRgb565 && data[24] != kXrgb8888)) {
          return refuse(kStatusInvalidParameter);
        }
        format = data[24];
        status = kStatusOk;
        return 0;
      }
      case kSetStateCommit:
        committed = format != 0;
        status = committed ? kStatusOk : kStatusProtocolError;
        return committed ? 0 : -EPIPE;
      case kSetControllerEnable:
        controller_on = len == 1 && data[0] == 1;
        status = kStatusOk;
        return 0;
      case kSetDisplayEnable:
        display_on = len == 1 && data[0] == 1;
        status = kStatusOk;
        return 0;
      case kSetBuffer: {
        ++set_buffers;
        if (stall_set_buffer > 0) {
          --stall_set_buffer;
          return refuse(kStatusBusy);
        }
        if (len != kSetBufferSize || !committed) {
          protocol_error("SET_BUFFER before commit or with " + std::to_string(len) + " bytes");
          return refuse(kStatusProtocolError);
        }
        auto u32 = [&](int off) {
          uint32_t v;
          std::memcpy(&v, data + off, 4);
          return v;
        };
        pending = SetBuffer{u32(0), u32(4), u32(8), u32(12), u32(16), data[20], u32(21)};
        if (pending.x + pending.width > static_cast<uint32_t>(kW) ||
            pending.y + pending.height > static_cast<uint32_t>(kH) ||
            pending.length != pending.width * pending.height * 2) {
          protocol_error("SET_BUFFER outside the panel or with a wrong length");
          return refuse(kStatusInvalidParameter);
        }
        have_buffer = true;
        status = kStatusOk;
        if (set_buffers == unplug_at_set_buffer) {  // pulled out before the bulk data
          unplugged = true;
          unplug_at_set_buffer = 0;
          replug_at = std::chrono::steady_clock::now() + std::chrono::milliseconds(replug_after_ms);
        }
        return 0;
      }
      default:
        return refuse(kStatusRequestNotSupported);
    }
  }

  void bulk(const uint8_t* data, size_t len) {
    if (!have_buffer) {
      protocol_error("bulk data without SET_BUFFER");
      return;
    }
    have_buffer = false;
    std::vector<uint8_t> px;
    std::string e;
    if (!unpack_band(pending, data, len, &px, &e)) {
      protocol_error("band: " + e);
      return;
    }
    ++bulk_bands;
    compressed_bands += pending.compression != 0 ? 1 : 0;
    for (uint32_t r = 0; r < pending.height; ++r) {
      std::memcpy(fb.data() + ((pending.y + r) * kW + pending.x) * 2,
                  px.data() + r * pending.width * 2, pending.width * 2);
    }
  }
};

inline GudDeviceEmulation& gud() {
  static GudDeviceEmulation* d = new GudDeviceEmulation;  // outlives the testbed's worker thread
  return *d;
}

inline gboolean handle_usb(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer) {
  GudDeviceEmulation& d = gud();
  const unsigned long request = umockdev_ioctl_client_get_request(client);
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  std::lock_guard<std::mutex> lock(d.mutex);
  d.check_replug();
  switch (request) {
    case USBDEVFS_GET_CAPABILITIES: {
      g_autoptr(UMockdevIoctlData) c = umockdev_ioctl_data_resolve(arg, 0, 4, nullptr);
      const uint32_t caps = USBDEVFS_CAP_BULK_SCATTER_GATHER | USBDEVFS_CAP_BULK_CONTINUATION |
                            USBDEVFS_CAP_NO_PACKET_SIZE_LIM | USBDEVFS_CAP_ZERO_PACKET |
                            USBDEVFS_CAP_REAP_AFTER_DISCONNECT;
      std::memcpy(c->data, &caps, 4);
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    case USBDEVFS_GETDRIVER:
      umockdev_ioctl_client_complete(client, -1, ENODATA);  // no kernel driver bound
      return TRUE;
    case USBDEVFS_CLAIMINTERFACE:
    case USBDEVFS_RELEASEINTERFACE:
    case USBDEVFS_DISCONNECT_CLAIM:
    case USBDEVFS_CLEAR_HALT:
    case USBDEVFS_RESETEP:
      umockdev_ioctl_client_complete(client, d.unplugged ? -1 : 0, d.unplugged ? ENODEV : 0);
      return TRUE;
    case USBDEVFS_SUBMITURB: {
      if (d.urbs++ == d.unplug_at_urb) {
        d.unplugged = true;
      }
      if (d.unplugged) {
        umockdev_ioctl_client_complete(client, -1, ENODEV);
        return TRUE;
      }
      UMockdevIoctlData* urb_data =
          umockdev_ioctl_data_resolve(arg, 0, sizeof(usbdevfs_urb), nullptr);
      usbdevfs_urb urb;
      std::memcpy(&urb, urb_data->data, sizeof urb);
      const int buffer_length = urb.buffer_length;
      g_autoptr(UMockdevIoctlData) buf = umockdev_ioctl_data_resolve(
          urb_data, offsetof(usbdevfs_urb, buffer), static_cast<size_t>(buffer_length), nullptr);
      int status = 0, actual = 0;
      if (urb.type == USBDEVFS_URB_TYPE_CONTROL && buffer_length >= 8) {
        const int r = d.control(buf->data, buf->data + 8, buffer_length - 8);
        if (r < 0) {
          status = r;
        } else {
          actual = (buf->data[0] & 0x80) != 0 ? r : buffer_length - 8;  // OUT: all taken
        }
      } else if (urb.type == USBDEVFS_URB_TYPE_BULK && (urb.endpoint & 0x80) == 0) {
        if (d.swallow_bulk > 0 && d.swallowed == nullptr) {
          --d.swallow_bulk;
          d.swallowed = urb_data;  // completes only when the host discards it
          umockdev_ioctl_client_complete(client, 0, 0);
          return TRUE;
        }
        if (d.stall_bulk > 0) {
          --d.stall_bulk;
          status = -EPIPE;
        } else {
          d.bulk(buf->data, static_cast<size_t>(buffer_length));
          actual = buffer_length;
        }
      } else {
        status = -EPIPE;
      }
      usbdevfs_urb* live = reinterpret_cast<usbdevfs_urb*>(urb_data->data);
      live->status = status;
      live->actual_length = actual;
      d.done.push_back(urb_data);  // keeps the reference until reaped
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    case USBDEVFS_REAPURB:
    case USBDEVFS_REAPURBNDELAY: {
      if (d.done.empty()) {
        umockdev_ioctl_client_complete(client, -1, d.unplugged ? ENODEV : EAGAIN);
        return TRUE;
      }
      UMockdevIoctlData* urb_data = d.done.front();
      d.done.pop_front();
      g_autoptr(UMockdevIoctlData) ptr =
          umockdev_ioctl_data_resolve(arg, 0, sizeof(void*), nullptr);
      umockdev_ioctl_data_set_ptr(ptr, 0, urb_data);
      umockdev_ioctl_client_complete(client, 0, 0);
      g_object_unref(urb_data);
      return TRUE;
    }
    case USBDEVFS_DISCARDURB: {
      // URBs complete at once here, but for a swallowed one: the host gave up on it (its
      // timeout), so it is reaped as cancelled. The argument is the URB's address in the client.
      gulong urb_addr = 0;
      std::memcpy(&urb_addr, arg->data,
                  std::min(sizeof urb_addr, static_cast<size_t>(arg->data_len)));
      if (d.swallowed == nullptr || d.swallowed->client_addr != urb_addr) {
        umockdev_ioctl_client_complete(client, -1, EINVAL);
        return TRUE;
      }
      usbdevfs_urb* live = reinterpret_cast<usbdevfs_urb*>(d.swallowed->data);
      live->status = -ENOENT;
      live->actual_length = 0;
      d.done.push_back(d.swallowed);
      d.swallowed = nullptr;
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    default:
      umockdev_ioctl_client_complete(client, -1, ENOTTY);
      return TRUE;
  }
}

inline std::string hex(const std::vector<uint8_t>& bytes) {
  static const char digits[] = "0123456789abcdef";
  std::string s;
  for (const uint8_t b : bytes) {
    s += digits[b >> 4];
    s += digits[b & 15];
  }
  return s;
}

// Adds the GUD display (sysfs record, usbfs node and handle_usb) to the process's testbed;
// returns what failed (empty: all there).
inline std::string add_gud_device() {
  std::string errors;
  linux_test::attach_handler("/dev/bus/usb/001/002", G_CALLBACK(handle_usb), nullptr, nullptr,
                             &errors);
  // gud-pico: full speed, EP0 64 B, interface 0 vendor class, bulk OUT 0x03 (64 B).
  const std::vector<uint8_t> descriptors = {
      0x12, 0x01, 0x10, 0x01, 0x00, 0x00, 0x00, 0x40, 0x50,
      0x1d, 0x4d, 0x61, 0x00, 0x01, 0x01, 0x02, 0x03, 0x01,  // device
      0x09, 0x02, 0x19, 0x00, 0x01, 0x01, 0x00, 0x80, 0x32,  // configuration
      0x09, 0x04, 0x00, 0x00, 0x01, 0xff, 0x00, 0x00, 0x00,  // interface
      0x07, 0x05, 0x03, 0x02, 0x40, 0x00, 0x00};             // endpoint
  const std::string record =
      "P: /devices/pci0000:00/0000:00:14.0/usb1/1-1\n"
      "N: bus/usb/001/002\n"
      "E: SUBSYSTEM=usb\n"
      "E: DEVTYPE=usb_device\n"
      "E: DEVNAME=/dev/bus/usb/001/002\n"
      "E: BUSNUM=001\n"
      "E: DEVNUM=002\n"
      "A: busnum=1\\n\n"
      "A: devnum=2\\n\n"
      "A: speed=12\\n\n"
      "A: bConfigurationValue=1\\n\n"
      "H: descriptors=" +
      hex(descriptors) + "\n";
  linux_test::add_device(record, &errors);
  return errors;
}

// add_gud_device(), once per process (umockdev's worker keeps serving the node).
inline const std::string& gud_device_errors() {
  static const std::string* errors = new std::string(add_gud_device());
  return *errors;
}

// A whole frame in wire order (big-endian RGB565): a gradient, or noise (seeded) that LZ4
// cannot shrink.
inline std::vector<uint8_t> test_frame(uint32_t seed, bool noisy) {
  std::vector<uint8_t> f(kW * kH * 2);
  for (int32_t y = 0; y < kH; ++y) {
    for (int32_t x = 0; x < kW; ++x) {
      seed = seed * 1664525u + 1013904223u;
      const uint16_t v = noisy ? static_cast<uint16_t>(seed >> 16)
                               : static_cast<uint16_t>(((x >> 3) << 11) | ((y >> 2) << 5) | 9);
      f[(y * kW + x) * 2] = static_cast<uint8_t>(v >> 8);
      f[(y * kW + x) * 2 + 1] = static_cast<uint8_t>(v);
    }
  }
  return f;
}

// The device's little-endian frame buffer equals the big-endian frame.
inline bool arrived_intact(const std::vector<uint8_t>& frame) {
  std::lock_guard<std::mutex> lock(gud().mutex);
  for (size_t i = 0; i < frame.size(); i += 2) {
    if (gud().fb[i] != frame[i + 1] || gud().fb[i + 1] != frame[i]) {
      return false;
    }
  }
  return true;
}

// Every test starts with the device just plugged in and no fault armed.
class GudDeviceTest : public testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(gud_device_errors().empty()) << gud_device_errors();
    gud().reset();
  }
};

}  // namespace fxr::hal::gud::emulation

#endif  // FXR_TESTS_LINUX_GUD_DEVICE_EMULATION_HPP
