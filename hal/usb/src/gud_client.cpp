#include "fxr/hal/usb/gud_client.hpp"

#include <libusb.h>

#include <cerrno>
#include <cstdio>
#include <ctime>
#include <string>

#include "fxr/hal/usb/gud_flush.hpp"

namespace fxr::hal::gud {

namespace {

constexpr unsigned kControlTimeoutMs = 5000;
constexpr unsigned kBulkTimeoutMs = 3000;
constexpr uint8_t kRequestIn =
    LIBUSB_ENDPOINT_IN | LIBUSB_REQUEST_TYPE_VENDOR | LIBUSB_RECIPIENT_INTERFACE;  // 0xC1
constexpr uint8_t kRequestOut =
    LIBUSB_ENDPOINT_OUT | LIBUSB_REQUEST_TYPE_VENDOR | LIBUSB_RECIPIENT_INTERFACE;  // 0x41

bool known_ids(uint16_t vendor, uint16_t product) {
  return (vendor == kVendorOpenMoko && product == kProductOpenMoko) ||
         (vendor == kVendorOnDev && product == kProductOnDev);
}

int errno_of(int libusb_error) {
  switch (libusb_error) {
    case LIBUSB_ERROR_IO:
      return EIO;
    case LIBUSB_ERROR_INVALID_PARAM:
      return EINVAL;
    case LIBUSB_ERROR_ACCESS:
      return EACCES;
    case LIBUSB_ERROR_NO_DEVICE:
      return ENODEV;
    case LIBUSB_ERROR_NOT_FOUND:
      return ENOENT;
    case LIBUSB_ERROR_BUSY:
      return EBUSY;
    case LIBUSB_ERROR_TIMEOUT:
      return ETIMEDOUT;
    case LIBUSB_ERROR_OVERFLOW:
      return EOVERFLOW;
    case LIBUSB_ERROR_PIPE:
      return EPIPE;
    case LIBUSB_ERROR_NO_MEM:
      return ENOMEM;
    case LIBUSB_ERROR_NOT_SUPPORTED:
      return EOPNOTSUPP;
    default:
      return EIO;
  }
}

std::string hex(uint8_t v) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02x", v);
  return text;
}

}  // namespace

Status GudClient::fail(StatusCode code, int32_t detail, const std::string& message) {
  char ids[16];
  std::snprintf(ids, sizeof ids, "%04x:%04x", device_.vendor, device_.product);
  last_error_ = std::string("GUD display ") + ids + ": " + message;
  return Status::error(code, detail);
}

Status GudClient::usb_failure(const std::string& what, int libusb_error, uint8_t request,
                              bool control) {
  const int err = errno_of(libusb_error);
  std::string message = what + ": " + libusb_error_name(libusb_error);
  if (libusb_error == LIBUSB_ERROR_NO_DEVICE) {
    message += " - the display was unplugged; it is used again once open() finds it";
    close();
    return fail(StatusCode::kIoError, ENODEV, message);
  }
  if (control && libusb_error == LIBUSB_ERROR_PIPE && handle_ != nullptr) {
    // A STALL: the device says why in GET_STATUS.
    uint8_t status = 0;
    const int n = libusb_control_transfer(handle_, kRequestIn, kGetStatus, 0, device_.interface,
                                          &status, 1, kControlTimeoutMs);
    if (n == 1) {
      message += std::string(" (device status ") + device_status_name(status) + ")";
      if (status != kStatusOk) {
        return fail(StatusCode::kIoError, status_to_errno(status),
                    message + " for request " + hex(request));
      }
    } else {
      message += " (GET_STATUS failed too)";
    }
  }
  if (libusb_error == LIBUSB_ERROR_ACCESS) {
    message += " - permission denied: add a udev rule for the device (or the plugdev group)";
  }
  return fail(libusb_error == LIBUSB_ERROR_TIMEOUT ? StatusCode::kTimeout : StatusCode::kIoError,
              err, message + " for request " + hex(request));
}

Status GudClient::control_in(uint8_t request, uint16_t value, uint8_t* data, uint16_t len,
                             int* got) {
  const int n = libusb_control_transfer(handle_, kRequestIn, request, value, device_.interface,
                                        data, len, kControlTimeoutMs);
  if (n < 0) {
    return usb_failure("control IN", n, request, true);
  }
  *got = n;
  return kOkStatus;
}

