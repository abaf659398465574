// Fuzz target: the raster core (firmware/core: triangle setup, scan conversion, clipping and
// the mesh pipeline) on arbitrary fixed-point vertices anywhere in the 32-bit range.
// Input: byte 0 picks the case (below), byte 1 the subpixel bits (4 or 8), then the case's data.
//   case 0  snapped screen vertices straight into draw_triangle (no clipping), random raster
//           state, RGB565 + D16 or Gray4 (two pixels a byte) + D24
//   case 1  clip-space vertices (x, y, z, w any int32) through the mesh pipeline's clipping
//   case 2  a closed fan: a centre and rim points around a rectangle that holds the frame
//   case 3  a closed grid: a jittered (nx+1) x (ny+1) grid over a rectangle that holds the
//           frame, each cell split into two triangles along a fuzzed diagonal
//   case 4  textured triangles (draw_triangle_textured / _mipmapped): any texel coordinates
//           and q, a fuzzed texture of any texel format and size (bytes and palette from the
//           input), any filter, wrap, combine; the texture is read-only and bounds-checked
//           by ASan (its bytes live in a vector of exactly the size the format needs)
//   case 5  blended triangles (draw_triangle_blended): any vertices, alpha per vertex, blend
//           mode and alpha test per triangle, over a cleared frame of any colour, into
//           dithered RGB565 + D16 or Gray4 (two pixels a byte, read back and rewritten) + D24
// Properties: no store outside the buffers (every row is padded with canary bytes, and the
// buffers have canary blocks before and after); the frame rendered band by band (any band
// height) gives the bytes of the whole frame; for the closed meshes every pixel is covered
// exactly once (the top-left rule leaves no gap and no double hit on shared edges).
// An unbounded loop shows as a libFuzzer timeout.
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "fxr/core.hpp"
#include "fxr/blended_triangle.hpp"
#include "fxr/textured_triangle.hpp"

namespace {

using fxr::RasterVertex;
using fxr_fuzz::ByteReader;

constexpr uint8_t kCanary = 0xA5;
constexpr uint32_t kPad = 3;   // canary bytes after every row
constexpr size_t kGuard = 32;  // canary bytes before and after every buffer

/// Inputs that reach core bugs already reported (README.md, "Findings") are steered around
/// them, so the search keeps looking for new ones; set to false to reproduce them.
constexpr bool kAvoidKnownCoreFindings = false;  // finding 1 is fixed

/// One byte per pixel counting the core's stores: coverage counts for watertightness.
struct CountFormat {
  static constexpr int kPlanes = 1;
  static constexpr uint32_t row_bytes(int32_t width, int /*plane*/) {
    return static_cast<uint32_t>(width);
  }
  static void store(const fxr::PlaneRows& rows, int32_t x, int32_t /*wy*/, uint32_t /*r*/,
                    uint32_t /*g*/, uint32_t /*b*/) {
    uint8_t& c = rows.row[0][x];
    c = static_cast<uint8_t>(c == 255 ? 255 : c + 1);
  }
  static fxr::Rgb8 load(const fxr::PlaneRows& rows, int32_t x) {
    const uint8_t c = rows.row[0][x];
    return fxr::Rgb8{c, c, c};
  }
};

/// Canary-guarded buffers for rows [y0, y0 + rows) of a w x h frame.
template <class Format, class Depth>
class GuardedTarget {
 public:
  using DepthValue = typename Depth::value_type;

  GuardedTarget(int32_t w, int32_t h, int32_t y0, int32_t rows, uint8_t fill)
      : stride_(Format::row_bytes(w, 0) + kPad) {
    colour_.assign(2 * kGuard + size_t{stride_} * rows, kCanary);
    for (int32_t r = 0; r < rows; ++r) {
      std::memset(colour_.data() + kGuard + size_t{stride_} * r, fill, Format::row_bytes(w, 0));
    }
    depth_.assign(2 * kGuard + size_t(w) * rows, static_cast<DepthValue>(0xA5A5A5A5u));
    std::fill(depth_.begin() + kGuard, depth_.end() - kGuard, static_cast<DepthValue>(Depth::kMax));
    t_.frame_width = w;
    t_.frame_height = h;
    t_.band_y0 = y0;
    t_.band_rows = rows;
    t_.plane[0] = colour_.data() + kGuard;
    t_.plane_stride[0] = stride_;
    t_.depth = Depth::kEnabled ? depth_.data() + kGuard : nullptr;
  }

