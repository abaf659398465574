// Shared helpers of the core's raster tests: a hit-counting pixel format, buffers that own a
// frame or band, the reference library's coverage and attributes on the core's vertices
// (tools/reference, written from the numeric contract (docs/contract.md) independently of the
// core), random triangle and mesh generators, and comparison reports that print coordinates and
// numbers.
//
// The reference does not reuse the core's formulation: coverage decides the top-left rule
// from the contract's words (horizontal edge with the triangle below it, or a non-horizontal
// edge with the triangle to its right), and attributes are evaluated from the exact integer
// barycentric weights in double.
#ifndef FXR_TESTS_CORE_RASTER_TEST_SUPPORT_HPP
#define FXR_TESTS_CORE_RASTER_TEST_SUPPORT_HPP

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "fxr/core.hpp"
#include "fxr/reference/raster.hpp"

namespace fxr_test {

using fxr::RasterVertex;

// ---------------------------------------------------------------------------------------------
// Random numbers: mt19937_64 is fully specified by the standard and the mapping to ranges is
// ours, so every target draws the same cases.

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  uint64_t bits() { return engine_(); }
  /// Uniform in [lo, hi] (inclusive; modulo bias is irrelevant here).
  int64_t uniform(int64_t lo, int64_t hi) {
    const uint64_t span = static_cast<uint64_t>(hi) - static_cast<uint64_t>(lo) + 1u;
    if (span == 0) {  // the full 64-bit range
      return static_cast<int64_t>(bits());
    }
    return static_cast<int64_t>(static_cast<uint64_t>(lo) + bits() % span);
  }
  bool coin() { return (bits() & 1u) != 0; }
  bool percent(int p) { return uniform(0, 99) < p; }
  /// A value whose magnitude has a random bit width in [0, max_bits] (so small, medium and
  /// extreme values are all frequent), random sign when `signed_value`.
  int64_t log_uniform(int max_bits, bool signed_value) {
    const int width = static_cast<int>(uniform(0, max_bits));
    const uint64_t mag = width == 0 ? 0u : (bits() >> (64 - width)) | (uint64_t{1} << (width - 1));
    const int64_t v = static_cast<int64_t>(mag);
    return signed_value && coin() ? -v : v;
  }

 private:
  std::mt19937_64 engine_;
};

// ---------------------------------------------------------------------------------------------
// Typed tests over the subpixel precision: draw_triangle<4> and draw_triangle<8>.

/// Subpixel bits as a type (CTest shows test names as Suite.Test<fxr_test::SubpixelBits<8>>).
template <int S>
struct SubpixelBits : std::integral_constant<int, S> {};
using BothSubpixelBits = ::testing::Types<SubpixelBits<4>, SubpixelBits<8>>;

// ---------------------------------------------------------------------------------------------
// A test-only pixel format: one byte per pixel counting the core's stores (saturating at 255),
// so a render gives per-pixel hit counts.

struct CountFormat {
  static constexpr int kPlanes = 1;
  static constexpr uint32_t row_bytes(int32_t width, int /*plane*/) {
    return static_cast<uint32_t>(width);
  }
  static void store(const fxr::PlaneRows& rows, int32_t x, int32_t /*wy*/, uint32_t /*r*/,
                    uint32_t /*g*/, uint32_t /*b*/) {
    uint8_t& c = rows.row[0][x];
    if (c != 255) {
      ++c;
    }
  }
  static fxr::Rgb8 load(const fxr::PlaneRows& rows, int32_t x) {
    const uint8_t c = rows.row[0][x];
    return fxr::Rgb8{c, c, c};
  }
};

// ---------------------------------------------------------------------------------------------
// Buffers a test owns for a frame or one band of it.

template <class Format, class Depth>
class Surface {
 public:
  using DepthValue = typename Depth::value_type;