Status GudClient::control_out(uint8_t request, uint16_t value, const uint8_t* data, uint16_t len) {
  const int n = libusb_control_transfer(handle_, kRequestOut, request, value, device_.interface,
                                        const_cast<uint8_t*>(data), len, kControlTimeoutMs);
  if (n < 0) {
    return usb_failure("control OUT", n, request, true);
  }
  if (n != len) {
    return fail(StatusCode::kIoError, EIO, "short control OUT for request " + hex(request));
  }
  if ((device_.descriptor.flags & kFlagStatusOnSet) != 0) {
    uint8_t status = 0;
    int got = 0;
    FXR_HAL_TRY(control_in(kGetStatus, 0, &status, 1, &got));
    if (got != 1 || status != kStatusOk) {
      return fail(StatusCode::kIoError, got == 1 ? status_to_errno(status) : EPROTO,
                  "request " + hex(request) +
                      " refused: " + (got == 1 ? device_status_name(status) : "no status"));
    }
  }
  return kOkStatus;
}

std::string describe_selector(const GudSelector& selector) {
  char text[64];
  if (selector.by_ids && selector.by_address) {
    std::snprintf(text, sizeof text, "%04x:%04x at bus %u address %u", selector.vendor,
                  selector.product, selector.bus, selector.address);
  } else if (selector.by_ids) {
    std::snprintf(text, sizeof text, "%04x:%04x", selector.vendor, selector.product);
  } else if (selector.by_address) {
    std::snprintf(text, sizeof text, "bus %u address %u", selector.bus, selector.address);
  } else {
    return "a GUD display (1d50:614d or 16d0:10a9)";
  }
  return text;
}

bool GudClient::hotplug_supported() { return libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG) != 0; }

namespace {

int LIBUSB_CALL note_arrival(libusb_context*, libusb_device*, libusb_hotplug_event, void* arrived) {
  *static_cast<bool*>(arrived) = true;
  return 0;  // stay registered
}

uint64_t now_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000u + static_cast<uint64_t>(ts.tv_nsec) / 1000000u;
}

}  // namespace

Status GudClient::wait_and_open(const GudSelector& selector, uint32_t timeout_ms,
                                uint32_t poll_ms) {
  // A context of its own for the arrival events: open() makes (and close() ends) its own.
  libusb_context* events = nullptr;
  bool arrived = false;
  libusb_hotplug_callback_handle callback = 0;
  bool registered = false;
  if (hotplug_supported() && libusb_init(&events) == 0) {
    registered = libusb_hotplug_register_callback(
                     events, LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED, LIBUSB_HOTPLUG_NO_FLAGS,
                     LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY,
                     note_arrival, &arrived, &callback) == LIBUSB_SUCCESS;
  }
  const uint64_t deadline = now_ms() + timeout_ms;
  // Not there yet: absent (ENODEV), or present but still settling - gone again in mid-probe
  // (ENODEV from a claim or a transfer) or its node not yet given its permissions by udev.
  auto absent = [](const Status& st) {
    return !st.ok() && (st.detail == ENODEV || st.detail == EACCES);
  };
  Status s = open(selector);
  while (absent(s) && now_ms() < deadline) {
    const uint64_t left = deadline - now_ms();
    const uint32_t wait = static_cast<uint32_t>(left < poll_ms ? left : poll_ms);
    if (registered) {
      timeval tv{static_cast<time_t>(wait / 1000u), static_cast<suseconds_t>(wait % 1000u) * 1000};
      libusb_handle_events_timeout_completed(events, &tv, nullptr);  // returns early on arrival
    } else {
      timespec ts{static_cast<time_t>(wait / 1000u), static_cast<long>(wait % 1000u) * 1000000L};
      nanosleep(&ts, nullptr);
    }
    s = open(selector);
  }
  if (events != nullptr) {
    if (registered) {
      libusb_hotplug_deregister_callback(events, callback);
    }
    libusb_exit(events);
  }
  if (absent(s)) {
    last_error_ = "no " + describe_selector(selector) + " came back within " +
                  std::to_string(timeout_ms) + " ms (" +
                  (registered ? "hotplug events and polling" : "polling") +
                  "): check the cable and lsusb; last attempt: " + last_error_;
    return Status::error(StatusCode::kTimeout, ETIMEDOUT);
  }
  return s;
}