  const fxr::RenderTarget<Format, Depth>& target() const { return t_; }

  /// Abort when a canary changed; `what` names the draw.
  void check_canaries(const std::string& what) const {
    const uint32_t row = Format::row_bytes(t_.frame_width, 0);
    for (size_t i = 0; i < kGuard; ++i) {
      FXR_FUZZ_CHECK(colour_[i] == kCanary && colour_[colour_.size() - 1 - i] == kCanary,
                     what + ": a colour store outside the buffer");
      FXR_FUZZ_CHECK(depth_[i] == static_cast<DepthValue>(0xA5A5A5A5u) &&
                         depth_[depth_.size() - 1 - i] == static_cast<DepthValue>(0xA5A5A5A5u),
                     what + ": a depth store outside the buffer");
    }
    for (int32_t r = 0; r < t_.band_rows; ++r) {
      for (uint32_t k = 0; k < kPad; ++k) {
        FXR_FUZZ_CHECK(colour_[kGuard + size_t{stride_} * r + row + k] == kCanary,
                       what + ": a store past the end of band row " + std::to_string(r) +
                           " (frame row " + std::to_string(t_.band_y0 + r) + ")");
      }
    }
  }

  /// The band's colour rows (without padding) and depth, appended to `out`.
  void append_bytes(std::vector<uint8_t>* colour, std::vector<DepthValue>* depth) const {
    const uint32_t row = Format::row_bytes(t_.frame_width, 0);
    for (int32_t r = 0; r < t_.band_rows; ++r) {
      const uint8_t* p = colour_.data() + kGuard + size_t{stride_} * r;
      colour->insert(colour->end(), p, p + row);
    }
    depth->insert(depth->end(), depth_.begin() + kGuard, depth_.end() - kGuard);
  }

