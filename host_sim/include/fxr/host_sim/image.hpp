// An image as the file sinks take and the readers return it: grey or RGB, 8 or 16 bits per
// sample, rows top to bottom without padding. Samples are kept in file order, 16-bit ones
// big-endian (as PGM/PPM and PNG store them), so a decoded file compares byte for byte.
#ifndef FXR_HOST_SIM_IMAGE_HPP
#define FXR_HOST_SIM_IMAGE_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fxr::host_sim {

/// Largest side the readers accept (a bound on what a corrupt header can make us allocate).
constexpr int32_t kMaxImageSide = 8192;

struct Image {
  int32_t width = 0;
  int32_t height = 0;
  int channels = 3;   ///< 1 (grey) or 3 (RGB)
  int bit_depth = 8;  ///< 8 or 16
  std::vector<uint8_t> data;

  /// A zero-filled image; the arguments must satisfy valid().
  static Image make(int32_t width, int32_t height, int channels, int bit_depth);

  /// Sizes in [1, kMaxImageSide], channels 1 or 3, bit depth 8 or 16, data of the right size.
  bool valid() const;
  std::size_t bytes_per_sample() const { return bit_depth == 16 ? 2 : 1; }
  std::size_t row_bytes() const;
  std::size_t sample_offset(int32_t x, int32_t y, int channel) const;
  uint32_t sample(int32_t x, int32_t y, int channel) const;
  void set_sample(int32_t x, int32_t y, int channel, uint32_t value);
};

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_IMAGE_HPP