  /// Frame rows [band_y0, band_y0 + band_rows) of a frame_width x frame_height frame. Colour
  /// bytes start at `fill`, depth at the far value.
  Surface(int32_t frame_width, int32_t frame_height, int32_t band_y0, int32_t band_rows,
          uint8_t fill = 0) {
    target_.frame_width = frame_width;
    target_.frame_height = frame_height;
    target_.band_y0 = band_y0;
    target_.band_rows = band_rows;
    for (int p = 0; p < Format::kPlanes; ++p) {
      const uint32_t stride = Format::row_bytes(frame_width, p);
      planes_[p].assign(static_cast<size_t>(stride) * static_cast<size_t>(band_rows), fill);
      target_.plane[p] = planes_[p].data();
      target_.plane_stride[p] = stride;
    }
    if (Depth::kEnabled) {
      depth_.assign(static_cast<size_t>(frame_width) * static_cast<size_t>(band_rows),
                    static_cast<DepthValue>(Depth::kMax));
      target_.depth = depth_.data();
    }
  }
  Surface(int32_t frame_width, int32_t frame_height)
      : Surface(frame_width, frame_height, 0, frame_height) {}
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;
  Surface(Surface&&) noexcept = default;  // vector moves keep their buffers: target_ stays valid
  Surface& operator=(Surface&&) noexcept = default;
  ~Surface() = default;

  const fxr::RenderTarget<Format, Depth>& target() const { return target_; }
  int32_t width() const { return target_.frame_width; }
  int32_t band_y0() const { return target_.band_y0; }
  int32_t band_rows() const { return target_.band_rows; }

  /// Set every colour byte and depth value directly (CountFormat counts format stores, so
  /// clear_target would not reset it).
  void fill(uint8_t colour_byte, uint32_t depth_value = Depth::kMax) {
    for (auto& p : planes_) {
      std::fill(p.begin(), p.end(), colour_byte);
    }
    std::fill(depth_.begin(), depth_.end(), static_cast<DepthValue>(depth_value));
  }

  const std::vector<uint8_t>& plane(int p) const { return planes_[p]; }
  const uint8_t* row(int p, int32_t window_y) const {
    return planes_[p].data() + static_cast<size_t>(target_.plane_stride[p]) *
                                   static_cast<size_t>(window_y - target_.band_y0);
  }
  const std::vector<DepthValue>& depth() const { return depth_; }
  DepthValue depth_at(int32_t x, int32_t window_y) const {
    return depth_[static_cast<size_t>(window_y - target_.band_y0) *
                      static_cast<size_t>(target_.frame_width) +
                  static_cast<size_t>(x)];
  }
  fxr::Rgb8 load(int32_t x, int32_t window_y) const {
    const fxr::PlaneRows rows = target_.rows_at(window_y - target_.band_y0);
    if (rows.row[0] == nullptr) {
      return fxr::Rgb8{};  // an empty surface (rows_at gives null for a missing plane)
    }
    return Format::load(rows, x);
  }

 private:
  std::vector<uint8_t> planes_[3];
  std::vector<DepthValue> depth_;
  fxr::RenderTarget<Format, Depth> target_{};
};

using CountSurface = Surface<CountFormat, fxr::DepthNone>;

// ---------------------------------------------------------------------------------------------
// Triangles.

struct Tri {
  RasterVertex v[3];
};

inline RasterVertex vtx(int32_t x, int32_t y, int32_t z_raw = 0, uint16_t r = 0, uint16_t g = 0,
                        uint16_t b = 0) {
  return RasterVertex{x, y, fxr::WindowDepth::from_raw(z_raw), r, g, b};
}

/// A position in pixels to subpixels. Only for values the grid holds exactly (the tests use
/// halves and quarters of pixels).
template <int S>
constexpr int32_t sub(double pixels) {
  return static_cast<int32_t>(pixels * (1 << S));
}

template <int S>
constexpr int32_t kGuardMin = -(fxr::Profile<S>::kGuardBandPx << S);  // smallest inside
template <int S>
constexpr int32_t kGuardMax = (fxr::Profile<S>::kGuardBandPx << S) - 1;  // largest inside
template <int S>
constexpr int32_t kFrameSide = fxr::Profile<S>::kMaxFrameSide;  // the profile's largest frame

inline std::string describe(const RasterVertex& v) {
  std::ostringstream os;
  os << "(" << v.x << ", " << v.y << "; z=" << v.z.raw() << " rgb=" << v.r << "," << v.g << ","
     << v.b << ")";
  return os.str();
}
inline std::string describe(const Tri& t) {
  return describe(t.v[0]) + " " + describe(t.v[1]) + " " + describe(t.v[2]);
}