 private:
  uint32_t stride_;
  std::vector<uint8_t> colour_;
  std::vector<DepthValue> depth_;
  fxr::RenderTarget<Format, Depth> t_;
};

/// Draw with `draw(target)` into the whole frame, then band by band; both must agree and
/// leave every canary alone. Returns the frame's colour bytes.
template <class Format, class Depth, class Draw>
std::vector<uint8_t> frame_equals_bands(int32_t w, int32_t h, int32_t band, const Draw& draw,
                                        const std::string& what) {
  std::vector<uint8_t> whole_colour, band_colour;
  std::vector<typename Depth::value_type> whole_depth, band_depth;
  {
    GuardedTarget<Format, Depth> t(w, h, 0, h, 0);
    draw(t.target());
    t.check_canaries(what + ", whole frame");
    t.append_bytes(&whole_colour, &whole_depth);
  }
  for (int32_t y0 = 0; y0 < h; y0 += band) {
    GuardedTarget<Format, Depth> t(w, h, y0, std::min(band, h - y0), 0);
    draw(t.target());
    t.check_canaries(what + ", band at row " + std::to_string(y0));
    t.append_bytes(&band_colour, &band_depth);
  }
  for (size_t i = 0; i < whole_colour.size(); ++i) {
    FXR_FUZZ_CHECK(whole_colour[i] == band_colour[i],
                   what + ": bands of " + std::to_string(band) + " rows differ at colour byte " +
                       std::to_string(i) + " (" + std::to_string(whole_colour[i]) + " vs " +
                       std::to_string(band_colour[i]) + ")");
  }
  FXR_FUZZ_CHECK(whole_depth == band_depth,
                 what + ": bands of " + std::to_string(band) + " rows differ in depth");
  return whole_colour;
}

/// A coordinate: often the full 32-bit range, often near the frame (so triangles get drawn).
int32_t coordinate(ByteReader& in, int32_t side, int S) {
  const uint8_t how = in.u8();
  if ((how & 3) == 0) {
    return in.i32();
  }
  const int64_t span = (int64_t{side} + 16) << S;
  return static_cast<int32_t>(in.range(-(int64_t{8} << S), span));
}

fxr::RasterState raster_state(ByteReader& in) {
  const uint8_t b = in.u8();
  fxr::RasterState s;
  s.depth_func = static_cast<fxr::DepthFunc>(b & 7);
  s.depth_write = (b & 8) != 0;
  s.cull = static_cast<fxr::CullMode>(((b >> 4) & 3) % 3);
  s.shade = (b & 0x40) != 0 ? fxr::ShadeModel::kFlat : fxr::ShadeModel::kGouraud;
  return s;
}

/// A snapped screen vertex: position near the frame or anywhere, any depth and colour.
template <int S>
RasterVertex screen_vertex(ByteReader& in, int32_t w, int32_t h) {
  RasterVertex r{};
  r.x = coordinate(in, w, S);
  r.y = coordinate(in, h, S);
  r.z = fxr::WindowDepth::from_raw(in.i32());
  r.r = in.u16();
  r.g = in.u16();
  r.b = in.u16();
  return r;
}

template <int S>
void screen_triangles(ByteReader& in, int32_t w, int32_t h, int32_t band) {
  const fxr::RasterState state = raster_state(in);
  const bool gray4 = (in.u8() & 1) != 0;
  std::vector<RasterVertex> v;
  while (in.remaining() >= 4 && v.size() < 3 * 24) {
    v.push_back(screen_vertex<S>(in, w, h));
  }
  const auto count = static_cast<uint32_t>(v.size() / 3);
  auto draw = [&](const auto& target) { fxr::draw_triangles<S>(target, state, v.data(), count); };
  const std::string what = "screen triangles S=" + std::to_string(S);
  if (gray4) {
    frame_equals_bands<fxr::FormatGray4<>, fxr::DepthD24>(w, h, band, draw, what);
  } else {
    frame_equals_bands<fxr::FormatRgb565<>, fxr::DepthD16>(w, h, band, draw, what);
  }
}

template <int S>
void clipped_triangles(ByteReader& in, int32_t w, int32_t h, int32_t band) {
  const fxr::Viewport vp = fxr::make_viewport(w, h);
  const uint8_t mode = in.u8();
  std::vector<fxr::ShadedVertex> shaded;
  while (in.remaining() >= 8 && shaded.size() < 24) {
    fxr::ShadedVertex sv{};
    fxr::ClipVertex& c = sv.clip;
    const bool full = (in.u8() & 1) != 0;
    if (full) {
      c.x = in.i32();
      c.y = in.i32();
      c.z = in.i32();
      c.w = in.i32();
      if (kAvoidKnownCoreFindings && c.w == INT32_MIN) {
        c.w = INT32_MIN + 1;  // clip_outcode negates w: core finding 1 (README.md)
      }
    } else {  // near the view volume, w in (0, 8]
      c.w = static_cast<int32_t>(in.range(1, 8 << 16));
      c.x = static_cast<int32_t>(in.range(-4 * int64_t{c.w}, 4 * int64_t{c.w}));
      c.y = static_cast<int32_t>(in.range(-4 * int64_t{c.w}, 4 * int64_t{c.w}));
      c.z = static_cast<int32_t>(in.range(-2 * int64_t{c.w}, 2 * int64_t{c.w}));
    }
    c.r = in.u16();
    c.g = in.u16();
    c.b = in.u16();
    sv.outcode = fxr::clip_outcode(c, vp);
    sv.screen = (sv.outcode & fxr::kClipMustClip) == 0 && c.w > 0 ? fxr::project_to_screen<S>(c, vp)
                                                                  : RasterVertex{};
    shaded.push_back(sv);
  }
  if (shaded.empty()) {
    return;
  }
  std::vector<fxr::Vec3> positions(shaded.size());
  std::vector<fxr::Unit3> normals(shaded.size());
  std::vector<uint16_t> indices;
  while (!in.empty() && indices.size() < 3 * 32) {
    indices.push_back(static_cast<uint16_t>(in.u8() % (shaded.size() + 1)));  // some invalid
  }
  indices.resize(indices.size() / 3 * 3);
  fxr::MeshView mesh{positions.data(), normals.data(), static_cast<uint32_t>(shaded.size()),
                     indices.data(), static_cast<uint32_t>(indices.size() / 3)};
  fxr::MeshDraw draw_desc;
  draw_desc.shade = (mode & 1) != 0 ? fxr::ShadeModel::kFlat : fxr::ShadeModel::kGouraud;
  draw_desc.cull_back_faces = (mode & 2) != 0;
  draw_desc.perspective_correct = (mode & 4) != 0;
  const fxr::RasterState state;
  auto draw = [&](const auto& target) {
    fxr::draw_shaded_mesh<S>(target, state, mesh, draw_desc, vp, shaded.data());
  };
  frame_equals_bands<fxr::FormatRgb565<>, fxr::DepthD16>(
      w, h, band, draw, "clipped triangles S=" + std::to_string(S));
}

/// Every pixel of the frame covered exactly once by `tris`, whole and in bands.
template <int S>
void check_watertight(const std::vector<RasterVertex>& tris, int32_t w, int32_t h, int32_t band,
                      const std::string& what) {
  fxr::RasterState state;
  state.cull = fxr::CullMode::kNone;
  const auto count = static_cast<uint32_t>(tris.size() / 3);
  uint32_t drawn_or_empty = 0;
  auto draw = [&](const auto& target) {
    fxr::RasterStats stats;
    fxr::draw_triangles<S>(target, state, tris.data(), count, &stats);
    drawn_or_empty = stats.drawn + stats.degenerate + stats.outside_target;
  };
  const std::vector<uint8_t> hits =
      frame_equals_bands<CountFormat, fxr::DepthNone>(w, h, band, draw, what);
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      const uint8_t n = hits[size_t(y) * size_t(w) + size_t(x)];
      FXR_FUZZ_CHECK(n == 1, what + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                 ") covered " + std::to_string(n) + " times by " +
                                 std::to_string(count) + " triangles");
    }
  }
  FXR_FUZZ_CHECK(drawn_or_empty == count, what + ": a triangle inside the guard band was refused");
}

