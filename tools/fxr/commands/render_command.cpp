#include "commands/render_command.hpp"

#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>
#include <vector>

#include "commands/frame_set.hpp"
#include "commands/interrupt.hpp"
#include "commands/output_files.hpp"
#include "commands/progress_bar.hpp"
#include "fxr/app/demo_scene.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "fxr/host_sim/y4m.hpp"
#include "options/numeric_checks.hpp"
#include "options/profile_option.hpp"
#include "render/frame_renderer.hpp"
#include "render/reference_frames.hpp"
#include "render/scene_source.hpp"

namespace fxr::tools {
namespace {

void apply_overrides(const RenderOptions& o, scene::Scene* scene) {
  if (o.size) {
    scene->width = o.size->width;
    scene->height = o.size->height;
  }
  if (o.shading) {
    scene->shading = *o.shading;
  }
  scene->perspective_correct = scene->perspective_correct || o.perspective_correct;
}

/// The ray tracer's part of the -v line: rays by kind, times and the rate.
void print_raytrace_summary(std::ostream& err, const RaytraceTotals& t) {
  const uint64_t rays = t.primary_rays + t.shadow_rays + t.reflection_rays + t.refraction_rays;
  const double seconds = t.trace_ms / 1000.0;
  std::ostringstream line;
  line << std::fixed << std::setprecision(1) << "; BVH of " << t.triangles << " triangles built in "
       << t.build_ms << " ms; " << t.primary_rays << " primary, " << t.shadow_rays << " shadow, "
       << t.reflection_rays << " reflection, " << t.refraction_rays << " refraction rays traced in "
       << t.trace_ms << " ms on " << t.threads << " thread(s) (" << std::setprecision(2)
       << (seconds > 0 ? static_cast<double>(rays) / seconds / 1e6 : 0.0) << " M rays/s)";
  err << line.str();
}

}  // namespace

std::string numbered_file_name(const std::string& path, uint32_t frame) {
  std::string number = std::to_string(frame);
  if (number.size() < 3) {
    number.insert(0, 3 - number.size(), '0');
  }
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "_" + number + p.extension().string())).string();
}

std::string frame_set_manifest_path(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "_manifest.txt")).string();
}

