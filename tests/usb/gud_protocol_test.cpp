// GUD protocol parsing: a device's replies are untrusted, so every length, count and size is
// checked; these tests feed well-formed replies (as gud-pico sends them) and then break them
// one field at a time.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/hal/usb/gud_protocol.hpp"

namespace fxr::hal::gud {
namespace {

void put32(std::vector<uint8_t>& v, size_t off, uint32_t x) {
  for (int i = 0; i < 4; ++i) {
    v[off + i] = static_cast<uint8_t>(x >> (8 * i));
  }
}

// gud-pico's descriptor for a 240x240 panel: version 1, LZ4, computed buffer size.
std::vector<uint8_t> descriptor(uint32_t w = 240, uint32_t h = 240) {
  std::vector<uint8_t> d(kDescriptorSize, 0);
  put32(d, 0, kMagic);
  d[4] = 1;
  put32(d, 5, 0);
  d[9] = kCompressionLz4;
  put32(d, 10, 0);
  put32(d, 14, w);
  put32(d, 18, w);
  put32(d, 22, h);
  put32(d, 26, h);
  return d;
}

DisplayDescriptor parsed(const std::vector<uint8_t>& d) {
  DisplayDescriptor out;
  std::string error;
  const Status s = parse_display_descriptor(d.data(), d.size(), &out, &error);
  EXPECT_TRUE(s.ok()) << error;
  return out;
}

Status parse_desc(const std::vector<uint8_t>& d, std::string* error) {
  DisplayDescriptor out;
  out.version = 77;
  const Status s = parse_display_descriptor(d.data(), d.size(), &out, error);
  if (!s.ok()) {
    EXPECT_EQ(out.version, 77) << "output touched on failure";
  }
  return s;
}

TEST(GudDescriptor, WellFormed) {
  const DisplayDescriptor d = parsed(descriptor());
  EXPECT_EQ(d.version, 1);
  EXPECT_EQ(d.compression, kCompressionLz4);
  EXPECT_EQ(d.max_width, 240u);
  EXPECT_EQ(d.min_height, 240u);
}

TEST(GudDescriptor, TruncatedAndOverlongRepliesAreRejected) {
  std::string error;
  for (const size_t len : {size_t{0}, size_t{1}, size_t{4}, size_t{29}, size_t{31}, size_t{64}}) {
    std::vector<uint8_t> d = descriptor();
    d.resize(len, 0);
    const Status s = parse_desc(d, &error);
    EXPECT_EQ(s.code, StatusCode::kBadFormat) << len;
    EXPECT_NE(error.find("exactly 30"), std::string::npos) << error;
  }
  DisplayDescriptor out;
  EXPECT_FALSE(parse_display_descriptor(nullptr, 30, &out, &error).ok());
}

TEST(GudDescriptor, BadFieldsAreRejectedWithTheirOffset) {
  struct Case {
    size_t offset;
    uint32_t value;
    bool word;
    int32_t bad_byte;
  };
  const Case cases[] = {
      {0, 0x12345678, true, 0},     // magic
      {4, 0, false, 4},             // version 0
      {4, 2, false, 4},             // version 2
      {18, 0, true, 18},            // max_width 0
      {26, 0, true, 26},            // max_height 0
      {18, 0x80000000u, true, 18},  // absurd width: would overflow size products
      {26, kMaxDimension + 1, true, 26},
      {14, 241, true, 14},            // min_width > max_width
      {22, 300, true, 22},            // min_height > max_height
      {5, kFlagFullUpdate, true, 5},  // FULL_UPDATE with LZ4
  };
  for (const Case& c : cases) {
    std::vector<uint8_t> d = descriptor();
    if (c.word) {
      put32(d, c.offset, c.value);
    } else {
      d[c.offset] = static_cast<uint8_t>(c.value);
    }
    std::string error;
    const Status s = parse_desc(d, &error);
    EXPECT_EQ(s.code, StatusCode::kBadFormat) << "offset " << c.offset;
    EXPECT_EQ(s.detail, c.bad_byte) << error;
    EXPECT_FALSE(error.empty());
  }
}

TEST(GudDescriptor, UnknownCompressionBitsAreDropped) {
  std::vector<uint8_t> d = descriptor();
  d[9] = 0xFE;  // no LZ4, unknown bits
  EXPECT_EQ(parsed(d).compression, 0);
  put32(d, 5, kFlagFullUpdate);  // FULL_UPDATE is fine without (known) compression
  EXPECT_EQ(parsed(d).flags, kFlagFullUpdate);
}

TEST(GudFormats, UnknownSkippedLimitsChecked) {
  std::vector<uint8_t> out;
  std::string error;
  const std::vector<uint8_t> offered = {0x99, kXrgb8888, 0x42, kRgb565};
  ASSERT_TRUE(parse_formats(offered.data(), offered.size(), &out, &error).ok()) << error;
  EXPECT_EQ(out, (std::vector<uint8_t>{kXrgb8888, kRgb565}));
  EXPECT_EQ(choose_format(out), kRgb565);
  EXPECT_EQ(choose_format({kR1, kXrgb8888}), kXrgb8888);
  EXPECT_EQ(choose_format({kR1, kRgb888}), kRgb888);
  EXPECT_EQ(choose_format({kR1, kR8}), 0);

  EXPECT_EQ(parse_formats(nullptr, 0, &out, &error).code, StatusCode::kBadFormat);  // none
  const std::vector<uint8_t> unknown = {0x02, 0x03};
  EXPECT_EQ(parse_formats(unknown.data(), unknown.size(), &out, &error).code,
            StatusCode::kNotSupported);
  const std::vector<uint8_t> too_many(kMaxFormats + 1, kRgb565);
  EXPECT_EQ(parse_formats(too_many.data(), too_many.size(), &out, &error).code,
            StatusCode::kBadFormat);
}

TEST(GudProperties, LengthsAndCounts) {
  std::vector<uint8_t> two(20, 0);
  two[0] = 12;  // BACKLIGHT_BRIGHTNESS
  two[2] = 80;
  two[10] = 50;  // ROTATION
  two[12] = 0x0F;
  two[19] = 0x80;  // a 64-bit value
  std::vector<Property> out;
  std::string error;
  ASSERT_TRUE(parse_properties(two.data(), two.size(), &out, &error).ok()) << error;
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].prop, 12);
  EXPECT_EQ(out[0].val, 80u);
  EXPECT_EQ(out[1].val, 0x800000000000000Fu);
  EXPECT_TRUE(parse_properties(nullptr, 0, &out, &error).ok());
  EXPECT_TRUE(out.empty());
  const Status truncated = parse_properties(two.data(), 15, &out, &error);
  EXPECT_EQ(truncated.code, StatusCode::kBadFormat);
  EXPECT_EQ(truncated.detail, 10);
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  const std::vector<uint8_t> many((kMaxProperties + 1) * kPropertySize, 0);
  EXPECT_EQ(parse_properties(many.data(), many.size(), &out, &error).code, StatusCode::kBadFormat);
}

