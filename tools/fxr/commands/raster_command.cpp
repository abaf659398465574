#include "commands/raster_command.hpp"

#include <vector>

#include "commands/output_files.hpp"
#include "fxr/host_sim/atomic_file.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "options/profile_option.hpp"
#include "render/frame_renderer.hpp"
#include "render/reference_frames.hpp"
#include "render/texture_file.hpp"
#include "render/textured_draw.hpp"
#include "render/triangle_list.hpp"

namespace fxr::tools {

const std::map<std::string, BlendMode>& blend_mode_names() {
  static const std::map<std::string, BlendMode> names = {{"alpha", BlendMode::kAlpha},
                                                         {"add", BlendMode::kAdd},
                                                         {"multiply", BlendMode::kMultiply},
                                                         {"opaque", BlendMode::kOpaque}};
  return names;
}

namespace {

/// The image outputs must have an extension whose file type holds the image (RGB for the
/// frame, grey for depth); checked before rendering so a typo writes nothing.
Result check_image_output(const std::string& path, int channels, const char* what) {
  host_sim::ImageFileType type{};
  Result s = host_sim::image_file_type(path, &type);
  if (!s.ok()) {
    return s;
  }
  if (!host_sim::file_type_holds(type, channels)) {
    return Result::error(host_sim::echo_path(path) + ": the " + std::string(what) + " must be " +
                         (channels == 3 ? ".ppm or .png" : ".pgm or .png"));
  }
  return Result();
}

Result check_options(const RasterOptions& o) {
  if (o.background.size() != 3) {
    return Result::error("--background takes three channels R,G,B");
  }
  if (o.subpixel_bits < 4 || o.subpixel_bits > 8) {
    return Result::error("--subpixel-bits must be 4..8");
  }
  if (o.band_height < 0) {
    return Result::error("--band-height must be positive");
  }
  if (Result fits =
          check_frame_fits_profile("--size", o.size.width, o.size.height, o.subpixel_bits);
      !fits.ok()) {
    return fits;
  }
  if (o.reference) {
    Result s = check_reference_format(o.format);
    if (!s.ok()) {
      return s;
    }
    if (o.band_height > 0) {
      return Result::error(
          "--reference draws the whole frame: --band-height does not apply "
          "(bands give the same bytes by the contract)");
    }
  }
  if ((o.blend_set || !o.alpha_test.empty()) && (!o.texture.empty() || o.perspective)) {
    return Result::error(std::string(o.blend_set ? "--blend" : "--alpha-test") +
                         " does not combine with " +
                         (o.texture.empty() ? "--perspective" : "--texture") +
                         ": blended triangles are Gouraud-shaded, affine");
  }
  if (!o.alpha_test.empty()) {
    uint8_t threshold = 0;
    Result t = parse_alpha(o.alpha_test, "--alpha-test", &threshold);
    if (!t.ok()) {
      return t;
    }
  }
  Result s = check_image_output(o.output, 3, "frame output");
  if (s.ok() && !o.depth_output.empty()) {
    s = check_image_output(o.depth_output, 1, "depth output");
  }
  return s;
}

Result write_outputs(const RasterOptions& o, const RenderedFrame& frame) {
  Result s = host_sim::write_image(o.output, frame.rgb);
  if (s.ok() && !o.depth_output.empty()) {
    s = host_sim::write_image(o.depth_output, frame.depth);
  }
  if (s.ok() && !o.raw_output.empty()) {
    s = host_sim::write_file_atomic(o.raw_output, frame.raw);
  }
  return s;
}

void print_summary(const RasterOptions& o, std::size_t triangles, const FrameCounts& st,
                   std::ostream& err) {
  err << "fxr raster" << (o.reference ? " (reference)" : "") << ": " << o.input << ": " << triangles
      << " triangles: " << st.drawn << " drawn, " << st.culled << " culled, " << st.degenerate
      << " degenerate, " << st.outside_guard_band << " outside the guard band; " << st.fragments
      << " fragments, " << st.written << " passed the depth test (" << o.size.width << "x"
      << o.size.height << " " << format_info(o.format).name << ")\n";
}

}  // namespace

int run_raster(const RasterOptions& options, std::ostream& err) {
  OutputFiles outputs;
  outputs.expect(options.output);
  outputs.expect(options.depth_output);
  outputs.expect(options.raw_output);
  Result s = check_options(options);
  if (s.ok()) {
    s = outputs.check_writable();
  }
  TriangleList list;
  if (s.ok()) {
    s = load_triangle_list(options.input, options.subpixel_bits, &list);
  }
  const std::vector<RasterVertex>& vertices = list.vertices;
  TextureFile texture_file;
  if (s.ok() && !options.texture.empty()) {
    s = load_texture_file(options.texture, &texture_file);
  }
  MipmapChain mipmaps;
  if (s.ok() && options.mipmap) {
    s = options.texture.empty() ? Result::error("--mipmap needs a --texture")
                                : build_mipmaps(texture_file.texture, &mipmaps);
    if (!s.ok() && !options.texture.empty()) {
      s = Result::error(host_sim::echo_path(options.texture) + ": " + s.message());
    }
  }
  const bool textured = !options.texture.empty() || options.perspective;
  std::vector<TexturedVertex> textured_vertices;
  TexturedDraw draw;
  if (s.ok() && textured) {
    draw.texture = options.texture.empty() ? &white_texel() : &texture_file.texture;
    draw.sampler = options.sampler;
    draw.perspective = options.perspective;
    draw.mipmaps = options.mipmap ? &mipmaps.chain : nullptr;
    s = fxr::tools::textured_vertices(list, *draw.texture, &textured_vertices);
    if (!s.ok()) {
      const bool short_form = list.extras.size() != list.vertices.size();
      s = Result::error(
          host_sim::echo_path(options.input) + ": " +
          (short_form ? (options.texture.empty() ? "--perspective " : "--texture ") : "") +
          s.message());
    }
    draw.vertices = textured_vertices.data();
  }
  // A list with alpha (the 21-number form) blends its translucent triangles (--blend, alpha
  // by default); --blend and --alpha-test need such a list.
  const bool blended = !list.alpha.empty();
  BlendedDraw blend;
  // (A list with alpha is never textured: textured_vertices has refused it above.)
  if (s.ok() && !blended && !vertices.empty() &&
      (options.blend_set || !options.alpha_test.empty())) {
    s = Result::error(host_sim::echo_path(options.input) + ": " +
                      (options.blend_set ? "--blend" : "--alpha-test") +
                      " needs lines with alpha (21 numbers: x y z r g b a per vertex)");
  }
  if (s.ok() && blended) {
    blend.alpha = list.alpha.data();
    blend.blend.mode = options.blend;
    if (!options.alpha_test.empty()) {
      s = parse_alpha(options.alpha_test, "--alpha-test", &blend.blend.alpha_test);
    }
  }
  // Three channels in 0..255 (CLI11 checks them; check_options refused any other count).
  const bool three = options.background.size() == 3;
  const Rgb8 background = three ? Rgb8{static_cast<uint8_t>(options.background[0]),
                                       static_cast<uint8_t>(options.background[1]),
                                       static_cast<uint8_t>(options.background[2])}
                                : Rgb8{0, 0, 0};
  RenderedFrame frame;
  if (s.ok() && options.reference) {
    s = render_reference_triangles(
        vertices, options.size.width, options.size.height, options.subpixel_bits, options.format,
        options.dither, &frame, textured ? &draw : nullptr, blended ? &blend : nullptr, background);
  } else if (s.ok()) {
    RenderRequest request;
    request.vertices = vertices.data();
    request.vertex_count = vertices.size();
    request.width = options.size.width;
    request.height = options.size.height;
    request.format = options.format;
    request.dither = options.dither;
    request.band_height = options.band_height;
    request.subpixel_bits = options.subpixel_bits;
    request.textured = textured ? &draw : nullptr;
    request.blended = blended ? &blend : nullptr;
    request.background = background;
    s = render_frame(request, &frame);
  }
  if (s.ok()) {
    s = write_outputs(options, frame);
    if (!s.ok()) {
      outputs.remove_created();  // all outputs or none
    }
  }
  if (!s.ok()) {
    err << s.message() << "\n";
    return 1;
  }
  if (options.verbose) {
    print_summary(options, vertices.size() / 3, frame.stats, err);
  }
  return 0;
}

}  // namespace fxr::tools
