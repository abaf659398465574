// The GUD client (hal/usb) running real libusb 1.0 against an emulated GUD display: umockdev
// provides the USB device in sysfs (descriptors) and /dev/bus/usb/001/002, whose usbfs ioctls
// the handler below answers the way the kernel does (SUBMITURB queues a URB after running the
// device on it, REAPURBNDELAY hands completed URBs back). The device side follows gud-pico:
// a 240x240 panel offering RGB565 and XRGB8888, LZ4 optional, one connector, one preferred
// mode; it STALLs what it refuses and reports why in GET_STATUS. Faults the test injects:
// malformed or truncated replies, a stalled SET_BUFFER, and an unplug.
#include <gtest/gtest.h>
#include <linux/usbdevice_fs.h>
#include <sys/ioctl.h>
#include <umockdev.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "frame_renderer.hpp"
#include "fxr/hal/usb/gud_client.hpp"
#include "fxr/hal/usb/gud_flush.hpp"
#include "fxr/hal/usb/gud_protocol.hpp"
#include "fxr/scene/fixed_scene.hpp"
#include "fxr/scene/scene_renderer.hpp"
#include "fxr_binary.hpp"
#include "run_command.hpp"
#include "scene_source.hpp"
#include "shared_testbed.hpp"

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
  int unplug_at_set_buffer = 0;  // unplug right after accepting this SET_BUFFER (1-based)
  int replug_after_ms = -1;      // then come back, fresh, after this long (< 0: never)
  std::chrono::steady_clock::time_point replug_at;
  int replugs = 0;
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

GudDeviceEmulation& gud() {
  static GudDeviceEmulation* d = new GudDeviceEmulation;
  return *d;
}

gboolean handle_usb(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer) {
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
        d.bulk(buf->data, static_cast<size_t>(buffer_length));
        actual = buffer_length;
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
    case USBDEVFS_DISCARDURB:
      umockdev_ioctl_client_complete(client, -1, EINVAL);  // URBs complete at once here
      return TRUE;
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
    tb_ = fxr::linux_test::shared_testbed();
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

class GudUsb : public testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(UsbTestbed::get().ok()) << UsbTestbed::get().error();
    gud().reset();
  }
};

TEST_F(GudUsb, ProbeEnableAndFramesArriveIntactPlainAndLz4) {
  for (const bool lz4 : {true, false}) {
    gud().reset();
    gud().lz4 = lz4;
    GudClient client;
    ASSERT_TRUE(client.open().ok()) << client.last_error();
    EXPECT_EQ(client.device().format, kRgb565);
    EXPECT_EQ(client.device().mode.hdisplay, kW);
    EXPECT_EQ(client.device().lz4, lz4);
    EXPECT_EQ(client.device().buffer_size, static_cast<uint32_t>(kW * kH * 4));
    ASSERT_TRUE(client.enable().ok()) << client.last_error();
    {
      std::lock_guard<std::mutex> lock(gud().mutex);
      EXPECT_TRUE(gud().controller_on && gud().display_on && gud().committed);
    }
    for (const bool noisy : {false, true}) {
      const std::vector<uint8_t> f = test_frame(lz4 ? 1 : 2, noisy);
      ASSERT_TRUE(client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2).ok()) << client.last_error();
      EXPECT_TRUE(arrived_intact(f)) << "lz4 " << lz4 << " noisy " << noisy;
    }
    // A damaged rectangle.
    std::vector<uint8_t> f = test_frame(3, false);
    ASSERT_TRUE(client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2).ok());
    for (int i = (50 * kW + 60) * 2; i < (50 * kW + 100) * 2; ++i) {
      f[static_cast<size_t>(i)] ^= 0x5A;
    }
    ASSERT_TRUE(client.flush(Rect{60, 50, 40, 1}, f.data() + (50 * kW + 60) * 2, kW * 2).ok());
    EXPECT_TRUE(arrived_intact(f));
    std::lock_guard<std::mutex> lock(gud().mutex);
    EXPECT_TRUE(gud().error.empty()) << gud().error;
    EXPECT_EQ(gud().compressed_bands > 0, lz4);
  }
}