/// Draw a list of triangles, counting results.
template <int S, class Format, class Depth>
fxr::RasterStats draw_all(const Surface<Format, Depth>& s, const std::vector<Tri>& tris,
                          const fxr::RasterState& state = {}) {
  fxr::RasterStats stats;
  for (const Tri& t : tris) {
    fxr::draw_triangle<S>(s.target(), state, t.v[0], t.v[1], t.v[2], &stats);
  }
  return stats;
}

/// Rotate the vertex order by 0..2 and reverse the winding half of the time.
inline void randomize_order(Tri& t, Rng& rng) {
  const int rot = static_cast<int>(rng.uniform(0, 2));
  std::rotate(t.v, t.v + rot, t.v + 3);
  if (rng.coin()) {
    std::swap(t.v[1], t.v[2]);
  }
}

// ---------------------------------------------------------------------------------------------
// Reference coverage and attributes: the reference library's (tools/reference, written from
// the contract independently of the core) on the core's vertices.

/// A core vertex on the reference's snapped grid: x and y are already subpixels; depth in
/// [0, 1] (raw / 2^30), colour in 0..255 (Q8.8 / 256).
inline fxr::reference::SnappedVertex snapped(const RasterVertex& v) {
  return fxr::reference::SnappedVertex{v.x,         v.y,         v.z.raw() / 1073741824.0,
                                       v.r / 256.0, v.g / 256.0, v.b / 256.0};
}
inline fxr::reference::SnappedTriangle snapped(const RasterVertex& a, const RasterVertex& b,
                                               const RasterVertex& c) {
  return fxr::reference::SnappedTriangle{snapped(a), snapped(b), snapped(c)};
}

class ReferenceTriangle {
 public:
  ReferenceTriangle(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c,
                    int subpixel_bits)
      : t_(snapped(a, b, c)), s_(subpixel_bits) {}
  explicit ReferenceTriangle(const Tri& t, int subpixel_bits)
      : ReferenceTriangle(t.v[0], t.v[1], t.v[2], subpixel_bits) {}

  bool degenerate() const { return area2() == 0; }
  /// Twice the signed area; > 0 when the vertices run clockwise on the screen (y down).
  int64_t area2() const { return fxr::reference::twice_area(t_); }

  /// Rule 3 at pixel (ix, iy)'s centre: inside, or on a top or left edge.
  bool covers_pixel(int32_t ix, int32_t iy) const {
    return fxr::reference::covers_pixel(t_, s_, ix, iy);
  }

  /// The affine function through (vertex k, a[k]) at pixel (ix, iy)'s centre, from the exact
  /// integer barycentric weights.
  double interpolate(int32_t ix, int32_t iy, const double a[3]) const {
    return fxr::reference::interpolate_at_pixel(t_, s_, ix, iy, a);
  }

 private:
  fxr::reference::SnappedTriangle t_;
  int s_;
};

/// Reference hit counts of a list of triangles on a w x h frame (no culling).
template <int S>
std::vector<uint8_t> reference_counts(int32_t w, int32_t h, const std::vector<Tri>& tris) {
  std::vector<uint8_t> counts(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  std::vector<fxr::reference::Fragment> fragments;
  for (const Tri& t : tris) {
    fxr::reference::rasterize_triangle(snapped(t.v[0], t.v[1], t.v[2]), S, w, h,
                                       fxr::CullMode::kNone, fxr::ShadeModel::kGouraud, &fragments);
    for (const fxr::reference::Fragment& f : fragments) {
      uint8_t& c =
          counts[static_cast<size_t>(f.y) * static_cast<size_t>(w) + static_cast<size_t>(f.x)];
      c = c == 255 ? c : static_cast<uint8_t>(c + 1);
    }
  }
  return counts;
}

/// Compares per-pixel hit counts; on failure reports holes (expected 1, got 0), double hits
/// (got more than expected), hits where none were expected, and the first offending pixels.
inline ::testing::AssertionResult CountsMatch(const std::vector<uint8_t>& got,
                                              const std::vector<uint8_t>& expected, int32_t w,
                                              int32_t h) {
  if (got.size() != expected.size() || got.size() != static_cast<size_t>(w) * h) {
    return ::testing::AssertionFailure() << "size mismatch: got " << got.size() << ", expected "
                                         << expected.size() << " for " << w << "x" << h;
  }
  int64_t holes = 0;
  int64_t doubles = 0;
  int64_t outside = 0;
  int64_t inside_pixels = 0;
  std::ostringstream first;
  int shown = 0;
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
      inside_pixels += expected[i] != 0 ? 1 : 0;
      if (got[i] == expected[i]) {
        continue;
      }
      if (expected[i] == 0) {
        ++outside;
      } else if (got[i] < expected[i]) {
        ++holes;
      } else {
        ++doubles;
      }
      if (shown < 8) {
        first << " (" << x << "," << y << "): expected " << int{expected[i]} << " got "
              << int{got[i]} << ";";
        ++shown;
      }
    }
  }
  if (holes == 0 && doubles == 0 && outside == 0) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << holes << " holes, " << doubles << " double hits, " << outside
         << " hits outside the covered region (" << inside_pixels << " pixels expected covered in "
         << w << "x" << h << "); first:" << first.str();
}

