#include "fxr/compare/stage_compare.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core_side.hpp"
#include "fxr/reference/pipeline.hpp"
#include "report_parts.hpp"
#include "visibility_parts.hpp"

namespace fxr::compare {
namespace {

using reference::Fragment;
using reference::Outcome;
using reference::SnappedTriangle;

void keep_worst(std::vector<ValueError>* worst, const ValueError& e, int count) {
  if (count <= 0) {
    return;
  }
  auto pos =
      std::upper_bound(worst->begin(), worst->end(), e,
                       [](const ValueError& x, const ValueError& y) { return x.error > y.error; });
  if (pos - worst->begin() >= count) {
    return;
  }
  worst->insert(pos, e);
  if (static_cast<int>(worst->size()) > count) {
    worst->pop_back();
  }
}

/// The core's outcome in the reference's categories (a triangle whose box holds no pixel
/// centre of the target counts as drawn: it was set up, it just covers nothing).
Outcome core_category(TriangleResult r) {
  switch (r) {
    case TriangleResult::kCulled:
      return Outcome::kCulled;
    case TriangleResult::kDegenerate:
      return Outcome::kDegenerate;
    case TriangleResult::kOutsideGuardBand:
      return Outcome::kOutsideGuardBand;
    default:
      return Outcome::kDrawn;
  }
}

ImageView view_rgb(const std::vector<uint8_t>& rgb, int32_t w, int32_t h) {
  return ImageView{w, h, 3, rgb.data()};
}

}  // namespace

reference::SnappedVertex to_reference(const RasterVertex& v) {
  return reference::SnappedVertex{
      v.x,         v.y,         static_cast<double>(v.z.raw()) / 1073741824.0,
      v.r / 256.0, v.g / 256.0, v.b / 256.0};
}

RasterStageReport compare_raster_stage(const std::vector<RasterVertex>& vertices, int32_t width,
                                       int32_t height, const RasterStageOptions& o) {
  RasterStageReport r;
  r.width = width;
  r.height = height;
  r.subpixel_bits = o.subpixel_bits;
  r.problem = detail::frame_input_problem(width, height, o.subpixel_bits);
  if (!r.problem.empty()) {
    return r;
  }
  const int s = o.subpixel_bits;
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
  std::vector<uint8_t> capture(4 * pixels, 0);
  std::vector<uint16_t> depth(pixels, 0xFFFF);
  RenderTarget<CaptureFormat, DepthD16> target;
  target.frame_width = width;
  target.frame_height = height;
  target.band_y0 = 0;
  target.band_rows = height;
  target.plane[0] = capture.data();
  target.plane_stride[0] = CaptureFormat::row_bytes(width, 0);
  target.depth = depth.data();
  RasterState state;
  state.depth_func = DepthFunc::kAlways;
  state.depth_write = true;
  state.cull = o.cull;
  state.shade = o.shade;

  std::array<double, 4> sums{0, 0, 0, 0};
  std::vector<Fragment> fragments;
  auto record_mismatch = [&](uint32_t tri, int32_t x, int32_t y, bool in_core) {
    if (static_cast<int>(r.first_coverage_mismatches.size()) < o.worst_count) {
      r.first_coverage_mismatches.push_back(CoverageMismatch{tri, x, y, in_core});
    }
  };
  for (size_t i = 0; i + 3 <= vertices.size(); i += 3) {
    const uint32_t tri = static_cast<uint32_t>(i / 3);
    ++r.triangles;
    RasterStats stats{};
    const TriangleResult core = core_draw_capture(s, target, state, &vertices[i], &stats);
    const SnappedTriangle rt{to_reference(vertices[i]), to_reference(vertices[i + 1]),
                             to_reference(vertices[i + 2])};
    const Outcome ref =
        reference::rasterize_triangle(rt, s, width, height, o.cull, o.shade, &fragments);
    r.drawn += ref == Outcome::kDrawn ? 1u : 0u;
    r.culled += ref == Outcome::kCulled ? 1u : 0u;
    r.degenerate += ref == Outcome::kDegenerate ? 1u : 0u;
    r.outside_guard_band += ref == Outcome::kOutsideGuardBand ? 1u : 0u;
    r.outcome_mismatches += core_category(core) != ref ? 1u : 0u;
    r.fragments_core += stats.fragments;
    r.fragments_reference += fragments.size();
    uint64_t matched = 0;
    uint64_t only_core = 0;
    for (const Fragment& f : fragments) {
      const size_t at =
          static_cast<size_t>(f.y) * static_cast<size_t>(width) + static_cast<size_t>(f.x);
      uint8_t* p = &capture[4 * at];
      if (p[3] == 0) {
        ++r.only_reference;
        record_mismatch(tri, f.x, f.y, false);
        continue;
      }
      p[3] = 0;
      ++matched;
      for (int c = 0; c < 4; ++c) {
        const int64_t core_value = c < 3 ? int64_t{p[c]} : int64_t{depth[at]};
        const int64_t ref_value = c < 3 ? int64_t{f.rgb[c]} : int64_t{f.depth};
        const int64_t e = std::abs(core_value - ref_value);
        const size_t cu = static_cast<size_t>(c);
        r.max_error[cu] = std::max(r.max_error[cu], e);
        ++r.histogram[cu][static_cast<size_t>(histogram_bin(e))];
        sums[cu] += static_cast<double>(e);
        if (e != 0) {
          keep_worst(&r.worst,
                     ValueError{tri, f.x, f.y, c, e, core_value, ref_value,
                                c < 3 ? f.colour[c] : f.z * 65535.0},
                     o.worst_count);
        }
      }
    }
    const reference::PixelBox box = reference::pixel_box(rt, s, width, height);
    for (int32_t y = box.y_first; y <= box.y_last; ++y) {
      for (int32_t x = box.x_first; x <= box.x_last; ++x) {
        uint8_t* p = &capture[4 * (static_cast<size_t>(y) * static_cast<size_t>(width) +
                                   static_cast<size_t>(x))];
        if (p[3] != 0) {
          p[3] = 0;
          ++only_core;
          record_mismatch(tri, x, y, true);
        }
      }
    }
    r.only_core += only_core;
    r.fragments_matched += matched;
    if (stats.fragments > matched + only_core) {
      // The core wrote outside the triangle's box: count it and reset the capture.
      r.core_outside_box += stats.fragments - matched - only_core;
      for (size_t k = 0; k < pixels; ++k) {
        capture[4 * k + 3] = 0;
      }
    }
  }
  for (size_t c = 0; c < 4; ++c) {
    r.mean_error[c] =
        r.fragments_matched == 0 ? 0 : sums[c] / static_cast<double>(r.fragments_matched);
  }

  if (o.frame_comparison) {
    r.has_frame = true;
    RasterState frame_state;
    frame_state.cull = o.cull;
    frame_state.shade = o.shade;
    std::vector<uint8_t> core_rgb;
    std::vector<uint16_t> core_depth;
    core_draw_frame(vertices, width, height, s, frame_state, o.clear_colour, &core_rgb,
                    &core_depth);
    std::vector<SnappedTriangle> tris;
    for (size_t i = 0; i + 3 <= vertices.size(); i += 3) {
      tris.push_back(SnappedTriangle{to_reference(vertices[i]), to_reference(vertices[i + 1]),
                                     to_reference(vertices[i + 2])});
    }
    reference::RasterOptions ro;
    ro.subpixel_bits = s;
    ro.cull = o.cull;
    ro.shade = o.shade;
    ro.clear_colour = o.clear_colour;
    const reference::RasterFrame ref = reference::render_snapped(tris, width, height, ro);
    r.ambiguous_pixels = static_cast<uint64_t>(std::count_if(
        ref.depth_ambiguous.begin(), ref.depth_ambiguous.end(), [](uint8_t v) { return v != 0; }));
    ImageCompareOptions io;
    io.worst_count = o.worst_count;
    io.ignore = &ref.depth_ambiguous;
    r.frame_image = compare_images(view_rgb(core_rgb, width, height),
                                   view_rgb(ref.image.rgb, width, height), io);
    r.frame_depth =
        compare_depth16(core_depth, ref.depth, width, height, o.worst_count, &ref.depth_ambiguous);
  }
  return r;
}

namespace {

template <int S>
VertexStageReport compare_vertex_stage_in(const scene::Scene& scene, const scene::FixedScene& fixed,
                                          uint32_t frame) {
  const double unit = static_cast<double>(1 << S);
  VertexStageReport r;
  scene::FramePlan plan;
  fixed.plan_frame(frame, &plan);
  const Viewport vp = make_viewport<S>(fixed.desc().width, fixed.desc().height);
  const reference::VertexStage ref = reference::run_vertex_stage(scene, frame, S);
  double sum_pos = 0;
  double sum_colour = 0;
  for (size_t o = 0; o < fixed.objects().size() && o < ref.objects.size(); ++o) {
    const MeshView mesh = fixed.objects()[o].mesh.view();
    std::vector<ShadedVertex> shaded(mesh.vertex_count);
    shade_vertices<S>(mesh, plan.draws[o], vp, shaded.data());
    const auto& rv = ref.objects[o].vertices;
    for (size_t i = 0; i < shaded.size() && i < rv.size(); ++i) {
      ++r.vertices;
      const ShadedVertex& c = shaded[i];
      const reference::StageVertex& v = rv[i];
      if ((c.outcode & kClipMustClip) != 0 || c.clip.w <= 0 || !v.projected ||
          (v.outcode & reference::kMustClip) != 0) {
        continue;
      }
      ++r.compared;
      VertexSample sample;
      sample.object = static_cast<uint32_t>(o);
      sample.vertex = static_cast<uint32_t>(i);
      sample.core_x = c.screen.x;
      sample.core_y = c.screen.y;
      sample.reference_x = v.screen_x * unit;
      sample.reference_y = v.screen_y * unit;
      const int32_t core_colour[3] = {c.clip.r, c.clip.g, c.clip.b};
      double colour_error = 0;
      for (size_t k = 0; k < 3; ++k) {
        sample.core_colour[k] = core_colour[k] / 256.0;
        sample.reference_colour[k] = v.colour[k];
        colour_error = std::max(colour_error, std::fabs(sample.core_colour[k] - v.colour[k]));
      }
      const double pos_error = std::max(std::fabs(sample.core_x - sample.reference_x),
                                        std::fabs(sample.core_y - sample.reference_y));
      if (v.screen_x >= 0 && v.screen_x <= scene.width && v.screen_y >= 0 &&
          v.screen_y <= scene.height) {
        ++r.on_screen;
        r.max_position_error_on_screen = std::max(r.max_position_error_on_screen, pos_error);
      }
      if (reference::snap_coordinate(v.screen_x, S) != c.screen.x ||
          reference::snap_coordinate(v.screen_y, S) != c.screen.y) {
        ++r.snapped_differently;
      }
      const double depth_error =
          std::fabs(static_cast<double>(c.screen.z.raw()) / 1073741824.0 - v.window_z) * 65535.0;
      r.max_depth_error = std::max(r.max_depth_error, depth_error);
      sum_pos += pos_error;
      sum_colour += colour_error;
      if (pos_error > r.max_position_error || r.compared == 1) {
        r.max_position_error = pos_error;
        r.worst_position = sample;
        r.worst_position.error = pos_error;
      }
      if (colour_error > r.max_colour_error || r.compared == 1) {
        r.max_colour_error = colour_error;
        r.worst_colour = sample;
        r.worst_colour.error = colour_error;
      }
    }
  }
  if (r.compared != 0) {
    r.mean_position_error = sum_pos / static_cast<double>(r.compared);
    r.mean_colour_error = sum_colour / static_cast<double>(r.compared);
  }
  return r;
}

}  // namespace

VertexStageReport compare_vertex_stage(const scene::Scene& scene, const scene::FixedScene& fixed,
                                       uint32_t frame, int subpixel_bits) {
  return subpixel_bits == kProfile32 ? compare_vertex_stage_in<kProfile32>(scene, fixed, frame)
                                     : compare_vertex_stage_in<kProfile64>(scene, fixed, frame);
}

bool compare_scene_stages(const scene::Scene& scene, uint32_t frame, const StageOptions& options,
                          SceneStageReport* report, std::string* error) {
  scene::FixedScene fixed;
  std::string why;
  if (!fixed.load(scene, &why)) {
    if (error != nullptr) {
      *error = "the core cannot load scene \"" + scene.name + "\": " + why;
    }
    return false;
  }
  if (const std::optional<size_t> i = scene::first_translucent_object(scene)) {
    if (error != nullptr) {
      *error = "scene \"" + scene.name + "\": objects[" + std::to_string(*i) +
               "] is translucent; the stage comparison covers opaque scenes (compare the "
               "frames of fxr render and fxr render --reference instead)";
    }
    return false;
  }
  SceneStageReport& r = *report;
  r = SceneStageReport{};
  r.scene = scene.name;
  r.frame = frame;
  r.width = scene.width;
  r.height = scene.height;
  const int bits = options.subpixel_bits == kProfile32 ? kProfile32 : kProfile64;
  r.vertex = compare_vertex_stage(scene, fixed, frame, bits);

  const CoreSceneFrame core = run_core_scene(fixed, frame, bits);
  {
    RasterState state;
    state.cull = core.cull;
    state.shade = core.shade;
    std::vector<uint8_t> rgb;
    std::vector<uint16_t> depth;
    core_draw_frame(core.triangles, scene.width, scene.height, bits, state, scene.clear_colour,
                    &rgb, &depth);
    r.raster_colour_compared = scene.shading != ShadeModel::kPhong &&
                               !(scene.perspective_correct && scene.shading != ShadeModel::kFlat);
    r.triangle_list_reproduces_frame =
        depth == core.depth && (!r.raster_colour_compared || rgb == core.image.rgb);
  }
  RasterStageOptions ro;
  ro.subpixel_bits = bits;
  ro.cull = core.cull;
  ro.shade = core.shade;
  ro.clear_colour = scene.clear_colour;
  ro.frame_comparison = options.raster_frame;
  ro.worst_count = options.worst_count;
  r.raster = compare_raster_stage(core.triangles, scene.width, scene.height, ro);

  if (options.formats) {
    for (reference::OutputFormat f : reference::all_output_formats()) {
      for (int d = 0; d < (reference::format_info(f).ditherable ? 2 : 1); ++d) {
        FormatStageEntry e;
        e.name = reference::format_info(f).name;
        e.dither = d != 0;
        std::vector<uint8_t> core_bytes;
        if (!render_core_scene_format(fixed, frame, f, e.dither, &core_bytes, bits)) {
          continue;
        }
        std::vector<uint8_t> ref_bytes = reference::encode(core.image, f, e.dither);
        if (f == reference::OutputFormat::kGray4 && scene.width % 2 != 0 &&
            ref_bytes.size() == core_bytes.size()) {
          // An odd width leaves half of each row's last byte to a padding pixel, which no
          // contract rule defines (the core clears it with the background): not judged.
          const size_t row = (static_cast<size_t>(scene.width) + 1) / 2;
          for (size_t at = row - 1; at < ref_bytes.size(); at += row) {
            ref_bytes[at] =
                static_cast<uint8_t>((ref_bytes[at] & 0xF0u) | (core_bytes[at] & 0x0Fu));
          }
        }
        e.bytes = compare_bytes(core_bytes, ref_bytes);
        r.formats.push_back(e);
      }
    }
  }

  if (options.end_to_end) {
    const reference::SceneFrame ref = reference::render_scene(scene, frame, bits);
    ImageCompareOptions io;
    io.worst_count = options.worst_count;
    r.end_to_end_image =
        compare_images(view_rgb(core.image.rgb, scene.width, scene.height),
                       view_rgb(ref.raster.image.rgb, scene.width, scene.height), io);
    r.end_to_end_depth = compare_depth16(core.depth, ref.raster.depth, scene.width, scene.height,
                                         options.worst_count);
    std::vector<uint8_t> cov_core(core.depth.size());
    std::vector<uint8_t> cov_ref(ref.raster.depth.size());
    for (size_t i = 0; i < cov_core.size(); ++i) {
      cov_core[i] = core.depth[i] != 0xFFFF ? 1 : 0;
    }
    for (size_t i = 0; i < cov_ref.size(); ++i) {
      cov_ref[i] = ref.raster.depth[i] != 0xFFFF ? 1 : 0;
    }
    r.end_to_end_coverage =
        compare_coverage(cov_core, cov_ref, scene.width, scene.height, options.worst_count);
  }

  if (options.raycast) {
    VisibilityOptions vo;
    vo.subpixel_bits = bits;
    vo.cull = core.cull;
    vo.threads = options.raycast_threads;
    vo.worst_count = options.worst_count;
    r.has_visibility = true;
    r.visibility = compare_visibility(core.triangles, scene.width, scene.height, vo);
    // The id pass must also be the frame the core's SceneRenderer draws.
    r.visibility.id_buffer_reproduces_depth =
        r.visibility.id_buffer_reproduces_depth && r.triangle_list_reproduces_frame;
  }
  return true;
}

// ---------------------------------------------------------------------------------------
// Verdicts

Verdict evaluate(const RasterStageReport& r, const Thresholds& t) {
  Verdict v;
  if (!r.problem.empty()) {
    v.fail("raster stage: " + r.problem);
    return v;
  }
  if (r.outcome_mismatches != 0) {
    v.fail("raster stage: " + std::to_string(r.outcome_mismatches) +
           " triangles classified differently (drawn / culled / degenerate / guard band)");
  }
  const int64_t cov_limit = t.bit_exact ? 0 : t.max_coverage_mismatches;
  if (cov_limit >= 0 && r.coverage_mismatches() > static_cast<uint64_t>(cov_limit)) {
    v.fail("raster stage: " + std::to_string(r.coverage_mismatches()) +
           " coverage mismatches (core only " + std::to_string(r.only_core) + ", reference only " +
           std::to_string(r.only_reference) + ", outside the box " +
           std::to_string(r.core_outside_box) + ") > " + std::to_string(cov_limit));
  }
  const int64_t colour_limit = t.bit_exact ? 0 : t.max_channel_error;
  const int64_t colour_max = std::max({r.max_error[0], r.max_error[1], r.max_error[2]});
  if (colour_limit >= 0 && colour_max > colour_limit) {
    v.fail("raster stage: colour error " + std::to_string(colour_max) + " > " +
           std::to_string(colour_limit) + " LSB");
  }
  const int64_t depth_limit = t.bit_exact ? 0 : t.max_depth_error;
  if (depth_limit >= 0 && r.max_error[3] > depth_limit) {
    v.fail("raster stage: depth error " + std::to_string(r.max_error[3]) + " > " +
           std::to_string(depth_limit) + " LSB");
  }
  if (r.has_frame) {
    Report fr;
    fr.has_image = true;
    fr.image = r.frame_image;
    fr.has_depth = true;
    fr.depth = r.frame_depth;
    Thresholds ft = t;
    ft.min_psnr_db = -1;
    ft.max_differing_pixels = -1;
    for (const std::string& f : evaluate(fr, ft).failures) {
      v.fail("raster stage, depth-tested frame: " + f);
    }
  }
  return v;
}

Verdict evaluate(const SceneStageReport& r, const StageThresholds& t) {
  Verdict v;
  if (t.max_position_error >= 0 && r.vertex.max_position_error > t.max_position_error) {
    v.fail("vertex stage: position error " + detail::format_double(r.vertex.max_position_error) +
           " > " + detail::format_double(t.max_position_error) + " subpixels");
  }
  if (t.max_position_error_on_screen >= 0 &&
      r.vertex.max_position_error_on_screen > t.max_position_error_on_screen) {
    v.fail("vertex stage: position error on screen " +
           detail::format_double(r.vertex.max_position_error_on_screen) + " > " +
           detail::format_double(t.max_position_error_on_screen) + " subpixels");
  }
  if (t.max_colour_error >= 0 && r.vertex.max_colour_error > t.max_colour_error) {
    v.fail("vertex stage: colour error " + detail::format_double(r.vertex.max_colour_error) +
           " > " + detail::format_double(t.max_colour_error) + " LSB");
  }
  if (t.max_depth_error >= 0 && r.vertex.max_depth_error > t.max_depth_error) {
    v.fail("vertex stage: depth error " + detail::format_double(r.vertex.max_depth_error) + " > " +
           detail::format_double(t.max_depth_error) + " D16 LSB");
  }
  if (!r.triangle_list_reproduces_frame) {
    v.fail("the assembled core triangle list does not reproduce the core's frame");
  }
  Thresholds raster = t.raster;
  if (!r.raster_colour_compared) {
    raster.max_channel_error = -1;
    raster.bit_exact = false;
  }
  for (const std::string& f : evaluate(r.raster, raster).failures) {
    v.fail(f);
  }
  if (r.has_visibility) {
    detail::add_failures(r.visibility, t.max_raycast_mismatches, &v);
  }
  if (t.formats_bit_exact) {
    for (const FormatStageEntry& e : r.formats) {
      if (!e.bytes.identical()) {
        v.fail("format " + e.name + (e.dither ? " (dithered)" : "") + ": " +
               std::to_string(e.bytes.differing) + " bytes differ, first at offset " +
               std::to_string(e.bytes.first_offset));
      }
    }
  }
  return v;
}

// ---------------------------------------------------------------------------------------
// Reports

namespace {

const char* kValueNames[4] = {"R", "G", "B", "depth"};

std::string raster_text(const RasterStageReport& r, const std::string& in) {
  if (!r.problem.empty()) {
    return in + "not compared: " + r.problem + "\n";
  }
  std::string s = in + std::to_string(r.triangles) + " triangles (" + std::to_string(r.drawn) +
                  " drawn, " + std::to_string(r.culled) + " culled, " +
                  std::to_string(r.degenerate) + " degenerate, " +
                  std::to_string(r.outside_guard_band) + " outside the guard band), " +
                  std::to_string(r.outcome_mismatches) + " classified differently\n";
  s += in + "fragments: core " + std::to_string(r.fragments_core) + ", reference " +
       std::to_string(r.fragments_reference) + ", matched " + std::to_string(r.fragments_matched) +
       "\n";
  s += in + "coverage mismatches: " + std::to_string(r.coverage_mismatches()) + " (core only " +
       std::to_string(r.only_core) + ", reference only " + std::to_string(r.only_reference) +
       ", core outside the box " + std::to_string(r.core_outside_box) + ")\n";
  for (const CoverageMismatch& m : r.first_coverage_mismatches) {
    s += in + "  triangle " + std::to_string(m.triangle) + " pixel (" + std::to_string(m.x) + ", " +
         std::to_string(m.y) + ") covered by the " + (m.in_core ? "core" : "reference") + " only\n";
  }
  for (size_t c = 0; c < 4; ++c) {
    s += in + kValueNames[c] + ": max " + std::to_string(r.max_error[c]) + " LSB, mean " +
         detail::format_double(r.mean_error[c], 5) + "; " + detail::histogram_text(r.histogram[c]) +
         "\n";
  }
  if (!r.worst.empty()) {
    s += in + "largest errors:\n";
    for (const ValueError& e : r.worst) {
      s += in + "  triangle " + std::to_string(e.triangle) + " pixel (" + std::to_string(e.x) +
           ", " + std::to_string(e.y) + ") " + kValueNames[e.channel] + ": core " +
           std::to_string(e.core) + ", reference " + std::to_string(e.reference) + " (exact " +
           detail::format_double(e.exact, 4) + ")\n";
    }
  }
  if (r.has_frame) {
    s += in + "depth-tested frame (" + std::to_string(r.ambiguous_pixels) +
         " pixels with a depth decision within 2 LSB ignored):\n";
    s += detail::text(r.frame_image, in + "  ");
    s += in + "  depth (D16):\n" + detail::text(r.frame_depth, in + "    ");
  }
  return s;
}

detail::Json raster_json(const RasterStageReport& r) {
  if (!r.problem.empty()) {
    return {{"problem", r.problem}};
  }
  detail::Json j = {{"width", r.width},
                    {"height", r.height},
                    {"subpixel_bits", r.subpixel_bits},
                    {"triangles", r.triangles},
                    {"drawn", r.drawn},
                    {"culled", r.culled},
                    {"degenerate", r.degenerate},
                    {"outside_guard_band", r.outside_guard_band},
                    {"outcome_mismatches", r.outcome_mismatches},
                    {"fragments_core", r.fragments_core},
                    {"fragments_reference", r.fragments_reference},
                    {"fragments_matched", r.fragments_matched}};
  detail::Json first = detail::Json::array();
  for (const CoverageMismatch& m : r.first_coverage_mismatches) {
    first.push_back({{"triangle", m.triangle},
                     {"x", m.x},
                     {"y", m.y},
                     {"in", m.in_core ? "core" : "reference"}});
  }
  j["coverage"] = {{"mismatches", r.coverage_mismatches()},
                   {"core_only", r.only_core},
                   {"reference_only", r.only_reference},
                   {"core_outside_box", r.core_outside_box},
                   {"first", first}};
  detail::Json& errors = j["errors"] = detail::Json::object();
  for (size_t c = 0; c < 4; ++c) {
    errors[c < 3 ? std::string(1, "rgb"[c]) : std::string("depth")] = {
        {"max", r.max_error[c]},
        {"mean", r.mean_error[c]},
        {"histogram", detail::json_of(r.histogram[c])}};
  }
  detail::Json& worst = j["worst"] = detail::Json::array();
  for (const ValueError& e : r.worst) {
    worst.push_back({{"triangle", e.triangle},
                     {"x", e.x},
                     {"y", e.y},
                     {"value", kValueNames[e.channel]},
                     {"core", e.core},
                     {"reference", e.reference},
                     {"exact", e.exact}});
  }
  if (r.has_frame) {
    j["frame"] = {{"ambiguous_pixels_ignored", r.ambiguous_pixels},
                  {"image", detail::json_of(r.frame_image)},
                  {"depth", detail::json_of(r.frame_depth)}};
  }
  return j;
}

detail::Json sample_json(const VertexSample& s) {
  return {
      {"object", s.object},
      {"vertex", s.vertex},
      {"error", s.error},
      {"core", {{"x", s.core_x}, {"y", s.core_y}, {"colour", s.core_colour}}},
      {"reference", {{"x", s.reference_x}, {"y", s.reference_y}, {"colour", s.reference_colour}}}};
}

std::string sample_text(const VertexSample& s) {
  return "object " + std::to_string(s.object) + " vertex " + std::to_string(s.vertex) + ": core (" +
         detail::format_double(s.core_x, 1) + ", " + detail::format_double(s.core_y, 1) + ") rgb " +
         detail::format_double(s.core_colour[0], 3) + "," +
         detail::format_double(s.core_colour[1], 3) + "," +
         detail::format_double(s.core_colour[2], 3) + "; reference (" +
         detail::format_double(s.reference_x, 3) + ", " + detail::format_double(s.reference_y, 3) +
         ") rgb " + detail::format_double(s.reference_colour[0], 3) + "," +
         detail::format_double(s.reference_colour[1], 3) + "," +
         detail::format_double(s.reference_colour[2], 3);
}

}  // namespace

std::string to_text(const RasterStageReport& r, const Verdict* verdict,
                    const VisibilityReport* visibility) {
  std::string s = "raster stage (identical snapped inputs):\n" + raster_text(r, "  ");
  if (visibility != nullptr) {
    s += "visibility on the same triangles: the core's z-buffer vs ray casting:\n" +
         detail::visibility_text(*visibility, "  ");
  }
  if (verdict != nullptr) {
    s += detail::text(*verdict, "  ");
  }
  return s;
}

std::string to_json(const RasterStageReport& r, const Verdict* verdict,
                    const VisibilityReport* visibility) {
  detail::Json j = {{"raster_stage", raster_json(r)}};
  if (visibility != nullptr) {
    j["visibility"] = detail::json_of(*visibility);
  }
  if (verdict != nullptr) {
    j["verdict"] = detail::json_of(*verdict);
  }
  return detail::json_text(j);
}

std::string to_text(const SceneStageReport& r, const Verdict* verdict) {
  const VertexStageReport& v = r.vertex;
  std::string s = "scene " + r.scene + " frame " + std::to_string(r.frame) + " (" +
                  std::to_string(r.width) + "x" + std::to_string(r.height) + ")\n";
  s += "1. vertex stage: " + std::to_string(v.compared) + " of " + std::to_string(v.vertices) +
       " vertices compared\n";
  s += "  screen position: max " + detail::format_double(v.max_position_error, 3) +
       " subpixels, mean " + detail::format_double(v.mean_position_error, 3) + "; " +
       std::to_string(v.snapped_differently) + " vertices snap differently\n";
  s += "  on screen (" + std::to_string(v.on_screen) + " vertices): max " +
       detail::format_double(v.max_position_error_on_screen, 3) + " subpixels\n";
  s += "    worst: " + sample_text(v.worst_position) + "\n";
  s += "  lit colour: max " + detail::format_double(v.max_colour_error, 4) + " LSB, mean " +
       detail::format_double(v.mean_colour_error, 4) + "\n";
  s += "    worst: " + sample_text(v.worst_colour) + "\n";
  s += "  window depth: max " + detail::format_double(v.max_depth_error, 3) + " D16 LSB\n";
  s += "2. raster stage on the core's snapped triangles (assembled list reproduces the core "
       "frame: " +
       std::string(r.triangle_list_reproduces_frame ? "yes" : "NO") + "):\n";
  if (!r.raster_colour_compared) {
    s += "  (Phong / perspective-correct scene: colour is shaded per pixel by the pipeline; this "
         "stage checks coverage and depth, end to end compares colour)\n";
  }
  s += raster_text(r.raster, "  ");
  if (!r.formats.empty()) {
    s += "3. output formats on the core's RGB888 frame:\n";
    for (const FormatStageEntry& e : r.formats) {
      s += "  " + e.name + (e.dither ? " dithered" : "") + ": " +
           (e.bytes.identical() ? std::string("identical")
                                : std::to_string(e.bytes.differing) + " bytes differ (first at " +
                                      std::to_string(e.bytes.first_offset) + ")") +
           " (" + std::to_string(e.bytes.size_a) + " bytes)\n";
    }
  }
  if (r.has_visibility) {
    s += "4. visibility on the core's snapped triangles: its z-buffer vs ray casting:\n";
    s += detail::visibility_text(r.visibility, "  ");
  }
  if (r.end_to_end_image.valid) {
    s += "end to end (core a, reference pipeline b):\n";
    s += detail::text(r.end_to_end_image, "  ");
    s += "  depth (D16):\n" + detail::text(r.end_to_end_depth, "    ");
    s += "  coverage (depth below the far value):\n" + detail::text(r.end_to_end_coverage, "    ");
  }
  if (verdict != nullptr) {
    s += detail::text(*verdict, "");
  }
  return s;
}

std::string to_json(const SceneStageReport& r, const Verdict* verdict) {
  const VertexStageReport& v = r.vertex;
  detail::Json j = {
      {"scene", r.scene}, {"frame", r.frame}, {"width", r.width}, {"height", r.height}};
  j["vertex_stage"] = {{"vertices", v.vertices},
                       {"compared", v.compared},
                       {"snapped_differently", v.snapped_differently},
                       {"max_position_error_subpixels", v.max_position_error},
                       {"mean_position_error_subpixels", v.mean_position_error},
                       {"on_screen", v.on_screen},
                       {"max_position_error_on_screen_subpixels", v.max_position_error_on_screen},
                       {"max_colour_error_lsb", v.max_colour_error},
                       {"mean_colour_error_lsb", v.mean_colour_error},
                       {"max_depth_error_d16_lsb", v.max_depth_error},
                       {"worst_position", sample_json(v.worst_position)},
                       {"worst_colour", sample_json(v.worst_colour)}};
  j["triangle_list_reproduces_frame"] = r.triangle_list_reproduces_frame;
  j["raster_colour_compared"] = r.raster_colour_compared;
  j["raster_stage"] = raster_json(r.raster);
  detail::Json& formats = j["formats"] = detail::Json::array();
  for (const FormatStageEntry& e : r.formats) {
    formats.push_back({{"name", e.name},
                       {"dither", e.dither},
                       {"bytes", e.bytes.size_a},
                       {"differing", e.bytes.differing},
                       {"first_offset", e.bytes.first_offset},
                       {"identical", e.bytes.identical()}});
  }
  if (r.has_visibility) {
    j["visibility"] = detail::json_of(r.visibility);
  }
  if (r.end_to_end_image.valid) {
    j["end_to_end"] = {{"image", detail::json_of(r.end_to_end_image)},
                       {"depth", detail::json_of(r.end_to_end_depth)},
                       {"coverage", detail::json_of(r.end_to_end_coverage)}};
  }
  if (verdict != nullptr) {
    j["verdict"] = detail::json_of(*verdict);
  }
  return detail::json_text(j);
}

}  // namespace fxr::compare