int run_render(const RenderOptions& o, std::ostream& out, std::ostream& err, bool progress) {
  auto fail = [&err](const Result& s) {
    err << s.message() << "\n";
    return 1;
  };
  const bool video = ends_with(o.output, ".y4m");
  if (!video && o.video_matrix) {
    return fail(Result::error("--video-matrix applies to a .y4m output, not " +
                              host_sim::echo_path(o.output)));
  }
  const bool ycgco_format = o.format == FormatId::kYcgco420 || o.format == FormatId::kYcgco444;
  const host_sim::VideoMatrix matrix = o.video_matrix.value_or(
      ycgco_format ? host_sim::VideoMatrix::kYcgco : host_sim::VideoMatrix::kBt601);
  const bool ycgco_video = video && matrix == host_sim::VideoMatrix::kYcgco;
  // A YCgCo video holds the format's bytes; the reference has no 4:2:0 encoder, so its YCgCo
  // videos default to 4:4:4. A YCbCr video is encoded from the frame's RGB.
  const bool whole_frames = o.reference || o.raytrace;  // the reference's encoders
  const FormatId ycgco_default = whole_frames ? FormatId::kYcgco444 : FormatId::kYcgco420;
  const FormatId format = o.format.value_or(ycgco_video ? ycgco_default
                                            : video     ? FormatId::kRgb888
                                                        : FormatId::kRgb565);
  if (ycgco_video && format != FormatId::kYcgco420 && format != FormatId::kYcgco444) {
    return fail(Result::error(host_sim::echo_path(o.output) +
                              ": a YCgCo video holds the format's planes: use "
                              "--format ycgco420 or ycgco444"));
  }
  if (whole_frames) {
    Result s = check_reference_format(format);
    if (!s.ok()) {
      return fail(s);
    }
    if (o.band_height > 0) {
      return fail(Result::error(std::string(o.reference ? "--reference" : "--raytrace") +
                                " draws the whole frame: --band-height does not "
                                "apply (bands give the same bytes by the contract)"));
    }
  }
  if (!video) {
    host_sim::ImageFileType type{};
    Result s = host_sim::image_file_type(o.output, &type);
    if (!s.ok()) {
      return fail(s);
    }
  }
  if (o.frames == 0) {
    return fail(Result::error("--frames must be at least 1"));
  }
  if (const std::string e = frame_range_error(o.first_frame, o.frames); !e.empty()) {
    return fail(Result::error("fxr render: " + e));
  }
  // Several image frames form a set with a manifest (frame_set.hpp); a video is one file.
  const bool numbered = !video && o.frames > 1;
  FrameSet set(o.output, frame_set_manifest_path(o.output));
  OutputFiles outputs;
  for (uint32_t i = 0; i < (numbered ? o.frames : 1u); ++i) {
    outputs.expect(numbered ? set.frame_path(i) : o.output);
  }
  if (numbered) {
    outputs.expect(set.manifest_path());
  }
  if (const Result writable = outputs.check_writable(); !writable.ok()) {
    return fail(writable);
  }
  const bool pinwheel = is_pinwheel(o.scene);
  scene::Scene desc;
  Result s;
  if (pinwheel) {
    if (o.raytrace) {
      return fail(Result::error(
          "pinwheel: a screen-space scene has no 3D geometry to ray trace: --raytrace needs a "
          "built-in or JSON scene"));
    }
    if (o.shading || o.perspective_correct) {
      return fail(
          Result::error("pinwheel: a screen-space scene, always Gouraud: --shading and "
                        "--perspective do not apply"));
    }
    desc.name = o.scene;
    desc.width = o.size ? o.size->width : kPinwheelSize.width;
    desc.height = o.size ? o.size->height : kPinwheelSize.height;
  } else {
    s = load_scene_by_name(o.scene, &desc);
    if (!s.ok()) {
      return fail(s);
    }
    apply_overrides(o, &desc);
    if (s = check_frame_fits_profile(o.scene, desc.width, desc.height, o.subpixel_bits); !s.ok()) {
      return fail(s);
    }
  }
  scene::FixedScene fixed;
  std::string error;
  if (!pinwheel && !fixed.load(desc, &error)) {
    return fail(Result::error(host_sim::echo_path(o.scene) + ": " + error));
  }
  scene::SceneRenderer renderer(fixed, o.subpixel_bits);
  // Frames go to their files as they are rendered: memory holds one frame, whatever --frames.
  host_sim::Y4mStream y4m(desc.width, desc.height,
                          ycgco_video && format == FormatId::kYcgco444 ? host_sim::Y4mChroma::k444
                                                                       : host_sim::Y4mChroma::k420,
                          25, matrix);
  if (video) {
    s = y4m.open(o.output);
  } else if (numbered) {
    s = set.begin();
  }
  if (!s.ok()) {
    return fail(s);
  }
  // SIGINT / SIGTERM end a run of several frames after the frame in flight (interrupt.hpp).
  std::optional<InterruptGuard> interrupts;
  if (o.frames > 1) {
    interrupts.emplace();
  }
  FrameCounts total{};
  reference::RaytraceOptions raytrace_options;
  raytrace_options.max_depth = o.max_depth;
  raytrace_options.shadow_samples = o.shadow_samples;
  RaytraceTotals traced;
  uint32_t done = 0;
  for (; s.ok() && done < o.frames && InterruptGuard::signal_received() == 0; ++done) {
    const uint32_t i = done;
    RenderedFrame frame;
    if (pinwheel) {
      const std::vector<RasterVertex> vertices =
          pinwheel_vertices(o.first_frame + i, desc.width, desc.height);
      if (o.reference) {
        s = render_reference_triangles(vertices, desc.width, desc.height, app::kDemoSubpixelBits,
                                       format, o.dither, &frame);
      } else {
        RenderRequest request;
        request.vertices = vertices.data();
        request.vertex_count = vertices.size();
        request.width = desc.width;
        request.height = desc.height;
        request.format = format;
        request.dither = o.dither;
        request.band_height = o.band_height;
        request.subpixel_bits = app::kDemoSubpixelBits;
        s = render_frame(request, &frame);
      }
    } else if (o.raytrace) {
      s = render_raytraced_scene_frame(desc, o.first_frame + i, format, o.dither, &frame,
                                       raytrace_options, &traced);
    } else if (o.reference) {
      s = render_reference_scene_frame(desc, o.first_frame + i, format, o.dither, &frame,
                                       o.subpixel_bits);
    } else {
      renderer.prepare(o.first_frame + i);
      SceneRenderRequest request;
      request.renderer = &renderer;
      request.width = desc.width;
      request.height = desc.height;
      request.format = format;
      request.dither = o.dither;
      request.band_height = o.band_height;
      s = render_scene_frame(request, &frame);
    }
    if (s.ok()) {
      total.add(frame.stats);
      s = video      ? y4m.add_frame(ycgco_video ? frame.raw
                                                 : host_sim::ycbcr420_planes(frame.rgb, matrix))
          : numbered ? set.add(frame.rgb)
                     : host_sim::write_image(o.output, frame.rgb);
    }
    if (s.ok() && progress && o.frames > 1) {
      print_progress(err, "rendering", i + 1, o.frames);
    }
    if (!s.ok()) {
      break;
    }
  }
  const int stopped_by = InterruptGuard::signal_received();
  if (s.ok() && video) {
    s = y4m.commit();
  } else if (s.ok() && numbered) {
    s = set.finish(o.frames, {},
                   stopped_by != 0 ? InterruptGuard::signal_name(stopped_by) : nullptr);
  }
  if (!s.ok()) {
    y4m.abort();
    if (numbered) {
      set.abandon();  // a set of several frames: whole or none
    }
    return fail(s);
  }
  if (stopped_by != 0) {
    err << (progress ? "\n" : "") << "fxr render: interrupted by "
        << InterruptGuard::signal_name(stopped_by) << " after " << done << " of " << o.frames
        << " frames: "
        << (video ? host_sim::echo_path(o.output) + " holds them"
                  : host_sim::echo_path(set.manifest_path()) + " lists them")
        << "\n";
    return 128 + stopped_by;
  }
  if (o.verbose) {
    err << "fxr render: " << desc.name
        << (o.reference  ? " (reference)"
            : o.raytrace ? " (ray traced)"
                         : "")
        << ", " << o.frames << " frame(s), " << total.fragments << " fragments, " << total.written
        << " written";
    if (o.raytrace) {
      print_raytrace_summary(err, traced);
    }
    err << "\n";
  }
  out << "fxr render: wrote "
      << (video || o.frames == 1 ? o.output : numbered_file_name(o.output, 0))
      << (o.frames > 1 && !video ? " ... " + numbered_file_name(o.output, o.frames - 1) : "")
      << "\n";
  return 0;
}

}  // namespace fxr::tools
