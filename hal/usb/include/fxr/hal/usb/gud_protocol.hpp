// The GUD protocol (the Linux kernel's drivers/gpu/drm/gud, header include/drm/gud.h) as pure
// functions: everything a device sends is parsed here and checked before use - lengths,
// counts, sizes, magic, version, mode bounds - and everything the host sends is encoded here.
// All structures are packed little-endian on the wire (docs/displays.md §10).
//
// A parse function takes the bytes a control transfer returned (which may be short: GUD
// devices may answer less than the host asked for) and fills its output only on success.
// Failures are Status{kBadFormat, byte offset of the first bad byte} (or kNotSupported when
// the data is well formed but offers nothing this host can use), plus a message in `error`.
#ifndef FXR_HAL_USB_GUD_PROTOCOL_HPP
#define FXR_HAL_USB_GUD_PROTOCOL_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/hal/status.hpp"

namespace fxr::hal::gud {

constexpr uint32_t kMagic = 0x1D50614D;
constexpr uint16_t kVendorOpenMoko = 0x1d50, kProductOpenMoko = 0x614d;
constexpr uint16_t kVendorOnDev = 0x16d0, kProductOnDev = 0x10a9;

/// Control requests (vendor, recipient interface; wIndex = interface number).
enum Request : uint8_t {
  kGetStatus = 0x00,
  kGetDescriptor = 0x01,
  kGetFormats = 0x40,
  kGetProperties = 0x41,
  kGetConnectors = 0x50,
  kGetConnectorProperties = 0x51,
  kSetConnectorForceDetect = 0x53,
  kGetConnectorStatus = 0x54,
  kGetConnectorModes = 0x55,
  kGetConnectorEdid = 0x56,
  kSetBuffer = 0x60,
  kSetStateCheck = 0x61,
  kSetStateCommit = 0x62,
  kSetControllerEnable = 0x63,
  kSetDisplayEnable = 0x64,
};

/// The size the host asks for in each GET (the kernel's), and the protocol's count limits.
constexpr size_t kDescriptorSize = 30;
constexpr size_t kMaxFormats = 32;
constexpr size_t kPropertySize = 10;
constexpr size_t kMaxProperties = 32;
constexpr size_t kConnectorSize = 5;
constexpr size_t kMaxConnectors = 32;
constexpr size_t kModeSize = 24;
constexpr size_t kMaxModes = 128;
constexpr size_t kSetBufferSize = 25;
constexpr size_t kStateHeaderSize = 26;
/// Largest width/height accepted from a device (DRM's usual limit); keeps every size product
/// below 2^32 for 4-byte pixels (16384 * 16384 * 4 = 2^30).
constexpr uint32_t kMaxDimension = 16384;
/// The kernel caps the transfer buffer at 64 MiB.
constexpr uint32_t kMaxBufferSize = 64u << 20;

constexpr uint32_t kFlagStatusOnSet = 1u << 0;
constexpr uint32_t kFlagFullUpdate = 1u << 1;
constexpr uint8_t kCompressionLz4 = 1u << 0;
constexpr uint32_t kModeFlagPreferred = 1u << 10;

enum Format : uint8_t {
  kR1 = 0x01,
  kR8 = 0x08,
  kXrgb1111 = 0x20,
  kRgb332 = 0x30,
  kRgb565 = 0x40,
  kRgb888 = 0x50,
  kXrgb8888 = 0x80,
  kArgb8888 = 0x81,
};

/// Device status codes (GET_STATUS) and their errno, as gud_status_to_errno.
enum DeviceStatus : uint8_t {
  kStatusOk = 0,
  kStatusBusy = 1,
  kStatusRequestNotSupported = 2,
  kStatusProtocolError = 3,
  kStatusInvalidParameter = 4,
  kStatusError = 5,
};
int status_to_errno(uint8_t status);
const char* device_status_name(uint8_t status);

struct DisplayDescriptor {
  uint8_t version = 0;
  uint32_t flags = 0;
  uint8_t compression = 0;  ///< known bits only (kCompressionLz4)
  uint32_t max_buffer_size = 0;
  uint32_t min_width = 0, max_width = 0, min_height = 0, max_height = 0;
};

struct Property {
  uint16_t prop = 0;
  uint64_t val = 0;
};

struct Connector {
  uint8_t type = 0;  ///< 0 PANEL ... 7 HDMI; unknown types become 0
  uint32_t flags = 0;
};

struct DisplayMode {
  uint32_t clock_khz = 0;
  uint16_t hdisplay = 0, hsync_start = 0, hsync_end = 0, htotal = 0;
  uint16_t vdisplay = 0, vsync_start = 0, vsync_end = 0, vtotal = 0;
  uint32_t flags = 0;
};

/// Exactly 30 bytes, magic, version 1, 0 < max sizes <= kMaxDimension, min <= max, and not
/// FULL_UPDATE together with compression (the kernel refuses that pair). Unknown
/// compression bits are dropped.
Status parse_display_descriptor(const uint8_t* data, size_t len, DisplayDescriptor* out,
                                std::string* error);
/// <= kMaxFormats codes; unknown codes are skipped; kNotSupported when none is known.
Status parse_formats(const uint8_t* data, size_t len, std::vector<uint8_t>* out,
                     std::string* error);
/// n x 10 bytes, n <= kMaxProperties (0 allowed).
Status parse_properties(const uint8_t* data, size_t len, std::vector<Property>* out,
                        std::string* error);
/// n x 5 bytes, 1 <= n <= kMaxConnectors.
Status parse_connectors(const uint8_t* data, size_t len, std::vector<Connector>* out,
                        std::string* error);
/// n x 24 bytes, n <= kMaxModes (0 allowed: modes would come from EDID). Each mode: active
/// size inside the descriptor's min..max, hdisplay <= hsync_start <= hsync_end <= htotal and
/// likewise vertically.
Status parse_modes(const uint8_t* data, size_t len, const DisplayDescriptor& desc,
                   std::vector<DisplayMode>* out, std::string* error);
/// GET_STATUS: exactly one byte.
Status parse_status(const uint8_t* data, size_t len, uint8_t* status, std::string* error);

/// Bytes of a w x h rectangle in `format` (R1 and XRGB1111 rows byte-aligned); 0 for an
/// unknown format.
uint64_t buffer_length(uint8_t format, uint32_t width, uint32_t height);
/// Bytes of one row of `width` pixels.
uint64_t row_pitch(uint8_t format, uint32_t width);
/// The host's choice: RGB565 when offered, else XRGB8888, else RGB888; 0 if none of these
/// (this host converts from RGB565 only to those).
uint8_t choose_format(const std::vector<uint8_t>& formats);
/// Transfer buffer size: the descriptor's max_buffer_size, or the largest frame over the
/// offered formats, capped at kMaxBufferSize.
uint32_t transfer_buffer_size(const DisplayDescriptor& desc, const std::vector<uint8_t>& formats);
/// Rows per band when a rectangle of `pitch` bytes per row goes through a `buffer_size`
/// buffer: min(height, buffer_size / pitch); 0 when a single row does not fit.
uint32_t rows_per_band(uint64_t pitch, uint32_t height, uint32_t buffer_size);

struct SetBuffer {
  uint32_t x = 0, y = 0, width = 0, height = 0;
  uint32_t length = 0;  ///< uncompressed bytes
  uint8_t compression = 0;
  uint32_t compressed_length = 0;
};
std::array<uint8_t, kSetBufferSize> encode_set_buffer(const SetBuffer& b);
/// SET_STATE_CHECK payload: mode, format, connector index, then the properties.
std::vector<uint8_t> encode_state(const DisplayMode& mode, uint8_t format, uint8_t connector,
                                  const std::vector<Property>& properties);
/// The inverse of the device's side (for tests and emulators).
std::array<uint8_t, kModeSize> encode_mode(const DisplayMode& mode);

}  // namespace fxr::hal::gud

#endif  // FXR_HAL_USB_GUD_PROTOCOL_HPP
