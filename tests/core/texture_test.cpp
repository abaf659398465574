// Textures (contract rule 13): texel decoding, wrap modes, filters and combine modes against
// the reference's formulas (tools/reference, texture.hpp), and textured triangles against the
// reference at every covered pixel: the nearest texel exact except within 2^-6 texel of a
// texel boundary, the colour within 1 LSB, bands equal to the whole frame.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <vector>

#include "fxr/core.hpp"
#include "fxr/reference/raster.hpp"
#include "fxr/reference/texture.hpp"
#include "fxr/textured_triangle.hpp"
#include "raster_test_support.hpp"

namespace {

using fxr::FilteredTexel;
using fxr::RasterVertex;
using fxr::Texel;
using fxr::TexelFormat;
using fxr::Texture;
using fxr::TextureCombine;
using fxr::TexturedVertex;
using fxr::TextureFilter;
using fxr::TextureSampler;
using fxr::TextureWrap;
using fxr_test::Rng;

constexpr TexelFormat kAllFormats[] = {
    TexelFormat::kRgb565,   TexelFormat::kArgb1555, TexelFormat::kArgb4444, TexelFormat::kRgb888,
    TexelFormat::kRgba8888, TexelFormat::kGray8,    TexelFormat::kIndex8,   TexelFormat::kIndex4};
constexpr TextureWrap kAllWraps[] = {TextureWrap::kRepeat, TextureWrap::kClampToEdge,
                                     TextureWrap::kMirroredRepeat};

/// A texture that owns its bytes.
struct OwnedTexture {
  std::vector<uint8_t> texels;
  std::vector<uint8_t> palette;
  Texture texture;
};

OwnedTexture random_texture(Rng& rng, TexelFormat format, uint16_t width, uint16_t height) {
  OwnedTexture t;
  const uint32_t row_bytes = (width * fxr::texel_bits(format) + 7) / 8 + 3;  // padded rows
  t.texels.resize(static_cast<size_t>(row_bytes) * height);
  for (uint8_t& b : t.texels) {
    b = static_cast<uint8_t>(rng.bits());
  }
  t.palette.resize(4 * fxr::palette_entries(format));
  for (uint8_t& b : t.palette) {
    b = static_cast<uint8_t>(rng.bits());
  }
  t.texture.texels = t.texels.data();
  t.texture.palette = t.palette.empty() ? nullptr : t.palette.data();
  t.texture.row_bytes = row_bytes;
  t.texture.width = width;
  t.texture.height = height;
  t.texture.format = format;
  return t;
}

/// RGB888 texels naming their own position (r = column, g = row), for reading back which
/// texel a replace-mode pixel took.
OwnedTexture identity_texture(uint16_t width, uint16_t height) {
  OwnedTexture t;
  t.texels.resize(static_cast<size_t>(width) * height * 3);
  for (uint32_t j = 0; j < height; ++j) {
    for (uint32_t i = 0; i < width; ++i) {
      uint8_t* p = &t.texels[(j * width + i) * 3];
      p[0] = static_cast<uint8_t>(i);
      p[1] = static_cast<uint8_t>(j);
      p[2] = 77;
    }
  }
  t.texture.texels = t.texels.data();
  t.texture.row_bytes = width * 3u;
  t.texture.width = width;
  t.texture.height = height;
  t.texture.format = TexelFormat::kRgb888;
  return t;
}

TEST(TextureWrap, MirroredRepeatPattern) {
  // Size 4 over texel indices -9..12.
  const std::vector<uint32_t> expected = {0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1,
                                          2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3};
  std::vector<uint32_t> got;
  for (int32_t i = -9; i <= 12; ++i) {
    got.push_back(fxr::wrap_texel_index(i, 4, TextureWrap::kMirroredRepeat));
  }
  EXPECT_EQ(got, expected);
}

TEST(TextureWrap, EveryModeEqualsTheReferenceFormula) {
  int checked = 0;
  for (int32_t size : {1, 2, 3, 4, 5, 7, 8, 16, 100, 256, 1000, 1024}) {
    for (TextureWrap mode : kAllWraps) {
      for (int32_t i = -32769; i <= 32768; i += (i > -3000 && i < 3000) ? 1 : 97) {
        const uint32_t core = fxr::wrap_texel_index(i, size, mode);
        const int64_t ref = fxr::reference::wrap_index(i, size, mode);
        ASSERT_EQ(int64_t{core}, ref)
            << "size " << size << " mode " << static_cast<int>(mode) << " index " << i;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 200000);
}

TEST(TexelFormats, EveryCodeDecodesAsTheRoundedQuotient) {
  // 16-bit formats: every one of the 65,536 codes; the others: every byte value.
  for (TexelFormat format : kAllFormats) {
    const uint32_t bits = fxr::texel_bits(format);
    const uint32_t codes = bits >= 16 ? 65536u : 256u;
    OwnedTexture t;
    const uint32_t bytes_per_code = bits >= 8 ? bits / 8 : 1;
    const uint32_t width = bits == 4 ? 2 * codes : codes;
    t.texels.resize(static_cast<size_t>(codes) * bytes_per_code);
    Rng rng(static_cast<uint64_t>(format) + 1);
    for (uint32_t c = 0; c < codes; ++c) {
      for (uint32_t b = 0; b < bytes_per_code; ++b) {
        // The code's low 16 bits, then random bytes (RGB888, RGBA8888).
        t.texels[c * bytes_per_code + b] =
            b < 2 ? static_cast<uint8_t>(c >> (8 * b)) : static_cast<uint8_t>(rng.bits());
      }
    }
    t.palette.resize(4 * fxr::palette_entries(format));
    for (uint8_t& b : t.palette) {
      b = static_cast<uint8_t>(rng.bits());
    }
    t.texture = Texture{t.texels.data(),
                        t.palette.empty() ? nullptr : t.palette.data(),
                        static_cast<uint32_t>(t.texels.size()),
                        1,
                        1,
                        format};
    // One row of `width` texels, decoded texel by texel (the side limit is for drawing).
    for (uint32_t i = 0; i < width; ++i) {
      const Texel core = fxr::fetch_texel(t.texture, i, 0);
      Texture ref_texture = t.texture;
      const uint32_t byte = bits == 4 ? i / 2 : i * (bits / 8);
      ref_texture.texels = t.texels.data() + byte;
      // A 4-bit texel at an odd index is the low nibble of its byte: decode a 2-wide row.
      ref_texture.width = bits == 4 ? 2 : 1;
      const fxr::reference::TextureImage ref = fxr::reference::decode_texture(ref_texture);
      const std::array<double, 4>& e = ref.at(bits == 4 ? i % 2 : 0, 0);
      ASSERT_EQ(core.r, e[0]) << "format " << static_cast<int>(format) << " texel " << i;
      ASSERT_EQ(core.g, e[1]) << "format " << static_cast<int>(format) << " texel " << i;
      ASSERT_EQ(core.b, e[2]) << "format " << static_cast<int>(format) << " texel " << i;
      ASSERT_EQ(core.a, e[3]) << "format " << static_cast<int>(format) << " texel " << i;
    }
  }
}

TEST(TextureFilter, BilinearHalfwayBetweenBlackAndWhiteIsExactlyHalf) {
  const uint8_t texels[6] = {0, 0, 0, 255, 255, 255};
  const Texture t{texels, nullptr, 6, 2, 1, TexelFormat::kRgb888};
  TextureSampler s;
  s.filter = TextureFilter::kBilinear;
  s.wrap_u = TextureWrap::kClampToEdge;
  // u = 1.0 texel: halfway between the centres 0.5 and 1.5; 127.5 is 32640 in Q8.8.
  EXPECT_EQ(fxr::sample_texture(t, s, 1 << 16, 1 << 15).r, 32640u);
  // At a centre the texel itself, exactly.
  EXPECT_EQ(fxr::sample_texture(t, s, 1 << 15, 1 << 15).r, 0u);
  EXPECT_EQ(fxr::sample_texture(t, s, 3 << 15, 1 << 15).r, 65280u);
  // Repeat wraps the left neighbour of texel 0 to texel 1: at u = 0 half of each.
  s.wrap_u = TextureWrap::kRepeat;
  EXPECT_EQ(fxr::sample_texture(t, s, 0, 1 << 15).r, 32640u);
}

TEST(TextureFilter, BilinearWithinAnEighthOfAnLsbOfTheExactWeights) {
  Rng rng(11);
  double worst = 0;
  for (TexelFormat format : {TexelFormat::kRgb888, TexelFormat::kRgba8888, TexelFormat::kIndex4}) {
    for (int n = 0; n < 20; ++n) {
      const auto w = static_cast<uint16_t>(rng.uniform(1, 40));
      const auto h = static_cast<uint16_t>(rng.uniform(1, 40));
      OwnedTexture t = random_texture(rng, format, w, h);
      const fxr::reference::TextureImage image = fxr::reference::decode_texture(t.texture);
      for (TextureWrap wrap : kAllWraps) {
        TextureSampler s;
        s.filter = TextureFilter::kBilinear;
        s.wrap_u = s.wrap_v = wrap;
        for (int k = 0; k < 300; ++k) {
          const auto u = static_cast<int32_t>(rng.uniform(-(int64_t{w} << 18), int64_t{w} << 18));
          const auto v = static_cast<int32_t>(rng.uniform(-(int64_t{h} << 18), int64_t{h} << 18));
          const FilteredTexel core = fxr::sample_texture(t.texture, s, u, v);
          const fxr::reference::TextureSample ref =
              fxr::reference::sample_texture(image, s, u / 65536.0, v / 65536.0);
          const uint32_t got[4] = {core.r, core.g, core.b, core.a};
          for (int c = 0; c < 4; ++c) {
            const double err = std::fabs(got[c] / 256.0 - ref.rgba[static_cast<size_t>(c)]);
            worst = std::max(worst, err);
            // 12-bit truncated weights: at most 2 * 255 / 4096 LSB, plus the Q8.8 rounding.
            ASSERT_LE(err, 2 * 255.0 / 4096 + 1.0 / 512)
                << "format " << static_cast<int>(format) << " u " << u << " v " << v << " channel "
                << c;
          }
        }
      }
    }
  }
  std::cout << "bilinear: worst channel error " << worst << " LSB\n";
}

TEST(TextureCombine, EveryModeIsTheRoundedExactValue) {
  // Every 8-bit texel t, colour c and alpha a (decal on a sampled grid of a), entering as
  // Q8.8 values t * 256 and c * 256: the exact quotient never lies on a tie.
  for (uint32_t t = 0; t < 256; ++t) {
    for (uint32_t c = 0; c < 256; ++c) {
      const uint32_t shaded[3] = {c << 8, c << 8, c << 8};
      uint32_t rgb[3];
      fxr::combine_texel(TextureCombine::kModulate, FilteredTexel{t << 8, 0, 0, 65280}, shaded,
                         rgb);
      ASSERT_EQ(rgb[0], static_cast<uint32_t>(std::lround(t * c / 255.0))) << t << " " << c;
      fxr::combine_texel(TextureCombine::kReplace, FilteredTexel{t << 8, 0, 0, 0}, shaded, rgb);
      ASSERT_EQ(rgb[0], t);
      for (uint32_t a = 0; a < 256; a += 5) {
        fxr::combine_texel(TextureCombine::kDecal, FilteredTexel{t << 8, 0, 0, a << 8}, shaded,
                           rgb);
        ASSERT_EQ(rgb[0], static_cast<uint32_t>(std::lround((t * a + c * (255.0 - a)) / 255.0)))
            << t << " " << c << " " << a;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Textured triangles against the reference.

struct TexturedTri {
  RasterVertex v[3];
  TexturedVertex tex[3];
};

/// A random triangle in a w x h frame with texel coordinates within +-3 texture sides and
/// clip w in [1, 8] (q from perspective_q30).
template <int S>
TexturedTri random_textured(Rng& rng, int32_t w, int32_t h, const Texture& texture) {
  TexturedTri t{};
  int64_t clip_w[3];
  for (int k = 0; k < 3; ++k) {
    t.v[k] = fxr_test::vtx(
        static_cast<int32_t>(rng.uniform(-(4 << S), (w + 4) << S)),
        static_cast<int32_t>(rng.uniform(-(4 << S), (h + 4) << S)),
        static_cast<int32_t>(rng.uniform(0, 1 << 30)), static_cast<uint16_t>(rng.uniform(0, 65280)),
        static_cast<uint16_t>(rng.uniform(0, 65280)), static_cast<uint16_t>(rng.uniform(0, 65280)));
    t.tex[k].u = static_cast<int32_t>(
        rng.uniform(-(int64_t{texture.width} * 3 << 16), int64_t{texture.width} * 3 << 16));
    t.tex[k].v = static_cast<int32_t>(
        rng.uniform(-(int64_t{texture.height} * 3 << 16), int64_t{texture.height} * 3 << 16));
    clip_w[k] = rng.uniform(1 << 16, 8 << 16);
  }
  int32_t q[3];
  fxr::perspective_q30(clip_w, q);
  for (int k = 0; k < 3; ++k) {
    t.tex[k].q = q[k];
  }
  return t;
}

struct TriangleReport {
  uint64_t pixels = 0;
  uint64_t texel_mismatches = 0;  ///< nearest + replace on the identity texture only
  double worst_mismatch_distance = 0;
  int worst_colour_error = 0;
  std::string first_failure;
};

/// Draw `t` with the core (RGB888, no depth) and check every covered pixel against the
/// reference; `identity`: the texture is identity_texture and the draw nearest + replace, so
/// each pixel names the texel the core chose.
template <int S>
void check_triangle(const TexturedTri& t, const Texture& texture,
                    const fxr::reference::TextureImage& image, const TextureSampler& sampler,
                    bool perspective, bool identity, int32_t w, int32_t h, TriangleReport* report) {
  fxr_test::Surface<fxr::FormatRgb888, fxr::DepthNone> surface(w, h);
  fxr::RasterState state;
  state.depth_func = fxr::DepthFunc::kAlways;
  fxr::draw_triangle_textured<S>(surface.target(), state, t.v[0], t.v[1], t.v[2], t.tex, texture,
                                 sampler, perspective);
  std::vector<fxr::reference::Fragment> fragments;
  fxr::reference::rasterize_triangle(fxr_test::snapped(t.v[0], t.v[1], t.v[2]), S, w, h,
                                     fxr::CullMode::kNone, fxr::ShadeModel::kGouraud, &fragments);
  std::array<fxr::reference::TexturedCorner, 3> corners;
  for (int k = 0; k < 3; ++k) {
    corners[k].colour = {t.v[k].r / 256.0, t.v[k].g / 256.0, t.v[k].b / 256.0};
    corners[k].u = t.tex[k].u / 65536.0;
    corners[k].v = t.tex[k].v / 65536.0;
    corners[k].q = t.tex[k].q / 1073741824.0;
  }
  for (const fxr::reference::Fragment& f : fragments) {
    ++report->pixels;
    const fxr::reference::TexturedFragment r =
        fxr::reference::shade_textured_fragment(f.weight, corners, perspective, image, sampler);
    const fxr::reference::TextureSample& s = r.sample;
    const double u = r.u;
    const double v = r.v;
    const std::array<double, 3>& ideal = r.colour;
    const fxr::Rgb8 got = surface.load(f.x, f.y);
    const uint32_t g[3] = {got.r, got.g, got.b};
    if (identity) {
      if (int64_t{g[0]} != s.texel_u || int64_t{g[1]} != s.texel_v) {
        ++report->texel_mismatches;
        const double d = std::min(fxr::reference::distance_to_texel_boundary(u),
                                  fxr::reference::distance_to_texel_boundary(v));
        report->worst_mismatch_distance = std::max(report->worst_mismatch_distance, d);
      }
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      const double e =
          std::min(255.0, std::max(0.0, std::floor(ideal[static_cast<size_t>(c)] + 0.5)));
      const int err = static_cast<int>(std::fabs(g[c] - e));
      if (err > report->worst_colour_error) {
        report->worst_colour_error = err;
        std::ostringstream o;
        o << "pixel (" << f.x << ", " << f.y << ") channel " << c << ": core " << g[c]
          << ", reference " << ideal[static_cast<size_t>(c)] << " (u " << u << ", v " << v << ")";
        report->first_failure = o.str();
      }
    }
  }
}

template <class T>
class TexturedTriangles : public ::testing::Test {};
TYPED_TEST_SUITE(TexturedTriangles, fxr_test::BothSubpixelBits);

TYPED_TEST(TexturedTriangles, NearestTexelIsExactAwayFromTexelBoundaries) {
  constexpr int S = TypeParam::value;
  Rng rng(2024 + S);
  for (const auto& size : {std::array<uint16_t, 2>{16, 16}, std::array<uint16_t, 2>{13, 7}}) {
    OwnedTexture t = identity_texture(size[0], size[1]);
    const fxr::reference::TextureImage image = fxr::reference::decode_texture(t.texture);
    for (bool perspective : {false, true}) {
      for (TextureWrap wrap : kAllWraps) {
        TextureSampler s;
        s.combine = TextureCombine::kReplace;
        s.wrap_u = s.wrap_v = wrap;
        TriangleReport report;
        for (int n = 0; n < 60; ++n) {
          check_triangle<S>(random_textured<S>(rng, 48, 40, t.texture), t.texture, image, s,
                            perspective, true, 48, 40, &report);
        }
        EXPECT_GT(report.pixels, 5000u);
        // Mismatches only within 2^-6 texel of a boundary.
        EXPECT_LT(report.worst_mismatch_distance, 1.0 / 64)
            << report.texel_mismatches << " of " << report.pixels << " pixels took another texel";
        std::cout << "S=" << S << (perspective ? " perspective" : " affine") << " wrap "
                  << static_cast<int>(wrap) << " " << size[0] << "x" << size[1] << ": "
                  << report.pixels << " pixels, " << report.texel_mismatches
                  << " texel flips, farthest from a boundary " << report.worst_mismatch_distance
                  << " texel\n";
      }
    }
  }
}

TYPED_TEST(TexturedTriangles, ColourWithinOneLsbOfTheReference) {
  constexpr int S = TypeParam::value;
  Rng rng(77 + S);
  for (TexelFormat format : kAllFormats) {
    OwnedTexture t = random_texture(rng, format, static_cast<uint16_t>(rng.uniform(1, 24)),
                                    static_cast<uint16_t>(rng.uniform(1, 24)));
    const fxr::reference::TextureImage image = fxr::reference::decode_texture(t.texture);
    for (TextureFilter filter : {TextureFilter::kNearest, TextureFilter::kBilinear}) {
      for (TextureCombine combine :
           {TextureCombine::kModulate, TextureCombine::kReplace, TextureCombine::kDecal}) {
        for (bool perspective : {false, true}) {
          TextureSampler s;
          s.filter = filter;
          s.combine = combine;
          s.wrap_u = kAllWraps[rng.uniform(0, 2)];
          s.wrap_v = kAllWraps[rng.uniform(0, 2)];
          TriangleReport report;
          for (int n = 0; n < 6; ++n) {
            check_triangle<S>(random_textured<S>(rng, 40, 32, t.texture), t.texture, image, s,
                              perspective, false, 40, 32, &report);
          }
          // Nearest can take the neighbouring texel within 2^-6 texel of a boundary, which
          // may differ by anything: only bilinear (continuous there) is held to 1 LSB.
          if (filter == TextureFilter::kBilinear) {
            EXPECT_LE(report.worst_colour_error, 1)
                << "format " << static_cast<int>(format) << " combine " << static_cast<int>(combine)
                << (perspective ? " perspective" : " affine") << ": " << report.first_failure;
          }
          EXPECT_GT(report.pixels, 100u);
        }
      }
    }
  }
}

TEST(TexturedBands, EveryBandHeightGivesTheWholeFramesBytes) {
  Rng rng(5);
  OwnedTexture t = random_texture(rng, TexelFormat::kRgb565, 32, 16);
  std::vector<TexturedTri> tris;
  for (int n = 0; n < 40; ++n) {
    tris.push_back(random_textured<8>(rng, 64, 48, t.texture));
  }
  TextureSampler s;
  s.filter = TextureFilter::kBilinear;
  s.wrap_v = TextureWrap::kMirroredRepeat;
  const auto render = [&](int32_t band_rows) {
    std::vector<uint8_t> bytes;
    for (int32_t y0 = 0; y0 < 48; y0 += band_rows) {
      const int32_t rows = std::min(band_rows, 48 - y0);
      fxr_test::Surface<fxr::FormatRgb565<>, fxr::DepthD16> band(64, 48, y0, rows);
      fxr::RasterState state;
      for (size_t i = 0; i < tris.size(); ++i) {
        fxr::draw_triangle_textured(band.target(), state, tris[i].v[0], tris[i].v[1], tris[i].v[2],
                                    tris[i].tex, t.texture, s, i % 2 == 0);
      }
      bytes.insert(bytes.end(), band.plane(0).begin(), band.plane(0).end());
    }
    return bytes;
  };
  const std::vector<uint8_t> whole = render(48);
  for (int32_t rows : {1, 3, 7, 16}) {
    EXPECT_EQ(render(rows), whole) << rows << "-row bands";
  }
}

/// An affine textured draw's varyings per vertex: colour (v0's when flat), U, V.
void affine_varyings(const fxr::RasterState& state, const TexturedTri& t,
                     fxr::VertexVaryings<5> (&vv)[3]) {
  for (int k = 0; k < 3; ++k) {
    const RasterVertex& c = state.shade == fxr::ShadeModel::kFlat ? t.v[0] : t.v[k];
    vv[k] = {{c.r, c.g, c.b, t.tex[k].u, t.tex[k].v}};
  }
}

/// draw_triangle_textured's general loop for an affine draw (what it takes when the fast
/// path of fxr/scan/textured_spans.hpp does not apply): the varyings through VaryingShading.
template <int S, class Format, class Depth>
void draw_general_affine(const fxr::RenderTarget<Format, Depth>& target,
                         const fxr::RasterState& state, const TexturedTri& t,
                         const Texture& texture, const TextureSampler& sampler,
                         fxr::RasterStats* stats) {
  fxr::VertexVaryings<5> vv[3];
  affine_varyings(state, t, vv);
  fxr::draw_triangle_varying<S>(target, state, t.v[0], t.v[1], t.v[2], vv[0], vv[1], vv[2],
                                fxr::scan::TextureShader<false>{texture, sampler}, stats);
}

/// Whether the fast path takes the affine draw of `t` (the test of draw_triangle_textured).
template <int S, class Format, class Depth>
bool fast_path_applies(const fxr::RenderTarget<Format, Depth>& target,
                       const fxr::RasterState& state, const TexturedTri& t, const Texture& texture,
                       const TextureSampler& sampler) {
  fxr::TriangleSetup setup{};
  if (fxr::scan::setup_for_target<S>(target, state, t.v[0], t.v[1], t.v[2], &setup, nullptr) !=
      fxr::TriangleResult::kDrawn) {
    return false;
  }
  fxr::VertexVaryings<5> vv[3];
  affine_varyings(state, t, vv);
  fxr::AttributePlane planes[5];
  fxr::make_varying_planes<S>(setup, vv[0], vv[1], vv[2], planes);
  const int32_t uv[6] = {t.tex[0].u, t.tex[0].v, t.tex[1].u, t.tex[1].v, t.tex[2].u, t.tex[2].v};
  return fxr::scan::textured_spans_apply<Depth>(state, setup, planes, texture, sampler, uv);
}

/// Draws `tris` once through draw_triangle_textured (affine) and once through the general loop
/// into frames of Format and Depth; expects the same colour bytes, depth and pixel counts.
template <int S, class Format, class Depth>
void expect_fast_equals_general(const std::vector<TexturedTri>& tris, const Texture& texture,
                                const TextureSampler& sampler, const fxr::RasterState& state,
                                const std::string& what, uint64_t* fast_triangles) {
  constexpr int32_t kW = 56;
  constexpr int32_t kH = 40;
  fxr_test::Surface<Format, Depth> fast(kW, kH);
  fxr_test::Surface<Format, Depth> general(kW, kH);
  fxr::RasterStats fast_stats;
  fxr::RasterStats general_stats;
  for (const TexturedTri& t : tris) {
    *fast_triangles += fast_path_applies<S>(fast.target(), state, t, texture, sampler) ? 1 : 0;
    fxr::draw_triangle_textured<S>(fast.target(), state, t.v[0], t.v[1], t.v[2], t.tex, texture,
                                   sampler, false, &fast_stats);
    draw_general_affine<S>(general.target(), state, t, texture, sampler, &general_stats);
  }
  for (int p = 0; p < Format::kPlanes; ++p) {
    const std::vector<uint8_t>& a = fast.plane(p);
    const std::vector<uint8_t>& b = general.plane(p);
    size_t differ = 0;
    size_t first = a.size();
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i] != b[i]) {
        first = differ++ == 0 ? i : first;
      }
    }
    EXPECT_EQ(differ, 0u) << what << ": plane " << p << ", first at byte " << first << " (fast "
                          << (first < a.size() ? int{a[first]} : -1) << ", general "
                          << (first < b.size() ? int{b[first]} : -1) << ")";
  }
  EXPECT_EQ(fast.depth(), general.depth()) << what;
  EXPECT_EQ(fast_stats.fragments, general_stats.fragments) << what;
  EXPECT_EQ(fast_stats.written, general_stats.written) << what;
}

TYPED_TEST(TexturedTriangles, FastPathGivesTheGeneralLoopsBytes) {
  constexpr int S = TypeParam::value;
  Rng rng(4242 + S);
  uint64_t fast_triangles = 0;
  uint64_t triangles = 0;
  const std::array<uint16_t, 2> sizes[] = {{1, 1}, {2, 8}, {16, 16}, {256, 32}, {64, 256}};
  for (TexelFormat format : kAllFormats) {
    for (const auto& size : sizes) {
      OwnedTexture t = random_texture(rng, format, size[0], size[1]);
      for (TextureCombine combine :
           {TextureCombine::kModulate, TextureCombine::kReplace, TextureCombine::kDecal}) {
        std::vector<TexturedTri> tris;
        for (int n = 0; n < 12; ++n) {
          TexturedTri tri = random_textured<S>(rng, 56, 40, t.texture);
          for (RasterVertex& v : tri.v) {  // colours up to the channel's 65535, past 255.0
            v.r = static_cast<uint16_t>(rng.uniform(0, 65535));
          }
          tris.push_back(tri);
        }
        triangles += 3 * tris.size();
        TextureSampler s;
        s.combine = combine;
        std::ostringstream what;
        what << "format " << static_cast<int>(format) << " " << size[0] << "x" << size[1]
             << " combine " << static_cast<int>(combine);
        fxr::RasterState state;
        expect_fast_equals_general<S, fxr::FormatRgb565<>, fxr::DepthD16>(
            tris, t.texture, s, state, what.str() + " RGB565 D16", &fast_triangles);
        state.shade = fxr::ShadeModel::kFlat;
        expect_fast_equals_general<S, fxr::FormatRgb888, fxr::DepthNone>(
            tris, t.texture, s, state, what.str() + " RGB888 flat", &fast_triangles);
        state.shade = fxr::ShadeModel::kGouraud;
        expect_fast_equals_general<S, fxr::FormatRgb888, fxr::DepthD24>(
            tris, t.texture, s, state, what.str() + " RGB888 D24", &fast_triangles);
      }
    }
  }
  // Most of the random triangles take the fast path (the others are clipped by their depth or
  // are slivers): the comparison is of the two paths, not of one with itself.
  EXPECT_GT(fast_triangles, triangles / 2) << fast_triangles << " of " << triangles;
}

TEST(TexturedTriangle, AFormatOutsideTheEnumIsAnInvalidTexture) {
  Rng rng(9);
  OwnedTexture t = random_texture(rng, TexelFormat::kRgb565, 4, 4);
  EXPECT_TRUE(t.texture.valid());
  t.texture.format = static_cast<TexelFormat>(99);
  EXPECT_FALSE(t.texture.valid());
}

TEST(TexturedTriangle, InvalidTextureDrawsNothing) {
  fxr_test::Surface<fxr::FormatRgb888, fxr::DepthNone> surface(8, 8);
  const TexturedVertex tex[3] = {};
  const Texture none{};
  fxr::RasterStats stats;
  const auto result = fxr::draw_triangle_textured(
      surface.target(), fxr::RasterState{}, fxr_test::vtx(0, 0), fxr_test::vtx(8 << 8, 0),
      fxr_test::vtx(0, 8 << 8), tex, none, TextureSampler{}, false, &stats);
  EXPECT_EQ(result, fxr::TriangleResult::kOutsideTarget);
  EXPECT_EQ(stats.outside_target, 1u);
  for (uint8_t b : surface.plane(0)) {
    ASSERT_EQ(b, 0);
  }
}

TEST(Mipmaps, LevelSwitchesExactlyWhereLambdaCrossesAHalf) {
  // A right triangle of legs L px (S = 8) with texel legs T: R = (T / L)^2 texels a pixel^2,
  // lambda = log2(T / L). Level k starts at lambda = k - 1/2, i.e. T / L = 2^(k - 1/2):
  // R = 2^(2k - 1) exactly when T^2 = 2^(2k - 1) L^2; with L = 16 px and T^2 = 2^(2k-1) 256
  // the boundary falls on integer areas for odd 2k - 1 only through A_tex, so test around it.
  constexpr int S = 8;
  const int64_t legs_px = 16;
  const RasterVertex v0 = fxr_test::vtx(0, 0);
  const RasterVertex v1 = fxr_test::vtx(static_cast<int32_t>(legs_px << S), 0);
  const RasterVertex v2 = fxr_test::vtx(0, static_cast<int32_t>(legs_px << S));
  for (uint32_t k = 1; k <= 6; ++k) {
    // A_tex (2^-16 texel^2) = A_scr 2^(2k - 1 + 16 - 2S): the texel legs t (Q16.8, 2^-8 texel)
    // with t^2 = (legs_px 2^S)^2 2^(2k - 1 + 16 - 2S), i.e. t = legs_px 2^8 2^(k - 1/2).
    const double t_exact = legs_px * 256.0 * std::pow(2.0, k - 0.5);
    for (int delta : {-1, 0, 1, 2}) {
      const auto t = static_cast<int64_t>(std::floor(t_exact)) + delta;
      const TexturedVertex tex[3] = {{0, 0, 1 << 30},
                                     {static_cast<int32_t>(t << 8), 0, 1 << 30},
                                     {0, static_cast<int32_t>(t << 8), 1 << 30}};
      const uint32_t level = fxr::mip_level<S>(v0, v1, v2, tex, 11);
      const int64_t a_tex = t * t;
      const int64_t a_scr = (legs_px << S) * (legs_px << S);
      const bool at_or_past = a_tex >= (a_scr << (2 * k - 1 + 16 - 2 * S));
      EXPECT_EQ(level, at_or_past ? k : k - 1) << "k " << k << " t " << t;
      // The reference agrees away from the boundary.
      const double xy[3][2] = {{0, 0}, {double(legs_px), 0}, {0, double(legs_px)}};
      const double uv[3][2] = {{0, 0}, {t / 256.0, 0}, {0, t / 256.0}};
      double lambda = 0;
      const int ref = fxr::reference::mip_level(xy, uv, 11, &lambda);
      if (std::fabs(lambda - (k - 0.5)) > 1e-6) {
        EXPECT_EQ(static_cast<int>(level), ref) << "k " << k << " t " << t << " lambda " << lambda;
      }
    }
  }
  // Clamped to the last level, and a magnified triangle takes level 0.
  const TexturedVertex huge[3] = {{0, 0, 1 << 30}, {1 << 30, 0, 1 << 30}, {0, 1 << 30, 1 << 30}};
  EXPECT_EQ(fxr::mip_level<S>(v0, v1, v2, huge, 4), 3u);
  const TexturedVertex tiny[3] = {{0, 0, 1 << 30}, {1 << 16, 0, 1 << 30}, {0, 1 << 16, 1 << 30}};
  EXPECT_EQ(fxr::mip_level<S>(v0, v1, v2, tiny, 4), 0u);
}

TEST(Mipmaps, ChainValidity) {
  OwnedTexture base = identity_texture(8, 2);
  OwnedTexture l1 = identity_texture(4, 1);
  OwnedTexture l2 = identity_texture(2, 1);
  OwnedTexture l3 = identity_texture(1, 1);
  const Texture levels[5] = {base.texture, l1.texture, l2.texture, l3.texture, l3.texture};
  EXPECT_TRUE((fxr::MipmappedTexture{levels, 4}.valid()));
  EXPECT_TRUE((fxr::MipmappedTexture{levels, 1}.valid()));
  EXPECT_FALSE((fxr::MipmappedTexture{levels, 5}.valid())) << "a level past 1 x 1";
  const Texture wrong[2] = {base.texture, l2.texture};
  EXPECT_FALSE((fxr::MipmappedTexture{wrong, 2}.valid())) << "level 1 of 8 x 2 is 4 x 1";
  OwnedTexture npot = identity_texture(6, 2);
  EXPECT_FALSE((fxr::MipmappedTexture{&npot.texture, 1}.valid()));
}

}  // namespace
