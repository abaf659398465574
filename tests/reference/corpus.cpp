#include "corpus.hpp"

#include "fxr/profile.hpp"

#include <algorithm>

namespace fxr_test {
namespace {

using fxr::RasterVertex;

enum class Attr { kRandom, kExtreme };

RasterVertex make_vertex(int64_t x, int64_t y, Rng& rng, Attr attr) {
  RasterVertex v{};
  v.x = static_cast<int32_t>(x);
  v.y = static_cast<int32_t>(y);
  if (attr == Attr::kExtreme) {
    v.z = fxr::WindowDepth::from_raw(rng.chance(50) ? 0 : (1 << 30));
    v.r = static_cast<uint16_t>(rng.chance(50) ? 0 : 65535);
    v.g = static_cast<uint16_t>(rng.chance(50) ? 0 : 65280);
    v.b = static_cast<uint16_t>(rng.range(0, 65535));
  } else {
    v.z = fxr::WindowDepth::from_raw(static_cast<int32_t>(rng.range(0, 1 << 30)));
    v.r = static_cast<uint16_t>(rng.range(0, 65280));
    v.g = static_cast<uint16_t>(rng.range(0, 65280));
    v.b = static_cast<uint16_t>(rng.range(0, 65535));
  }
  return v;
}

struct Frame {
  int32_t width;
  int32_t height;
  int s;
  int64_t px(int64_t pixels) const { return pixels * (int64_t{1} << s); }
  int64_t guard_lo() const { return -(int64_t{fxr::guard_band_px(s)} << s); }
  int64_t guard_hi() const { return (int64_t{fxr::guard_band_px(s)} << s) - 1; }
};

TriangleList start(const std::string& name, const Frame& f) {
  TriangleList l;
  l.name = name + "/S" + std::to_string(f.s) + "/" + std::to_string(f.width) + "x" +
           std::to_string(f.height);
  l.width = f.width;
  l.height = f.height;
  l.subpixel_bits = f.s;
  return l;
}

void push(TriangleList* l, const RasterVertex& a, const RasterVertex& b, const RasterVertex& c) {
  l->vertices.push_back(a);
  l->vertices.push_back(b);
  l->vertices.push_back(c);
}

int64_t clamp_guard(const Frame& f, int64_t v) {
  return std::min(std::max(v, f.guard_lo()), f.guard_hi());
}

TriangleList random_triangles(const Frame& f, Rng& rng, int count, int64_t margin_px) {
  TriangleList l = start("random", f);
  for (int i = 0; i < count; ++i) {
    RasterVertex v[3];
    for (auto& x : v) {
      x = make_vertex(rng.range(f.px(-margin_px), f.px(f.width + margin_px)),
                      rng.range(f.px(-margin_px), f.px(f.height + margin_px)), rng, Attr::kRandom);
    }
    push(&l, v[0], v[1], v[2]);
  }
  return l;
}

TriangleList slivers(const Frame& f, Rng& rng, int count, Attr attr) {
  TriangleList l = start(attr == Attr::kExtreme ? "steep-slivers" : "slivers", f);
  for (int i = 0; i < count; ++i) {
    const int64_t x0 = rng.range(f.px(-4), f.px(f.width + 4));
    const int64_t y0 = rng.range(f.px(-4), f.px(f.height + 4));
    const int64_t dx = rng.range(-f.px(f.width), f.px(f.width));
    const int64_t dy = rng.range(-f.px(f.height), f.px(f.height));
    // A point near the segment, a few subpixels off it.
    const int64_t t = rng.range(0, 1024);
    const int64_t off = rng.range(-3, 3);
    const int64_t x2 = x0 + dx * t / 1024 + (dy > 0 ? off : -off);
    const int64_t y2 = y0 + dy * t / 1024 + (dx > 0 ? -off : off);
    push(&l, make_vertex(x0, y0, rng, attr), make_vertex(x0 + dx, y0 + dy, rng, attr),
         make_vertex(x2, y2, rng, attr));
  }
  return l;
}

TriangleList big(const Frame& f, Rng& rng, int count) {
  TriangleList l = start("big", f);
  for (int i = 0; i < count; ++i) {
    RasterVertex v[3];
    for (auto& x : v) {
      x = make_vertex(rng.range(f.guard_lo(), f.guard_hi()), rng.range(f.guard_lo(), f.guard_hi()),
                      rng, Attr::kRandom);
    }
    push(&l, v[0], v[1], v[2]);
  }
  // And some that surely cover the frame: a corner at each extreme of the band.
  push(&l, make_vertex(f.guard_lo(), f.guard_lo(), rng, Attr::kRandom),
       make_vertex(f.guard_hi(), f.guard_lo(), rng, Attr::kRandom),
       make_vertex(f.guard_lo(), f.guard_hi(), rng, Attr::kRandom));
  push(&l, make_vertex(f.guard_hi(), f.guard_hi(), rng, Attr::kRandom),
       make_vertex(f.guard_lo(), f.guard_hi(), rng, Attr::kRandom),
       make_vertex(f.guard_hi(), f.guard_lo(), rng, Attr::kRandom));
  return l;
}

TriangleList tiny(const Frame& f, Rng& rng, int count) {
  TriangleList l = start("tiny", f);
  const int64_t one = int64_t{1} << f.s;
  for (int i = 0; i < count; ++i) {
    const int64_t x0 = rng.range(0, f.px(f.width));
    const int64_t y0 = rng.range(0, f.px(f.height));
    push(&l, make_vertex(x0, y0, rng, Attr::kRandom),
         make_vertex(x0 + rng.range(-one, one), y0 + rng.range(-one, one), rng, Attr::kRandom),
         make_vertex(x0 + rng.range(-one, one), y0 + rng.range(-one, one), rng, Attr::kRandom));
  }
  return l;
}

/// Vertices on the half-pixel grid: edges through pixel centres, exact ties everywhere.
TriangleList on_grid(const Frame& f, Rng& rng, int count) {
  TriangleList l = start("on-grid", f);
  const int64_t half = int64_t{1} << (f.s - 1);
  for (int i = 0; i < count; ++i) {
    RasterVertex v[3];
    for (auto& x : v) {
      x = make_vertex(rng.range(-4, 2 * f.width + 4) * half, rng.range(-4, 2 * f.height + 4) * half,
                      rng, Attr::kRandom);
    }
    push(&l, v[0], v[1], v[2]);
  }
  return l;
}

/// Right triangles with a horizontal and a vertical edge, both windings, on the half grid.
TriangleList axis_aligned(const Frame& f, Rng& rng, int count) {
  TriangleList l = start("axis-aligned", f);
  const int64_t half = int64_t{1} << (f.s - 1);
  for (int i = 0; i < count; ++i) {
    const int64_t x0 = rng.range(-2, 2 * f.width + 2) * half;
    const int64_t y0 = rng.range(-2, 2 * f.height + 2) * half;
    const int64_t x1 = x0 + rng.range(-2 * f.width, 2 * f.width) * half;
    const int64_t y1 = y0 + rng.range(-2 * f.height, 2 * f.height) * half;
    RasterVertex a = make_vertex(x0, y0, rng, Attr::kRandom);
    RasterVertex b = make_vertex(x1, y0, rng, Attr::kRandom);
    RasterVertex c = make_vertex(x0, y1, rng, Attr::kRandom);
    if (rng.chance(50)) {
      push(&l, a, b, c);
    } else {
      push(&l, a, c, b);
    }
  }
  return l;
}

/// A jittered grid of quads split into two triangles each, covering past the frame:
/// every interior edge is shared by two triangles.
TriangleList mesh(const Frame& f, Rng& rng, int nx, int ny) {
  TriangleList l = start("mesh", f);
  std::vector<RasterVertex> grid;
  const int64_t x_lo = f.px(-3);
  const int64_t y_lo = f.px(-3);
  const int64_t x_step = f.px(f.width + 6) / nx;
  const int64_t y_step = f.px(f.height + 6) / ny;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const bool border = i == 0 || j == 0 || i == nx || j == ny;
      const int64_t jx = border ? 0 : rng.range(-x_step / 3, x_step / 3);
      const int64_t jy = border ? 0 : rng.range(-y_step / 3, y_step / 3);
      grid.push_back(
          make_vertex(x_lo + i * x_step + jx, y_lo + j * y_step + jy, rng, Attr::kRandom));
    }
  }
  auto at = [&](int i, int j) { return grid[static_cast<size_t>(j * (nx + 1) + i)]; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (rng.chance(50)) {
        push(&l, at(i, j), at(i + 1, j), at(i + 1, j + 1));
        push(&l, at(i, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        push(&l, at(i, j), at(i + 1, j), at(i, j + 1));
        push(&l, at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  }
  return l;
}

/// A fan around a centre: spokes shared by neighbours, some rims outside the frame.
TriangleList fan(const Frame& f, Rng& rng, int spokes) {
  TriangleList l = start("fan", f);
  const RasterVertex centre =
      make_vertex(rng.range(0, f.px(f.width)), rng.range(0, f.px(f.height)), rng, Attr::kRandom);
  std::vector<RasterVertex> rim;
  // Rim points on a square walked clockwise, at random radii.
  for (int k = 0; k < spokes; ++k) {
    const int64_t r = f.px(rng.range(2, std::max(f.width, f.height)));
    const int64_t side = (4 * k) / spokes;
    const int64_t t = ((4 * k) % spokes) * 2 * r / spokes - r;
    int64_t x = 0;
    int64_t y = 0;
    switch (side) {
      case 0:
        x = t;
        y = -r;
        break;
      case 1:
        x = r;
        y = t;
        break;
      case 2:
        x = -t;
        y = r;
        break;
      default:
        x = -r;
        y = -t;
        break;
    }
    rim.push_back(make_vertex(clamp_guard(f, centre.x + x), clamp_guard(f, centre.y + y), rng,
                              Attr::kRandom));
  }
  for (int k = 0; k < spokes; ++k) {
    push(&l, centre, rim[static_cast<size_t>(k)], rim[static_cast<size_t>((k + 1) % spokes)]);
  }
  return l;
}

TriangleList degenerate(const Frame& f, Rng& rng, int count) {
  TriangleList l = start("degenerate", f);
  for (int i = 0; i < count; ++i) {
    const int64_t x0 = rng.range(0, f.px(f.width));
    const int64_t y0 = rng.range(0, f.px(f.height));
    const int64_t dx = rng.range(-f.px(8), f.px(8));
    const int64_t dy = rng.range(-f.px(8), f.px(8));
    const int64_t k = rng.range(-3, 3);
    push(&l, make_vertex(x0, y0, rng, Attr::kRandom),
         make_vertex(x0 + dx, y0 + dy, rng, Attr::kRandom),
         make_vertex(x0 + k * dx, y0 + k * dy, rng, Attr::kRandom));
  }
  return l;
}

TriangleList outside_guard(const Frame& f, Rng& rng, int count) {
  TriangleList l = start("outside-guard-band", f);
  for (int i = 0; i < count; ++i) {
    RasterVertex v[3];
    for (auto& x : v) {
      x = make_vertex(rng.range(0, f.px(f.width)), rng.range(0, f.px(f.height)), rng,
                      Attr::kRandom);
    }
    // One coordinate just outside: -2048 px - 1 subpixel, or exactly 2048 px.
    RasterVertex& out = v[rng.range(0, 2)];
    const bool low = rng.chance(50);
    const int64_t c = low ? f.guard_lo() - 1 : f.guard_hi() + 1;
    (rng.chance(50) ? out.x : out.y) = static_cast<int32_t>(c);
    push(&l, v[0], v[1], v[2]);
  }
  // Inside by one subpixel on each side: drawn.
  push(&l, make_vertex(f.guard_lo(), f.guard_lo(), rng, Attr::kRandom),
       make_vertex(f.guard_hi(), f.px(f.height / 2), rng, Attr::kRandom),
       make_vertex(f.px(f.width / 2), f.guard_hi(), rng, Attr::kRandom));
  return l;
}

}  // namespace

std::vector<TriangleList> triangle_corpus() {
  std::vector<TriangleList> corpus;
  const Frame frames[] = {{96, 64, 8}, {96, 64, 4}, {80, 60, 5},
                          {64, 64, 6}, {37, 29, 7}, {160, 120, 8}};
  uint64_t seed = 1;
  for (const Frame& f : frames) {
    Rng rng(seed++ * 7919);
    corpus.push_back(random_triangles(f, rng, 60, 8));
    corpus.push_back(slivers(f, rng, 60, Attr::kRandom));
    corpus.push_back(slivers(f, rng, 40, Attr::kExtreme));
    corpus.push_back(big(f, rng, 12));
    corpus.push_back(tiny(f, rng, 200));
    corpus.push_back(on_grid(f, rng, 80));
    corpus.push_back(axis_aligned(f, rng, 60));
    corpus.push_back(mesh(f, rng, 9, 7));
    corpus.push_back(fan(f, rng, 24));
    corpus.push_back(degenerate(f, rng, 30));
    corpus.push_back(outside_guard(f, rng, 20));
    TriangleList flat = random_triangles(f, rng, 40, 8);
    flat.name = "flat-" + flat.name;
    flat.shade = fxr::ShadeModel::kFlat;
    corpus.push_back(flat);
    for (fxr::CullMode cull : {fxr::CullMode::kCw, fxr::CullMode::kCcw}) {
      TriangleList culled = on_grid(f, rng, 40);
      culled.name =
          std::string(cull == fxr::CullMode::kCw ? "cull-cw-" : "cull-ccw-") + culled.name;
      culled.cull = cull;
      corpus.push_back(culled);
    }
  }
  // The widest frame the core takes: edge values near their bound at the far columns.
  {
    const Frame wide{2048, 4, 8};
    Rng rng(424242);
    corpus.push_back(big(wide, rng, 10));
    corpus.push_back(slivers(wide, rng, 30, Attr::kExtreme));
    const Frame tall{3, 2048, 8};
    corpus.push_back(big(tall, rng, 10));
  }
  return corpus;
}

}  // namespace fxr_test