/// A rectangle [x0, x1] x [y0, y1] (subpixels) that holds the frame and lies in the guard band.
struct Rect {
  int64_t x0, y0, x1, y1;
};

template <int S>
Rect enclosing_rect(ByteReader& in, int32_t w, int32_t h) {
  const int64_t limit = (int64_t{fxr::Profile<S>::kGuardBandPx} << S) - 1;
  return Rect{-in.range(0, limit), -in.range(0, limit), in.range(int64_t{w} << S, limit),
              in.range(int64_t{h} << S, limit)};
}

RasterVertex at(int64_t x, int64_t y) {
  return RasterVertex{static_cast<int32_t>(x),
                      static_cast<int32_t>(y),
                      fxr::WindowDepth::from_raw(1 << 29),
                      0,
                      0,
                      0};
}

template <int S>
void closed_fan(ByteReader& in, int32_t w, int32_t h, int32_t band) {
  const Rect r = enclosing_rect<S>(in, w, h);
  const RasterVertex centre = at(in.range(r.x0 + 1, r.x1 - 1), in.range(r.y0 + 1, r.y1 - 1));
  // Rim: positions along the perimeter (walked clockwise on the screen from the top-left
  // corner), the four corners always included, so consecutive rim points and the centre
  // never make a reflex wedge.
  const int64_t wdt = r.x1 - r.x0;
  const int64_t hgt = r.y1 - r.y0;
  const int64_t perimeter = 2 * (wdt + hgt);
  std::vector<int64_t> along = {0, wdt, wdt + hgt, 2 * wdt + hgt};
  const int extra = in.u8() % 24;
  for (int i = 0; i < extra; ++i) {
    along.push_back(in.range(0, perimeter - 1));
  }
  std::sort(along.begin(), along.end());
  along.erase(std::unique(along.begin(), along.end()), along.end());
  auto rim = [&](int64_t t) {
    if (t < wdt) return at(r.x0 + t, r.y0);
    t -= wdt;
    if (t < hgt) return at(r.x1, r.y0 + t);
    t -= hgt;
    if (t < wdt) return at(r.x1 - t, r.y1);
    return at(r.x0, r.y1 - (t - wdt));
  };
  std::vector<RasterVertex> tris;
  for (size_t i = 0; i < along.size(); ++i) {
    tris.push_back(centre);
    tris.push_back(rim(along[i]));
    tris.push_back(rim(along[(i + 1) % along.size()]));
  }
  check_watertight<S>(tris, w, h, band, "closed fan S=" + std::to_string(S));
}

