#include "frame_set.hpp"

#include <cstdio>
#include <optional>
#include <utility>

#include "fxr/scene/fixed_scene.hpp"
#include "fxr/scene/scene.hpp"
#include "fxr/scene/scene_renderer.hpp"
#include "render/frame_renderer.hpp"
#include "render/reference_frames.hpp"

namespace fxr::cross {
namespace {

using host_sim::Result;
using tools::FormatId;
using tools::RenderedFrame;

const char* source_name(Source s) {
  switch (s) {
    case Source::kCoreScene:
      return "core-scene";
    case Source::kCoreTriangles:
      return "core-triangles";
    case Source::kReferenceScene:
      return "reference-scene";
    case Source::kReferenceTriangles:
      return "reference-triangles";
  }
  return "?";
}

/// Every output format, and the dithered variant of those below 8 bits per channel.
std::vector<std::pair<FormatId, bool>> core_formats() {
  std::vector<std::pair<FormatId, bool>> out;
  for (const tools::FormatInfo& f : tools::kFormats) {
    out.emplace_back(f.id, false);
    if (f.ditherable) {
      out.emplace_back(f.id, true);
    }
  }
  return out;
}

/// The formats the reference encodes (reference_frames.hpp), dithered variants too.
std::vector<std::pair<FormatId, bool>> reference_formats() {
  std::vector<std::pair<FormatId, bool>> out;
  for (const auto& [id, dither] : core_formats()) {
    if (tools::check_reference_format(id).ok()) {
      out.emplace_back(id, dither);
    }
  }
  return out;
}

/// Knuth's MMIX LCG; the high 32 bits are used.
struct Lcg {
  uint64_t state;
  uint32_t next() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<uint32_t>(state >> 32);
  }
  /// Uniform enough in [lo, hi) for a test corpus (hi - lo < 2^32).
  int64_t range(int64_t lo, int64_t hi) {
    return lo + static_cast<int64_t>(next() % static_cast<uint64_t>(hi - lo));
  }
};

Result render_scene_case(const FrameCase& c, int band_height, RenderedFrame* out) {
  std::optional<scene::Scene> desc = scene::builtin_scene(c.scene);
  if (!desc) {
    return Result::error(c.scene + ": not a built-in scene");
  }
  if (c.phong_perspective) {
    desc->shading = ShadeModel::kPhong;
    desc->perspective_correct = true;
  }
  if (c.source == Source::kReferenceScene) {
    return tools::render_reference_scene_frame(*desc, c.frame, c.format, c.dither, out);
  }
  scene::FixedScene fixed;
  std::string error;
  if (!fixed.load(*desc, &error)) {
    return Result::error(c.scene + ": " + error);
  }
  scene::SceneRenderer renderer(fixed);
  renderer.prepare(c.frame);
  tools::SceneRenderRequest request;
  request.renderer = &renderer;
  request.width = desc->width;
  request.height = desc->height;
  request.format = c.format;
  request.dither = c.dither;
  request.band_height = band_height;
  return tools::render_scene_frame(request, out);
}

Result render_triangles_case(const FrameCase& c, int band_height, RenderedFrame* out) {
  const std::vector<RasterVertex> v = generated_triangles(c.subpixel_bits);
  if (c.source == Source::kReferenceTriangles) {
    return tools::render_reference_triangles(v, kTrianglesWidth, kTrianglesHeight, c.subpixel_bits,
                                             c.format, c.dither, out);
  }
  tools::RenderRequest request;
  request.vertices = v.data();
  request.vertex_count = v.size();
  request.width = kTrianglesWidth;
  request.height = kTrianglesHeight;
  request.format = c.format;
  request.dither = c.dither;
  request.band_height = band_height;
  request.subpixel_bits = c.subpixel_bits;
  return tools::render_frame(request, out);
}

Result render_once(const FrameCase& c, int band_height, RenderedFrame* out) {
  const bool scene_source = c.source == Source::kCoreScene || c.source == Source::kReferenceScene;
  return scene_source ? render_scene_case(c, band_height, out)
                      : render_triangles_case(c, band_height, out);
}

}  // namespace

uint64_t fnv1a64(const std::vector<uint8_t>& bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (const uint8_t b : bytes) {
    h = (h ^ b) * 0x100000001b3ull;  // wraps modulo 2^64 by definition
  }
  return h;
}

std::string FrameCase::id() const {
  std::string s = std::string(source_name(source)) + "/";
  if (source == Source::kCoreScene || source == Source::kReferenceScene) {
    s += scene + (phong_perspective ? "+phong+perspective" : "") + "/f" + std::to_string(frame);
  } else {
    s += "s" + std::to_string(subpixel_bits);
  }
  return s + "/" + tools::format_info(format).name + (dither ? "+dither" : "");
}

