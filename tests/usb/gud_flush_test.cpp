// GUD flush bands: a frame cut into SET_BUFFER bands (plain and LZ4) and unpacked the way a
// device does it arrives intact; bands respect the device's buffer size; an incompressible
// band falls back to plain; corrupt or truncated payloads are refused by the unpacker.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/hal/usb/gud_flush.hpp"

namespace fxr::hal::gud {
namespace {

// A w x h RGB565 big-endian frame: smooth gradient (compresses) or noise (does not).
std::vector<uint8_t> frame(int32_t w, int32_t h, bool noise) {
  std::vector<uint8_t> f(static_cast<size_t>(w) * h * 2);
  uint32_t seed = 12345;
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      uint16_t v;
      if (noise) {
        seed = seed * 1664525u + 1013904223u;
        v = static_cast<uint16_t>(seed >> 16);
      } else {
        v = static_cast<uint16_t>(((x * 31 / w) << 11) | ((y * 63 / h) << 5) | 7);
      }
      f[(static_cast<size_t>(y) * w + x) * 2] = static_cast<uint8_t>(v >> 8);
      f[(static_cast<size_t>(y) * w + x) * 2 + 1] = static_cast<uint8_t>(v);
    }
  }
  return f;
}

// The emulated device's frame buffer (GUD RGB565, little-endian), filled band by band.
std::vector<uint8_t> receive(const std::vector<Band>& bands, int32_t w, int32_t h) {
  std::vector<uint8_t> fb(static_cast<size_t>(w) * h * 2, 0);
  for (const Band& b : bands) {
    std::vector<uint8_t> px;
    std::string error;
    EXPECT_TRUE(unpack_band(b.request, b.payload.data(), b.payload.size(), &px, &error)) << error;
    EXPECT_EQ(px.size(), static_cast<size_t>(b.request.width) * b.request.height * 2);
    for (uint32_t r = 0; r < b.request.height && !px.empty(); ++r) {
      for (uint32_t c = 0; c < b.request.width * 2; ++c) {
        fb[((b.request.y + r) * static_cast<size_t>(w) + b.request.x) * 2 + c] =
            px[r * b.request.width * 2 + c];
      }
    }
  }
  return fb;
}

void expect_same_pixels(const std::vector<uint8_t>& be, const std::vector<uint8_t>& le) {
  ASSERT_EQ(be.size(), le.size());
  size_t bad = 0;
  for (size_t i = 0; i < be.size(); i += 2) {
    bad += (be[i] != le[i + 1] || be[i + 1] != le[i]) ? 1 : 0;
  }
  EXPECT_EQ(bad, 0u) << "pixels differ";
}

TEST(GudFlush, PlainAndLz4FramesArriveIntact) {
  const int32_t w = 240, h = 240;
  for (const bool noise : {false, true}) {
    const std::vector<uint8_t> f = frame(w, h, noise);
    for (const bool lz4 : {false, true}) {
      std::vector<Band> bands;
      ASSERT_TRUE(plan_flush(Rect{0, 0, w, h}, f.data(), w * 2, kRgb565, 16384, lz4, &bands).ok());
      EXPECT_EQ(bands.size(), (240u + 33u) / 34u);  // 16384 / 480 = 34 rows per band
      for (const Band& b : bands) {
        EXPECT_LE(b.request.length, 16384u);
        EXPECT_LE(b.payload.size(), 16384u);
        const auto encoded = encode_set_buffer(b.request);
        EXPECT_EQ(encoded.size(), kSetBufferSize);
        if (lz4 && !noise) {
          EXPECT_EQ(b.request.compression, kCompressionLz4);
          EXPECT_LT(b.request.compressed_length, b.request.length);
        }
        if (noise || !lz4) {
          EXPECT_EQ(b.request.compression, 0) << "noise must fall back to plain";
        }
      }
      expect_same_pixels(f, receive(bands, w, h));
    }
  }
}