template <int S>
void closed_grid(ByteReader& in, int32_t w, int32_t h, int32_t band) {
  const Rect r = enclosing_rect<S>(in, w, h);
  const int nx = 1 + in.u8() % 8;
  const int ny = 1 + in.u8() % 8;
  // Grid lines at fixed fractions of the rectangle; interior points move by less than a
  // quarter of the smallest cell, which keeps every triangle's winding (no fold-over).
  const int64_t cw = (r.x1 - r.x0) / nx;
  const int64_t ch = (r.y1 - r.y0) / ny;
  const int64_t jitter = std::max<int64_t>(0, std::min(cw, ch) / 4 - 1);
  std::vector<RasterVertex> p(size_t(nx + 1) * size_t(ny + 1));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      int64_t x = i == nx ? r.x1 : r.x0 + i * cw;
      int64_t y = j == ny ? r.y1 : r.y0 + j * ch;
      if (i > 0 && i < nx && j > 0 && j < ny && jitter > 0) {
        x += in.range(-jitter, jitter);
        y += in.range(-jitter, jitter);
      }
      p[size_t(j) * size_t(nx + 1) + size_t(i)] = at(x, y);
    }
  }
  std::vector<RasterVertex> tris;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const RasterVertex& a = p[size_t(j) * size_t(nx + 1) + size_t(i)];
      const RasterVertex& b = p[size_t(j) * size_t(nx + 1) + size_t(i + 1)];
      const RasterVertex& c = p[size_t(j + 1) * size_t(nx + 1) + size_t(i)];
      const RasterVertex& d = p[size_t(j + 1) * size_t(nx + 1) + size_t(i + 1)];
      if ((in.u8() & 1) != 0) {  // diagonal a-d
        tris.insert(tris.end(), {a, b, d, a, d, c});
      } else {  // diagonal b-c
        tris.insert(tris.end(), {a, b, c, b, d, c});
      }
    }
  }
  check_watertight<S>(tris, w, h, band, "closed grid S=" + std::to_string(S));
}

template <int S>
void textured_triangles(ByteReader& in, int32_t w, int32_t h, int32_t band) {
  const fxr::RasterState state = raster_state(in);
  const uint8_t mode = in.u8();
  const auto format = static_cast<fxr::TexelFormat>(mode % 8);
  fxr::TextureSampler sampler;
  sampler.filter = (mode & 8) != 0 ? fxr::TextureFilter::kBilinear : fxr::TextureFilter::kNearest;
  const uint8_t wraps = in.u8();
  sampler.wrap_u = static_cast<fxr::TextureWrap>((wraps & 3) % 3);
  sampler.wrap_v = static_cast<fxr::TextureWrap>(((wraps >> 2) & 3) % 3);
  sampler.combine = static_cast<fxr::TextureCombine>(((wraps >> 4) & 3) % 3);
  const bool perspective = (wraps & 0x40) != 0;
  const bool mipmap = (wraps & 0x80) != 0;
  // Mipmapped: power-of-two sides and every level; else any size up to 40 x 40.
  const uint32_t log_w = in.u8() % 6;
  const uint32_t log_h = in.u8() % 6;
  const auto tw = static_cast<uint16_t>(mipmap ? 1u << log_w : 1 + in.u8() % 40);
  const auto th = static_cast<uint16_t>(mipmap ? 1u << log_h : 1 + in.u8() % 40);
  std::vector<std::vector<uint8_t>> bytes;
  std::vector<fxr::Texture> levels;
  std::vector<uint8_t> palette(4 * fxr::palette_entries(format));
  for (uint8_t& b : palette) {
    b = in.u8();
  }
  const uint32_t count = mipmap ? std::max(log_w, log_h) + 1 : 1;
  for (uint32_t k = 0; k < count; ++k) {
    const auto lw = static_cast<uint16_t>(std::max(1, tw >> k));
    const auto lh = static_cast<uint16_t>(std::max(1, th >> k));
    const uint32_t row = (lw * fxr::texel_bits(format) + 7) / 8;
    bytes.emplace_back(size_t{row} * lh);
    for (uint8_t& b : bytes.back()) {
      b = in.u8();
    }
    levels.push_back(fxr::Texture{bytes.back().data(), palette.empty() ? nullptr : palette.data(),
                                  row, lw, lh, format});
  }
  const fxr::MipmappedTexture chain{levels.data(), count};
  std::vector<RasterVertex> v;
  std::vector<fxr::TexturedVertex> t;
  while (in.remaining() >= 4 && v.size() < 3 * 12) {
    v.push_back(screen_vertex<S>(in, w, h));
    fxr::TexturedVertex tv;
    tv.u = in.i32();
    tv.v = in.i32();
    tv.q = static_cast<int32_t>(in.range(1, int64_t{1} << 30));  // perspective_q30's range
    t.push_back(tv);
  }
  auto draw = [&](const auto& target) {
    for (size_t i = 0; i + 3 <= v.size(); i += 3) {
      const fxr::TexturedVertex tex[3] = {t[i], t[i + 1], t[i + 2]};
      if (mipmap) {
        fxr::draw_triangle_mipmapped<S>(target, state, v[i], v[i + 1], v[i + 2], tex, chain,
                                        sampler, perspective);
      } else {
        fxr::draw_triangle_textured<S>(target, state, v[i], v[i + 1], v[i + 2], tex, levels[0],
                                       sampler, perspective);
      }
    }
  };
  frame_equals_bands<fxr::FormatRgb565<>, fxr::DepthD16>(
      w, h, band, draw, "textured triangles S=" + std::to_string(S));
}

