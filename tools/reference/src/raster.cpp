#include "fxr/reference/raster.hpp"

#include <algorithm>
#include <cmath>

#include "wide_int.hpp"

namespace fxr::reference {
namespace {

using detail::I128;

/// Attribute values are read on a grid of 2^-30 of their unit.
constexpr int kAttributeGridBits = 30;
constexpr double kAttributeGrid = 1073741824.0;  // 2^30

/// An attribute value as an integer multiple of 2^-30, nearest (ties to even; the grid is
/// finer than any input the core takes: Q8.8 colour, Q1.30 depth). Clamped to +-2^15 of
/// its unit (colour is 0..255, depth 0..1): then |value| < 2^45 on the grid, the sums
/// below stay under 2^90 even after the D16 scale, and every rounded quotient under 2^48.
/// NaN reads as 0.
int64_t grid_value(double v) {
  if (!(v == v)) {
    return 0;
  }
  constexpr double kLimit = 32768.0;
  const double c = v > kLimit ? kLimit : v < -kLimit ? -kLimit : v;
  return static_cast<int64_t>(std::nearbyint(c * kAttributeGrid));
}

/// floor(n / d) for d > 0 in int64.
int64_t floor_div(int64_t n, int64_t d) {
  const int64_t q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}

int64_t ceil_div(int64_t n, int64_t d) { return -floor_div(-n, d); }

struct Edge {
  int64_t ax;
  int64_t ay;
  int64_t dx;
  int64_t dy;
  int64_t sign;
  bool owns_boundary;  ///< top or left edge
  /// s * ((b - a) x (P - a)), exact: every factor < 2^21.
  int64_t value(int64_t px, int64_t py) const { return sign * (dx * (py - ay) - dy * (px - ax)); }
};

Edge make_edge(const SnappedVertex& a, const SnappedVertex& b, int64_t sign) {
  Edge e{a.x, a.y, b.x - a.x, b.y - a.y, sign, false};
  const int64_t nx = -sign * e.dy;  // the inward normal
  const int64_t ny = sign * e.dx;
  const bool top = e.dy == 0 && ny > 0;
  const bool left = e.dy != 0 && nx > 0;
  e.owns_boundary = top || left;
  return e;
}

/// Edge k is opposite vertex k, so E_k / area is vertex k's barycentric weight.
void make_edges(const SnappedTriangle& t, int64_t sign, Edge edges[3]) {
  edges[0] = make_edge(t[1], t[2], sign);
  edges[1] = make_edge(t[2], t[0], sign);
  edges[2] = make_edge(t[0], t[1], sign);
}

/// Rule 3 for one edge value: inside, or on an edge the triangle owns.
bool edge_admits(const Edge& edge, int64_t value) {
  return value > 0 || (value == 0 && edge.owns_boundary);
}

int64_t pixel_centre(int32_t i, int subpixel_bits) {
  return int64_t{i} * (int64_t{1} << subpixel_bits) + (int64_t{1} << subpixel_bits) / 2;
}

uint8_t clamp_u8(int64_t v) { return static_cast<uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v); }
uint16_t clamp_u16(int64_t v) { return static_cast<uint16_t>(v < 0 ? 0 : v > 65535 ? 65535 : v); }

bool inside_guard_band(const SnappedVertex& v, int s) {
  const int64_t limit = int64_t{guard_band_pixels(s)} << s;
  return v.x >= -limit && v.x < limit && v.y >= -limit && v.y < limit;
}

}  // namespace

RgbImage RgbImage::make(int32_t width, int32_t height, std::array<uint8_t, 3> fill) {
  RgbImage img;
  img.width = width;
  img.height = height;
  const size_t n =
      static_cast<size_t>(std::max(width, 0)) * static_cast<size_t>(std::max(height, 0));
  img.rgb.resize(3 * n);
  for (size_t i = 0; i < n; ++i) {
    img.rgb[3 * i] = fill[0];
    img.rgb[3 * i + 1] = fill[1];
    img.rgb[3 * i + 2] = fill[2];
  }
  return img;
}

int64_t snap_coordinate(double pixels, int subpixel_bits) {
  if (!(pixels == pixels)) {
    return 0;
  }
  constexpr double kLimit = 1099511627776.0;                // 2^40 subpixels
  const double scaled = std::ldexp(pixels, subpixel_bits);  // exact
  const double c = scaled > kLimit ? kLimit : scaled < -kLimit ? -kLimit : scaled;
  // nearbyint in the default rounding mode rounds half to even.
  return static_cast<int64_t>(std::nearbyint(c));
}

SnappedVertex snap_vertex(const ScreenVertex& v, int subpixel_bits) {
  return SnappedVertex{
      snap_coordinate(v.x, subpixel_bits), snap_coordinate(v.y, subpixel_bits), v.z, v.r, v.g, v.b};
}