TEST(GudConnectors, AtLeastOneAtMost32) {
  std::vector<Connector> out;
  std::string error;
  const std::vector<uint8_t> one = {0x42, 1, 0, 0, 0};  // unknown type -> PANEL, POLL_STATUS
  ASSERT_TRUE(parse_connectors(one.data(), one.size(), &out, &error).ok()) << error;
  EXPECT_EQ(out[0].type, 0);
  EXPECT_EQ(out[0].flags, 1u);
  EXPECT_FALSE(parse_connectors(nullptr, 0, &out, &error).ok());
  EXPECT_FALSE(parse_connectors(one.data(), 4, &out, &error).ok());
  const std::vector<uint8_t> many((kMaxConnectors + 1) * kConnectorSize, 0);
  EXPECT_FALSE(parse_connectors(many.data(), many.size(), &out, &error).ok());
}

DisplayMode mode240() {
  DisplayMode m;
  m.clock_khz = 240 * 240 * 60 / 1000;
  m.hdisplay = m.hsync_start = m.hsync_end = m.htotal = 240;
  m.vdisplay = m.vsync_start = m.vsync_end = m.vtotal = 240;
  m.flags = kModeFlagPreferred;
  return m;
}

TEST(GudModes, RoundTripAndBounds) {
  const DisplayDescriptor desc = parsed(descriptor());
  const auto bytes = encode_mode(mode240());
  std::vector<DisplayMode> out;
  std::string error;
  ASSERT_TRUE(parse_modes(bytes.data(), bytes.size(), desc, &out, &error).ok()) << error;
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].hdisplay, 240);
  EXPECT_EQ(out[0].flags, kModeFlagPreferred);
  EXPECT_TRUE(parse_modes(nullptr, 0, desc, &out, &error).ok());  // modes from EDID

  EXPECT_FALSE(parse_modes(bytes.data(), 23, desc, &out, &error).ok());  // truncated
  DisplayMode wide = mode240();
  wide.hdisplay = 320;  // outside min..max width
  auto b = encode_mode(wide);
  Status s = parse_modes(b.data(), b.size(), desc, &out, &error);
  EXPECT_EQ(s.code, StatusCode::kBadFormat);
  EXPECT_EQ(s.detail, 4);
  DisplayMode zero = mode240();
  zero.vdisplay = 0;
  b = encode_mode(zero);
  EXPECT_EQ(parse_modes(b.data(), b.size(), desc, &out, &error).detail, 12);
  DisplayMode order = mode240();
  order.htotal = 100;
  b = encode_mode(order);
  EXPECT_FALSE(parse_modes(b.data(), b.size(), desc, &out, &error).ok());
  const std::vector<uint8_t> many((kMaxModes + 1) * kModeSize, 0);
  EXPECT_FALSE(parse_modes(many.data(), many.size(), desc, &out, &error).ok());
}

