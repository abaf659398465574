// The reference rasterizer: the numeric contract (docs/contract.md rules 1-5) evaluated exactly,
// with none of the core's arithmetic.
//
//  * Snapping (rule 2): x and y in pixels are snapped to S subpixel bits, round half to
//    even (snap_coordinate).
//  * Coverage (rule 3): pixel (i, j) is covered when its centre (i + 1/2, j + 1/2) lies
//    inside the snapped triangle, decided with exact 64-bit edge values. For the edge from
//    a to b, E(P) = s * ((b - a) x (P - a)) with s the sign of the triangle's area, so E > 0
//    inside; its gradient n = s * (-(b.y - a.y), b.x - a.x) points inside. A centre with
//    E = 0 belongs to the triangle only for a top edge (b.y == a.y and n.y > 0: horizontal,
//    the triangle below it, y down) or a left edge (b.y != a.y and n.x > 0: the triangle to
//    its right). Zero-area triangles cover nothing.
//  * Attributes (rule 4): depth and colour at a covered centre are the affine function
//    through the three snapped vertices, sum_k E_k(P) v_k / |area|, evaluated exactly: the
//    vertex values are taken on a grid of 2^-30 of their unit (colour LSB, window depth;
//    values beyond +-32768 of the unit are clamped there first),
//    the sum is formed in 128-bit integers and rounded once to the output integer (nearest,
//    ties toward +infinity), then clamped: colour to [0, 255], D16 to round(z * 65535) in
//    [0, 65535] (rule 5). Flat shading takes the first vertex's colour.
//  * Guard band: triangles with a vertex outside [-2048, 2048) px are not drawn (the core
//    asks the caller to clip those; the contract is stated inside the band).
//
// Edge values are exact in int64: |coordinate| <= 2^19 subpixels (S <= 8), so edge vectors
// and centre offsets are below 2^21 and every product below 2^42.
#ifndef FXR_REFERENCE_RASTER_HPP
#define FXR_REFERENCE_RASTER_HPP

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "fxr/raster_types.hpp"  // the enums only (CullMode, DepthFunc, ShadeModel)

