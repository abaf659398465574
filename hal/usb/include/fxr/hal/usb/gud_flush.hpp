// Turning a damaged rectangle into what a GUD device receives, as the Linux host does it
// (gud_pipe.c gud_flush_work): the rectangle is cut into bands of whole rows that fit the
// device's transfer buffer; each band's pixels are converted from the renderer's RGB565
// (big-endian, the HAL's wire order) to the device format (GUD RGB565 is a little-endian u16,
// XRGB8888 is bytes B, G, R, X) and packed tightly; with LZ4 offered, each band is compressed
// as a raw LZ4 block (no frame header) and sent uncompressed when that does not shrink it.
// A band is one SET_BUFFER request plus one bulk OUT of `payload`.
#ifndef FXR_HAL_USB_GUD_FLUSH_HPP
#define FXR_HAL_USB_GUD_FLUSH_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/hal/geometry.hpp"
#include "fxr/hal/status.hpp"
#include "fxr/hal/usb/gud_protocol.hpp"

namespace fxr::hal::gud {

struct Band {
  SetBuffer request;             ///< x, y, size, lengths, compression for SET_BUFFER
  std::vector<uint8_t> payload;  ///< the bulk OUT bytes (compressed_length or length of them)
};

/// Bands for `rect` of a frame whose row r starts at `pixels + r * stride` (the rect's first
/// pixel first; RGB565 big-endian). `format` is kRgb565 or kXrgb8888; `lz4` compresses.
/// Errors: kInvalidArgument (empty rect, null pixels, other formats), kBufferTooSmall when
/// one row does not fit `buffer_size` (detail: bytes needed).
Status plan_flush(const Rect& rect, const uint8_t* pixels, uint32_t stride, uint8_t format,
                  uint32_t buffer_size, bool lz4, std::vector<Band>* bands);

/// The device's side of one band, for tests and emulators: decompress (LZ4_decompress_safe,
/// bounded by `request.length`) and check the lengths. False with `error` on any mismatch.
bool unpack_band(const SetBuffer& request, const uint8_t* payload, size_t payload_len,
                 std::vector<uint8_t>* pixels, std::string* error);

}  // namespace fxr::hal::gud

#endif  // FXR_HAL_USB_GUD_FLUSH_HPP