TEST(GudStatus, OneByteAndErrnoMapping) {
  uint8_t status = 0xFF;
  std::string error;
  const uint8_t busy = kStatusBusy;
  ASSERT_TRUE(parse_status(&busy, 1, &status, &error).ok());
  EXPECT_EQ(status, kStatusBusy);
  EXPECT_FALSE(parse_status(&busy, 0, &status, &error).ok());
  EXPECT_EQ(status_to_errno(kStatusOk), 0);
  EXPECT_EQ(status_to_errno(kStatusBusy), EBUSY);
  EXPECT_EQ(status_to_errno(kStatusRequestNotSupported), EOPNOTSUPP);
  EXPECT_EQ(status_to_errno(kStatusProtocolError), EPROTO);
  EXPECT_EQ(status_to_errno(kStatusInvalidParameter), EINVAL);
  EXPECT_EQ(status_to_errno(kStatusError), EREMOTEIO);
  EXPECT_EQ(status_to_errno(200), EREMOTEIO);
}

TEST(GudSizes, BufferLengthsBandsAndCaps) {
  EXPECT_EQ(buffer_length(kRgb565, 240, 240), 115200u);
  EXPECT_EQ(buffer_length(kR1, 9, 2), 4u);
  EXPECT_EQ(buffer_length(kXrgb1111, 3, 1), 2u);
  EXPECT_EQ(buffer_length(kRgb888, 2, 2), 12u);
  EXPECT_EQ(buffer_length(0x77, 2, 2), 0u);
  DisplayDescriptor desc = parsed(descriptor());
  EXPECT_EQ(transfer_buffer_size(desc, {kRgb565, kXrgb8888}), 240u * 240u * 4u);
  desc.max_buffer_size = 4096;
  EXPECT_EQ(transfer_buffer_size(desc, {kRgb565}), 4096u);
  desc.max_buffer_size = 0xFFFFFFFFu;
  EXPECT_EQ(transfer_buffer_size(desc, {kRgb565}), kMaxBufferSize);
  EXPECT_EQ(rows_per_band(480, 240, 4096), 8u);
  EXPECT_EQ(rows_per_band(480, 5, 4096), 5u);
  EXPECT_EQ(rows_per_band(8192, 240, 4096), 0u);
  EXPECT_EQ(rows_per_band(0, 240, 4096), 0u);
}

TEST(GudEncode, SetBufferAndState) {
  SetBuffer b;
  b.x = 1;
  b.y = 0x0203;
  b.width = 240;
  b.height = 8;
  b.length = 3840;
  b.compression = kCompressionLz4;
  b.compressed_length = 0x01020304;
  const auto e = encode_set_buffer(b);
  EXPECT_EQ(e.size(), 25u);
  EXPECT_EQ(e[0], 1);
  EXPECT_EQ(e[4], 0x03);
  EXPECT_EQ(e[5], 0x02);
  EXPECT_EQ(e[8], 240);
  EXPECT_EQ(e[16], 3840 & 0xFF);
  EXPECT_EQ(e[17], 3840 >> 8);
  EXPECT_EQ(e[20], kCompressionLz4);
  EXPECT_EQ(e[21], 0x04);
  EXPECT_EQ(e[24], 0x01);

  const std::vector<uint8_t> s = encode_state(mode240(), kRgb565, 0, {{12, 80}});
  ASSERT_EQ(s.size(), 36u);
  EXPECT_EQ(s[4], 240);  // hdisplay
  EXPECT_EQ(s[24], kRgb565);
  EXPECT_EQ(s[25], 0);
  EXPECT_EQ(s[26], 12);
  EXPECT_EQ(s[28], 80);
}

}  // namespace
}  // namespace fxr::hal::gud
