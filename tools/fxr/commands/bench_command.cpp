#include "commands/bench_command.hpp"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

#include "fxr/app/frame_hash.hpp"
#include "fxr/scene/banded_scene_renderer.hpp"
#include "fxr/scene/fixed_scene.hpp"
#include "fxr/scene/scene_renderer.hpp"
#include "options/frame_size.hpp"
#include "options/numeric_checks.hpp"
#include "options/profile_option.hpp"
#include "render/format_dispatch.hpp"
#include "render/frame_assembly.hpp"
#include "render/frame_counts.hpp"
#include "render/frame_source.hpp"
#include "render/scene_source.hpp"

namespace fxr::tools {
namespace {

constexpr int32_t kCompactBandRows = 8;

struct BenchCounts {
  FrameCounts stats;  ///< all frames: 64 bits, added up per band
  uint64_t bands = 0;
  std::size_t colour_bytes = 0;  ///< one band's colour planes
  std::size_t depth_bytes = 0;   ///< one band's D16 buffer
  app::FrameHash64 hash;
};

/// N frames of the scene, each band rendered into the same band buffers (what a firmware
/// with one band buffer does before it sends the band to the panel).
template <class Format, class Renderer>
void bench_frames(int32_t width, int32_t height, const BenchOptions& o, int32_t band_rows,
                  Renderer* renderer, BenchCounts* counts) {
  BandStorage<Format> band(width, band_rows);
  counts->colour_bytes = band.colour_bytes();
  counts->depth_bytes = band.depth_bytes();
  auto take = [&](const RenderTarget<Format, DepthD16>& target) {
    ++counts->bands;
    if (o.hash) {
      counts->hash.add_band(target);  // BandStorage's rows are unpadded: every byte counts
    }
    return true;
  };
  BandCounter<Renderer> counted(*renderer, &counts->stats);
  for (uint32_t i = 0; i < o.frames; ++i) {
    renderer->prepare(o.first_frame + i);
    static_cast<void>(render_bands(width, height, band.buffers(), counted, take));
  }
}

}  // namespace

int run_bench(const BenchOptions& o, std::ostream& out, std::ostream& err) {
  auto fail = [&err](const std::string& message) {
    err << "fxr bench: " << message << "\n";
    return 1;
  };
  if (o.frames == 0) {
    return fail("--frames must be at least 1");
  }
  if (const std::string e = frame_range_error(o.first_frame, o.frames); !e.empty()) {
    return fail(e);
  }
  const bool pinwheel = is_pinwheel(o.scene);
  scene::Scene desc;
  if (pinwheel) {
    if (o.shading || o.perspective_correct || o.compact) {
      return fail(
          "pinwheel: a screen-space triangle list: --shading, --perspective and "
          "--compact do not apply");
    }
    desc.name = o.scene;
    desc.width = kPinwheelSize.width;
    desc.height = kPinwheelSize.height;
  } else if (const Result loaded = load_scene_by_name(o.scene, &desc); !loaded.ok()) {
    return fail(loaded.message());
  }
  if (o.size) {
    desc.width = o.size->width;
    desc.height = o.size->height;
  }
  if (o.shading) {
    desc.shading = *o.shading;
  }
  desc.perspective_correct = desc.perspective_correct || o.perspective_correct;
  if (o.band_height < 0) {
    return fail("--band-height must be positive");
  }
  if (const Result fits =
          check_frame_fits_profile(o.scene, desc.width, desc.height, o.subpixel_bits);
      !fits.ok()) {
    return fail(fits.message());
  }
  scene::FixedScene fixed;
  std::string error;
  if (!pinwheel && !fixed.load(desc, &error)) {
    return fail(host_sim::echo_path(o.scene) + ": " + error);
  }
  // The compact renderer's default band: 8 rows, its 16 KB configuration for torus-2304.
  const int32_t default_rows = o.compact ? kCompactBandRows : desc.height;
  const int32_t band_rows = o.band_height <= 0 ? std::min(default_rows, desc.height)
                                               : std::min<int32_t>(o.band_height, desc.height);
  BenchCounts counts;
  std::size_t compact_own_bytes = 0;
  uint64_t cache_misses = 0;
  std::size_t block_bytes = 0;
  if (o.compact) {
    scene::BandedSceneRenderer renderer(fixed, band_rows, o.subpixel_bits);
    if (renderer.vertex_count() > 65535) {
      return fail("--compact: the scene has more than 65535 vertices in all");
    }
    if (const std::optional<size_t> i = scene::first_translucent_object(desc)) {
      return fail("--compact: objects[" + std::to_string(*i) +
                  "] is translucent, and the compact renderer draws opaque objects only");
    }
    dispatch_format(o.format, o.dither, [&](auto tag) {
      using Format = typename OutputTraits<decltype(tag)>::RasterFormat;
      bench_frames<Format>(desc.width, desc.height, o, band_rows, &renderer, &counts);
    });
    compact_own_bytes = renderer.own_bytes();
    block_bytes = renderer.block_bytes();
    cache_misses = renderer.cache_misses();  // of the last frame
  } else if (pinwheel) {
    FrameSource source;
    if (const Result s = source.load(o.scene, desc.width, desc.height); !s.ok()) {
      return fail(s.message());
    }
    dispatch_format(o.format, o.dither, [&](auto tag) {
      using Format = typename OutputTraits<decltype(tag)>::RasterFormat;
      bench_frames<Format>(desc.width, desc.height, o, band_rows, &source, &counts);
    });
  } else {
    scene::SceneRenderer renderer(fixed, o.subpixel_bits);
    dispatch_format(o.format, o.dither, [&](auto tag) {
      using Format = typename OutputTraits<decltype(tag)>::RasterFormat;
      bench_frames<Format>(desc.width, desc.height, o, band_rows, &renderer, &counts);
    });
  }

  uint64_t submitted = 0;
  std::size_t vertices = 0;
  for (const scene::FixedObject& obj : fixed.objects()) {
    submitted += obj.mesh.indices.size() / 3;
    vertices += obj.mesh.positions.size();
  }
  if (pinwheel) {  // its vertices come per frame, three per triangle
    vertices = pinwheel_vertices(o.first_frame, desc.width, desc.height).size();
    submitted = vertices / 3;
  }
  // Working memory the caller owns: one band's colour and depth, the vertex stage's output
  // (compact: pass 1's bucket bytes and the vertex cache).
  const std::size_t scratch = o.compact ? compact_own_bytes : vertices * sizeof(ShadedVertex);
  const double frames = o.frames;
  const FrameCounts& s = counts.stats;
  out << "scene " << desc.name << "\n"
      << "size " << desc.width << "x" << desc.height << "\n"
      << "format " << format_info(o.format).name << (o.dither ? " dithered" : "") << " depth D16\n"
      << "renderer " << (o.compact ? "compact" : "full") << "\n"
      << "profile " << (o.subpixel_bits == kProfile32 && !pinwheel ? 32 : 64) << "\n"
      << "band_rows " << band_rows << "\n"
      << "frames " << o.frames << "\n"
      << "bands_per_frame " << counts.bands / o.frames << "\n"
      << "triangles_submitted_per_frame " << submitted
      << "\n"
      // Counted per band: a triangle that spans k bands is set up (and counted) k times.
      << "triangles_drawn_per_frame " << s.drawn / frames << "\n"
      << "triangles_culled_per_frame " << s.culled / frames << "\n"
      << "triangles_degenerate_per_frame " << s.degenerate / frames << "\n"
      << "triangles_off_target_per_frame " << s.outside_target / frames << "\n"
      << "covered_px_per_frame " << s.fragments / frames << "\n"
      << "written_px_per_frame " << s.written / frames << "\n"
      << "memory_colour_band_bytes " << counts.colour_bytes << "\n"
      << "memory_depth_band_bytes " << counts.depth_bytes << "\n"
      << "memory_vertex_scratch_bytes " << scratch << "\n"
      << "memory_working_bytes " << counts.colour_bytes + counts.depth_bytes + scratch << "\n";
  if (o.compact) {
    out << "memory_bucket_bytes " << vertices << "\n"
        << "memory_block_bytes " << block_bytes << "\n"
        << "memory_vertex_cache_bytes " << sizeof(scene::BandedSceneRenderer::Cache) << "\n"
        << "vertex_cache_misses_last_frame " << cache_misses << "\n";
  }
  if (o.hash) {
    char text[17];
    static const char kHex[] = "0123456789abcdef";
    for (int i = 0; i < 16; ++i) {
      text[i] = kHex[(counts.hash.value >> (60 - 4 * i)) & 15u];
    }
    text[16] = '\0';
    out << "hash " << text << "\n";
  }
  return 0;
}

}  // namespace fxr::tools