Status GudClient::open(const GudSelector& selector) {
  close();
  device_ = GudDevice{};
  if (libusb_init(&ctx_) != 0) {
    ctx_ = nullptr;
    return fail(StatusCode::kIoError, EIO, "libusb_init failed");
  }
  libusb_device** list = nullptr;
  const ssize_t count = libusb_get_device_list(ctx_, &list);
  for (ssize_t i = 0; i < count && handle_ == nullptr; ++i) {
    libusb_device_descriptor dd;
    if (libusb_get_device_descriptor(list[i], &dd) != 0) {
      continue;
    }
    const bool ids_match = selector.by_ids
                               ? dd.idVendor == selector.vendor && dd.idProduct == selector.product
                               : selector.by_address || known_ids(dd.idVendor, dd.idProduct);
    if (!ids_match ||
        (selector.by_address && (libusb_get_bus_number(list[i]) != selector.bus ||
                                 libusb_get_device_address(list[i]) != selector.address))) {
      continue;
    }
    libusb_config_descriptor* config = nullptr;
    if (libusb_get_active_config_descriptor(list[i], &config) != 0) {
      continue;
    }
    for (uint8_t n = 0; n < config->bNumInterfaces && handle_ == nullptr; ++n) {
      if (config->interface[n].num_altsetting < 1) {
        continue;
      }
      const libusb_interface_descriptor& alt = config->interface[n].altsetting[0];
      if (alt.bInterfaceClass != LIBUSB_CLASS_VENDOR_SPEC) {
        continue;
      }
      int bulk_out = -1;
      for (uint8_t e = 0; e < alt.bNumEndpoints; ++e) {
        const libusb_endpoint_descriptor& ep = alt.endpoint[e];
        if ((ep.bmAttributes & 0x3) == LIBUSB_TRANSFER_TYPE_BULK &&
            (ep.bEndpointAddress & LIBUSB_ENDPOINT_IN) == 0) {
          bulk_out = ep.bEndpointAddress;
          break;
        }
      }
      if (bulk_out < 0) {
        continue;
      }
      device_.vendor = dd.idVendor;
      device_.product = dd.idProduct;
      device_.bus = libusb_get_bus_number(list[i]);
      device_.address = libusb_get_device_address(list[i]);
      device_.interface = alt.bInterfaceNumber;
      device_.endpoint = static_cast<uint8_t>(bulk_out);
      const int r = libusb_open(list[i], &handle_);
      if (r != 0) {
        handle_ = nullptr;
        libusb_free_config_descriptor(config);
        libusb_free_device_list(list, 1);
        return usb_failure("open", r, 0, false);
      }
    }
    libusb_free_config_descriptor(config);
  }
  if (count > 0) {
    libusb_free_device_list(list, 1);
  }
  if (handle_ == nullptr) {
    close();
    last_error_ = "no GUD display found: " + describe_selector(selector) +
                  " with a vendor-class interface and a bulk OUT endpoint; check the cable and "
                  "lsusb";
    return Status::error(StatusCode::kNotSupported, ENODEV);
  }
  libusb_set_auto_detach_kernel_driver(handle_, 1);  // the kernel's gud driver lets go
  const int r = libusb_claim_interface(handle_, device_.interface);
  if (r != 0) {
    return usb_failure("claim interface", r, 0, false);
  }
  const Status s = probe();
  if (!s.ok()) {
    close();
  }
  return s;
}

