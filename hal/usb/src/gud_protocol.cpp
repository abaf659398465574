#include "fxr/hal/usb/gud_protocol.hpp"

#include <cerrno>

namespace fxr::hal::gud {

namespace {

uint16_t le16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
uint32_t le32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
uint64_t le64(const uint8_t* p) {
  return static_cast<uint64_t>(le32(p)) | (static_cast<uint64_t>(le32(p + 4)) << 32);
}
void put16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
void put32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) {
    p[i] = static_cast<uint8_t>(v >> (8 * i));
  }
}
void put64(uint8_t* p, uint64_t v) {
  put32(p, static_cast<uint32_t>(v));
  put32(p + 4, static_cast<uint32_t>(v >> 32));
}

Status bad(std::string* error, size_t offset, const std::string& what) {
  if (error != nullptr) {
    *error = what + " (byte " + std::to_string(offset) + ")";
  }
  return Status::error(StatusCode::kBadFormat, static_cast<int32_t>(offset));
}

bool known_format(uint8_t f) {
  switch (f) {
    case kR1:
    case kR8:
    case kXrgb1111:
    case kRgb332:
    case kRgb565:
    case kRgb888:
    case kXrgb8888:
    case kArgb8888:
      return true;
    default:
      return false;
  }
}

// Records of `size` bytes, at most `max`, at least `min`: the common shape of GUD lists.
Status check_records(const char* what, size_t len, size_t size, size_t min, size_t max,
                     std::string* error) {
  if (len % size != 0) {
    return bad(error, len - len % size,
               std::string(what) + ": " + std::to_string(len) + " bytes is not a multiple of " +
                   std::to_string(size) + " (truncated reply?)");
  }
  const size_t n = len / size;
  if (n < min) {
    return bad(error, 0, std::string(what) + ": none offered");
  }
  if (n > max) {
    return bad(error, max * size,
               std::string(what) + ": " + std::to_string(n) + " entries, at most " +
                   std::to_string(max) + " allowed");
  }
  return kOkStatus;
}

}  // namespace

int status_to_errno(uint8_t status) {
  switch (status) {
    case kStatusOk:
      return 0;
    case kStatusBusy:
      return EBUSY;
    case kStatusRequestNotSupported:
      return EOPNOTSUPP;
    case kStatusProtocolError:
      return EPROTO;
    case kStatusInvalidParameter:
      return EINVAL;
    default:
      return EREMOTEIO;
  }
}

const char* device_status_name(uint8_t status) {
  switch (status) {
    case kStatusOk:
      return "OK";
    case kStatusBusy:
      return "BUSY";
    case kStatusRequestNotSupported:
      return "REQUEST_NOT_SUPPORTED";
    case kStatusProtocolError:
      return "PROTOCOL_ERROR";
    case kStatusInvalidParameter:
      return "INVALID_PARAMETER";
    case kStatusError:
      return "ERROR";
    default:
      return "unknown status";
  }
}

Status parse_display_descriptor(const uint8_t* data, size_t len, DisplayDescriptor* out,
                                std::string* error) {
  if (data == nullptr && len != 0) {
    return Status::error(StatusCode::kInvalidArgument);
  }
  if (len != kDescriptorSize) {
    return bad(error, len < kDescriptorSize ? len : kDescriptorSize,
               "display descriptor: " + std::to_string(len) + " bytes, must be exactly 30");
  }
  if (le32(data) != kMagic) {
    return bad(error, 0, "display descriptor: bad magic (not a GUD device)");
  }
  DisplayDescriptor d;
  d.version = data[4];
  if (d.version != 1) {
    return bad(
        error, 4,
        "display descriptor: protocol version " + std::to_string(d.version) + ", only 1 is known");
  }
  d.flags = le32(data + 5);
  d.compression = data[9] & kCompressionLz4;
  d.max_buffer_size = le32(data + 10);
  d.min_width = le32(data + 14);
  d.max_width = le32(data + 18);
  d.min_height = le32(data + 22);
  d.max_height = le32(data + 26);
  if (d.max_width == 0 || d.max_width > kMaxDimension) {
    return bad(error, 18,
               "display descriptor: max_width " + std::to_string(d.max_width) + " outside 1.." +
                   std::to_string(kMaxDimension));
  }
  if (d.max_height == 0 || d.max_height > kMaxDimension) {
    return bad(error, 26,
               "display descriptor: max_height " + std::to_string(d.max_height) + " outside 1.." +
                   std::to_string(kMaxDimension));
  }
  if (d.min_width > d.max_width) {
    return bad(error, 14, "display descriptor: min_width > max_width");
  }
  if (d.min_height > d.max_height) {
    return bad(error, 22, "display descriptor: min_height > max_height");
  }
  if ((d.flags & kFlagFullUpdate) != 0 && d.compression != 0) {
    return bad(error, 5, "display descriptor: FULL_UPDATE together with compression");
  }
  *out = d;
  return kOkStatus;
}

