// Scan conversion: covered pixel spans from the exact edge functions, then the incremental
// z-buffer and Gouraud (or flat) colour along each span (lecture 4.4: z(x+1, y) = z(x, y) +
// dz/dx), written through the compile-time pixel format into a frame or band.
//
// Per row, each edge's inequality E(i) - bias >= 0 is solved for the column i exactly (one
// integer floor division per edge), so the span [lo, hi] holds exactly the covered centres;
// no pixel outside it is touched. The attribute values at the span start are evaluated
// from the plane (never stepped across rows), so they depend only on the pixel position:
// bands of any height give the frame's bytes. Along the span they are stepped by the
// per-pixel gradient.
#ifndef FXR_SCAN_CONVERSION_HPP
#define FXR_SCAN_CONVERSION_HPP

#include <stdint.h>

#include "fxr/depth_buffer.hpp"
#include "fxr/render_target.hpp"
#include "fxr/triangle_setup.hpp"

namespace fxr {

/// Counts kept by draw calls (optional).
struct RasterStats {
  uint32_t drawn = 0;
  uint32_t culled = 0;
  uint32_t degenerate = 0;
  uint32_t outside_guard_band = 0;
  uint32_t outside_target = 0;  ///< no pixel centre of the target in the box
  uint32_t fragments = 0;       ///< covered pixel centres scanned (before the depth test)
  uint32_t written = 0;         ///< fragments that passed the depth test
};

/// Extra fraction bits varyings carry while they are interpolated.
constexpr int kVaryingFracBits = 8;

namespace detail {

/// Clamp a Q.16 value to [0, max] after rounding to an integer (nearest, ties up).
inline uint32_t round_q16_clamped(int64_t v, uint32_t max) {
  const int64_t i = (v + (int64_t{1} << 15)) >> 16;
  return i < 0 ? 0u : i > int64_t{max} ? max : static_cast<uint32_t>(i);
}

/// Columns [lo, hi] of row `iy` whose centres are covered, clipped to [clip_lo, clip_hi].
/// Returns false when the row is empty.
template <int S>
inline bool covered_span(const TriangleSetup& t, int32_t iy, int32_t clip_lo, int32_t clip_hi,
                         int32_t* lo, int32_t* hi) {
  const int64_t half = int64_t{1} << (S - 1);
  const int64_t Y = (int64_t{iy} << S) + half;
  int64_t l = clip_lo;
  int64_t h = clip_hi;
  for (const EdgeFunction& e : t.edge) {
    // E(i) = e0 + i * step: e0 at the centre of column 0, step = a * 2^S (|step| < 2^28).
    const int64_t e0 = e.a * half + e.b * Y + e.c - e.bias;
    const int64_t step = e.a * (int64_t{1} << S);
    if (step > 0) {  // need i >= ceil(-e0 / step)
      const int64_t first = -floor_div_pos(e0, step);
      l = first > l ? first : l;
    } else if (step < 0) {  // need i <= floor(e0 / -step)
      const int64_t last = floor_div_pos(e0, -step);
      h = last < h ? last : h;
    } else if (e0 < 0) {
      return false;
    }
    if (l > h) {
      return false;
    }
  }
  *lo = static_cast<int32_t>(l);
  *hi = static_cast<int32_t>(h);
  return true;
}

/// Gouraud: colour planes evaluated at the span start, stepped by d/dx along the span.
template <int S>
struct GouraudShading {
  const TriangleSetup& t;
  int64_t r = 0;
  int64_t g = 0;
  int64_t b = 0;
  void begin_span(int64_t X, int64_t Y, int64_t w1, int64_t w2) {
    r = evaluate_attribute<S>(t.r, t, X, Y, w1, w2);
    g = evaluate_attribute<S>(t.g, t, X, Y, w1, w2);
    b = evaluate_attribute<S>(t.b, t, X, Y, w1, w2);
  }
  void colour(uint32_t rgb[3]) const {
    rgb[0] = round_q16_clamped(r, 255);
    rgb[1] = round_q16_clamped(g, 255);
    rgb[2] = round_q16_clamped(b, 255);
  }
  void step() {
    r += t.r.ddx;
    g += t.g.ddx;
    b += t.b.ddx;
  }
};

/// Flat: one colour for the whole triangle (the provoking vertex's).
struct FlatShading {
  uint32_t rgb[3];
  void begin_span(int64_t, int64_t, int64_t, int64_t) {}
  void colour(uint32_t out[3]) const {
    out[0] = rgb[0];
    out[1] = rgb[1];
    out[2] = rgb[2];
  }
  void step() {}
};

/// N further varyings (e.g. normals for Phong shading) interpolated like colour and handed
/// to a shader functor per pixel, which returns the colour.
template <int S, int N, class Shader>
struct VaryingShading {
  const TriangleSetup& t;
  const AttributePlane* planes;  // N planes, values carry kVaryingFracBits extra bits
  const Shader& shader;
  int64_t acc[N] = {};
  void begin_span(int64_t X, int64_t Y, int64_t w1, int64_t w2) {
    for (int i = 0; i < N; ++i) {
      acc[i] = evaluate_attribute<S>(planes[i], t, X, Y, w1, w2);
    }
  }
  void colour(uint32_t rgb[3]) const {
    int64_t values[N];
    for (int i = 0; i < N; ++i) {
      values[i] = shift_round(acc[i], kVaryingFracBits);
    }
    shader(values, rgb);
  }
  void step() {
    for (int i = 0; i < N; ++i) {
      acc[i] += planes[i].ddx;
    }
  }
};

/// The scan loop shared by every shading policy: exact spans, the incremental z-buffer,
/// the format store.
template <int S, class Shading, class Format, class Depth>
void scan_triangle(const RenderTarget<Format, Depth>& target, const RasterState& state,
                   const TriangleSetup& t, Shading& shading, RasterStats* stats) {
  const int32_t row_first = t.iy_min > target.band_y0 ? t.iy_min : target.band_y0;
  const int32_t row_last = t.iy_max < target.band_end() - 1 ? t.iy_max : target.band_end() - 1;
  const int32_t col_first = t.ix_min > 0 ? t.ix_min : 0;
  const int32_t col_last = t.ix_max < target.frame_width - 1 ? t.ix_max : target.frame_width - 1;
  const int64_t half = int64_t{1} << (S - 1);
  uint32_t fragments = 0;
  uint32_t written = 0;
  for (int32_t iy = row_first; iy <= row_last; ++iy) {
    int32_t lo = 0;
    int32_t hi = 0;
    if (!covered_span<S>(t, iy, col_first, col_last, &lo, &hi)) {
      continue;
    }
    const int64_t X = (int64_t{lo} << S) + half;
    const int64_t Y = (int64_t{iy} << S) + half;
    const EdgeFunction& e1 = t.edge[1];
    const EdgeFunction& e2 = t.edge[2];
    const int64_t w1 = e1.a * X + e1.b * Y + e1.c;
    const int64_t w2 = e2.a * X + e2.b * Y + e2.c;
    int64_t z = evaluate_attribute<S>(t.z, t, X, Y, w1, w2);
    shading.begin_span(X, Y, w1, w2);
    const int32_t band_row = iy - target.band_y0;
    const PlaneRows rows = target.rows_at(band_row);
    typename Depth::value_type* depth_row =
        Depth::kEnabled ? target.depth + static_cast<uint32_t>(band_row) *
                                             static_cast<uint32_t>(target.frame_width)
                        : nullptr;
    for (int32_t ix = lo; ix <= hi; ++ix) {
      bool pass = true;
      if constexpr (Depth::kEnabled) {
        const uint32_t zi = round_q16_clamped(z, Depth::kMax);
        pass = depth_test_passes(state.depth_func, zi, depth_row[ix]);
        if (pass && state.depth_write) {
          depth_row[ix] = static_cast<typename Depth::value_type>(zi);
        }
      }
      if (pass) {
        uint32_t rgb[3];
        shading.colour(rgb);
        Format::store(rows, ix, iy, rgb[0], rgb[1], rgb[2]);
        ++written;
      }
      z += t.z.ddx;
      shading.step();
    }
    fragments += static_cast<uint32_t>(hi - lo + 1);
  }
  if (stats != nullptr) {
    stats->fragments += fragments;
    stats->written += written;
  }
}

/// Setup shared by the draw calls: bounds of the target, the counters.
template <int S, class Format, class Depth>
TriangleResult setup_for_target(const RenderTarget<Format, Depth>& target, const RasterState& state,
                                const RasterVertex& v0, const RasterVertex& v1,
                                const RasterVertex& v2, TriangleSetup* setup, RasterStats* stats) {
  if (!target.valid()) {
    return TriangleResult::kOutsideTarget;
  }
  const TargetBounds bounds{0, target.frame_width - 1, target.band_y0, target.band_end() - 1};
  const TriangleResult result = setup_triangle<S, Depth>(v0, v1, v2, state.cull, bounds, setup);
  if (stats != nullptr) {
    stats->drawn += result == TriangleResult::kDrawn ? 1u : 0u;
    stats->culled += result == TriangleResult::kCulled ? 1u : 0u;
    stats->degenerate += result == TriangleResult::kDegenerate ? 1u : 0u;
    stats->outside_guard_band += result == TriangleResult::kOutsideGuardBand ? 1u : 0u;
    stats->outside_target += result == TriangleResult::kOutsideTarget ? 1u : 0u;
  }
  return result;
}

}  // namespace detail

/// Draw one triangle of snapped vertices into the target (the frame or one band of it).
/// Cost: setup (8 divides, ~60 multiplies), then per covered row 3 divides and the span
/// start, then per covered pixel one depth test and one format store.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
TriangleResult draw_triangle(const RenderTarget<Format, Depth>& target, const RasterState& state,
                             const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                             RasterStats* stats = nullptr) {
  TriangleSetup setup{};
  const TriangleResult result =
      detail::setup_for_target<S>(target, state, v0, v1, v2, &setup, stats);
  if (result != TriangleResult::kDrawn) {
    return result;
  }
  if (state.shade != ShadeModel::kFlat) {
    detail::GouraudShading<S> shading{setup};
    detail::scan_triangle<S>(target, state, setup, shading, stats);
  } else {
    detail::FlatShading shading{{detail::round_q16_clamped(int64_t{v0.r} << 8, 255),
                                 detail::round_q16_clamped(int64_t{v0.g} << 8, 255),
                                 detail::round_q16_clamped(int64_t{v0.b} << 8, 255)}};
    detail::scan_triangle<S>(target, state, setup, shading, stats);
  }
  return result;
}

/// Per-vertex values of N further varyings (raw integers, |value| < 2^31).
template <int N>
struct VertexVaryings {
  int32_t v[N];
};

/// Draw one triangle whose pixel colour comes from `shader`: it is called once per pixel
/// that passes the depth test, as shader(const int64_t (&values)[N], uint32_t rgb[3]), with
/// the N varyings interpolated affinely in screen space at the pixel centre (raw units,
/// rounded) and must write r, g, b in 0..255. The vertices' own colours are not used.
/// Cost per pixel: N 64-bit adds plus the shader.
template <int S = kDefaultSubpixelBits, int N, class Shader, class Format, class Depth>
TriangleResult draw_triangle_varying(const RenderTarget<Format, Depth>& target,
                                     const RasterState& state, const RasterVertex& v0,
                                     const RasterVertex& v1, const RasterVertex& v2,
                                     const VertexVaryings<N>& a0, const VertexVaryings<N>& a1,
                                     const VertexVaryings<N>& a2, const Shader& shader,
                                     RasterStats* stats = nullptr) {
  TriangleSetup setup{};
  const TriangleResult result =
      detail::setup_for_target<S>(target, state, v0, v1, v2, &setup, stats);
  if (result != TriangleResult::kDrawn) {
    return result;
  }
  AttributePlane planes[N];
  for (int i = 0; i < N; ++i) {
    // |value| < 2^31, so with 8 extra fraction bits < 2^39: inside the plane bound 2^40.
    planes[i] = make_attribute_plane<S>(setup, int64_t{a0.v[i]} * (1 << kVaryingFracBits),
                                        int64_t{a1.v[i]} * (1 << kVaryingFracBits),
                                        int64_t{a2.v[i]} * (1 << kVaryingFracBits));
  }
  detail::VaryingShading<S, N, Shader> shading{setup, planes, shader};
  detail::scan_triangle<S>(target, state, setup, shading, stats);
  return result;
}

/// Draw `count` triangles given as consecutive vertex triples.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
void draw_triangles(const RenderTarget<Format, Depth>& target, const RasterState& state,
                    const RasterVertex* vertices, uint32_t count, RasterStats* stats = nullptr) {
  for (uint32_t i = 0; i < count; ++i) {
    draw_triangle<S>(target, state, vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2],
                     stats);
  }
}

}  // namespace fxr

#endif  // FXR_SCAN_CONVERSION_HPP
