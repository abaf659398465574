// Netpbm binary formats in memory: P5 (PGM, grey) and P6 (PPM, RGB), maxval 255 (8-bit) or
// 65535 (16-bit samples, big-endian, as Netpbm defines them).
#ifndef FXR_HOST_SIM_PNM_CODEC_HPP
#define FXR_HOST_SIM_PNM_CODEC_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/result.hpp"

namespace fxr::host_sim {

/// P5 for a grey image, P6 for an RGB one; maxval 255 or 65535 by bit depth.
Result encode_pnm(const Image& image, std::vector<uint8_t>* out);

/// Decode the first image of a P5 or P6 file. Only maxval 255 and 65535 are accepted (the
/// two the sinks write), sides 1..kMaxImageSide; the pixel bytes the header claims must be in
/// `data` before the image is allocated ("truncated pixel data (14 of 402653184 bytes)").
/// `name` is used in error messages.
Result decode_pnm(const uint8_t* data, std::size_t size, const std::string& name, Image* out);

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_PNM_CODEC_HPP
