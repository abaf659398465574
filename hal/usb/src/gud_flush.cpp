#include "fxr/hal/usb/gud_flush.hpp"

#include <lz4.h>

#include <climits>

namespace fxr::hal::gud {

namespace {

// One row of big-endian RGB565 into the device format.
void convert_row(const uint8_t* src, int32_t width, uint8_t format, uint8_t* dst) {
  for (int32_t x = 0; x < width; ++x) {
    const uint8_t hi = src[2 * x];
    const uint8_t lo = src[2 * x + 1];
    if (format == kRgb565) {
      dst[2 * x] = lo;  // little-endian u16
      dst[2 * x + 1] = hi;
    } else {
      const uint32_t v = (static_cast<uint32_t>(hi) << 8) | lo;
      const uint32_t r5 = v >> 11, g6 = (v >> 5) & 0x3F, b5 = v & 0x1F;
      dst[4 * x] = static_cast<uint8_t>((b5 << 3) | (b5 >> 2));
      dst[4 * x + 1] = static_cast<uint8_t>((g6 << 2) | (g6 >> 4));
      dst[4 * x + 2] = static_cast<uint8_t>((r5 << 3) | (r5 >> 2));
      dst[4 * x + 3] = 0xFF;
    }
  }
}

}  // namespace

Status plan_flush(const Rect& rect, const uint8_t* pixels, uint32_t stride, uint8_t format,
                  uint32_t buffer_size, bool lz4, std::vector<Band>* bands) {
  bands->clear();
  if (rect.width <= 0 || rect.height <= 0 || rect.x < 0 || rect.y < 0 || pixels == nullptr ||
      (format != kRgb565 && format != kXrgb8888)) {
    return Status::error(StatusCode::kInvalidArgument);
  }
  const uint64_t pitch = row_pitch(format, static_cast<uint32_t>(rect.width));
  const uint32_t rows = rows_per_band(pitch, static_cast<uint32_t>(rect.height), buffer_size);
  if (rows == 0) {
    return Status::error(StatusCode::kBufferTooSmall, static_cast<int32_t>(pitch));
  }
  for (int32_t y = 0; y < rect.height; y += static_cast<int32_t>(rows)) {
    const int32_t h =
        rect.height - y < static_cast<int32_t>(rows) ? rect.height - y : static_cast<int32_t>(rows);
    const size_t len = static_cast<size_t>(pitch) * static_cast<size_t>(h);  // <= buffer_size
    std::vector<uint8_t> raw(len);
    for (int32_t r = 0; r < h; ++r) {
      convert_row(pixels + static_cast<size_t>(y + r) * stride, rect.width, format,
                  raw.data() + static_cast<size_t>(r) * pitch);
    }
    Band band;
    band.request.x = static_cast<uint32_t>(rect.x);
    band.request.y = static_cast<uint32_t>(rect.y + y);
    band.request.width = static_cast<uint32_t>(rect.width);
    band.request.height = static_cast<uint32_t>(h);
    band.request.length = static_cast<uint32_t>(len);
    if (lz4 && len <= static_cast<size_t>(INT_MAX)) {
      std::vector<uint8_t> packed(len);
      const int n = LZ4_compress_default(reinterpret_cast<const char*>(raw.data()),
                                         reinterpret_cast<char*>(packed.data()),
                                         static_cast<int>(len), static_cast<int>(len));
      if (n > 0) {  // 0: would not fit in len bytes, send this band uncompressed
        packed.resize(static_cast<size_t>(n));
        band.request.compression = kCompressionLz4;
        band.request.compressed_length = static_cast<uint32_t>(n);
        band.payload = std::move(packed);
      }
    }
    if (band.request.compression == 0) {
      band.payload = std::move(raw);
    }
    bands->push_back(std::move(band));
  }
  return kOkStatus;
}

bool unpack_band(const SetBuffer& request, const uint8_t* payload, size_t payload_len,
                 std::vector<uint8_t>* pixels, std::string* error) {
  if (request.compression == 0) {
    if (payload_len != request.length) {
      *error = "bulk " + std::to_string(payload_len) + " bytes, SET_BUFFER said " +
               std::to_string(request.length);
      return false;
    }
    pixels->assign(payload, payload + payload_len);
    return true;
  }
  if (request.compression != kCompressionLz4 || request.compressed_length == 0 ||
      payload_len != request.compressed_length || request.length > static_cast<uint32_t>(INT_MAX) ||
      payload_len > static_cast<size_t>(INT_MAX)) {
    *error = "bad compressed band header";
    return false;
  }
  pixels->assign(request.length, 0);
  const int n = LZ4_decompress_safe(
      reinterpret_cast<const char*>(payload), reinterpret_cast<char*>(pixels->data()),
      static_cast<int>(payload_len), static_cast<int>(request.length));
  if (n != static_cast<int>(request.length)) {
    *error = "LZ4 block decompressed to " + std::to_string(n) + " bytes, expected " +
             std::to_string(request.length);
    return false;
  }
  return true;
}

}  // namespace fxr::hal::gud