Status parse_formats(const uint8_t* data, size_t len, std::vector<uint8_t>* out,
                     std::string* error) {
  if (data == nullptr && len != 0) {
    return Status::error(StatusCode::kInvalidArgument);
  }
  FXR_HAL_TRY(check_records("formats", len, 1, 1, kMaxFormats, error));
  std::vector<uint8_t> formats;
  for (size_t i = 0; i < len; ++i) {
    if (known_format(data[i])) {
      formats.push_back(data[i]);
    }
  }
  if (formats.empty()) {
    if (error != nullptr) {
      *error = "formats: none of the " + std::to_string(len) + " offered is known";
    }
    return Status::error(StatusCode::kNotSupported);
  }
  *out = formats;
  return kOkStatus;
}

Status parse_properties(const uint8_t* data, size_t len, std::vector<Property>* out,
                        std::string* error) {
  if (data == nullptr && len != 0) {
    return Status::error(StatusCode::kInvalidArgument);
  }
  FXR_HAL_TRY(check_records("properties", len, kPropertySize, 0, kMaxProperties, error));
  std::vector<Property> props;
  for (size_t off = 0; off < len; off += kPropertySize) {
    props.push_back(Property{le16(data + off), le64(data + off + 2)});
  }
  *out = props;
  return kOkStatus;
}

Status parse_connectors(const uint8_t* data, size_t len, std::vector<Connector>* out,
                        std::string* error) {
  if (data == nullptr && len != 0) {
    return Status::error(StatusCode::kInvalidArgument);
  }
  FXR_HAL_TRY(check_records("connectors", len, kConnectorSize, 1, kMaxConnectors, error));
  std::vector<Connector> connectors;
  for (size_t off = 0; off < len; off += kConnectorSize) {
    Connector c;
    c.type = data[off] <= 7 ? data[off] : 0;
    c.flags = le32(data + off + 1);
    connectors.push_back(c);
  }
  *out = connectors;
  return kOkStatus;
}

Status parse_modes(const uint8_t* data, size_t len, const DisplayDescriptor& desc,
                   std::vector<DisplayMode>* out, std::string* error) {
  if (data == nullptr && len != 0) {
    return Status::error(StatusCode::kInvalidArgument);
  }
  FXR_HAL_TRY(check_records("modes", len, kModeSize, 0, kMaxModes, error));
  std::vector<DisplayMode> modes;
  for (size_t off = 0; off < len; off += kModeSize) {
    const uint8_t* p = data + off;
    DisplayMode m;
    m.clock_khz = le32(p);
    m.hdisplay = le16(p + 4);
    m.hsync_start = le16(p + 6);
    m.hsync_end = le16(p + 8);
    m.htotal = le16(p + 10);
    m.vdisplay = le16(p + 12);
    m.vsync_start = le16(p + 14);
    m.vsync_end = le16(p + 16);
    m.vtotal = le16(p + 18);
    m.flags = le32(p + 20);
    const std::string which = "mode " + std::to_string(off / kModeSize);
    if (m.hdisplay == 0 || m.hdisplay < desc.min_width || m.hdisplay > desc.max_width) {
      return bad(error, off + 4,
                 which + ": hdisplay " + std::to_string(m.hdisplay) + " outside " +
                     std::to_string(desc.min_width) + ".." + std::to_string(desc.max_width));
    }
    if (m.vdisplay == 0 || m.vdisplay < desc.min_height || m.vdisplay > desc.max_height) {
      return bad(error, off + 12,
                 which + ": vdisplay " + std::to_string(m.vdisplay) + " outside " +
                     std::to_string(desc.min_height) + ".." + std::to_string(desc.max_height));
    }
    if (!(m.hdisplay <= m.hsync_start && m.hsync_start <= m.hsync_end && m.hsync_end <= m.htotal)) {
      return bad(error, off + 6, which + ": horizontal timings out of order");
    }
    if (!(m.vdisplay <= m.vsync_start && m.vsync_start <= m.vsync_end && m.vsync_end <= m.vtotal)) {
      return bad(error, off + 14, which + ": vertical timings out of order");
    }
    modes.push_back(m);
  }
  *out = modes;
  return kOkStatus;
}

