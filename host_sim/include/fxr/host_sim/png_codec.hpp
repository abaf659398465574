// PNG in memory through libpng: grey 8/16-bit and RGB 8/16-bit, no alpha, no interlacing.
#ifndef FXR_HOST_SIM_PNG_CODEC_HPP
#define FXR_HOST_SIM_PNG_CODEC_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/result.hpp"

namespace fxr::host_sim {

Result encode_png(const Image& image, std::vector<uint8_t>* out);

/// Decode any PNG to grey or RGB: palettes are expanded to RGB, grey below 8 bits to 8,
/// alpha is dropped, interlacing undone; 8 and 16-bit depths are kept.
Result decode_png(const uint8_t* data, std::size_t size, const std::string& name, Image* out);

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_PNG_CODEC_HPP
