// Fault injection through the emulated USB stack: the GUD client (hal/usb) on real libusb
// against the emulated GUD display of gud_usb_test.cpp (copied here with more faults; one
// umockdev testbed per process, so this is its own executable). Faults at every step of a
// frame: the device unplugged at each URB of a flush, a halted bulk endpoint (STALL), a bulk
// transfer the device never completes (the host's timeout), a stalled SET_BUFFER. After each,
// the client reports what happened, and the next frame (after a replug where the device went
// away) arrives whole on the emulated device.
#include <gtest/gtest.h>
#include <linux/usbdevice_fs.h>
#include <sys/ioctl.h>
#include <umockdev.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "fxr/hal/usb/gud_client.hpp"
#include "fxr/hal/usb/gud_flush.hpp"
#include "fxr/hal/usb/gud_protocol.hpp"

namespace fxr::hal::gud {
namespace {

constexpr int32_t kW = 240, kH = 240;

struct GudDeviceEmulation {
  std::mutex mutex;
  // Configuration / faults.
  bool lz4 = true;
  int descriptor_len = 30;
  bool bad_magic = false;
  int connectors_len = 5;
  int stall_set_buffer = 0;  // stall this many SET_BUFFER requests
  bool unplugged = false;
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
    unplug_at_urb = -1;
    stall_bulk = 0;
    swallow_bulk = 0;
    urbs = 0;
    status = kStatusOk;
    controller_on = display_on = committed = false;
    format = 0;
    have_buffer = false;
    fb.assign(fb.size(), 0);
    bulk_bands = compressed_bands = set_buffers = 0;
    error.clear();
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

GudDeviceEmulation& gud() {
  static GudDeviceEmulation* d = new GudDeviceEmulation;
  return *d;
}

gboolean handle_usb(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer) {
  GudDeviceEmulation& d = gud();
  const unsigned long request = umockdev_ioctl_client_get_request(client);
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  std::lock_guard<std::mutex> lock(d.mutex);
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
      // The host gave up on the swallowed URB (its timeout): it is reaped as cancelled.
      // The argument is the URB's address in the client.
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

std::string hex(const std::vector<uint8_t>& bytes) {
  static const char digits[] = "0123456789abcdef";
  std::string s;
  for (const uint8_t b : bytes) {
    s += digits[b >> 4];
    s += digits[b & 15];
  }
  return s;
}

class UsbTestbed {
 public:
  static UsbTestbed& get() {
    static UsbTestbed* tb = new UsbTestbed;
    return *tb;
  }
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

 private:
  UsbTestbed() {
    tb_ = umockdev_testbed_new();
    handler_ = umockdev_ioctl_base_new();
    g_signal_connect(handler_, "handle-ioctl", G_CALLBACK(handle_usb), nullptr);
    GError* error = nullptr;
    if (!umockdev_testbed_attach_ioctl(tb_, "/dev/bus/usb/001/002", handler_, &error)) {
      error_ = std::string("attach: ") + (error != nullptr ? error->message : "?");
      g_clear_error(&error);
    }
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
    if (!umockdev_testbed_add_from_string(tb_, record.c_str(), &error)) {
      error_ += std::string("add: ") + (error != nullptr ? error->message : "?");
      g_clear_error(&error);
    }
  }
  UMockdevTestbed* tb_ = nullptr;
  UMockdevIoctlBase* handler_ = nullptr;
  std::string error_;
};

std::vector<uint8_t> test_frame(uint32_t seed, bool noisy) {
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
bool arrived_intact(const std::vector<uint8_t>& frame) {
  std::lock_guard<std::mutex> lock(gud().mutex);
  for (size_t i = 0; i < frame.size(); i += 2) {
    if (gud().fb[i] != frame[i + 1] || gud().fb[i + 1] != frame[i]) {
      return false;
    }
  }
  return true;
}

class GudFaults : public testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(UsbTestbed::get().ok()) << UsbTestbed::get().error();
    gud().reset();
  }
};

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
