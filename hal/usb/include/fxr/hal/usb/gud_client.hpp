// A host-side GUD client on libusb: finds a GUD display (vendor-class interface with one bulk
// OUT endpoint on 1d50:614d or 16d0:10a9), detaches a kernel driver, claims the interface,
// reads and validates descriptor, formats, properties, connectors and modes (gud_protocol),
// picks RGB565 where offered, sets the state (STATE_CHECK, CONTROLLER_ENABLE, STATE_COMMIT,
// DISPLAY_ENABLE) and flushes rectangles as SET_BUFFER + bulk OUT bands (gud_flush, LZ4 when
// offered). After a control STALL it reads GET_STATUS for the reason; a failed flush is
// retried once; an unplugged device (ENODEV) is reported and the client closes itself, so a
// later open() can find the device again (the next flush after that is a whole frame).
#ifndef FXR_HAL_USB_GUD_CLIENT_HPP
#define FXR_HAL_USB_GUD_CLIENT_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/hal/geometry.hpp"
#include "fxr/hal/status.hpp"
#include "fxr/hal/usb/gud_protocol.hpp"

struct libusb_context;
struct libusb_device_handle;

namespace fxr::hal::gud {

/// Which device open() takes. Default: the first with a known GUD VID:PID.
struct GudSelector {
  bool by_ids = false;  ///< match vendor:product (any ids, not only the known GUD ones)
  uint16_t vendor = 0, product = 0;
  bool by_address = false;  ///< match the USB bus number and device address
  uint8_t bus = 0, address = 0;
};

/// "1d50:614d", "bus 1 address 2", or "a GUD display" for messages.
std::string describe_selector(const GudSelector& selector);

struct GudDevice {
  uint16_t vendor = 0, product = 0;
  uint8_t bus = 0, address = 0;
  uint8_t interface = 0;
  uint8_t endpoint = 0;  ///< bulk OUT
  DisplayDescriptor descriptor;
  std::vector<uint8_t> formats;
  std::vector<Property> properties;
  std::vector<Connector> connectors;
  std::vector<DisplayMode> modes;
  uint8_t format = 0;  ///< chosen
  DisplayMode mode;    ///< chosen (preferred, else first)
  uint32_t buffer_size = 0;
  bool lz4 = false;
};

class GudClient {
 public:
  GudClient() = default;
  GudClient(const GudClient&) = delete;
  GudClient& operator=(const GudClient&) = delete;
  ~GudClient() { close(); }

  /// Find, claim and probe the first GUD display `selector` matches. kNotSupported (detail
  /// ENODEV) when none is attached.
  Status open(const GudSelector& selector = GudSelector{});
  /// open() until it finds the device or `timeout_ms` pass: retried every `poll_ms`, and at
  /// once when libusb reports a USB arrival (hotplug, where libusb supports it). kTimeout
  /// when the device did not come; other open() errors (a bad descriptor) end the wait.
  Status wait_and_open(const GudSelector& selector, uint32_t timeout_ms, uint32_t poll_ms);
  /// Whether this libusb delivers hotplug events (else wait_and_open() only polls).
  static bool hotplug_supported();
  /// Set the chosen mode and format and switch the display on.
  Status enable();
  /// Send `rect` of an RGB565 (big-endian) frame; row r at `pixels + r * stride`.
  Status flush(const Rect& rect, const uint8_t* pixels, uint32_t stride);
  void close();

  bool is_open() const { return handle_ != nullptr; }
  const GudDevice& device() const { return device_; }
  const std::string& last_error() const { return last_error_; }
  /// Flushes that failed once and succeeded on the retry.
  uint32_t retried_flushes() const { return retried_; }

 private:
  Status probe();
  Status flush_once(const Rect& rect, const uint8_t* pixels, uint32_t stride);
  Status control_in(uint8_t request, uint16_t value, uint8_t* data, uint16_t len, int* got);
  Status control_out(uint8_t request, uint16_t value, const uint8_t* data, uint16_t len);
  Status usb_failure(const std::string& what, int libusb_error, uint8_t request, bool control);
  Status fail(StatusCode code, int32_t detail, const std::string& message);

  libusb_context* ctx_ = nullptr;
  libusb_device_handle* handle_ = nullptr;
  GudDevice device_;
  std::string last_error_;
  uint32_t retried_ = 0;
};

}  // namespace fxr::hal::gud

#endif  // FXR_HAL_USB_GUD_CLIENT_HPP