std::vector<FrameCase> frame_set() {
  std::vector<FrameCase> set;
  struct SceneFrame {
    const char* scene;
    uint32_t frame;
    bool phong_perspective;
  };
  const SceneFrame scenes[] = {
      {"demo", 0, false},        {"demo", 37, false},  {"torus-2304", 0, false},
      {"torus-2304", 37, false}, {"shapes", 0, false}, {"shapes", 37, false},
      {"shapes", 11, true},
  };
  for (const SceneFrame& sf : scenes) {
    for (const auto& [format, dither] : core_formats()) {
      FrameCase c;
      c.source = Source::kCoreScene;
      c.scene = sf.scene;
      c.frame = sf.frame;
      c.phong_perspective = sf.phong_perspective;
      c.format = format;
      c.dither = dither;
      c.band_heights = {16, 57};  // a divisor of 240 and one that leaves a short last band
      set.push_back(c);
    }
  }
  for (int s : {4, 8}) {
    for (const auto& [format, dither] : core_formats()) {
      FrameCase c;
      c.source = Source::kCoreTriangles;
      c.subpixel_bits = s;
      c.format = format;
      c.dither = dither;
      c.band_heights = {1, 7};
      set.push_back(c);
    }
  }
  // The reference: every scene once in RGB888 (its frame before any encoder) and one scene
  // in each of its encoders; the triangle list in RGB888 and RGB565 with dithering.
  for (const SceneFrame& sf : scenes) {
    FrameCase c;
    c.source = Source::kReferenceScene;
    c.scene = sf.scene;
    c.frame = sf.frame;
    c.phong_perspective = sf.phong_perspective;
    c.format = FormatId::kRgb888;
    set.push_back(c);
  }
  for (const auto& [format, dither] : reference_formats()) {
    if (format == FormatId::kRgb888) {
      continue;
    }
    FrameCase c;
    c.source = Source::kReferenceScene;
    c.scene = "torus-2304";
    c.frame = 37;
    c.format = format;
    c.dither = dither;
    set.push_back(c);
  }
  for (int s : {4, 8}) {
    for (const std::pair<FormatId, bool>& f :
         {std::pair<FormatId, bool>{FormatId::kRgb888, false}, {FormatId::kRgb565, true}}) {
      FrameCase c;
      c.source = Source::kReferenceTriangles;
      c.subpixel_bits = s;
      c.format = f.first;
      c.dither = f.second;
      set.push_back(c);
    }
  }
  return set;
}

FrameHashes render_case(const FrameCase& c) {
  FrameHashes h;
  RenderedFrame whole;
  Result s = render_once(c, 0, &whole);
  if (!s.ok()) {
    h.error = s.message();
    return h;
  }
  h.raw = fnv1a64(whole.raw);
  h.depth = fnv1a64(whole.depth.data);
  h.bytes = whole.raw.size();
  for (const int band : c.band_heights) {
    RenderedFrame banded;
    s = render_once(c, band, &banded);
    if (!s.ok() || banded.raw != whole.raw || banded.depth.data != whole.depth.data) {
      h.band_mismatches.push_back(band);
    }
  }
  return h;
}

std::string hash_line(const std::string& id, const FrameHashes& h) {
  char text[80];
  std::snprintf(text, sizeof text, " raw=%016llx depth=%016llx bytes=%llu",
                static_cast<unsigned long long>(h.raw), static_cast<unsigned long long>(h.depth),
                static_cast<unsigned long long>(h.bytes));
  return id + text;
}

std::vector<RasterVertex> generated_triangles(int subpixel_bits) {
  Lcg rng{0x5eed'f00d'0000'0001ull};
  std::vector<RasterVertex> v;
  const int64_t one = int64_t{1} << subpixel_bits;
  for (int t = 0; t < 200; ++t) {
    // Mostly small triangles inside the frame, every 8th a large one reaching past its
    // edges; one colour in four constant per triangle (flat areas exercise dithering).
    const bool large = t % 8 == 0;
    const int64_t cx = rng.range(-10 * one, (kTrianglesWidth + 10) * one);
    const int64_t cy = rng.range(-10 * one, (kTrianglesHeight + 10) * one);
    const int64_t reach = (large ? 80 : 14) * one;
    const bool flat = t % 4 == 1;
    RasterVertex first{};
    for (int k = 0; k < 3; ++k) {
      RasterVertex p{};
      p.x = static_cast<int32_t>(cx + rng.range(-reach, reach));
      p.y = static_cast<int32_t>(cy + rng.range(-reach, reach));
      p.z = WindowDepth::from_raw(static_cast<int32_t>(rng.range(0, (int64_t{1} << 30) + 1)));
      p.r = static_cast<ChannelQ8_8>(rng.range(0, 255 * 256 + 1));
      p.g = static_cast<ChannelQ8_8>(rng.range(0, 255 * 256 + 1));
      p.b = static_cast<ChannelQ8_8>(rng.range(0, 255 * 256 + 1));
      if (k == 0) {
        first = p;
      } else if (flat) {
        p.r = first.r;
        p.g = first.g;
        p.b = first.b;
      }
      v.push_back(p);
    }
  }
  return v;
}

}  // namespace fxr::cross