TEST_F(GudUsb, MalformedAndTruncatedRepliesAreRejected) {
  struct Fault {
    const char* name;
    void (*apply)(GudDeviceEmulation&);
    const char* message;
  };
  const Fault faults[] = {
      {"truncated descriptor", [](GudDeviceEmulation& d) { d.descriptor_len = 29; }, "exactly 30"},
      {"bad magic", [](GudDeviceEmulation& d) { d.bad_magic = true; }, "magic"},
      {"no connectors", [](GudDeviceEmulation& d) { d.connectors_len = 0; }, "connectors"},
      {"truncated connectors", [](GudDeviceEmulation& d) { d.connectors_len = 7; }, "truncated"},
  };
  for (const Fault& fault : faults) {
    gud().reset();
    {
      std::lock_guard<std::mutex> lock(gud().mutex);
      fault.apply(gud());
    }
    GudClient client;
    const Status s = client.open();
    EXPECT_EQ(s.code, StatusCode::kBadFormat) << fault.name;
    EXPECT_NE(client.last_error().find(fault.message), std::string::npos)
        << fault.name << ": " << client.last_error();
    EXPECT_FALSE(client.is_open());
  }
}

TEST_F(GudUsb, StalledSetBufferReadsStatusAndTheFlushIsRetried) {
  GudClient client;
  ASSERT_TRUE(client.open().ok()) << client.last_error();
  ASSERT_TRUE(client.enable().ok()) << client.last_error();
  {
    std::lock_guard<std::mutex> lock(gud().mutex);
    gud().stall_set_buffer = 1;
  }
  const std::vector<uint8_t> f = test_frame(9, false);
  ASSERT_TRUE(client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2).ok()) << client.last_error();
  EXPECT_EQ(client.retried_flushes(), 1u);
  EXPECT_TRUE(arrived_intact(f));
  // Stalling twice: the error names the device's reason.
  {
    std::lock_guard<std::mutex> lock(gud().mutex);
    gud().stall_set_buffer = 2;
  }
  const Status s = client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2);
  EXPECT_EQ(s.detail, EBUSY);
  EXPECT_NE(client.last_error().find("BUSY"), std::string::npos) << client.last_error();
}

TEST_F(GudUsb, UnplugInMidFrameIsAnErrorThenAFullFrameAfterReplug) {
  GudClient client;
  ASSERT_TRUE(client.open().ok()) << client.last_error();
  ASSERT_TRUE(client.enable().ok()) << client.last_error();
  {
    std::lock_guard<std::mutex> lock(gud().mutex);
    gud().unplugged = true;
  }
  const std::vector<uint8_t> f = test_frame(4, true);
  const Status s = client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2);
  EXPECT_EQ(s.detail, ENODEV);
  EXPECT_NE(client.last_error().find("unplugged"), std::string::npos) << client.last_error();
  EXPECT_FALSE(client.is_open());
  EXPECT_FALSE(client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2).ok());  // no crash
  // Plugged in again (device state lost): open, enable, whole frame.
  gud().reset();
  ASSERT_TRUE(client.open().ok()) << client.last_error();
  ASSERT_TRUE(client.enable().ok()) << client.last_error();
  ASSERT_TRUE(client.flush(Rect{0, 0, kW, kH}, f.data(), kW * 2).ok()) << client.last_error();
  EXPECT_TRUE(arrived_intact(f));
}

// --- fxr run --display gud -------------------------------------------------------------

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

CliRun run_gud(const tools::RunOptions& o) {
  std::ostringstream out, err;
  CliRun r;
  r.exit_code = tools::run_main_job(o, out, err, false);
  r.out = out.str();
  r.err = err.str();
  return r;
}

tools::RunOptions gud_options(uint32_t frames) {
  tools::RunOptions o;
  o.display.display = "gud";
  o.frames = frames;
  o.video = false;
  o.tuning.reconnect_timeout_ms = 5000;
  o.tuning.reconnect_poll_ms = 50;
  return o;
}

/// Frame `frame` of the demo scene at 240x240 in wire-order RGB565, rendered on its own.
std::vector<uint8_t> demo_frame(uint32_t frame) {
  scene::Scene desc;
  EXPECT_TRUE(tools::load_scene_by_name("demo", &desc).ok());
  desc.width = kW;
  desc.height = kH;
  scene::FixedScene fixed;
  std::string error;
  EXPECT_TRUE(fixed.load(desc, &error)) << error;
  scene::SceneRenderer renderer(fixed);
  renderer.prepare(frame);
  tools::RenderedFrame out;
  tools::SceneRenderRequest req{&renderer, kW, kH, tools::FormatId::kRgb565Be, false, 0};
  EXPECT_TRUE(tools::render_scene_frame(req, &out).ok());
  return out.raw;
}