Status parse_status(const uint8_t* data, size_t len, uint8_t* status, std::string* error) {
  if (data == nullptr || len != 1) {
    return bad(error, 0, "status: " + std::to_string(len) + " bytes, must be 1");
  }
  *status = data[0];
  return kOkStatus;
}

uint64_t row_pitch(uint8_t format, uint32_t width) {
  const uint64_t w = width;
  switch (format) {
    case kR1:
      return (w + 7) / 8;
    case kXrgb1111:
      return (w + 1) / 2;
    case kR8:
    case kRgb332:
      return w;
    case kRgb565:
      return 2 * w;
    case kRgb888:
      return 3 * w;
    case kXrgb8888:
    case kArgb8888:
      return 4 * w;
    default:
      return 0;
  }
}

uint64_t buffer_length(uint8_t format, uint32_t width, uint32_t height) {
  return row_pitch(format, width) * height;
}

uint8_t choose_format(const std::vector<uint8_t>& formats) {
  for (const uint8_t want : {kRgb565, kXrgb8888, kRgb888}) {
    for (const uint8_t f : formats) {
      if (f == want) {
        return f;
      }
    }
  }
  return 0;
}

uint32_t transfer_buffer_size(const DisplayDescriptor& desc, const std::vector<uint8_t>& formats) {
  uint64_t size = desc.max_buffer_size;
  if (size == 0) {
    for (const uint8_t f : formats) {
      const uint64_t len = buffer_length(f, desc.max_width, desc.max_height);
      size = len > size ? len : size;
    }
  }
  return static_cast<uint32_t>(size < kMaxBufferSize ? size : kMaxBufferSize);
}

uint32_t rows_per_band(uint64_t pitch, uint32_t height, uint32_t buffer_size) {
  if (pitch == 0 || pitch > buffer_size) {
    return 0;
  }
  const uint64_t rows = buffer_size / pitch;
  return static_cast<uint32_t>(rows < height ? rows : height);
}

std::array<uint8_t, kSetBufferSize> encode_set_buffer(const SetBuffer& b) {
  std::array<uint8_t, kSetBufferSize> out{};
  put32(out.data() + 0, b.x);
  put32(out.data() + 4, b.y);
  put32(out.data() + 8, b.width);
  put32(out.data() + 12, b.height);
  put32(out.data() + 16, b.length);
  out[20] = b.compression;
  put32(out.data() + 21, b.compressed_length);
  return out;
}

std::array<uint8_t, kModeSize> encode_mode(const DisplayMode& m) {
  std::array<uint8_t, kModeSize> out{};
  uint8_t* p = out.data();
  put32(p, m.clock_khz);
  put16(p + 4, m.hdisplay);
  put16(p + 6, m.hsync_start);
  put16(p + 8, m.hsync_end);
  put16(p + 10, m.htotal);
  put16(p + 12, m.vdisplay);
  put16(p + 14, m.vsync_start);
  put16(p + 16, m.vsync_end);
  put16(p + 18, m.vtotal);
  put32(p + 20, m.flags);
  return out;
}

std::vector<uint8_t> encode_state(const DisplayMode& mode, uint8_t format, uint8_t connector,
                                  const std::vector<Property>& properties) {
  std::vector<uint8_t> out(kStateHeaderSize + kPropertySize * properties.size());
  const std::array<uint8_t, kModeSize> m = encode_mode(mode);
  for (size_t i = 0; i < kModeSize; ++i) {
    out[i] = m[i];
  }
  out[24] = format;
  out[25] = connector;
  size_t off = kStateHeaderSize;
  for (const Property& p : properties) {
    put16(out.data() + off, p.prop);
    put64(out.data() + off + 2, p.val);
    off += kPropertySize;
  }
  return out;
}

}  // namespace fxr::hal::gud
