#include "corpus.hpp"

#include <string.h>

#include <algorithm>

namespace fxr_bench {
namespace {

constexpr int32_t kOne = int32_t{1} << kS;  // one pixel in subpixels

/// splitmix64: a fixed-seed integer generator, identical on every platform.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, n) (n > 0), by the high half of a 32x32 product.
  uint32_t below(uint32_t n) {
    return static_cast<uint32_t>(((next() >> 32) * uint64_t{n}) >> 32);
  }
  /// Uniform in [lo, hi].
  int32_t in(int32_t lo, int32_t hi) {
    return lo + static_cast<int32_t>(below(static_cast<uint32_t>(hi - lo + 1)));
  }

 private:
  uint64_t state_;
};

/// Twice the area in subpixels^2, unsigned.
int64_t area2(const fxr::RasterVertex& a, const fxr::RasterVertex& b, const fxr::RasterVertex& c) {
  const int64_t v = (int64_t{b.x} - a.x) * (int64_t{c.y} - a.y) -
                    (int64_t{c.x} - a.x) * (int64_t{b.y} - a.y);
  return v < 0 ? -v : v;
}

fxr::RasterVertex random_vertex(Rng& rng, int32_t x, int32_t y) {
  fxr::RasterVertex v{};
  v.x = x;
  v.y = y;
  v.z = fxr::WindowDepth::from_raw(rng.in(0, int32_t{1} << 30));
  v.r = static_cast<uint16_t>(rng.in(0, 255 << 8));
  v.g = static_cast<uint16_t>(rng.in(0, 255 << 8));
  v.b = static_cast<uint16_t>(rng.in(0, 255 << 8));
  return v;
}

/// Append `count` triangles whose area in pixels lies in [min_px, max_px]: vertices within
/// `radius_px` of a random centre (radius 0: anywhere in the frame), all inside the frame.
void add_triangles(Rng& rng, std::vector<fxr::RasterVertex>* out, int count, int32_t radius_px,
                   int64_t min_px, int64_t max_px) {
  const int32_t w = kFrameWidth * kOne;
  const int32_t h = kFrameHeight * kOne;
  const int64_t px2 = int64_t{2} * kOne * kOne;  // area2 of one pixel
  for (int made = 0; made < count;) {
    int32_t x_lo = 0;
    int32_t x_hi = w;
    int32_t y_lo = 0;
    int32_t y_hi = h;
    if (radius_px > 0) {
      const int32_t cx = rng.in(0, w);
      const int32_t cy = rng.in(0, h);
      const int32_t r = radius_px * kOne;
      x_lo = std::max(0, cx - r);
      x_hi = std::min(w, cx + r);
      y_lo = std::max(0, cy - r);
      y_hi = std::min(h, cy + r);
    }
    fxr::RasterVertex v[3];
    for (fxr::RasterVertex& vertex : v) {
      const int32_t x = rng.in(x_lo, x_hi);
      const int32_t y = rng.in(y_lo, y_hi);
      vertex = random_vertex(rng, x, y);
    }
    const int64_t a = area2(v[0], v[1], v[2]);
    if (a < min_px * px2 || a > max_px * px2) {
      continue;
    }
    out->insert(out->end(), v, v + 3);
    ++made;
  }
}

Corpus make_corpus() {
  Rng rng(0x0F1A5EEDu);
  Corpus c;
  add_triangles(rng, &c.vertices, 2000, 8, 5, 50);
  add_triangles(rng, &c.vertices, 200, 40, 400, 600);
  add_triangles(rng, &c.vertices, 20, 0, 18000, 22000);
  // Fisher-Yates over whole triangles, so sizes interleave as in a scene.
  for (uint32_t i = c.triangles() - 1; i > 0; --i) {
    const uint32_t j = rng.below(i + 1);
    for (uint32_t k = 0; k < 3; ++k) {
      std::swap(c.vertices[3 * i + k], c.vertices[3 * j + k]);
    }
  }
  return c;
}

}  // namespace

const Corpus& corpus() {
  static const Corpus c = make_corpus();
  return c;
}

const Corpus& corpus_below_frame() {
  static const Corpus c = [] {
    Corpus moved = corpus();
    for (fxr::RasterVertex& v : moved.vertices) {
      v.y += kFrameHeight * kOne;  // rows 240 .. 480 px: inside the guard band
    }
    return moved;
  }();
  return c;
}

BandBuffers::BandBuffers(int32_t band_rows)
    : rows(band_rows),
      colour(static_cast<size_t>(Format::row_bytes(kFrameWidth, 0)) * static_cast<size_t>(band_rows)),
      depth(static_cast<size_t>(kFrameWidth) * static_cast<size_t>(band_rows)) {}

Target BandBuffers::target(int32_t band_y0) {
  Target t;
  t.frame_width = kFrameWidth;
  t.frame_height = kFrameHeight;
  t.band_y0 = band_y0;
  t.band_rows = std::min(rows, kFrameHeight - band_y0);
  t.plane[0] = colour.data();
  t.plane_stride[0] = Format::row_bytes(kFrameWidth, 0);
  t.depth = depth.data();
  return t;
}

__attribute__((noinline)) void draw_band(const Corpus& c, const Target& target,
                                         fxr::ShadeModel shade, fxr::RasterStats* stats) {
  fxr::RasterState state;
  state.depth_func = fxr::DepthFunc::kLess;
  state.shade = shade;
  fxr::draw_triangles<kS>(target, state, c.vertices.data(), c.triangles(), stats);
}

void render_frame(const Corpus& c, BandBuffers& buffers, fxr::ShadeModel shade,
                  fxr::RasterStats* stats, uint8_t* frame) {
  for (int32_t y0 = 0; y0 < kFrameHeight; y0 += buffers.rows) {
    const Target target = buffers.target(y0);
    fxr::clear_target(target, fxr::Rgb8{0, 0, 0});
    draw_band(c, target, shade, stats);
    if (frame != nullptr) {
      const size_t stride = target.plane_stride[0];
      memcpy(frame + static_cast<size_t>(y0) * stride, buffers.colour.data(),
             stride * static_cast<size_t>(target.band_rows));
    }
  }
}

}  // namespace fxr_bench