template <int S>
void blended_triangles(ByteReader& in, int32_t w, int32_t h, int32_t band) {
  const fxr::RasterState state = raster_state(in);
  const bool gray4 = (in.u8() & 1) != 0;
  const fxr::Rgb8 clear{in.u8(), in.u8(), in.u8()};
  struct Blended {
    RasterVertex v[3];
    uint8_t alpha[3];
    fxr::BlendState blend;
  };
  std::vector<Blended> tris;
  while (in.remaining() >= 8 && tris.size() < 16) {
    Blended b{};
    const uint8_t mode = in.u8();
    b.blend.mode = static_cast<fxr::BlendMode>(mode & 3);
    b.blend.alpha_test = (mode & 4) != 0 ? in.u8() : 0;
    for (int k = 0; k < 3; ++k) {
      b.v[k] = screen_vertex<S>(in, w, h);
      b.alpha[k] = in.u8();
    }
    tris.push_back(b);
  }
  auto draw = [&](const auto& target) {
    fxr::clear_target(target, clear);
    for (const Blended& b : tris) {
      fxr::draw_triangle_blended<S>(target, state, b.v[0], b.v[1], b.v[2], b.alpha, b.blend);
    }
  };
  const std::string what = "blended triangles S=" + std::to_string(S);
  if (gray4) {
    frame_equals_bands<fxr::FormatGray4<>, fxr::DepthD24>(w, h, band, draw, what);
  } else {
    frame_equals_bands<fxr::FormatRgb565<fxr::ByteOrder::kNative, true>, fxr::DepthD16>(
        w, h, band, draw, what);
  }
}

template <int S>
void run_case(int which, ByteReader& in) {
  const int32_t w = 1 + in.u8() % 48;
  const int32_t h = 1 + in.u8() % 40;
  const int32_t band = 1 + in.u8() % 16;
  switch (which) {
    case 0:
      return screen_triangles<S>(in, w, h, band);
    case 1:
      return clipped_triangles<S>(in, w, h, band);
    case 2:
      return closed_fan<S>(in, w, h, band);
    case 3:
      return closed_grid<S>(in, w, h, band);
    case 4:
      return textured_triangles<S>(in, w, h, band);
    default:
      return blended_triangles<S>(in, w, h, band);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) {
    return 0;
  }
  ByteReader in(data, size);
  // Cases 0..3 by the first byte mod 4, as before the textured case; 0xF0..0xFF: case 4;
  // 0xE8..0xEF: case 5 (so the corpus keeps its meaning but for inputs starting with those
  // bytes).
  const uint8_t first = in.u8();
  const int which = first >= 0xF0 ? 4 : first >= 0xE8 ? 5 : first % 4;
  if ((in.u8() & 1) != 0) {
    run_case<8>(which, in);
  } else {
    run_case<4>(which, in);
  }
  return 0;
}