int64_t twice_area(const SnappedTriangle& t) {
  return (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
}

PixelBox pixel_box(const SnappedTriangle& t, int subpixel_bits, int32_t width, int32_t height) {
  const int64_t one = int64_t{1} << subpixel_bits;
  const int64_t half = one / 2;
  const int64_t xmin = std::min({t[0].x, t[1].x, t[2].x});
  const int64_t xmax = std::max({t[0].x, t[1].x, t[2].x});
  const int64_t ymin = std::min({t[0].y, t[1].y, t[2].y});
  const int64_t ymax = std::max({t[0].y, t[1].y, t[2].y});
  // Centre of pixel i: i * one + half; columns with xmin <= centre <= xmax.
  PixelBox box;
  box.x_first = static_cast<int32_t>(std::max<int64_t>(0, ceil_div(xmin - half, one)));
  box.x_last = static_cast<int32_t>(std::min<int64_t>(width - 1, floor_div(xmax - half, one)));
  box.y_first = static_cast<int32_t>(std::max<int64_t>(0, ceil_div(ymin - half, one)));
  box.y_last = static_cast<int32_t>(std::min<int64_t>(height - 1, floor_div(ymax - half, one)));
  return box;
}

PointSample sample_point(const SnappedTriangle& t, int64_t px, int64_t py) {
  PointSample p;
  const int64_t area2 = twice_area(t);
  if (area2 == 0) {
    return p;
  }
  const int64_t sign = area2 > 0 ? 1 : -1;
  p.area = area2 * sign;
  Edge edges[3];
  make_edges(t, sign, edges);
  p.covered = true;
  for (int k = 0; k < 3; ++k) {
    p.edge[k] = edges[k].value(px, py);
    p.covered = p.covered && edge_admits(edges[k], p.edge[k]);
  }
  return p;
}

bool covers_pixel(const SnappedTriangle& t, int subpixel_bits, int32_t x, int32_t y) {
  return sample_point(t, pixel_centre(x, subpixel_bits), pixel_centre(y, subpixel_bits)).covered;
}

double interpolate_at_pixel(const SnappedTriangle& t, int subpixel_bits, int32_t x, int32_t y,
                            const double values[3]) {
  const PointSample p =
      sample_point(t, pixel_centre(x, subpixel_bits), pixel_centre(y, subpixel_bits));
  if (p.area == 0) {
    return 0.0;
  }
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    sum += values[k] * static_cast<double>(p.edge[k]);
  }
  return sum / static_cast<double>(p.area);
}

Outcome rasterize_triangle(const SnappedTriangle& t, int subpixel_bits, int32_t width,
                           int32_t height, CullMode cull, ShadeModel shade,
                           std::vector<Fragment>* fragments) {
  fragments->clear();
  const int s = subpixel_bits;
  if (!inside_guard_band(t[0], s) || !inside_guard_band(t[1], s) || !inside_guard_band(t[2], s)) {
    return Outcome::kOutsideGuardBand;
  }
  const int64_t area2 = twice_area(t);
  if (area2 == 0) {
    return Outcome::kDegenerate;
  }
  if ((cull == CullMode::kCw && area2 > 0) || (cull == CullMode::kCcw && area2 < 0)) {
    return Outcome::kCulled;
  }
  const int64_t sign = area2 > 0 ? 1 : -1;
  const int64_t area = area2 * sign;
  Edge edges[3];
  make_edges(t, sign, edges);
  int64_t z[3];
  int64_t c[3][3];
  for (int k = 0; k < 3; ++k) {
    z[k] = grid_value(t[static_cast<size_t>(k)].z);
    c[k][0] = grid_value(t[static_cast<size_t>(k)].r);
    c[k][1] = grid_value(t[static_cast<size_t>(k)].g);
    c[k][2] = grid_value(t[static_cast<size_t>(k)].b);
  }
  const bool flat = shade == ShadeModel::kFlat;
  uint8_t flat_rgb[3];
  double flat_colour[3];
  for (int ch = 0; ch < 3; ++ch) {
    flat_rgb[ch] = clamp_u8(detail::round_div(detail::i128(c[0][ch]), 1, kAttributeGridBits));
    flat_colour[ch] = static_cast<double>(c[0][ch]) / kAttributeGrid;
  }
  const PixelBox box = pixel_box(t, s, width, height);
  const int64_t one = int64_t{1} << s;
  const int64_t half = one / 2;
  const double inv_area = 1.0 / (static_cast<double>(area) * kAttributeGrid);
  for (int32_t j = box.y_first; j <= box.y_last; ++j) {
    const int64_t py = int64_t{j} * one + half;
    for (int32_t i = box.x_first; i <= box.x_last; ++i) {
      const int64_t px = int64_t{i} * one + half;
      int64_t e[3];
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) {
        e[k] = edges[k].value(px, py);
        inside = edge_admits(edges[k], e[k]);
      }
      if (!inside) {
        continue;
      }
      Fragment f;
      f.x = i;
      f.y = j;
      for (int k = 0; k < 3; ++k) {
        f.weight[k] = static_cast<double>(e[k]) / static_cast<double>(area);
      }
      // sum_k E_k v_k: the attribute times area, on the 2^-30 grid.
      I128 nz = detail::mul(e[0], z[0]) + detail::mul(e[1], z[1]) + detail::mul(e[2], z[2]);
      f.z = detail::to_double(nz) * inv_area;
      // D16 = round(z * 65535): (nz * 65535) / (area * 2^30).
      const I128 nd = detail::shl(nz, 16) - nz;
      f.depth = clamp_u16(detail::round_div(nd, area, kAttributeGridBits));
      for (int ch = 0; ch < 3; ++ch) {
        if (flat) {
          f.rgb[ch] = flat_rgb[ch];
          f.colour[ch] = flat_colour[ch];
          continue;
        }
        const I128 nc =
            detail::mul(e[0], c[0][ch]) + detail::mul(e[1], c[1][ch]) + detail::mul(e[2], c[2][ch]);
        f.colour[ch] = detail::to_double(nc) * inv_area;
        f.rgb[ch] = clamp_u8(detail::round_div(nc, area, kAttributeGridBits));
      }
      fragments->push_back(f);
    }
  }
  return Outcome::kDrawn;
}