template <int S>
std::vector<uint8_t> render_counts(int32_t w, int32_t h, const std::vector<Tri>& tris,
                                   const fxr::RasterState& state = {},
                                   fxr::RasterStats* stats_out = nullptr) {
  CountSurface s(w, h);
  const fxr::RasterStats stats = draw_all<S>(s, tris, state);
  if (stats_out != nullptr) {
    *stats_out = stats;
  }
  return s.plane(0);
}

// ---------------------------------------------------------------------------------------------
// Random triangles.

enum class Shape {
  kTiny,        ///< within +-2 px of a point near the frame
  kMedium,      ///< within +-40 px
  kLarge,       ///< within +-600 px
  kHuge,        ///< anywhere in the guard band
  kSliver,      ///< two points up to 200 px apart, the third near the segment (3 subpixels or
                ///< half a pixel off)
  kLongSliver,  ///< the same across the guard band
  kOnCentres,   ///< vertices on pixel centres: many centres exactly on edges and vertices
  kRightAngle,  ///< axis-aligned legs through pixel centres or pixel corners
};
constexpr Shape kAllShapes[] = {Shape::kTiny,      Shape::kMedium,    Shape::kLarge,
                                Shape::kHuge,      Shape::kSliver,    Shape::kLongSliver,
                                Shape::kOnCentres, Shape::kRightAngle};

inline const char* shape_name(Shape s) {
  switch (s) {
    case Shape::kTiny:
      return "tiny";
    case Shape::kMedium:
      return "medium";
    case Shape::kLarge:
      return "large";
    case Shape::kHuge:
      return "huge";
    case Shape::kSliver:
      return "sliver";
    case Shape::kLongSliver:
      return "long sliver";
    case Shape::kOnCentres:
      return "on centres";
    case Shape::kRightAngle:
      return "right angle";
  }
  return "?";
}

/// Random colour (Q8.8, the full accepted range 0..65535) and depth (Q1.30 in [0, 1], now and
/// then outside to exercise the clamp).
inline void random_attributes(Rng& rng, RasterVertex* v) {
  v->r = static_cast<uint16_t>(rng.uniform(0, 65535));
  v->g = static_cast<uint16_t>(rng.uniform(0, 65535));
  v->b = static_cast<uint16_t>(rng.uniform(0, 65535));
  const int64_t z =
      rng.percent(5) ? rng.uniform(-(1 << 29), (1 << 30) + (1 << 29)) : rng.uniform(0, 1 << 30);
  v->z = fxr::WindowDepth::from_raw(static_cast<int32_t>(z));
}

template <int S>
int32_t clamp_guard(int64_t v) {
  return static_cast<int32_t>(std::clamp<int64_t>(v, kGuardMin<S>, kGuardMax<S>));
}

