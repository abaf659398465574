// The reference of textures (docs/contract.md rule 13) in double: texel coordinates
// interpolated exactly from a fragment's barycentric weights, the texel chosen by floor and
// the wrap formulas, bilinear weights as the exact fractions (not the core's 12-bit ones), and
// the combine modes as real-valued products. It shares the texture's description (the byte
// layout of fxr::Texture and the sampler's enums) with the core, not its arithmetic: texels
// widen by the rounded quotient c * 255 / (2^n - 1) in double, where the core multiplies
// and shifts.
#ifndef FXR_REFERENCE_TEXTURE_HPP
#define FXR_REFERENCE_TEXTURE_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fxr/texture.hpp"  // Texture (the bytes' layout) and the sampler's enums only

namespace fxr::reference {

/// A texture decoded to RGBA, 0..255 per channel, rows top to bottom.
struct TextureImage {
  int32_t width = 0;
  int32_t height = 0;
  std::vector<std::array<double, 4>> rgba;
  const std::array<double, 4>& at(int64_t i, int64_t j) const {
    return rgba[static_cast<std::size_t>(j * width + i)];
  }
};

/// Decode the bytes of a valid texture (Texture::valid()).
TextureImage decode_texture(const Texture& texture);

/// The wrap mode on texel index i of a side of `size` texels.
int64_t wrap_index(int64_t i, int64_t size, TextureWrap mode);

/// What sampling at one texel coordinate gives.
struct TextureSample {
  std::array<double, 4> rgba{};  ///< filtered, 0..255
  int64_t texel_u = 0;           ///< nearest: the chosen texel (wrapped); bilinear: i0 (unwrapped)
  int64_t texel_v = 0;
  double weight_u = 0;  ///< bilinear: frac(u - 1/2), the weight of texel i0 + 1
  double weight_v = 0;
};

/// Sample at texel coordinate (u, v) (texels: texel i covers [i, i + 1)).
TextureSample sample_texture(const TextureImage& image, const TextureSampler& sampler, double u,
                             double v);

/// The combine mode on a filtered texel and a shaded colour (both 0..255, unrounded).
std::array<double, 3> combine_texel(TextureCombine mode, const std::array<double, 4>& texel,
                                    const std::array<double, 3>& shaded);

/// An attribute at a fragment from its barycentric weights: sum_k w_k a_k, or with
/// perspective weights q (q != nullptr) sum_k w_k q_k a_k / sum_k w_k q_k.
double interpolate_fragment(const double weight[3], const double a[3], const double* q);

/// Distance from u (texels) to the nearest texel boundary (an integer).
double distance_to_texel_boundary(double u);

/// The mipmap level of a triangle: lambda = log2(A_tex / A_scr) / 2 with A_tex its area in
/// level-0 texels (from `uv`, texels) and A_scr its screen area (from `xy`, pixels); the level
/// floor(lambda + 1/2) clamped to [0, level_count - 1] (0 for a zero area). `lambda` (optional)
/// receives lambda.
int mip_level(const double xy[3][2], const double uv[3][2], int level_count,
              double* lambda = nullptr);

/// One vertex of a textured triangle for the reference: colour 0..255 per channel, texel
/// coordinates in texels, q the perspective weight (read when perspective).
struct TexturedCorner {
  std::array<double, 3> colour{};
  double u = 0;
  double v = 0;
  double q = 1;
};

/// What a textured fragment is exactly: its shaded colour, texel coordinates, the sample
/// there and the combined colour (0..255, unrounded).
struct TexturedFragment {
  std::array<double, 3> shaded{};
  double u = 0;
  double v = 0;
  TextureSample sample;
  std::array<double, 3> colour{};
};

/// The textured fragment at barycentric weights `weight` (vertex order of `corners`).
TexturedFragment shade_textured_fragment(const double weight[3],
                                         const std::array<TexturedCorner, 3>& corners,
                                         bool perspective, const TextureImage& image,
                                         const TextureSampler& sampler);

}  // namespace fxr::reference

#endif  // FXR_REFERENCE_TEXTURE_HPP