bool depth_passes(DepthFunc func, uint32_t incoming, uint32_t stored) {
  switch (func) {
    case DepthFunc::kNever:
      return false;
    case DepthFunc::kLess:
      return incoming < stored;
    case DepthFunc::kEqual:
      return incoming == stored;
    case DepthFunc::kLequal:
      return incoming <= stored;
    case DepthFunc::kGreater:
      return incoming > stored;
    case DepthFunc::kNotequal:
      return incoming != stored;
    case DepthFunc::kGequal:
      return incoming >= stored;
    case DepthFunc::kAlways:
      return true;
  }
  return false;
}

RasterFrame cleared_frame(int32_t width, int32_t height, const RasterOptions& options) {
  RasterFrame frame;
  const int32_t w = std::clamp(width, 0, max_frame_side(options.subpixel_bits));
  const int32_t h = std::clamp(height, 0, max_frame_side(options.subpixel_bits));
  const size_t pixels = static_cast<size_t>(w) * static_cast<size_t>(h);
  frame.image = RgbImage::make(w, h, options.clear_colour);
  frame.depth.assign(pixels, options.clear_depth);
  frame.depth_ambiguous.assign(pixels, 0);
  frame.covered.assign(pixels, 0);
  return frame;
}

void count_outcome(RasterCounts& counts, Outcome outcome) {
  counts.drawn += outcome == Outcome::kDrawn ? 1u : 0u;
  counts.culled += outcome == Outcome::kCulled ? 1u : 0u;
  counts.degenerate += outcome == Outcome::kDegenerate ? 1u : 0u;
  counts.outside_guard_band += outcome == Outcome::kOutsideGuardBand ? 1u : 0u;
}

bool depth_test_fragment(RasterFrame& frame, const RasterOptions& options, const Fragment& f) {
  const size_t at =
      static_cast<size_t>(f.y) * static_cast<size_t>(frame.image.width) + static_cast<size_t>(f.x);
  ++frame.counts.fragments;
  frame.covered[at] = 1;
  const uint32_t stored = frame.depth[at];
  const int64_t gap = int64_t{f.depth} - int64_t{stored};
  if (gap >= -2 && gap <= 2 && options.depth_func != DepthFunc::kAlways &&
      options.depth_func != DepthFunc::kNever) {
    frame.depth_ambiguous[at] = 1;
  }
  return depth_passes(options.depth_func, f.depth, stored);
}

RasterFrame render_snapped(const std::vector<SnappedTriangle>& triangles, int32_t width,
                           int32_t height, const RasterOptions& options,
                           const FragmentShader& shader) {
  RasterFrame frame = cleared_frame(width, height, options);
  const int32_t w = frame.image.width;
  const int32_t h = frame.image.height;
  std::vector<Fragment> fragments;
  for (size_t ti = 0; ti < triangles.size(); ++ti) {
    count_outcome(frame.counts, rasterize_triangle(triangles[ti], options.subpixel_bits, w, h,
                                                   options.cull, options.shade, &fragments));
    for (Fragment& f : fragments) {
      if (shader) {
        shader(ti, &f);
      }
      if (!depth_test_fragment(frame, options, f)) {
        continue;
      }
      const size_t at =
          static_cast<size_t>(f.y) * static_cast<size_t>(w) + static_cast<size_t>(f.x);
      ++frame.counts.written;
      if (options.depth_write) {
        frame.depth[at] = f.depth;
      }
      frame.image.rgb[3 * at] = f.rgb[0];
      frame.image.rgb[3 * at + 1] = f.rgb[1];
      frame.image.rgb[3 * at + 2] = f.rgb[2];
    }
  }
  return frame;
}

RasterFrame render_triangle_list(const std::vector<ScreenTriangle>& triangles, int32_t width,
                                 int32_t height, int subpixel_bits) {
  std::vector<SnappedTriangle> snapped;
  snapped.reserve(triangles.size());
  for (const ScreenTriangle& t : triangles) {
    snapped.push_back(SnappedTriangle{snap_vertex(t[0], subpixel_bits),
                                      snap_vertex(t[1], subpixel_bits),
                                      snap_vertex(t[2], subpixel_bits)});
  }
  RasterOptions options;
  options.subpixel_bits = subpixel_bits;
  return render_snapped(snapped, width, height, options);
}

}  // namespace fxr::reference
