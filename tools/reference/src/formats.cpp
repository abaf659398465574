#include "fxr/reference/formats.hpp"

#include <cmath>
#include <cstring>

namespace fxr::reference {
namespace {

bool host_little_endian() {
  const uint16_t probe = 1;
  uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

/// H.273 Round(x) = Sign(x) * Floor(Abs(x) + 0.5), on the exact quarter values used here.
int32_t h273_round(double x) {
  const double r = std::floor(std::fabs(x) + 0.5);
  return static_cast<int32_t>(x < 0 ? -r : r);
}

uint8_t clip8(int32_t v) { return static_cast<uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v); }

void put16(std::vector<uint8_t>* out, size_t at, uint32_t word, bool big_endian) {
  (*out)[at] = static_cast<uint8_t>(big_endian ? word >> 8 : word & 0xFF);
  (*out)[at + 1] = static_cast<uint8_t>(big_endian ? word & 0xFF : word >> 8);
}

uint32_t get16(const std::vector<uint8_t>& in, size_t at, bool big_endian) {
  return big_endian ? (uint32_t{in[at]} << 8) | in[at + 1] : (uint32_t{in[at + 1]} << 8) | in[at];
}

uint8_t expand(uint32_t v, int bits) {
  const uint32_t max = (1u << bits) - 1u;
  // round(v * 255 / max): never a tie (max is odd).
  return static_cast<uint8_t>((2u * v * 255u + max) / (2u * max));
}

}  // namespace

OutputFormatInfo format_info(OutputFormat f) {
  switch (f) {
    case OutputFormat::kRgb565:
      return {"rgb565", true};
    case OutputFormat::kRgb565BigEndian:
      return {"rgb565be", true};
    case OutputFormat::kRgb666:
      return {"rgb666", true};
    case OutputFormat::kRgb888:
      return {"rgb888", false};
    case OutputFormat::kXrgb8888:
      return {"xrgb8888", false};
    case OutputFormat::kGray8:
      return {"gray8", false};
    case OutputFormat::kGray4:
      return {"gray4", true};
    case OutputFormat::kYcgco444:
      return {"ycgco444", false};
  }
  return {"?", false};
}

std::vector<OutputFormat> all_output_formats() {
  return {OutputFormat::kRgb565, OutputFormat::kRgb565BigEndian, OutputFormat::kRgb666,
          OutputFormat::kRgb888, OutputFormat::kXrgb8888,        OutputFormat::kGray8,
          OutputFormat::kGray4,  OutputFormat::kYcgco444};
}

uint32_t bayer_index(int32_t x, int32_t y) {
  const uint32_t a = static_cast<uint32_t>(x ^ y) & 7u;
  const uint32_t b = static_cast<uint32_t>(y) & 7u;
  uint32_t interleaved = 0;
  for (int k = 0; k < 3; ++k) {
    interleaved |= ((a >> k) & 1u) << (2 * k);
    interleaved |= ((b >> k) & 1u) << (2 * k + 1);
  }
  uint32_t reversed = 0;
  for (int k = 0; k < 6; ++k) {
    reversed |= ((interleaved >> k) & 1u) << (5 - k);
  }
  return reversed;
}

uint32_t dither_threshold(int32_t x, int32_t y) { return 4u * bayer_index(x, y) + 2u; }

uint32_t quantize(uint32_t c, int bits, bool dither, int32_t x, int32_t y) {
  const uint32_t max = (1u << bits) - 1u;
  if (dither) {
    return (c * max + dither_threshold(x, y)) / 255u;
  }
  return (2u * c * max + 255u) / 510u;  // round(c * max / 255), no ties
}

uint8_t ycgco_y(uint8_t r, uint8_t g, uint8_t b) {
  return clip8(h273_round(r / 4.0 + g / 2.0 + b / 4.0));
}
uint8_t ycgco_cg(uint8_t r, uint8_t g, uint8_t b) {
  return clip8(h273_round(-r / 4.0 + g / 2.0 - b / 4.0) + 128);
}
uint8_t ycgco_co(uint8_t r, uint8_t /*g*/, uint8_t b) {
  return clip8(h273_round(r / 2.0 - b / 2.0) + 128);
}

size_t encoded_size(int32_t width, int32_t height, OutputFormat format) {
  const size_t w = static_cast<size_t>(width < 0 ? 0 : width);
  const size_t h = static_cast<size_t>(height < 0 ? 0 : height);
  switch (format) {
    case OutputFormat::kRgb565:
    case OutputFormat::kRgb565BigEndian:
      return 2 * w * h;
    case OutputFormat::kRgb666:
    case OutputFormat::kRgb888:
      return 3 * w * h;
    case OutputFormat::kXrgb8888:
      return 4 * w * h;
    case OutputFormat::kGray8:
      return w * h;
    case OutputFormat::kGray4:
      return (w + 1) / 2 * h;
    case OutputFormat::kYcgco444:
      return 3 * w * h;
  }
  return 0;
}

std::vector<uint8_t> encode(const RgbImage& image, OutputFormat format, bool dither) {
  const int32_t w = image.width;
  const int32_t h = image.height;
  std::vector<uint8_t> out(encoded_size(w, h, format), 0);
  const bool dith = dither && format_info(format).ditherable;
  const bool little = host_little_endian();
  const size_t plane = static_cast<size_t>(w) * static_cast<size_t>(h);
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      const size_t p = static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
      const uint8_t r = image.rgb[3 * p];
      const uint8_t g = image.rgb[3 * p + 1];
      const uint8_t b = image.rgb[3 * p + 2];
      switch (format) {
        case OutputFormat::kRgb565:
        case OutputFormat::kRgb565BigEndian: {
          const uint32_t word = (quantize(r, 5, dith, x, y) << 11) |
                                (quantize(g, 6, dith, x, y) << 5) | quantize(b, 5, dith, x, y);
          put16(&out, 2 * p, word, format == OutputFormat::kRgb565BigEndian || !little);
          break;
        }
        case OutputFormat::kRgb666:
          out[3 * p] = static_cast<uint8_t>(quantize(r, 6, dith, x, y) << 2);
          out[3 * p + 1] = static_cast<uint8_t>(quantize(g, 6, dith, x, y) << 2);
          out[3 * p + 2] = static_cast<uint8_t>(quantize(b, 6, dith, x, y) << 2);
          break;
        case OutputFormat::kRgb888:
          out[3 * p] = r;
          out[3 * p + 1] = g;
          out[3 * p + 2] = b;
          break;
        case OutputFormat::kXrgb8888: {
          const uint32_t word = 0xFF000000u | (uint32_t{r} << 16) | (uint32_t{g} << 8) | b;
          for (int i = 0; i < 4; ++i) {
            const int shift = little ? 8 * i : 8 * (3 - i);
            out[4 * p + static_cast<size_t>(i)] = static_cast<uint8_t>(word >> shift);
          }
          break;
        }
        case OutputFormat::kGray8:
          out[p] = ycgco_y(r, g, b);
          break;
        case OutputFormat::kGray4: {
          const uint32_t level = quantize(ycgco_y(r, g, b), 4, dith, x, y);
          const size_t at = static_cast<size_t>(y) * ((static_cast<size_t>(w) + 1) / 2) +
                            static_cast<size_t>(x) / 2;
          out[at] = static_cast<uint8_t>(out[at] | ((x & 1) != 0 ? level : level << 4));
          break;
        }
        case OutputFormat::kYcgco444:
          out[p] = ycgco_y(r, g, b);
          out[plane + p] = ycgco_cg(r, g, b);
          out[2 * plane + p] = ycgco_co(r, g, b);
          break;
      }
    }
  }
  return out;
}