/// A random triangle of the given shape near (or over) a w x h frame, vertex order and
/// winding random, attributes random.
template <int S>
Tri random_triangle(Rng& rng, Shape shape, int32_t w, int32_t h) {
  const int64_t one = int64_t{1} << S;
  const int64_t half = one / 2;
  const int64_t ax = rng.uniform(-4 * one, (w + 4) * one);
  const int64_t ay = rng.uniform(-4 * one, (h + 4) * one);
  int64_t x[3] = {};
  int64_t y[3] = {};
  auto around = [&](int64_t radius) {
    for (int k = 0; k < 3; ++k) {
      x[k] = ax + rng.uniform(-radius, radius);
      y[k] = ay + rng.uniform(-radius, radius);
    }
  };
  auto sliver = [&](int64_t px, int64_t py, int64_t qx, int64_t qy) {
    x[0] = px;
    y[0] = py;
    x[1] = qx;
    y[1] = qy;
    const int64_t t = rng.uniform(0, 1024);
    const int64_t off = rng.coin() ? 3 : half;  // within 3 subpixels, or half a pixel
    x[2] = px + (qx - px) * t / 1024 + rng.uniform(-off, off);
    y[2] = py + (qy - py) * t / 1024 + rng.uniform(-off, off);
  };
  switch (shape) {
    case Shape::kTiny:
      around(2 * one);
      break;
    case Shape::kMedium:
      around(40 * one);
      break;
    case Shape::kLarge:
      around(600 * one);
      break;
    case Shape::kHuge:
      for (int k = 0; k < 3; ++k) {
        x[k] = rng.uniform(kGuardMin<S>, kGuardMax<S>);
        y[k] = rng.uniform(kGuardMin<S>, kGuardMax<S>);
      }
      break;
    case Shape::kSliver: {
      const int64_t dx = rng.uniform(-200 * one, 200 * one);
      const int64_t dy = rng.uniform(-200 * one, 200 * one);
      sliver(ax - dx / 2, ay - dy / 2, ax + dx / 2, ay + dy / 2);
      break;
    }
    case Shape::kLongSliver: {
      // Through the anchor: P anywhere in the guard band, Q opposite it across the anchor,
      // pulled toward the anchor until it lies in the guard band too.
      const int64_t px = rng.uniform(kGuardMin<S>, kGuardMax<S>);
      const int64_t py = rng.uniform(kGuardMin<S>, kGuardMax<S>);
      int64_t qx = 2 * ax - px;
      int64_t qy = 2 * ay - py;
      while (qx < kGuardMin<S> || qx > kGuardMax<S> || qy < kGuardMin<S> || qy > kGuardMax<S>) {
        qx = (qx + ax) / 2;
        qy = (qy + ay) / 2;
      }
      sliver(px, py, qx, qy);
      break;
    }
    case Shape::kOnCentres:
      for (int k = 0; k < 3; ++k) {
        x[k] = rng.uniform(-3, w + 3) * one + half;
        y[k] = rng.uniform(-3, h + 3) * one + half;
      }
      break;
    case Shape::kRightAngle: {
      const int64_t offset = rng.coin() ? half : 0;  // legs through centres or pixel corners
      const int64_t cx = (ax / one) * one + offset;
      const int64_t cy = (ay / one) * one + offset;
      const int64_t lx = rng.uniform(1, 20) * one * (rng.coin() ? 1 : -1);
      const int64_t ly = rng.uniform(1, 20) * one * (rng.coin() ? 1 : -1);
      x[0] = cx;
      y[0] = cy;
      x[1] = cx + lx;
      y[1] = cy;
      x[2] = cx;
      y[2] = cy + ly;
      break;
    }
  }
  Tri t{};
  for (int k = 0; k < 3; ++k) {
    t.v[k].x = clamp_guard<S>(x[k]);
    t.v[k].y = clamp_guard<S>(y[k]);
    random_attributes(rng, &t.v[k]);
  }
  randomize_order(t, rng);
  return t;
}

// ---------------------------------------------------------------------------------------------
// Meshes that tile a rectangle exactly.

/// Triangles covering the half-open subpixel rectangle [x0, x1) x [y0, y1) exactly once (by
/// construction every triangle is clockwise before the order is randomized).
struct Mesh {
  std::vector<Tri> tris;
  int64_t x0 = 0;
  int64_t y0 = 0;
  int64_t x1 = 0;
  int64_t y1 = 0;
  std::string name;
};

/// Expected hit counts of a mesh: 1 for every pixel whose centre lies in [x0, x1) x [y0, y1)
/// (the top-left rule makes the left and top sides inclusive), 0 elsewhere.
template <int S>
std::vector<uint8_t> rectangle_counts(const Mesh& m, int32_t w, int32_t h) {
  std::vector<uint8_t> counts(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  const int64_t one = int64_t{1} << S;
  for (int32_t y = 0; y < h; ++y) {
    const int64_t cy = y * one + one / 2;
    for (int32_t x = 0; x < w; ++x) {
      const int64_t cx = x * one + one / 2;
      counts[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)] =
          cx >= m.x0 && cx < m.x1 && cy >= m.y0 && cy < m.y1 ? 1 : 0;
    }
  }
  return counts;
}

