// A palette for the 4- and 8-bit texel formats: the image's own colours when they fit, else a
// median cut, each deterministic (the same image gives the same palette and indices on every
// host).
//
//  * At most N distinct colours: they are the palette, sorted by (r, g, b), and every texel
//    keeps its colour exactly.
//  * More: median cut over the distinct colours weighted by their counts. Until there are N
//    boxes, the box whose widest channel range is largest (ties: the earlier box; channels
//    r, g, b in that order) is split on that channel at the weighted median (the colours of
//    the lower half by that channel, then by (r, g, b), up to and including the one where
//    the running count first reaches half of the box's). An entry is its box's count-weighted
//    mean colour, rounded half up. Each texel then takes the entry nearest in squared RGB
//    distance (ties: the lower index).
#ifndef FXR_SCENE_PALETTE_QUANTIZER_HPP
#define FXR_SCENE_PALETTE_QUANTIZER_HPP

#include <array>
#include <cstdint>
#include <vector>

namespace fxr::scene {

using Rgb = std::array<uint8_t, 3>;

struct Palette {
  std::vector<Rgb> entries;      ///< at most the requested size
  std::vector<uint8_t> indices;  ///< one per texel, into entries
};

/// Quantise `texels` (RGB triples) to at most `size` (2..256) colours.
Palette quantize_palette(const std::vector<Rgb>& texels, uint32_t size);

}  // namespace fxr::scene

#endif  // FXR_SCENE_PALETTE_QUANTIZER_HPP
