#include "render/reference_frames.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "fxr/compare/stage_compare.hpp"
#include "fxr/reference/blend.hpp"
#include "fxr/reference/pipeline.hpp"
#include "fxr/reference/raster.hpp"
#include "fxr/reference/raytrace.hpp"
#include "fxr/reference/texture.hpp"

namespace fxr::tools {
namespace {

using reference::OutputFormat;

struct FormatPair {
  FormatId id;
  OutputFormat format;
};

constexpr FormatPair kReferenceFormats[] = {
    {FormatId::kRgb565, OutputFormat::kRgb565},
    {FormatId::kRgb565Be, OutputFormat::kRgb565BigEndian},
    {FormatId::kRgb666, OutputFormat::kRgb666},
    {FormatId::kRgb888, OutputFormat::kRgb888},
    {FormatId::kXrgb8888, OutputFormat::kXrgb8888},
    {FormatId::kGray8, OutputFormat::kGray8},
    {FormatId::kGray4, OutputFormat::kGray4},
    {FormatId::kYcgco444, OutputFormat::kYcgco444},
};

host_sim::Image to_image(const reference::RgbImage& rgb) {
  host_sim::Image img = host_sim::Image::make(rgb.width, rgb.height, 3, 8);
  img.data = rgb.rgb;
  return img;
}

host_sim::Image depth_image(const std::vector<uint16_t>& depth, int32_t width, int32_t height) {
  host_sim::Image img = host_sim::Image::make(width, height, 1, 16);
  for (int32_t y = 0; y < height; ++y) {
    for (int32_t x = 0; x < width; ++x) {
      img.set_sample(x, y, 0, depth[static_cast<size_t>(y) * static_cast<size_t>(width) + x]);
    }
  }
  return img;
}

/// The counts in the tools' 64-bit shape. The reference draws one target, the whole frame,
/// so no triangle is "outside the target" of a band.
FrameCounts to_stats(const reference::RasterCounts& c) {
  FrameCounts s{};
  s.drawn = c.drawn;
  s.culled = c.culled;
  s.degenerate = c.degenerate;
  s.outside_guard_band = c.outside_guard_band;
  s.fragments = c.fragments;
  s.written = c.written;
  return s;
}

/// Encode the reference frame in the output format and decode it back for viewing, as the
/// core's commands do with their own encoders.
void finish_frame(const reference::RasterFrame& frame, OutputFormat format, bool dither,
                  RenderedFrame* out) {
  const int32_t w = frame.image.width;
  const int32_t h = frame.image.height;
  out->raw = reference::encode(frame.image, format, dither);
  out->rgb = to_image(reference::decode(out->raw, w, h, format));
  out->depth = depth_image(frame.depth, w, h);
  out->stats = to_stats(frame.counts);
}

}  // namespace

bool reference_format(FormatId id, OutputFormat* out) {
  for (const FormatPair& p : kReferenceFormats) {
    if (p.id == id) {
      *out = p.format;
      return true;
    }
  }
  return false;
}

Result check_reference_format(FormatId id) {
  OutputFormat f{};
  if (reference_format(id, &f)) {
    return Result();
  }
  std::string names;
  for (const FormatPair& p : kReferenceFormats) {
    names += std::string(names.empty() ? "" : ", ") + format_info(p.id).name;
  }
  return Result::error("--reference: the reference has no " + std::string(format_info(id).name) +
                       " encoder; use one of " + names);
}

Result render_reference_scene_frame(const scene::Scene& scene, uint32_t frame, FormatId format,
                                    bool dither, RenderedFrame* out, int subpixel_bits) {
  OutputFormat f{};
  if (!reference_format(format, &f)) {
    return check_reference_format(format);
  }
  const reference::SceneFrame rendered = reference::render_scene(scene, frame, subpixel_bits);
  finish_frame(rendered.raster, f, dither, out);
  return Result();
}

void RaytraceTotals::add(const reference::RaytraceFrame& f) {
  triangles = f.triangles;
  build_ms += f.build_ms;
  trace_ms += f.trace_ms;
  primary_rays += f.primary_rays;
  shadow_rays += f.shadow_rays;
  reflection_rays += f.reflection_rays;
  refraction_rays += f.refraction_rays;
  threads = f.threads;
}

Result render_raytraced_scene_frame(const scene::Scene& scene, uint32_t frame, FormatId format,
                                    bool dither, RenderedFrame* out,
                                    const reference::RaytraceOptions& options,
                                    RaytraceTotals* totals) {
  OutputFormat f{};
  if (!reference_format(format, &f)) {
    return check_reference_format(format);
  }
  const reference::RaytraceFrame traced = reference::raytrace_scene(scene, frame, options);
  if (totals != nullptr) {
    totals->add(traced);
  }
  finish_frame(traced.raster, f, dither, out);
  return Result();
}

Result render_reference_triangles(const std::vector<RasterVertex>& vertices, int32_t width,
                                  int32_t height, int subpixel_bits, FormatId format, bool dither,
                                  RenderedFrame* out, const TexturedDraw* textured,
                                  const BlendedDraw* blended, Rgb8 background) {
  OutputFormat f{};
  if (!reference_format(format, &f)) {
    return check_reference_format(format);
  }
  if (blended != nullptr && format != FormatId::kRgb888 && format != FormatId::kXrgb8888) {
    return Result::error(
        "--reference blends in RGB888: use --format rgb888 or xrgb8888 (the core blends with "
        "the colour each format decodes)");
  }
  if (width < 1 || height < 1 || width > reference::kMaxFrameSide ||
      height > reference::kMaxFrameSide) {
    return Result::error("frame size must be 1..2048 on each side");
  }
  std::vector<reference::SnappedTriangle> triangles;
  triangles.reserve(vertices.size() / 3);
  for (size_t i = 0; i + 3 <= vertices.size(); i += 3) {
    triangles.push_back({compare::to_reference(vertices[i]), compare::to_reference(vertices[i + 1]),
                         compare::to_reference(vertices[i + 2])});
  }
  reference::RasterOptions options;  // LESS, depth writes, no culling, Gouraud, black, 1.0
  options.subpixel_bits = subpixel_bits;
  options.clear_colour = {background.r, background.g, background.b};
  if (blended != nullptr) {
    std::vector<reference::TriangleAlpha> alpha;
    std::vector<BlendState> blend;
    for (size_t i = 0; i + 3 <= vertices.size(); i += 3) {
      blend.push_back(triangle_blend(*blended, i));
      alpha.push_back({static_cast<double>(blended->alpha[i]),
                       static_cast<double>(blended->alpha[i + 1]),
                       static_cast<double>(blended->alpha[i + 2])});
    }
    const reference::RasterFrame frame =
        reference::render_snapped_blended(triangles, alpha, width, height, options, blend);
    finish_frame(frame, f, dither, out);
    return Result();
  }
  reference::FragmentShader shader;
  std::vector<reference::TextureImage> levels;
  if (textured != nullptr) {
    if (textured->mipmaps != nullptr) {
      for (uint32_t k = 0; k < textured->mipmaps->level_count; ++k) {
        levels.push_back(reference::decode_texture(textured->mipmaps->levels[k]));
      }
    } else {
      levels.push_back(reference::decode_texture(*textured->texture));
    }
    const double scale = std::ldexp(1.0, -subpixel_bits);
    shader = [&, scale](size_t triangle, reference::Fragment* fragment) {
      std::array<reference::TexturedCorner, 3> corners;
      double xy[3][2];
      double uv[3][2];
      for (size_t k = 0; k < 3; ++k) {
        const RasterVertex& v = vertices[3 * triangle + k];
        const TexturedVertex& t = textured->vertices[3 * triangle + k];
        corners[k].colour = {v.r / 256.0, v.g / 256.0, v.b / 256.0};
        corners[k].u = t.u / 65536.0;
        corners[k].v = t.v / 65536.0;
        corners[k].q = t.q / 1073741824.0;
        xy[k][0] = v.x * scale;
        xy[k][1] = v.y * scale;
        uv[k][0] = corners[k].u;
        uv[k][1] = corners[k].v;
      }
      const int level = reference::mip_level(xy, uv, static_cast<int>(levels.size()));
      const reference::TextureImage& image = levels[static_cast<size_t>(level)];
      // Level k's texels are 2^k of level 0's along each side that is still above 1.
      const double su = static_cast<double>(levels[0].width / image.width);
      const double sv = static_cast<double>(levels[0].height / image.height);
      for (reference::TexturedCorner& c : corners) {
        c.u /= su;
        c.v /= sv;
      }
      const reference::TexturedFragment r = reference::shade_textured_fragment(
          fragment->weight, corners, textured->perspective, image, textured->sampler);
      for (size_t c = 0; c < 3; ++c) {
        fragment->colour[c] = r.colour[c];
        fragment->rgb[c] =
            static_cast<uint8_t>(std::min(255.0, std::max(0.0, std::floor(r.colour[c] + 0.5))));
      }
    };
  }
  const reference::RasterFrame frame =
      reference::render_snapped(triangles, width, height, options, shader);
  finish_frame(frame, f, dither, out);
  return Result();
}

}  // namespace fxr::tools