inline Tri make_tri(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t cx, int64_t cy) {
  Tri t{};
  t.v[0] = vtx(static_cast<int32_t>(ax), static_cast<int32_t>(ay));
  t.v[1] = vtx(static_cast<int32_t>(bx), static_cast<int32_t>(by));
  t.v[2] = vtx(static_cast<int32_t>(cx), static_cast<int32_t>(cy));
  return t;
}

inline int64_t cross3(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t cx, int64_t cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/// `count` sorted distinct values in (lo, hi), plus lo and hi.
inline std::vector<int64_t> sorted_points(Rng& rng, int64_t lo, int64_t hi, int count) {
  std::vector<int64_t> v{lo, hi};
  for (int i = 0; i < count && hi - lo > 1; ++i) {
    v.push_back(rng.uniform(lo + 1, hi - 1));
  }
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

/// An nx x ny grid of quads over the rectangle, each split along a random diagonal. Interior
/// vertices move by up to `jitter` subpixels on each axis, boundary vertices along the
/// boundary only; a jitter that would fold a triangle over is drawn again.
inline Mesh jittered_grid(Rng& rng, int64_t x0, int64_t y0, int64_t x1, int64_t y1, int nx, int ny,
                          int64_t jitter) {
  Mesh m;
  m.x0 = x0;
  m.y0 = y0;
  m.x1 = x1;
  m.y1 = y1;
  std::ostringstream name;
  name << "jittered grid " << nx << "x" << ny << " jitter " << jitter;
  m.name = name.str();
  const int cols = nx + 1;
  std::vector<int64_t> gx(static_cast<size_t>(cols * (ny + 1)));
  std::vector<int64_t> gy(gx.size());
  auto at = [&](int i, int j) { return static_cast<size_t>(j * cols + i); };
  std::vector<bool> diag(static_cast<size_t>(nx * ny));
  for (auto&& d : diag) {
    d = rng.coin();
  }
  for (int attempt = 0;; ++attempt) {
    const int64_t j_now = jitter >> (attempt / 20);  // back off: jitter 0 always succeeds
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        int64_t x = x0 + (x1 - x0) * i / nx;
        int64_t y = y0 + (y1 - y0) * j / ny;
        const bool edge_x = i == 0 || i == nx;
        const bool edge_y = j == 0 || j == ny;
        if (!edge_x) {
          x += rng.uniform(-j_now, j_now);
        }
        if (!edge_y) {
          y += rng.uniform(-j_now, j_now);
        }
        gx[at(i, j)] = x;
        gy[at(i, j)] = y;
      }
    }
    m.tris.clear();
    bool ok = true;
    for (int j = 0; j < ny && ok; ++j) {
      for (int i = 0; i < nx && ok; ++i) {
        const size_t a = at(i, j);  // top-left, then clockwise on the screen
        const size_t b = at(i + 1, j);
        const size_t c = at(i + 1, j + 1);
        const size_t d = at(i, j + 1);
        const size_t quads[2][2][3] = {{{a, b, c}, {a, c, d}}, {{a, b, d}, {b, c, d}}};
        for (const auto& q : quads[diag[static_cast<size_t>(j * nx + i)] ? 1 : 0]) {
          if (cross3(gx[q[0]], gy[q[0]], gx[q[1]], gy[q[1]], gx[q[2]], gy[q[2]]) <= 0) {
            ok = false;
            break;
          }
          m.tris.push_back(make_tri(gx[q[0]], gy[q[0]], gx[q[1]], gy[q[1]], gx[q[2]], gy[q[2]]));
        }
      }
    }
    if (ok) {
      break;
    }
  }
  for (Tri& t : m.tris) {
    randomize_order(t, rng);
  }
  return m;
}

