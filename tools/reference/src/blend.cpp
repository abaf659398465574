#include "fxr/reference/blend.hpp"

#include <algorithm>
#include <cmath>

namespace fxr::reference {

double blend_exact(BlendMode mode, double a, double s, double d) {
  const double alpha = a / 255.0;
  switch (mode) {
    case BlendMode::kOpaque:
      return s;
    case BlendMode::kAlpha:
      return alpha * s + (1.0 - alpha) * d;
    case BlendMode::kAdd:
      return std::min(255.0, alpha * s + d);
    case BlendMode::kMultiply:
      return s * d / 255.0;
  }
  return s;
}

uint8_t blend_rounded(BlendMode mode, uint32_t a, uint32_t s, uint32_t d) {
  // The exact value is n / 255 for an integer n: at least 1/510 from any half, far more than
  // the double's error, so floor(v + 1/2) is the rounding of the exact rational.
  const double v = std::floor(blend_exact(mode, a, s, d) + 0.5);
  return static_cast<uint8_t>(std::clamp(v, 0.0, 255.0));
}

RasterFrame render_snapped_blended(const std::vector<SnappedTriangle>& triangles,
                                   const std::vector<TriangleAlpha>& alpha, int32_t width,
                                   int32_t height, const RasterOptions& options,
                                   const std::vector<BlendState>& blend) {
  RasterFrame frame = cleared_frame(width, height, options);
  draw_snapped_blended(triangles, alpha, options, blend, &frame);
  return frame;
}

void draw_snapped_blended(const std::vector<SnappedTriangle>& triangles,
                          const std::vector<TriangleAlpha>& alpha, const RasterOptions& options,
                          const std::vector<BlendState>& blend, RasterFrame* frame_out) {
  RasterFrame& frame = *frame_out;
  const int32_t w = frame.image.width;
  const int32_t h = frame.image.height;
  std::vector<Fragment> fragments;
  for (size_t ti = 0; ti < triangles.size() && ti < alpha.size() && ti < blend.size(); ++ti) {
    const SnappedTriangle& t = triangles[ti];
    const BlendMode mode = blend[ti].mode;
    const bool writes_depth = mode == BlendMode::kOpaque && options.depth_write;
    count_outcome(frame.counts, rasterize_triangle(t, options.subpixel_bits, w, h, options.cull,
                                                   options.shade, &fragments));
    RasterCounts& n = frame.counts;
    for (const Fragment& f : fragments) {
      if (!depth_test_fragment(frame, options, f)) {
        continue;
      }
      const size_t at =
          static_cast<size_t>(f.y) * static_cast<size_t>(w) + static_cast<size_t>(f.x);
      const double exact_alpha =
          options.shade == ShadeModel::kFlat
              ? alpha[ti][0]
              : interpolate_at_pixel(t, options.subpixel_bits, f.x, f.y, alpha[ti].data());
      const auto a = static_cast<uint32_t>(std::clamp(std::floor(exact_alpha + 0.5), 0.0, 255.0));
      if (a < blend[ti].alpha_test) {
        continue;
      }
      ++n.written;
      if (writes_depth) {
        frame.depth[at] = f.depth;
      }
      for (size_t c = 0; c < 3; ++c) {
        uint8_t& dst = frame.image.rgb[3 * at + c];
        dst = blend_rounded(mode, a, f.rgb[c], dst);
      }
    }
  }
}

}  // namespace fxr::reference