Status GudClient::probe() {
  uint8_t buf[kModeSize * kMaxModes];
  int got = 0;
  std::string error;
  FXR_HAL_TRY(control_in(kGetDescriptor, 0, buf, kDescriptorSize, &got));
  Status s = parse_display_descriptor(buf, static_cast<size_t>(got), &device_.descriptor, &error);
  if (!s.ok()) {
    return fail(s.code, s.detail, error);
  }
  FXR_HAL_TRY(control_in(kGetFormats, 0, buf, kMaxFormats, &got));
  s = parse_formats(buf, static_cast<size_t>(got), &device_.formats, &error);
  if (!s.ok()) {
    return fail(s.code, s.detail, error);
  }
  device_.format = choose_format(device_.formats);
  if (device_.format == 0) {
    return fail(StatusCode::kNotSupported, 0, "offers no RGB565, XRGB8888 or RGB888");
  }
  FXR_HAL_TRY(control_in(kGetProperties, 0, buf, kMaxProperties * kPropertySize, &got));
  s = parse_properties(buf, static_cast<size_t>(got), &device_.properties, &error);
  if (!s.ok()) {
    return fail(s.code, s.detail, error);
  }
  FXR_HAL_TRY(control_in(kGetConnectors, 0, buf, kMaxConnectors * kConnectorSize, &got));
  s = parse_connectors(buf, static_cast<size_t>(got), &device_.connectors, &error);
  if (!s.ok()) {
    return fail(s.code, s.detail, error);
  }
  FXR_HAL_TRY(control_in(kGetConnectorModes, 0, buf, sizeof buf, &got));
  s = parse_modes(buf, static_cast<size_t>(got), device_.descriptor, &device_.modes, &error);
  if (!s.ok()) {
    return fail(s.code, s.detail, error);
  }
  if (device_.modes.empty()) {
    return fail(StatusCode::kNotSupported, 0, "no modes (EDID-only devices are not supported)");
  }
  device_.mode = device_.modes[0];
  for (const DisplayMode& m : device_.modes) {
    if ((m.flags & kModeFlagPreferred) != 0) {
      device_.mode = m;
      break;
    }
  }
  device_.buffer_size = transfer_buffer_size(device_.descriptor, device_.formats);
  device_.lz4 = (device_.descriptor.compression & kCompressionLz4) != 0;
  return kOkStatus;
}

Status GudClient::enable() {
  if (handle_ == nullptr) {
    return fail(StatusCode::kNotInitialized, 0, "not open");
  }
  const std::vector<uint8_t> state = encode_state(device_.mode, device_.format, 0, {});
  FXR_HAL_TRY(control_out(kSetStateCheck, 0, state.data(), static_cast<uint16_t>(state.size())));
  const uint8_t one = 1;
  FXR_HAL_TRY(control_out(kSetControllerEnable, 0, &one, 1));
  FXR_HAL_TRY(control_out(kSetStateCommit, 0, nullptr, 0));
  return control_out(kSetDisplayEnable, 0, &one, 1);
}

Status GudClient::flush_once(const Rect& rect, const uint8_t* pixels, uint32_t stride) {
  std::vector<Band> bands;
  const Status planned =
      plan_flush(rect, pixels, stride, device_.format, device_.buffer_size, device_.lz4, &bands);
  if (!planned.ok()) {
    return fail(planned.code, planned.detail, "cannot cut the rectangle into bands");
  }
  for (Band& band : bands) {
    const auto req = encode_set_buffer(band.request);
    FXR_HAL_TRY(control_out(kSetBuffer, 0, req.data(), static_cast<uint16_t>(req.size())));
    int sent = 0;
    const int r =
        libusb_bulk_transfer(handle_, device_.endpoint, band.payload.data(),
                             static_cast<int>(band.payload.size()), &sent, kBulkTimeoutMs);
    if (r != 0) {
      return usb_failure("bulk OUT", r, kSetBuffer, false);
    }
    if (static_cast<size_t>(sent) != band.payload.size()) {
      return fail(StatusCode::kIoError, EIO, "short bulk transfer");
    }
  }
  return kOkStatus;
}

Status GudClient::flush(const Rect& rect, const uint8_t* pixels, uint32_t stride) {
  if (handle_ == nullptr) {
    return fail(StatusCode::kNotInitialized, ENODEV, "not open (unplugged?)");
  }
  Status s = flush_once(rect, pixels, stride);
  if (!s.ok() && handle_ != nullptr && s.detail != ENODEV && s.detail != EPROTO) {
    s = flush_once(rect, pixels, stride);  // the kernel host retries once too
    if (s.ok()) {
      ++retried_;
    }
  }
  return s;
}

void GudClient::close() {
  if (handle_ != nullptr) {
    libusb_release_interface(handle_, device_.interface);
    libusb_close(handle_);
    handle_ = nullptr;
  }
  if (ctx_ != nullptr) {
    libusb_exit(ctx_);
    ctx_ = nullptr;
  }
}

}  // namespace fxr::hal::gud