TEST(GudFlush, DamageRectangleBands) {
  const int32_t w = 160, h = 128;
  const std::vector<uint8_t> f = frame(w, h, false);
  const Rect r{10, 20, 50, 30};
  std::vector<Band> bands;
  ASSERT_TRUE(plan_flush(r, f.data() + (20 * w + 10) * 2, w * 2, kRgb565, 1000, true, &bands).ok());
  ASSERT_EQ(bands.size(), 3u);  // 1000 / 100 = 10 rows per band
  EXPECT_EQ(bands[0].request.x, 10u);
  EXPECT_EQ(bands[2].request.y, 40u);
  EXPECT_EQ(bands[2].request.height, 10u);
  const std::vector<uint8_t> fb = receive(bands, w, h);
  for (int32_t y = r.y; y < r.y + r.height; ++y) {
    for (int32_t x = r.x; x < r.x + r.width; ++x) {
      const size_t i = (static_cast<size_t>(y) * w + x) * 2;
      ASSERT_EQ(fb[i], f[i + 1]) << x << "," << y;
      ASSERT_EQ(fb[i + 1], f[i]) << x << "," << y;
    }
  }
}

TEST(GudFlush, Xrgb8888Conversion) {
  const std::vector<uint8_t> px = {0xF8, 0x00, 0x07, 0xE0, 0x00, 0x1F};  // red, green, blue
  std::vector<Band> bands;
  ASSERT_TRUE(plan_flush(Rect{0, 0, 3, 1}, px.data(), 6, kXrgb8888, 4096, false, &bands).ok());
  ASSERT_EQ(bands.size(), 1u);
  EXPECT_EQ(bands[0].payload,
            (std::vector<uint8_t>{0, 0, 0xFF, 0xFF, 0, 0xFF, 0, 0xFF, 0xFF, 0, 0, 0xFF}));
}

TEST(GudFlush, RefusedArguments) {
  const std::vector<uint8_t> px(480, 0);
  std::vector<Band> bands;
  EXPECT_EQ(plan_flush(Rect{0, 0, 240, 1}, px.data(), 480, kRgb565, 479, false, &bands).code,
            StatusCode::kBufferTooSmall);
  EXPECT_EQ(plan_flush(Rect{0, 0, 0, 1}, px.data(), 480, kRgb565, 4096, false, &bands).code,
            StatusCode::kInvalidArgument);
  EXPECT_EQ(plan_flush(Rect{0, 0, 1, 1}, nullptr, 480, kRgb565, 4096, false, &bands).code,
            StatusCode::kInvalidArgument);
  EXPECT_EQ(plan_flush(Rect{0, 0, 1, 1}, px.data(), 480, kR1, 4096, false, &bands).code,
            StatusCode::kInvalidArgument);
}

TEST(GudFlush, CorruptAndTruncatedPayloadsAreRefused) {
  const std::vector<uint8_t> f = frame(64, 64, false);
  std::vector<Band> bands;
  ASSERT_TRUE(plan_flush(Rect{0, 0, 64, 64}, f.data(), 128, kRgb565, 8192, true, &bands).ok());
  ASSERT_EQ(bands[0].request.compression, kCompressionLz4);
  const Band& b = bands[0];
  std::vector<uint8_t> out;
  std::string error;
  // Truncated bulk payload.
  EXPECT_FALSE(unpack_band(b.request, b.payload.data(), b.payload.size() - 1, &out, &error));
  // A header claiming fewer pixels than the block holds.
  SetBuffer short_len = b.request;
  short_len.length -= 2;
  EXPECT_FALSE(unpack_band(short_len, b.payload.data(), b.payload.size(), &out, &error));
  // Garbage in the block.
  std::vector<uint8_t> garbage = b.payload;
  for (size_t i = 0; i < garbage.size(); i += 3) {
    garbage[i] ^= 0xA5;
  }
  EXPECT_FALSE(unpack_band(b.request, garbage.data(), garbage.size(), &out, &error));
  // compressed_length 0 with compression set.
  SetBuffer zero = b.request;
  zero.compressed_length = 0;
  EXPECT_FALSE(unpack_band(zero, b.payload.data(), b.payload.size(), &out, &error));
}

}  // namespace
}  // namespace fxr::hal::gud
