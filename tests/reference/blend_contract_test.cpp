// Blending (docs/contract.md rule 14), core against the double-precision reference
// (tools/reference blend.hpp) on identical inputs: the rounded blend of every mode over all
// 256^3 (alpha, source, destination), and whole frames of blended triangles — random
// positions at S = 4 and 8, every mode, alpha tests, depth tests against opaque triangles —
// whose colour and alpha are exact (one value a triangle, or flat shading), so the frames must
// be equal byte for byte: coverage (rule 3), the depth test without depth writes, the alpha
// test and the blend.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "fxr/blended_triangle.hpp"
#include "fxr/compare/stage_compare.hpp"
#include "fxr/reference/blend.hpp"
#include "fxr/render_target.hpp"

namespace {

using fxr::BlendMode;
using fxr::BlendState;

TEST(BlendContract, CoreBlendEqualsTheReferenceOverAll256Cubed) {
  for (const BlendMode mode :
       {BlendMode::kOpaque, BlendMode::kAlpha, BlendMode::kAdd, BlendMode::kMultiply}) {
    uint64_t mismatches = 0;
    std::string first;
    for (uint32_t a = 0; a < 256; ++a) {
      for (uint32_t s = 0; s < 256; ++s) {
        for (uint32_t d = 0; d < 256; ++d) {
          const uint32_t core = fxr::blend_channel(mode, a, s, d);
          const uint32_t ref = fxr::reference::blend_rounded(mode, a, s, d);
          if (core != ref && mismatches++ == 0) {
            first = "a=" + std::to_string(a) + " s=" + std::to_string(s) +
                    " d=" + std::to_string(d) + ": core " + std::to_string(core) +
                    ", reference " + std::to_string(ref);
          }
        }
      }
    }
    EXPECT_EQ(mismatches, 0u) << "mode " << static_cast<int>(mode) << ", first " << first;
  }
}

constexpr int32_t kW = 61;
constexpr int32_t kH = 43;

struct Case {
  std::vector<fxr::RasterVertex> vertices;  // triples
  std::vector<std::array<uint8_t, 3>> alpha;
  std::vector<BlendState> blend;
  std::vector<bool> flat;
};

/// Window depth whose D16 value is the integer d in both renderers: z = round(d 2^30 / 65535)
/// lies within 2^-14 LSB of d.
fxr::WindowDepth depth_of(uint32_t d) {
  return fxr::WindowDepth::from_raw(
      static_cast<int32_t>((uint64_t{d} * (uint64_t{1} << 30) + 32767u) / 65535u));
}

/// A triangle list: each triangle of one depth; colour and alpha one value a triangle, or
/// per vertex with flat shading (the first vertex's taken); modes and alpha tests mixed.
template <int S>
Case random_case(std::mt19937_64& rng) {
  Case c;
  const auto uniform = [&rng](int64_t lo, int64_t hi) {
    return lo + static_cast<int64_t>(rng() % static_cast<uint64_t>(hi - lo + 1));
  };
  const int count = static_cast<int>(uniform(4, 24));
  for (int t = 0; t < count; ++t) {
    const bool flat = uniform(0, 2) == 0;
    const fxr::WindowDepth z = depth_of(static_cast<uint32_t>(uniform(1000, 64000)));
    std::array<uint8_t, 3> alpha{};
    fxr::RasterVertex first{};
    for (int k = 0; k < 3; ++k) {
      fxr::RasterVertex v{};
      v.x = static_cast<int32_t>(uniform(-(8 << S), (kW + 8) << S));
      v.y = static_cast<int32_t>(uniform(-(8 << S), (kH + 8) << S));
      v.z = z;
      v.r = static_cast<uint16_t>(uniform(0, 255) << 8);
      v.g = static_cast<uint16_t>(uniform(0, 255) << 8);
      v.b = static_cast<uint16_t>(uniform(0, 255) << 8);
      alpha[static_cast<size_t>(k)] = static_cast<uint8_t>(uniform(0, 255));
      if (k == 0) {
        first = v;
      } else if (!flat) {  // one colour and alpha for the triangle
        v.r = first.r;
        v.g = first.g;
        v.b = first.b;
        alpha[static_cast<size_t>(k)] = alpha[0];
      }
      c.vertices.push_back(v);
    }
    c.alpha.push_back(alpha);
    c.blend.push_back(BlendState{static_cast<BlendMode>(uniform(0, 3)),
                                 static_cast<uint8_t>(uniform(0, 3) == 0 ? uniform(0, 255) : 0)});
    c.flat.push_back(flat);
  }
  return c;
}

/// The core's frame: RGB888 and D16, cleared to `clear` and the far depth.
template <int S>
std::pair<std::vector<uint8_t>, std::vector<uint16_t>> core_frame(const Case& c,
                                                                  const fxr::Rgb8& clear) {
  std::vector<uint8_t> rgb(3 * kW * kH);
  std::vector<uint16_t> depth(kW * kH);
  fxr::RenderTarget<fxr::FormatRgb888, fxr::DepthD16> t;
  t.frame_width = kW;
  t.frame_height = kH;
  t.band_rows = kH;
  t.plane[0] = rgb.data();
  t.plane_stride[0] = 3 * kW;
  t.depth = depth.data();
  fxr::clear_target(t, clear);
  for (size_t i = 0; i < c.blend.size(); ++i) {
    fxr::RasterState state;
    state.shade = c.flat[i] ? fxr::ShadeModel::kFlat : fxr::ShadeModel::kGouraud;
    const uint8_t alpha[3] = {c.alpha[i][0], c.alpha[i][1], c.alpha[i][2]};
    fxr::draw_triangle_blended<S>(t, state, c.vertices[3 * i], c.vertices[3 * i + 1],
                                  c.vertices[3 * i + 2], alpha, c.blend[i]);
  }
  return {rgb, depth};
}

/// The reference's frame of the same case, triangle by triangle (each its own shade model).
fxr::reference::RasterFrame reference_frame(const Case& c, int S, const fxr::Rgb8& clear) {
  fxr::reference::RasterOptions options;
  options.subpixel_bits = S;
  options.clear_colour = {clear.r, clear.g, clear.b};
  fxr::reference::RasterFrame frame =
      fxr::reference::render_snapped_blended({}, {}, kW, kH, options, {});
  for (size_t i = 0; i < c.blend.size(); ++i) {
    options.shade = c.flat[i] ? fxr::ShadeModel::kFlat : fxr::ShadeModel::kGouraud;
    const std::vector<fxr::reference::SnappedTriangle> tri = {
        {fxr::compare::to_reference(c.vertices[3 * i]),
         fxr::compare::to_reference(c.vertices[3 * i + 1]),
         fxr::compare::to_reference(c.vertices[3 * i + 2])}};
    const std::vector<fxr::reference::TriangleAlpha> alpha = {
        {static_cast<double>(c.alpha[i][0]), static_cast<double>(c.alpha[i][1]),
         static_cast<double>(c.alpha[i][2])}};
    fxr::reference::draw_snapped_blended(tri, alpha, options, {c.blend[i]}, &frame);
  }
  return frame;
}

template <int S>
void check_corpus(uint64_t seed, int cases) {
  std::mt19937_64 rng(seed);
  uint64_t blended_pixels = 0;
  for (int n = 0; n < cases; ++n) {
    const Case c = random_case<S>(rng);
    const fxr::Rgb8 clear{static_cast<uint8_t>(rng() % 256), static_cast<uint8_t>(rng() % 256),
                          static_cast<uint8_t>(rng() % 256)};
    const auto core = core_frame<S>(c, clear);
    const fxr::reference::RasterFrame ref = reference_frame(c, S, clear);
    blended_pixels += ref.counts.written;
    ASSERT_EQ(core.first.size(), ref.image.rgb.size());
    for (size_t i = 0; i < core.first.size(); ++i) {
      ASSERT_EQ(int{core.first[i]}, int{ref.image.rgb[i]})
          << "S=" << S << " case " << n << ": pixel (" << (i / 3) % kW << ", " << (i / 3) / kW
          << ") channel " << i % 3 << " of " << c.blend.size() << " triangles";
    }
    ASSERT_EQ(core.second, ref.depth) << "S=" << S << " case " << n << ": depth";
  }
  // The corpus blends: many stored pixels (a check that it is not empty).
  EXPECT_GT(blended_pixels, uint64_t(cases) * 500) << "S=" << S;
}

TEST(BlendContract, FramesOfExactTrianglesEqualTheReferenceAtS8) { check_corpus<8>(1408, 300); }
TEST(BlendContract, FramesOfExactTrianglesEqualTheReferenceAtS4) { check_corpus<4>(1404, 300); }

}  // namespace