namespace fxr::reference {

/// RGB888, rows top to bottom, 3 bytes per pixel (R, G, B), no padding.
struct RgbImage {
  int32_t width = 0;
  int32_t height = 0;
  std::vector<uint8_t> rgb;
  static RgbImage make(int32_t width, int32_t height, std::array<uint8_t, 3> fill = {0, 0, 0});
};

/// A screen-space vertex in double: x, y pixels (origin top-left, y down), z window depth
/// in [0, 1], r, g, b in 0..255. The input of `fxr raster`.
struct ScreenVertex {
  double x = 0;
  double y = 0;
  double z = 0;
  double r = 0;
  double g = 0;
  double b = 0;
};
using ScreenTriangle = std::array<ScreenVertex, 3>;

/// A vertex after snapping: x, y in units of 2^-S pixel; attributes still in double.
struct SnappedVertex {
  int64_t x = 0;
  int64_t y = 0;
  double z = 0;
  double r = 0;
  double g = 0;
  double b = 0;
};
using SnappedTriangle = std::array<SnappedVertex, 3>;

constexpr int32_t kGuardBandPixels = 2048;
constexpr int32_t kMaxFrameSide = 2048;

// The profiles (docs/contract.md rule 12), named by their subpixel bits: S = 4 is the
// 32-bit profile, S = 5..8 the 64-bit one.
/// Snapped vertices must lie in [-g, g) pixels: 1024 at S = 4, else kGuardBandPixels.
constexpr int32_t guard_band_pixels(int subpixel_bits) {
  return subpixel_bits == 4 ? 1024 : kGuardBandPixels;
}
/// The clipper's guard-band planes lie this far from the frame's origin and far corner.
constexpr int32_t clip_edge_pixels(int subpixel_bits) {
  return guard_band_pixels(subpixel_bits) - 8;
}
/// Largest frame side: 1016 at S = 4, else kMaxFrameSide.
constexpr int32_t max_frame_side(int subpixel_bits) {
  return subpixel_bits == 4 ? clip_edge_pixels(subpixel_bits) : kMaxFrameSide;
}

/// Round half to even of `pixels * 2^S` (saturated to +-2^40, far outside the guard band).
int64_t snap_coordinate(double pixels, int subpixel_bits);
SnappedVertex snap_vertex(const ScreenVertex& v, int subpixel_bits);

/// One covered pixel centre: its exact attribute values and their rounded outputs.
struct Fragment {
  int32_t x = 0;
  int32_t y = 0;
  uint16_t depth = 0;  ///< D16
  uint8_t rgb[3] = {0, 0, 0};
  double z = 0;  ///< the exact plane values (double of the exact rational)
  double colour[3] = {0, 0, 0};
  /// Barycentric weights of the centre (E_k / |area| in double, vertex order as given):
  /// what a per-pixel shader interpolates with.
  double weight[3] = {0, 0, 0};
};

enum class Outcome : uint8_t { kDrawn, kCulled, kDegenerate, kOutsideGuardBand };

/// The inclusive pixel range whose centres lie in the snapped triangle's bounding box,
/// clipped to the frame; empty when x_first > x_last or y_first > y_last.
struct PixelBox {
  int32_t x_first = 0;
  int32_t x_last = -1;
  int32_t y_first = 0;
  int32_t y_last = -1;
};
PixelBox pixel_box(const SnappedTriangle& t, int subpixel_bits, int32_t width, int32_t height);

/// Twice the signed area on the snapped grid (subpixel^2); > 0 is clockwise on the screen.
int64_t twice_area(const SnappedTriangle& t);

/// One sample point against the snapped triangle, by the coverage rule above: what
/// rasterize_triangle decides at each pixel centre, for callers that ask about one point.
struct PointSample {
  bool covered = false;
  /// E_k(P), exact: vertex k's barycentric weight times `area` (> 0 inside).
  int64_t edge[3] = {0, 0, 0};
  int64_t area = 0;  ///< |twice_area|; 0 for a zero-area triangle, which covers nothing
};
/// P = (px, py) in units of 2^-S pixel; P and the vertices inside the guard band (the edge
/// values are exact there).
PointSample sample_point(const SnappedTriangle& t, int64_t px, int64_t py);

/// Whether the centre of pixel (x, y) is covered.
bool covers_pixel(const SnappedTriangle& t, int subpixel_bits, int32_t x, int32_t y);

/// The affine function through (vertex k, values[k]) at the centre of pixel (x, y), from the
/// exact weights in double: sum_k E_k values[k] / area (inside the triangle a sum of
/// non-negative terms, relative error about 2^-51). Any values, in any unit: the caller's
/// exact expectation for an attribute (not the rounded output a Fragment carries).
double interpolate_at_pixel(const SnappedTriangle& t, int subpixel_bits, int32_t x, int32_t y,
                            const double values[3]);

/// The fragments of one triangle in a width x height frame (row by row, left to right).
/// `fragments` is cleared first.
Outcome rasterize_triangle(const SnappedTriangle& t, int subpixel_bits, int32_t width,
                           int32_t height, CullMode cull, ShadeModel shade,
                           std::vector<Fragment>* fragments);

struct RasterOptions {
  int subpixel_bits = 8;
  CullMode cull = CullMode::kNone;
  ShadeModel shade = ShadeModel::kGouraud;
  DepthFunc depth_func = DepthFunc::kLess;
  bool depth_write = true;
  std::array<uint8_t, 3> clear_colour{0, 0, 0};
  uint16_t clear_depth = 0xFFFF;
};

struct RasterCounts {
  uint64_t drawn = 0;
  uint64_t culled = 0;
  uint64_t degenerate = 0;
  uint64_t outside_guard_band = 0;
  uint64_t fragments = 0;
  uint64_t written = 0;
};

/// A rendered frame: colour, D16 depth and, per pixel, whether some depth test there
/// compared two values within 2 LSB of each other (a decision an implementation within the
/// contract's 1 LSB depth tolerance may take the other way; sticky once set).
struct RasterFrame {
  RgbImage image;
  std::vector<uint16_t> depth;
  std::vector<uint8_t> depth_ambiguous;
  std::vector<uint8_t> covered;  ///< 1 where at least one fragment was produced
  RasterCounts counts;
};

/// Depth test of the contract (rule 5): true when `incoming` passes against `stored`.
bool depth_passes(DepthFunc func, uint32_t incoming, uint32_t stored);

/// Optional per-fragment shading: called with the triangle's index for every fragment
/// before its depth test; it may replace the fragment's colour (colour and rgb).
using FragmentShader = std::function<void(size_t triangle, Fragment* fragment)>;

/// A frame of width x height (each clamped to the profile's largest frame side) cleared to
/// options' colour and depth, nothing covered.
RasterFrame cleared_frame(int32_t width, int32_t height, const RasterOptions& options);

/// Adds a triangle's outcome to the counts.
void count_outcome(RasterCounts& counts, Outcome outcome);

/// The depth test of fragment f against the frame (options' function): counts the fragment,
/// marks its pixel covered (and depth-ambiguous when the two depths are within 2 LSB under a
/// test that compares them) and returns whether it passes. Writes nothing else.
bool depth_test_fragment(RasterFrame& frame, const RasterOptions& options, const Fragment& f);

/// Clear, then draw the triangles in order.
RasterFrame render_snapped(const std::vector<SnappedTriangle>& triangles, int32_t width,
                           int32_t height, const RasterOptions& options,
                           const FragmentShader& shader = nullptr);

/// `fxr raster` semantics: snap, black background, depth cleared to 1.0, LESS, no culling,
/// Gouraud.
RasterFrame render_triangle_list(const std::vector<ScreenTriangle>& triangles, int32_t width,
                                 int32_t height, int subpixel_bits = 8);

}  // namespace fxr::reference

#endif  // FXR_REFERENCE_RASTER_HPP