/// A fan from an interior point to `per_side` random points on each side of the rectangle
/// (corners included): many thin slivers meeting at one vertex.
inline Mesh centre_fan(Rng& rng, int64_t x0, int64_t y0, int64_t x1, int64_t y1, int per_side) {
  Mesh m;
  m.x0 = x0;
  m.y0 = y0;
  m.x1 = x1;
  m.y1 = y1;
  m.name = "centre fan";
  const int64_t cx = rng.uniform(x0 + 1, x1 - 1);
  const int64_t cy = rng.uniform(y0 + 1, y1 - 1);
  std::vector<std::pair<int64_t, int64_t>> ring;  // clockwise on the screen from (x0, y0)
  for (int64_t x : sorted_points(rng, x0, x1, per_side)) ring.emplace_back(x, y0);
  ring.pop_back();
  for (int64_t y : sorted_points(rng, y0, y1, per_side)) ring.emplace_back(x1, y);
  ring.pop_back();
  std::vector<int64_t> bottom = sorted_points(rng, x0, x1, per_side);
  std::reverse(bottom.begin(), bottom.end());
  for (int64_t x : bottom) ring.emplace_back(x, y1);
  ring.pop_back();
  std::vector<int64_t> left = sorted_points(rng, y0, y1, per_side);
  std::reverse(left.begin(), left.end());
  for (int64_t y : left) ring.emplace_back(x0, y);
  ring.pop_back();
  for (size_t i = 0; i < ring.size(); ++i) {
    const auto& p = ring[i];
    const auto& q = ring[(i + 1) % ring.size()];
    m.tris.push_back(make_tri(cx, cy, p.first, p.second, q.first, q.second));
  }
  for (Tri& t : m.tris) {
    randomize_order(t, rng);
  }
  return m;
}

/// A fan from the top-left corner to points on the right and bottom sides: long slivers.
inline Mesh corner_fan(Rng& rng, int64_t x0, int64_t y0, int64_t x1, int64_t y1, int per_side) {
  Mesh m;
  m.x0 = x0;
  m.y0 = y0;
  m.x1 = x1;
  m.y1 = y1;
  m.name = "corner fan";
  std::vector<std::pair<int64_t, int64_t>> chain;
  for (int64_t y : sorted_points(rng, y0, y1, per_side)) chain.emplace_back(x1, y);
  chain.pop_back();
  std::vector<int64_t> bottom = sorted_points(rng, x0, x1, per_side);
  std::reverse(bottom.begin(), bottom.end());
  for (int64_t x : bottom) chain.emplace_back(x, y1);
  for (size_t i = 0; i + 1 < chain.size(); ++i) {
    m.tris.push_back(
        make_tri(x0, y0, chain[i].first, chain[i].second, chain[i + 1].first, chain[i + 1].second));
  }
  for (Tri& t : m.tris) {
    randomize_order(t, rng);
  }
  return m;
}

/// The strip between the top and bottom sides, triangulated between random points on each:
/// in a tall rectangle every triangle is a long sliver. `transpose` builds it between the
/// left and right sides instead (nearly horizontal slivers).
inline Mesh strip(Rng& rng, int64_t x0, int64_t y0, int64_t x1, int64_t y1, int per_side,
                  bool transpose) {
  Mesh m;
  m.x0 = x0;
  m.y0 = y0;
  m.x1 = x1;
  m.y1 = y1;
  m.name = transpose ? "horizontal sliver strip" : "vertical sliver strip";
  // Work in (u, v) = (x, y), or (y, x) when transposed; transposing only flips windings.
  const int64_t u0 = transpose ? y0 : x0;
  const int64_t u1 = transpose ? y1 : x1;
  const int64_t v0 = transpose ? x0 : y0;
  const int64_t v1 = transpose ? x1 : y1;
  const std::vector<int64_t> top = sorted_points(rng, u0, u1, per_side);
  const std::vector<int64_t> bottom = sorted_points(rng, u0, u1, per_side);
  auto emit = [&](int64_t au, int64_t av, int64_t bu, int64_t bv, int64_t cu, int64_t cv) {
    m.tris.push_back(transpose ? make_tri(av, au, bv, bu, cv, cu)
                               : make_tri(au, av, bu, bv, cu, cv));
  };
  size_t i = 0;
  size_t j = 0;
  while (i + 1 < top.size() || j + 1 < bottom.size()) {
    const bool advance_top = j + 1 >= bottom.size() || (i + 1 < top.size() && rng.coin());
    if (advance_top) {
      emit(top[i], v0, top[i + 1], v0, bottom[j], v1);
      ++i;
    } else {
      emit(top[i], v0, bottom[j + 1], v1, bottom[j], v1);
      ++j;
    }
  }
  for (Tri& t : m.tris) {
    randomize_order(t, rng);
  }
  return m;
}

}  // namespace fxr_test

#endif  // FXR_TESTS_CORE_RASTER_TEST_SUPPORT_HPP
