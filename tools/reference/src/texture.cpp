#include "fxr/reference/texture.hpp"

#include <cmath>

namespace fxr::reference {
namespace {

/// An n-bit channel widened to 0..255 by the rounded quotient (the contract's value).
double widen(uint32_t code, int bits) {
  const double max = std::ldexp(1.0, bits) - 1.0;
  return std::floor(code * 255.0 / max + 0.5);
}

uint32_t le16(const uint8_t* p) { return p[0] + 256u * p[1]; }

std::array<double, 4> decode_one(const Texture& t, int32_t i, int32_t j) {
  const uint8_t* row = t.texels + static_cast<size_t>(j) * t.row_bytes;
  const auto palette = [&t](uint32_t index) {
    const uint8_t* p = t.palette + 4 * static_cast<size_t>(index);
    return std::array<double, 4>{double(p[0]), double(p[1]), double(p[2]), double(p[3])};
  };
  const size_t x = static_cast<size_t>(i);
  switch (t.format) {
    case TexelFormat::kRgb565: {
      const uint32_t p = le16(row + 2 * x);
      return {widen(p / 2048, 5), widen((p / 32) % 64, 6), widen(p % 32, 5), 255.0};
    }
    case TexelFormat::kArgb1555: {
      const uint32_t p = le16(row + 2 * x);
      return {widen((p / 1024) % 32, 5), widen((p / 32) % 32, 5), widen(p % 32, 5),
              p >= 32768 ? 255.0 : 0.0};
    }
    case TexelFormat::kArgb4444: {
      const uint32_t p = le16(row + 2 * x);
      return {widen((p / 256) % 16, 4), widen((p / 16) % 16, 4), widen(p % 16, 4),
              widen(p / 4096, 4)};
    }
    case TexelFormat::kRgb888:
      return {double(row[3 * x]), double(row[3 * x + 1]), double(row[3 * x + 2]), 255.0};
    case TexelFormat::kRgba8888:
      return {double(row[4 * x]), double(row[4 * x + 1]), double(row[4 * x + 2]),
              double(row[4 * x + 3])};
    case TexelFormat::kGray8:
      return {double(row[x]), double(row[x]), double(row[x]), 255.0};
    case TexelFormat::kIndex8:
      return palette(row[x]);
    case TexelFormat::kIndex4:
      return palette(i % 2 == 0 ? row[x / 2] / 16u : row[x / 2] % 16u);
  }
  return {0, 0, 0, 0};
}

/// a - b floor(a / b) for b > 0.
int64_t floor_mod(int64_t a, int64_t b) {
  int64_t r = a % b;
  return r < 0 ? r + b : r;
}

}  // namespace

TextureImage decode_texture(const Texture& texture) {
  TextureImage image;
  image.width = texture.width;
  image.height = texture.height;
  image.rgba.reserve(static_cast<size_t>(image.width) * static_cast<size_t>(image.height));
  for (int32_t j = 0; j < image.height; ++j) {
    for (int32_t i = 0; i < image.width; ++i) {
      image.rgba.push_back(decode_one(texture, i, j));
    }
  }
  return image;
}

int64_t wrap_index(int64_t i, int64_t size, TextureWrap mode) {
  switch (mode) {
    case TextureWrap::kRepeat:
      return floor_mod(i, size);
    case TextureWrap::kClampToEdge:
      return i < 0 ? 0 : i > size - 1 ? size - 1 : i;
    case TextureWrap::kMirroredRepeat: {
      const int64_t a = floor_mod(i, 2 * size) - size;
      const int64_t mirrored = a >= 0 ? a : -(1 + a);
      return (size - 1) - mirrored;
    }
  }
  return 0;
}

TextureSample sample_texture(const TextureImage& image, const TextureSampler& sampler, double u,
                             double v) {
  TextureSample s;
  if (sampler.filter == TextureFilter::kNearest) {
    s.texel_u = wrap_index(static_cast<int64_t>(std::floor(u)), image.width, sampler.wrap_u);
    s.texel_v = wrap_index(static_cast<int64_t>(std::floor(v)), image.height, sampler.wrap_v);
    s.rgba = image.at(s.texel_u, s.texel_v);
    return s;
  }
  const double us = u - 0.5;
  const double vs = v - 0.5;
  s.texel_u = static_cast<int64_t>(std::floor(us));
  s.texel_v = static_cast<int64_t>(std::floor(vs));
  s.weight_u = us - std::floor(us);
  s.weight_v = vs - std::floor(vs);
  const int64_t x[2] = {wrap_index(s.texel_u, image.width, sampler.wrap_u),
                        wrap_index(s.texel_u + 1, image.width, sampler.wrap_u)};
  const int64_t y[2] = {wrap_index(s.texel_v, image.height, sampler.wrap_v),
                        wrap_index(s.texel_v + 1, image.height, sampler.wrap_v)};
  const double wu[2] = {1.0 - s.weight_u, s.weight_u};
  const double wv[2] = {1.0 - s.weight_v, s.weight_v};
  for (int c = 0; c < 4; ++c) {
    double sum = 0;
    for (int b = 0; b < 2; ++b) {
      for (int a = 0; a < 2; ++a) {
        sum += wu[a] * wv[b] * image.at(x[a], y[b])[static_cast<size_t>(c)];
      }
    }
    s.rgba[static_cast<size_t>(c)] = sum;
  }
  return s;
}

std::array<double, 3> combine_texel(TextureCombine mode, const std::array<double, 4>& texel,
                                    const std::array<double, 3>& shaded) {
  std::array<double, 3> out{};
  const double alpha = texel[3] / 255.0;
  for (size_t c = 0; c < 3; ++c) {
    switch (mode) {
      case TextureCombine::kModulate:
        out[c] = texel[c] * shaded[c] / 255.0;
        break;
      case TextureCombine::kReplace:
        out[c] = texel[c];
        break;
      case TextureCombine::kDecal:
        out[c] = alpha * texel[c] + (1.0 - alpha) * shaded[c];
        break;
    }
  }
  return out;
}

double interpolate_fragment(const double weight[3], const double a[3], const double* q) {
  double num = 0;
  double den = 0;
  for (int k = 0; k < 3; ++k) {
    const double wq = q == nullptr ? weight[k] : weight[k] * q[k];
    num += wq * a[k];
    den += wq;
  }
  return q == nullptr ? num : num / den;
}

int mip_level(const double xy[3][2], const double uv[3][2], int level_count, double* lambda) {
  const auto area = [](const double p[3][2]) {
    return std::fabs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
                     (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
  };
  const double screen = area(xy);
  const double texel = area(uv);
  if (screen == 0 || texel == 0) {
    if (lambda != nullptr) {
      *lambda = screen == 0 ? 0 : -INFINITY;
    }
    return 0;
  }
  const double l = 0.5 * std::log2(texel / screen);
  if (lambda != nullptr) {
    *lambda = l;
  }
  const double k = std::floor(l + 0.5);
  return k < 0 ? 0 : k > level_count - 1 ? level_count - 1 : static_cast<int>(k);
}

double distance_to_texel_boundary(double u) { return std::fabs(u - std::nearbyint(u)); }

TexturedFragment shade_textured_fragment(const double weight[3],
                                         const std::array<TexturedCorner, 3>& corners,
                                         bool perspective, const TextureImage& image,
                                         const TextureSampler& sampler) {
  const double q[3] = {corners[0].q, corners[1].q, corners[2].q};
  const double* qp = perspective ? q : nullptr;
  TexturedFragment f;
  for (size_t c = 0; c < 3; ++c) {
    const double a[3] = {corners[0].colour[c], corners[1].colour[c], corners[2].colour[c]};
    f.shaded[c] = interpolate_fragment(weight, a, qp);
  }
  const double us[3] = {corners[0].u, corners[1].u, corners[2].u};
  const double vs[3] = {corners[0].v, corners[1].v, corners[2].v};
  f.u = interpolate_fragment(weight, us, qp);
  f.v = interpolate_fragment(weight, vs, qp);
  f.sample = sample_texture(image, sampler, f.u, f.v);
  f.colour = combine_texel(sampler.combine, f.sample.rgba, f.shaded);
  return f;
}

}  // namespace fxr::reference