TEST_F(GudUsb, FxrRunDrivesTheGudDisplay) {
  const CliRun r = run_gud(gud_options(3));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("on GUD display 1d50:614d (240x240)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 frames (1 whole, 0 failed, 0 reconnects)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("LZ4"), std::string::npos) << r.out;
  EXPECT_TRUE(arrived_intact(demo_frame(2))) << "the device does not show frame 2";
  std::lock_guard<std::mutex> lock(gud().mutex);
  EXPECT_TRUE(gud().error.empty()) << gud().error;
  EXPECT_EQ(gud().bulk_bands, 3);
  std::printf("[ figures  ] %s", r.out.substr(r.out.find("  usb")).c_str());
}

TEST_F(GudUsb, FxrRunSelectsTheDeviceByIdsOrAddress) {
  for (const char* usb : {"1d50:614d", "1/2"}) {
    gud().reset();
    tools::RunOptions o = gud_options(1);
    o.display.usb = usb;
    const CliRun r = run_gud(o);
    EXPECT_EQ(r.exit_code, 0) << usb << ": " << r.err;
    EXPECT_TRUE(arrived_intact(demo_frame(0))) << usb;
  }
  for (const char* usb : {"dead:beef", "1/3"}) {
    tools::RunOptions o = gud_options(1);
    o.display.usb = usb;
    const CliRun r = run_gud(o);
    EXPECT_EQ(r.exit_code, 1) << usb;
    EXPECT_NE(r.err.find("no GUD display found: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(std::string(usb) == "1/3" ? "bus 1 address 3" : "dead:beef"),
              std::string::npos)
        << r.err;
  }
}

TEST_F(GudUsb, FxrRunWaitsForAnUnpluggedDisplayAndSendsAWholeFrame) {
  {
    std::lock_guard<std::mutex> lock(gud().mutex);
    gud().unplug_at_set_buffer = 3;  // frame 3, between its SET_BUFFER and its pixels
    gud().replug_after_ms = 300;
  }
  const CliRun r = run_gud(gud_options(4));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("GUD display 1d50:614d: bulk OUT: LIBUSB_ERROR_NO_DEVICE"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("unplugged"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("waiting up to 5 s for 1d50:614d to come back"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is back; sending a whole frame"), std::string::npos) << r.err;
  // Frames 1 and 3 (the resend after the replug) whole, 2 and 4 damage only.
  EXPECT_NE(r.out.find("4 frames (2 whole, 1 failed, 1 reconnects)"), std::string::npos) << r.out;
  // The device lost its RAM on the replug: only a whole resend makes this true.
  EXPECT_TRUE(arrived_intact(demo_frame(3)));
  std::lock_guard<std::mutex> lock(gud().mutex);
  EXPECT_EQ(gud().replugs, 1);
  EXPECT_TRUE(gud().error.empty()) << gud().error;
}

TEST_F(GudUsb, FxrRunGivesUpWhenTheDisplayStaysAway) {
  {
    std::lock_guard<std::mutex> lock(gud().mutex);
    gud().unplug_at_set_buffer = 2;
    gud().replug_after_ms = -1;
  }
  tools::RunOptions o = gud_options(3);
  o.tuning.reconnect_timeout_ms = 400;
  const CliRun r = run_gud(o);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("came back within 400 ms"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("check the cable"), std::string::npos) << r.err;
}

// The fxr binary: its libusb talks to this process's emulated device (usbfs URBs cross the
// process boundary through umockdev).
TEST_F(GudUsb, TheFxrCommandDrivesTheGudDisplay) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fxr-gud-cli";
  std::filesystem::create_directories(dir);
  const fxr::linux_test::CommandResult r = fxr::linux_test::run_fxr_binary(
      {"run", "--display", "gud", "--usb", "1d50:614d", "--frames", "2"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 frames of 'demo' on GUD display 1d50:614d (240x240)"), std::string::npos)
      << r.out;
  EXPECT_TRUE(arrived_intact(demo_frame(1)));
  std::lock_guard<std::mutex> lock(gud().mutex);
  EXPECT_TRUE(gud().error.empty()) << gud().error;
}

}  // namespace
}  // namespace fxr::hal::gud
