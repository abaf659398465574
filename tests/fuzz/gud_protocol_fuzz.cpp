// Fuzz target: the GUD replies a USB display sends (hal/usb gud_protocol), which a broken or
// hostile device controls completely.
// Input: byte 0 = flags (bit 0: build a valid descriptor from bytes 1..8 instead of parsing
// 30 bytes), then the descriptor bytes, then four length-prefixed replies: formats,
// properties, connectors, modes; the last byte is a status reply.
// Properties: every accepted value obeys the documented limits; an accepted mode encodes back
// to the same 24 bytes; the host's derived sizes (transfer buffer, pitch, rows per band) stay
// inside the kernel's 64 MiB cap and a band always fits the buffer.
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "fxr/hal/usb/gud_protocol.hpp"

namespace gud = fxr::hal::gud;

namespace {

std::vector<uint8_t> reply(fxr_fuzz::ByteReader& in) {
  const size_t lo = in.u8();
  const size_t n = lo | (size_t{static_cast<uint8_t>(in.u8() & 0x0F)} << 8);  // up to 4095 bytes
  const std::string s = in.bytes(n);
  return std::vector<uint8_t>(s.begin(), s.end());
}

void put32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) {
    p[i] = static_cast<uint8_t>(v >> (8 * i));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fxr_fuzz::ByteReader in(data, size);
  const uint8_t flags = in.u8();
  std::vector<uint8_t> desc_bytes;
  if ((flags & 1) != 0) {
    desc_bytes.assign(gud::kDescriptorSize, 0);
    put32(desc_bytes.data(), gud::kMagic);
    desc_bytes[4] = 1;
    desc_bytes[9] = in.u8() & 1;  // LZ4 or not
    put32(desc_bytes.data() + 10, in.u32() & 0x7FFFFFF);
    const uint32_t max_w = 1 + in.u16() % gud::kMaxDimension;
    const uint32_t max_h = 1 + in.u16() % gud::kMaxDimension;
    put32(desc_bytes.data() + 14, in.u8() % (max_w + 1));
    put32(desc_bytes.data() + 18, max_w);
    put32(desc_bytes.data() + 22, in.u8() % (max_h + 1));
    put32(desc_bytes.data() + 26, max_h);
  } else {
    const std::string s = in.bytes(gud::kDescriptorSize - (flags & 2));  // sometimes short
    desc_bytes.assign(s.begin(), s.end());
  }
  std::string error;
  gud::DisplayDescriptor desc;
  const fxr::hal::Status ds =
      gud::parse_display_descriptor(desc_bytes.data(), desc_bytes.size(), &desc, &error);
  if ((flags & 1) != 0) {
    FXR_FUZZ_CHECK(ds.ok(), "a well-formed descriptor was refused: " + error);
  }
  if (ds.ok()) {
    FXR_FUZZ_CHECK(desc.max_width >= 1 && desc.max_width <= gud::kMaxDimension &&
                       desc.max_height >= 1 && desc.max_height <= gud::kMaxDimension &&
                       desc.min_width <= desc.max_width && desc.min_height <= desc.max_height,
                   "descriptor sizes out of bounds");
    FXR_FUZZ_CHECK(!((desc.flags & gud::kFlagFullUpdate) != 0 && desc.compression != 0),
                   "FULL_UPDATE with compression accepted");
  } else {
    FXR_FUZZ_CHECK(!error.empty(), "a refused descriptor without a message");
    desc = gud::DisplayDescriptor{};
    desc.max_width = desc.max_height = 320;
  }

  const std::vector<uint8_t> f = reply(in);
  std::vector<uint8_t> formats;
  error.clear();
  if (gud::parse_formats(f.data(), f.size(), &formats, &error).ok()) {
    FXR_FUZZ_CHECK(!formats.empty() && formats.size() <= gud::kMaxFormats, "format count");
    for (uint8_t code : formats) {
      FXR_FUZZ_CHECK(gud::row_pitch(code, 1) > 0,
                     "unknown format " + std::to_string(code) + " kept");
    }
  } else {
    FXR_FUZZ_CHECK(!error.empty(), "formats refused without a message");
    formats = {gud::kRgb565};
  }

  const std::vector<uint8_t> p = reply(in);
  std::vector<gud::Property> props;
  if (gud::parse_properties(p.data(), p.size(), &props, &error).ok()) {
    FXR_FUZZ_CHECK(
        props.size() * gud::kPropertySize == p.size() && props.size() <= gud::kMaxProperties,
        "property count " + std::to_string(props.size()));
  }
  const std::vector<uint8_t> c = reply(in);
  std::vector<gud::Connector> connectors;
  if (gud::parse_connectors(c.data(), c.size(), &connectors, &error).ok()) {
    FXR_FUZZ_CHECK(!connectors.empty() && connectors.size() <= gud::kMaxConnectors &&
                       connectors.size() * gud::kConnectorSize == c.size(),
                   "connector count " + std::to_string(connectors.size()));
    for (const gud::Connector& k : connectors) {
      FXR_FUZZ_CHECK(k.type <= 7, "connector type " + std::to_string(k.type));
    }
  }
  const std::vector<uint8_t> m = reply(in);
  std::vector<gud::DisplayMode> modes;
  if (gud::parse_modes(m.data(), m.size(), desc, &modes, &error).ok()) {
    FXR_FUZZ_CHECK(modes.size() * gud::kModeSize == m.size() && modes.size() <= gud::kMaxModes,
                   "mode count " + std::to_string(modes.size()));
    for (size_t i = 0; i < modes.size(); ++i) {
      const gud::DisplayMode& mode = modes[i];
      FXR_FUZZ_CHECK(mode.hdisplay >= 1 && mode.hdisplay >= desc.min_width &&
                         mode.hdisplay <= desc.max_width && mode.vdisplay >= 1 &&
                         mode.vdisplay >= desc.min_height && mode.vdisplay <= desc.max_height,
                     "mode " + std::to_string(i) + " outside the descriptor");
      FXR_FUZZ_CHECK(mode.hsync_start >= mode.hdisplay && mode.hsync_end >= mode.hsync_start &&
                         mode.htotal >= mode.hsync_end && mode.vsync_start >= mode.vdisplay &&
                         mode.vsync_end >= mode.vsync_start && mode.vtotal >= mode.vsync_end,
                     "mode " + std::to_string(i) + " timings out of order");
      const auto bytes = gud::encode_mode(mode);
      FXR_FUZZ_CHECK(std::memcmp(bytes.data(), m.data() + i * gud::kModeSize, gud::kModeSize) == 0,
                     "mode " + std::to_string(i) + " does not encode back to its bytes");
    }
    // What the host derives for the first mode, as the client would.
    const uint8_t format = gud::choose_format(formats);
    const uint32_t buffer = gud::transfer_buffer_size(desc, formats);
    FXR_FUZZ_CHECK(buffer <= gud::kMaxBufferSize, "transfer buffer " + std::to_string(buffer));
    if (format != 0 && !modes.empty()) {
      const uint64_t pitch = gud::row_pitch(format, modes[0].hdisplay);
      const uint32_t rows = gud::rows_per_band(pitch, modes[0].vdisplay, buffer);
      FXR_FUZZ_CHECK(rows <= modes[0].vdisplay && pitch * rows <= buffer,
                     std::to_string(rows) + " rows of " + std::to_string(pitch) +
                         " bytes do not fit a buffer of " + std::to_string(buffer));
      FXR_FUZZ_CHECK(gud::buffer_length(format, modes[0].hdisplay, modes[0].vdisplay) ==
                         pitch * modes[0].vdisplay,
                     "buffer_length differs from pitch x height");
      const std::vector<uint8_t> state = gud::encode_state(modes[0], format, 0, props);
      FXR_FUZZ_CHECK(state.size() == gud::kStateHeaderSize + props.size() * gud::kPropertySize,
                     "state payload of " + std::to_string(state.size()) + " bytes");
    }
  }
  uint8_t status = 0xEE;
  const std::string st = in.rest();
  if (gud::parse_status(reinterpret_cast<const uint8_t*>(st.data()), st.size(), &status, &error)
          .ok()) {
    FXR_FUZZ_CHECK(st.size() == 1 && status == static_cast<uint8_t>(st[0]), "status reply");
    FXR_FUZZ_CHECK(gud::device_status_name(status) != nullptr, "status name");
  }
  return 0;
}