RgbImage decode(const std::vector<uint8_t>& bytes, int32_t width, int32_t height,
                OutputFormat format) {
  RgbImage img = RgbImage::make(width, height);
  if (bytes.size() < encoded_size(width, height, format)) {
    return img;
  }
  const bool little = host_little_endian();
  const size_t plane = static_cast<size_t>(width) * static_cast<size_t>(height);
  for (int32_t y = 0; y < height; ++y) {
    for (int32_t x = 0; x < width; ++x) {
      const size_t p = static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
      uint8_t rgb[3] = {0, 0, 0};
      switch (format) {
        case OutputFormat::kRgb565:
        case OutputFormat::kRgb565BigEndian: {
          const uint32_t v =
              get16(bytes, 2 * p, format == OutputFormat::kRgb565BigEndian || !little);
          rgb[0] = expand(v >> 11, 5);
          rgb[1] = expand((v >> 5) & 63u, 6);
          rgb[2] = expand(v & 31u, 5);
          break;
        }
        case OutputFormat::kRgb666:
          for (size_t c = 0; c < 3; ++c) {
            rgb[c] = expand(bytes[3 * p + c] >> 2, 6);
          }
          break;
        case OutputFormat::kRgb888:
          for (size_t c = 0; c < 3; ++c) {
            rgb[c] = bytes[3 * p + c];
          }
          break;
        case OutputFormat::kXrgb8888:
          for (size_t c = 0; c < 3; ++c) {
            const size_t byte = little ? 2 - c : 1 + c;
            rgb[c] = bytes[4 * p + byte];
          }
          break;
        case OutputFormat::kGray8:
          rgb[0] = rgb[1] = rgb[2] = bytes[p];
          break;
        case OutputFormat::kGray4: {
          const uint8_t byte =
              bytes[static_cast<size_t>(y) * ((static_cast<size_t>(width) + 1) / 2) +
                    static_cast<size_t>(x) / 2];
          const uint32_t level = (x & 1) != 0 ? byte & 15u : byte >> 4;
          rgb[0] = rgb[1] = rgb[2] = expand(level, 4);
          break;
        }
        case OutputFormat::kYcgco444: {
          const int32_t yy = bytes[p];
          const int32_t cg = int32_t{bytes[plane + p]} - 128;
          const int32_t co = int32_t{bytes[2 * plane + p]} - 128;
          rgb[0] = clip8(yy - cg + co);
          rgb[1] = clip8(yy + cg);
          rgb[2] = clip8(yy - cg - co);
          break;
        }
      }
      for (size_t c = 0; c < 3; ++c) {
        img.rgb[3 * p + c] = rgb[c];
      }
    }
  }
  return img;
}

}  // namespace fxr::reference
