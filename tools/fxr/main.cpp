// The `fxr` command: CLI wiring only. Each subcommand lives in its own file and takes a
// plain options struct, so the commands are usable (and testable) without CLI11.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands/bake_command.hpp"
#include "commands/bench_command.hpp"
#include "commands/compare_command.hpp"
#include "commands/convert_command.hpp"
#include "commands/raster_command.hpp"
#include "commands/render_command.hpp"
#include "commands/run_command.hpp"
#include "displays/window_display.hpp"
#include "fxr/compare/vertex_bounds.hpp"
#include "fxr/hal/bus.hpp"
#include "fxr/host_sim/result.hpp"
#include "fxr/host_sim/y4m.hpp"
#include "fxr_tools/version.hpp"
#include "options/cli_text.hpp"
#include "options/config_file.hpp"
#include "options/frame_size.hpp"
#include "options/numeric_checks.hpp"
#include "options/profile_option.hpp"
#include "render/format_dispatch.hpp"
#include "render/scene_source.hpp"
#include "render/textured_draw.hpp"

#include <unistd.h>

namespace {

using fxr::tools::FormatId;
using fxr::tools::FrameSize;

/// The longest line of a command-line error (CLI11's own messages quote the whole value).
constexpr std::size_t kCliMessageBytes = 400;

const CLI::Validator kFrameSizeCheck(
    [](std::string& text) {
      FrameSize size;
      return fxr::tools::parse_frame_size(text, &size)
                 ? std::string()
                 : "expected WxH with each side 1..2048, got '" + fxr::host_sim::echo_input(text) +
                       "'";
    },
    "", "frame size");

/// Every threshold option: a finite number >= 0 (options/numeric_checks.hpp).
const CLI::Validator kThresholdCheck(
    [](std::string& text) { return fxr::tools::threshold_error(text); }, "", "threshold");

/// A floating-point option within [lo, hi], NaN refused (CLI::Range lets NaN through).
CLI::Validator number_range(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) { return fxr::tools::number_range_error(text, lo, hi); }, "",
      "range");
}

std::vector<std::string> format_names() {
  std::vector<std::string> names;
  for (const fxr::tools::FormatInfo& f : fxr::tools::kFormats) {
    names.emplace_back(f.name);
  }
  return names;
}

std::string format_list() {
  std::string text = "Formats (--format):\n";
  for (const fxr::tools::FormatInfo& f : fxr::tools::kFormats) {
    std::string name = f.name;
    name.resize(11, ' ');
    text += "  " + name + f.description + (f.ditherable ? " (--dither applies)" : "") + "\n";
  }
  return text;
}

/// "<what>: a built-in scene (demo, torus-2304, shapes, pinwheel), a .json scene file, or a mesh
/// file ...", the one list of every command (builtin_scene_list()).
std::string scene_help(const std::string& what) {
  return what + ": a built-in scene (" + fxr::tools::builtin_scene_text() +
         "), a .json scene file, or a mesh file (" + fxr::tools::kMeshFileTypes +
         ") for a quick look: centred, fitted, default camera and light";
}

/// Option texts that main() converts once CLI11 has validated them.
struct RawOptions {
  std::string size;
  std::string format = fxr::tools::format_info(fxr::tools::kDefaultFileFormat).name;
};

std::string frame_size_text(FrameSize size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

/// flat | gouraud | phong (validated by CLI11's IsMember).
fxr::ShadeModel shade_model_of(const std::string& text) {
  return text == "flat"    ? fxr::ShadeModel::kFlat
         : text == "phong" ? fxr::ShadeModel::kPhong
                           : fxr::ShadeModel::kGouraud;
}

void add_format_options(CLI::App* cmd, RawOptions* raw, bool* dither) {
  cmd->add_option("--format", raw->format, "Output pixel format (see the list below)")
      ->check(CLI::IsMember(format_names()).description(""))
      ->type_name("F")
      ->capture_default_str();
  cmd->add_flag(
      "--dither", *dither,
      "Ordered 8x8 Bayer dithering (no effect on 8-bit formats; 1-bit panels always dither)");
}

/// --profile 64|32: the numeric profile (docs/contract.md rule 12), as the subpixel bits the
/// core renders with (8 or 4).
CLI::Option* add_profile_option(CLI::App* cmd, int* subpixel_bits) {
  return cmd
      ->add_option_function<std::string>(
          "--profile",
          [subpixel_bits](const std::string& text) {
            static_cast<void>(fxr::tools::parse_profile(text, subpixel_bits));
          },
          "Numeric profile: 64 (the default: 8 subpixel bits, frames to 2048 px) or 32 (the "
          "32-bit cores' profile: 4 subpixel bits, int32 edge functions, frames to 1016 px)")
      ->check(CLI::IsMember({"64", "32"}).description(""))
      ->type_name("64|32");
}

/// --video-matrix bt601|bt709|ycgco: the planes of a .y4m video.
CLI::Option* add_video_matrix_option(CLI::App* cmd,
                                     std::optional<fxr::host_sim::VideoMatrix>* matrix,
                                     const std::string& ycgco_note) {
  return cmd
      ->add_option_function<std::string>(
          "--video-matrix",
          [matrix](const std::string& text) {
            fxr::host_sim::VideoMatrix m{};
            static_cast<void>(fxr::host_sim::parse_video_matrix(text, &m));
            *matrix = m;
          },
          "Planes of the .y4m video: bt601 (the default: YCbCr 4:2:0, limited range, what "
          "players assume), bt709 (Y4M cannot say so: tell the player), or ycgco (" +
              ycgco_note + ")")
      ->check(CLI::IsMember({"bt601", "bt709", "ycgco"}).description(""))
      ->type_name("bt601|bt709|ycgco");
}

CLI::Option* add_reference_flag(CLI::App* cmd, bool* reference) {
  return cmd->add_flag("--reference", *reference,
                       "Draw with the double-precision reference (tools/reference), whole frame; "
                       "formats rgb565 .. ycgco444");
}

CLI::App* add_raster(CLI::App& app, fxr::tools::RasterOptions* o, RawOptions* raw) {
  CLI::App* cmd = app.add_subcommand("raster", "Render a screen-space triangle list into images");
  cmd->add_option("TRIS", o->input, "Triangle list (format below)")->required()->type_name("FILE");
  cmd->add_option("--size", raw->size, "Frame size in pixels, each side 1..2048")
      ->required()
      ->check(kFrameSizeCheck)
      ->type_name("WxH");
  cmd->add_option("-o,--output", o->output, "Frame decoded to RGB888: .ppm or .png")
      ->required()
      ->type_name("OUT");
  cmd->add_option("--depth", o->depth_output, "D16 depth: .pgm (16-bit) or .png (gray16)")
      ->type_name("OUT");
  cmd->add_option("--raw", o->raw_output, "The format's bytes, planes concatenated")
      ->type_name("OUT");
  add_format_options(cmd, raw, &o->dither);
  cmd->add_option("--band-height", o->band_height,
                  "Render in bands of N rows (same bytes; default: whole frame)")
      ->check(CLI::Range(1, 2048).description(""))
      ->type_name("N");
  CLI::Option* bits =
      cmd->add_option("--subpixel-bits", o->subpixel_bits,
                      "Snap x, y to S fraction bits, 4..8 (4 is the 32-bit profile)")
          ->check(CLI::Range(4, 8).description(""))
          ->type_name("S")
          ->capture_default_str();
  add_profile_option(cmd, &o->subpixel_bits)->excludes(bits);
  add_reference_flag(cmd, &o->reference);
  cmd->add_option("--texture", o->texture,
                  "Texture image (.png, .ppm or .pgm, at most 1024x1024) sampled at the lines' u v")
      ->type_name("FILE");
  const auto& filters = fxr::tools::texture_filter_names();
  const auto& wraps = fxr::tools::texture_wrap_names();
  const auto& combines = fxr::tools::texture_combine_names();
  cmd->add_option("--filter", o->sampler.filter, "Texture filter (default nearest)")
      ->transform(CLI::CheckedTransformer(filters).description(""))
      ->type_name("nearest|bilinear");
  cmd->add_option_function<fxr::TextureWrap>(
         "--wrap", [o](fxr::TextureWrap w) { o->sampler.wrap_u = o->sampler.wrap_v = w; },
         "Texture wrap mode, both axes (default repeat)")
      ->transform(CLI::CheckedTransformer(wraps).description(""))
      ->type_name("repeat|clamp|mirror");
  cmd->add_option("--combine", o->sampler.combine,
                  "Texel with the vertex colour (default modulate)")
      ->transform(CLI::CheckedTransformer(combines).description(""))
      ->type_name("modulate|replace|decal");
  cmd->add_flag("--perspective", o->perspective,
                "Perspective-correct colour and texture coordinates (the lines' w)");
  cmd->add_flag("--mipmap", o->mipmap,
                "Mipmap levels of the texture (sides powers of two), one level a triangle");
  cmd->add_option_function<std::string>(
         "--blend",
         [o](const std::string& name) {
           o->blend = fxr::tools::blend_mode_names().at(name);  // IsMember checked it
           o->blend_set = true;
         },
         "How the translucent triangles of a list with alpha blend (default alpha)")
      ->check(CLI::IsMember({"alpha", "add", "multiply", "opaque"}).description(""))
      ->type_name("alpha|add|multiply|opaque");
  cmd->add_option("--alpha-test", o->alpha_test,
                  "Discard fragments whose alpha is below T, T in [0, 1] (cut-out)")
      ->type_name("T");
  cmd->add_option("--background", o->background, "Clear colour R,G,B, each 0..255 (default black)")
      ->delimiter(',')
      ->expected(3)
      ->check(CLI::Range(0, 255).description(""))
      ->type_name("R,G,B");
  cmd->add_flag("-v,--verbose", o->verbose, "Print a one-line summary to stderr");
  cmd->footer(
      "Triangle list: '#' starts a comment; every other non-blank line holds three vertices\n"
      "of 'x y z r g b', of 'x y z r g b a' or of 'x y z w r g b u v' (one form a list):\n"
      "a the alpha in [0, 1] (0 transparent; round(a * 255), half to even); x, y in pixels (y "
      "down,\n"
      "origin top-left; they must snap into [-2048, 2048), or [-1024, 1024) at S = 4), z\n"
      "window depth in [0, 1], r g b in 0..255, w > 0 the clip-space w, u v texture\n"
      "coordinates (texel (i, j) of a WxH texture centred at ((i + 1/2) / W, (j + 1/2) / H),\n"
      "v down the image); decimals and exponents are exact (round half to even: x, y to S\n"
      "bits, z to Q1.30, r g b to Q8.8, w to Q16.16, u v times the texture's side to 2^-16).\n"
      "Depth test LESS against a cleared depth of 1.0 (D16), no culling, black background\n"
      "(--background),"
      "Gouraud shading, textured with --texture (nearest, repeat, modulate by default).\n"
      "Lines with a: a triangle whose three a are 1 is opaque; the others blend (--blend,\n"
      "default alpha): alpha a*src + (1-a)*dst, add a*src + dst (saturated), multiply\n"
      "src*dst, opaque src; exact, rounded to nearest (docs/contract.md rule 14). Translucent\n"
      "triangles are depth-tested but write no depth: list them back to front.\n\n" +
      format_list());
  return cmd;
}

struct RunRaw {
  RawOptions base;
  std::string config_file;  ///< --config: read into the options once the command line is parsed
  std::string size;
  std::map<std::string, std::string> display;  ///< run_config keys given on the command line
  bool backlight_active_low = false;
  bool overclock = false;
  std::string render_cost;
  std::optional<fxr::host_sim::VideoMatrix> video_matrix;
};

/// Checks a display setting with the same validator the config file uses.
CLI::Validator display_setting_check(const std::string& key) {
  return CLI::Validator(
      [key](std::string& text) {
        fxr::tools::DisplaySettings scratch;
        std::string error;
        return fxr::tools::set_display_setting(key, text, &scratch, &error) ? std::string() : error;
      },
      "", key);
}

void add_display_options(CLI::App* cmd, RunRaw* raw) {
  struct Opt {
    const char* key;
    const char* type;
    std::string help;
  };
  const Opt opts[] = {
      {"display", "NAME",
       "Panel (st7789, st7789-240x240, st7789-170x320, ili9341, st7735r, st7735s-80x160, "
       "gc9a01, ssd1351, ili9488, ili9486, st7796s, ssd0323, ssd1306, sh1106, ...), mipi-dbi "
       "(with --firmware and --size), gud, file, fbdev:/dev/fbN or drm:/dev/dri/cardN (a panel "
       "the kernel's driver owns), or window (the default panel in a live window). Default: "
       "simulated " +
           std::string(fxr::tools::kDefaultRunDisplay)},
      {"spi", "DEV", "A real panel on this spidev node (/dev/spidev0.0); without it: simulated"},
      {"dc", "CHIP:LINE", "D/C line of a real panel (gpiochip0:24)"},
      {"reset", "CHIP:LINE", "Reset line (gpiochip0:25); none: software reset"},
      {"backlight", "CHIP:LINE", "Backlight line (gpiochip0:18)"},
      {"cs", "CHIP:LINE", "Chip select as a GPIO (only if the SPI controller does not drive it)"},
      {"spi-mode", "0..3",
       "SPI mode (default " + std::to_string(fxr::tools::kDefaultSpiMode) +
           "; CS-less ST7789 modules need 3)"},
      {"speed", "HZ",
       "SPI clock: Hz, or with a unit: 62.5MHz, 500kHz (default: the controller's datasheet "
       "write clock limit, e.g. 62.5 MHz ST7789, 10 MHz ILI9341, 20 MHz SSD1351; else " +
           std::to_string(fxr::hal::kDefaultSpiClockHz) + " Hz). Above the limit: a warning"},
      {"rotate", "DEG", "Panel rotation: 0, 90, 180 or 270"},
      {"usb", "VID:PID|BUS/ADDR", "Which GUD display (--display gud): 1d50:614d or 1/5"},
      {"firmware", "FILE.bin",
       "--display mipi-dbi: the panel-mipi-dbi init file (the kernel's format; mipi-dbi-cmd "
       "makes one)"},
  };
  for (const Opt& o : opts) {
    cmd->add_option(std::string("--") + o.key, raw->display[o.key], o.help)
        ->type_name(o.type)
        ->check(display_setting_check(o.key));
  }
  cmd->add_flag("--backlight-active-low", raw->backlight_active_low,
                "The backlight is on when its line is low");
  cmd->add_flag("--overclock", raw->overclock,
                "--speed above the controller's write clock limit is meant: no warning");
}

CLI::App* add_run(CLI::App& app, fxr::tools::RunOptions* o, RunRaw* raw) {
  CLI::App* cmd = app.add_subcommand(
      "run", "The main job: render a scene to a display (default: simulated ST7789 240x240)");
  add_display_options(cmd, raw);
  const fxr::host_sim::RenderCost default_cost;
  cmd->add_option("--config", raw->config_file,
                  "Options file: 'key = value' lines, the keys the long options without '--' "
                  "(frames = 2, display = st7789, no-video = true), '#' comments; "
                  "command-line options win")
      ->type_name("FILE")
      ->configurable(false);
  cmd->add_option("--scene", o->scene, scene_help("Scene"))->capture_default_str();
  cmd->add_option("--frames", o->frames, "Number of frames, 1..100000")
      ->check(CLI::Range(1, 100000).description(""))
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--out", o->out_dir,
                  "Output folder for simulated panels and files (created if missing)")
      ->type_name("DIR")
      ->capture_default_str();
  cmd->add_flag("--full-frames", o->full_frames, "No damage tracking: send every frame whole");
  cmd->add_flag("--window", o->window,
                "Also show the glass (a simulated panel's, or --display file's frames) in a live "
                "window, magnified (SDL2); closing it ends the run");
  cmd->add_option("--zoom", o->zoom, "The window's magnification")
      ->check(CLI::Range(1, fxr::tools::kMaxWindowZoom).description(""))
      ->type_name("N")
      ->capture_default_str();
  add_profile_option(cmd, &o->subpixel_bits);
  cmd->add_option("--band-height", o->band_height,
                  "Render and send in bands of N rows (same picture; default: whole frame, or "
                  "1/8 of it rounded up to 8 rows on a real display with 2 band buffers)")
      ->check(CLI::Range(1, 2048).description(""))
      ->type_name("N");
  CLI::Option* no_video = cmd->add_flag(
      "--no-video", [o](int64_t) { o->video = false; }, "Do not write video.y4m");
  add_video_matrix_option(cmd, &raw->video_matrix,
                          "the core's 4:2:0 encoder; players show its chroma wrong")
      ->excludes(no_video);
  cmd->add_option("--band-buffers", o->band_buffers,
                  "Band buffers: 2 renders the next band while this one is sent (simulated "
                  "panels: DMA, modelled; SPI panels and GUD: a sender thread), 1 sends after "
                  "rendering; real displays use at most 2 (default " +
                      std::to_string(fxr::tools::kDefaultBandBuffers) + ", GUD " +
                      std::to_string(fxr::tools::kDefaultGudBandBuffers) + ")")
      ->check(CLI::Range(1, 8).description(""))
      ->type_name("N");
  cmd->add_option("--render-cost", raw->render_cost,
                  "Simulated panels: render time model in ns, per band, per pixel, per fragment "
                  "and (optional, else 0) per vertex, per triangle set up (default " +
                      std::to_string(default_cost.per_band_ns) + "," +
                      std::to_string(default_cost.per_pixel_ns) + "," +
                      std::to_string(default_cost.per_fragment_ns) + "," +
                      std::to_string(default_cost.per_vertex_ns) + "," +
                      std::to_string(default_cost.per_triangle_ns) +
                      ": a Cortex-M4 at 168 MHz, from the boards' instruction counts)")
      ->check(CLI::Validator(
          [](std::string& text) {
            fxr::host_sim::RenderCost cost;
            std::string error;
            return fxr::tools::parse_render_cost(text, &cost, &error) ? std::string() : error;
          },
          "", "render-cost"))
      ->type_name("B,P,F[,V,T]");
  cmd->add_option("--size", raw->size,
                  "Frame size for --display file (default " +
                      frame_size_text(fxr::tools::kDefaultFileSize) +
                      "); the visible size for --display mipi-dbi; fbdev:/drm: take the device's, "
                      "a --size must match it")
      ->check(kFrameSizeCheck)
      ->type_name("WxH");
  add_format_options(cmd, &raw->base, &o->dither);
  cmd->footer(
      "--format applies to --display file (a panel has its own wire format).\n"
      "Real SPI panel: fxr run --display st7789 --spi /dev/spidev0.0 --dc gpiochip0:24 \\\n"
      "  --reset gpiochip0:25 --backlight gpiochip0:18 --speed 62500000 --rotate 90\n"
      "GUD USB display: fxr run --display gud [--usb 1d50:614d]\n"
      "Any MIPI-DBI panel from its init file: fxr run --display mipi-dbi --firmware panel.bin "
      "--size 240x320\n"
      "Panel driven by the kernel (panel-mipi-dbi, fbtft): fxr run --display drm:/dev/dri/card0\n"
      "  (dumb buffer + DIRTYFB damage clips) or --display fbdev:/dev/fb1 (mmap); the size and\n"
      "  pixel format (RGB565 or XRGB8888) are the device's\n"
      "Live window: fxr run --display window (or --display ili9341 --window --zoom 2)\n\n" +
      format_list());
  return cmd;
}

void convert_run(const RunRaw& raw, CLI::App* cmd, fxr::tools::RunOptions* o) {
  if (!raw.size.empty()) {
    FrameSize size;
    static_cast<void>(fxr::tools::parse_frame_size(raw.size, &size));
    o->size = size;
  }
  if (cmd->count("--format") > 0) {
    FormatId format{};
    static_cast<void>(fxr::tools::parse_format(raw.base.format, &format));
    o->format = format;
  }
  for (const auto& [key, value] : raw.display) {
    if (cmd->count("--" + key) > 0) {
      std::string error;  // validated by display_setting_check
      static_cast<void>(fxr::tools::set_display_setting(key, value, &o->display, &error));
    }
  }
  if (raw.backlight_active_low) {
    o->display.backlight_active_low = true;
  }
  if (raw.overclock) {
    o->display.overclock = true;
  }
  if (raw.video_matrix) {
    o->video_matrix = *raw.video_matrix;
  }
  if (!raw.render_cost.empty()) {
    std::string error;  // validated by the option's check
    static_cast<void>(fxr::tools::parse_render_cost(raw.render_cost, &o->render_cost, &error));
  }
}

struct RenderRaw {
  RawOptions base;
  std::string size;
  std::string shading;
  bool format_given = false;
};

CLI::App* add_render(CLI::App& app, fxr::tools::RenderOptions* o, RenderRaw* raw) {
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a 3D scene (built-in, JSON file, or a mesh file for a quick look)");
  cmd->add_option("SCENE", o->scene, scene_help("Scene"))->required();
  cmd->add_option("-o,--output", o->output,
                  ".png or .ppm (with --frames N: name_000.png ...), or a .y4m video")
      ->required()
      ->type_name("OUT");
  cmd->add_option("--frames", o->frames, "Number of frames, 1..100000")
      ->check(CLI::Range(1, 100000).description(""))
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--first-frame", o->first_frame,
                  "Animation frame to start at (frames are numbered 0..4294967295)")
      ->type_name("K");
  cmd->add_option("--size", raw->size, "Override the scene's frame size")
      ->check(kFrameSizeCheck)
      ->type_name("WxH");
  cmd->add_option("--shading", raw->shading, "Override the scene's shading model")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}).description(""))
      ->type_name("flat|gouraud|phong");
  add_format_options(cmd, &raw->base, &o->dither);
  add_video_matrix_option(cmd, &o->video_matrix,
                          "the bytes of --format ycgco420 or ycgco444, the default with those "
                          "formats; players show its chroma wrong");
  cmd->add_flag("--perspective", o->perspective_correct, "Perspective-correct interpolation");
  CLI::Option* reference = add_reference_flag(cmd, &o->reference);
  CLI::Option* raytrace =
      cmd->add_flag("--raytrace", o->raytrace,
                    "Ray trace with the reference (BVH, shadow rays to every light, soft for a "
                    "light with a radius; mirror reflection and refraction by the materials; "
                    "per-pixel lighting, perspective-correct, unsnapped), whole frame; formats "
                    "as --reference")
          ->excludes(reference);
  // It lights every pixel from the exact geometry: shading, perspective and the snapping
  // profile would be ignored, so they are usage errors with it.
  for (const char* ignored : {"--shading", "--perspective"}) {
    raytrace->excludes(cmd->get_option(ignored));
  }
  raytrace->excludes(add_profile_option(cmd, &o->subpixel_bits));
  cmd->add_option("--max-depth", o->max_depth,
                  "With --raytrace: bounces of reflection and refraction after the primary ray, "
                  "0.." +
                      std::to_string(fxr::reference::kMaxRaytraceDepth) + " (0: no secondary rays)")
      ->check(CLI::Range(0, fxr::reference::kMaxRaytraceDepth).description(""))
      ->needs(raytrace)
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--shadow-samples", o->shadow_samples,
                  "With --raytrace: shadow rays per area light (a light with a radius) and hit, "
                  "1.." +
                      std::to_string(fxr::reference::kMaxShadowSamples))
      ->check(CLI::Range(1, fxr::reference::kMaxShadowSamples).description(""))
      ->needs(raytrace)
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--band-height", o->band_height,
                  "Render in bands of N rows (same bytes; default: whole frame)")
      ->check(CLI::Range(1, 2048).description(""))
      ->type_name("N");
  cmd->add_flag("-v,--verbose", o->verbose, "Print a one-line summary to stderr");
  cmd->footer(format_list());
  return cmd;
}

/// --size and --shading, when given, as the typed overrides of a scene command's options
/// (CLI11 validated both texts, so the conversions cannot fail).
template <class Options>
void convert_scene_overrides(const std::string& size_text, const std::string& shading_text,
                             Options* o) {
  if (!size_text.empty()) {
    FrameSize size;
    static_cast<void>(fxr::tools::parse_frame_size(size_text, &size));
    o->size = size;
  }
  if (!shading_text.empty()) {
    o->shading = shade_model_of(shading_text);
  }
}

void convert_render(const RenderRaw& raw, CLI::App* cmd, fxr::tools::RenderOptions* o) {
  convert_scene_overrides(raw.size, raw.shading, o);
  if (cmd->count("--format") > 0) {
    FormatId format{};
    static_cast<void>(fxr::tools::parse_format(raw.base.format, &format));
    o->format = format;
  }
}

CLI::App* add_convert(CLI::App& app, fxr::tools::ConvertOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "convert", "Write a mesh or a texture as a C++ header of constexpr arrays for flash");
  cmd->add_option("MESH", o->mesh,
                  "A .obj, .stl, .ply, .gltf or .glb file, or torus-2304; or an image (.png, "
                  ".ppm, .pgm, at most 1024x1024) for a texture")
      ->required();
  cmd->add_option("--texel-format", o->texel_format,
                  "Images: the texture's texel format (index8 and index4 quantise to a palette)")
      ->check(CLI::IsMember({"rgb565", "argb1555", "argb4444", "rgb888", "rgba8888", "gray8",
                             "index8", "index4"})
                  .description(""))
      ->type_name("rgb565|argb1555|argb4444|rgb888|rgba8888|gray8|index8|index4")
      ->capture_default_str();
  cmd->add_option("--header", o->header, "The header to write (.hpp)")->required();
  cmd->add_option("--name", o->name,
                  "Identifier prefix (default: from the file's stem, stanford-bunny.obj -> "
                  "stanford_bunny)");
  cmd->add_option("--namespace", o->name_space, "C++ namespace for the arrays");
  add_profile_option(cmd, &o->subpixel_bits);
  cmd->add_option("--crease-angle", o->crease_angle_degrees,
                  "Degrees: sharper edges keep one normal per face (0 flat, 180 smooth)")
      ->check(number_range(0.0, 180.0))
      ->capture_default_str();
  cmd->add_flag("--vertex-colours", o->vertex_colours,
                "Keep the mesh file's vertex colours (e.g. an `fxr bake` PLY) as <name>_colors, "
                "to draw unlit; a file without them is an error");
  return cmd;
}

CLI::App* add_bake(CLI::App& app, fxr::tools::BakeOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "bake",
      "Solve the scene's diffuse light transport (radiosity) and write the subdivided mesh with "
      "a colour per vertex as a PLY file");
  cmd->add_option("SCENE", o->scene,
                  "A .json scene file whose materials give an emission (SCENE_FORMAT.md)")
      ->required();
  cmd->add_option("-o,--output", o->output, "The .ply file to write")->required();
  cmd->add_option("--max-edge", o->max_edge, "Longest patch edge, scene units")
      ->check(number_range(1e-6, 16384.0))
      ->capture_default_str();
  cmd->add_option("--max-patches", o->max_patches, "Refuse a subdivision into more patches")
      ->check(CLI::Range(1u, 1000000u))
      ->capture_default_str();
  cmd->add_option("--samples", o->source_samples,
                  "Points per edge on a shooting patch (the square of it per patch)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--visibility-samples", o->target_samples,
                  "Visibility rays per point: the square of this, to points on the receiver")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the sample points")->capture_default_str();
  cmd->add_option_function<std::string>(
         "--form-factors", [o](const std::string& method) { o->hemicube = method == "hemicube"; },
         "How form factors are found: raycast (rays on a BVH, the sample options above) or "
         "hemicube (each shooting patch's hemicube drawn by the fixed-point core's z-buffer)")
      ->check(CLI::IsMember({"raycast", "hemicube"}))
      ->default_str("raycast");
  cmd->add_option("--hemicube-resolution", o->hemicube_resolution,
                  "With --form-factors hemicube: pixels on a side of the top face (even)")
      ->check(CLI::Range(8, 2048))
      ->check(CLI::Validator(
          [](std::string& text) {
            return std::stoi(text) % 2 == 0 ? std::string()
                                            : "a side face is half the top face: give an even "
                                              "number, got " +
                                                  text;
          },
          "", "even"))
      ->capture_default_str();
  cmd->add_option("--tolerance", o->tolerance,
                  "Stop when the unshot power is below this fraction of the emitted power")
      ->check(number_range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--max-iterations", o->max_iterations, "Stop after this many shots")
      ->check(CLI::Range(1u, 10000000u))
      ->capture_default_str();
  cmd->add_option("--exposure", o->exposure,
                  "Radiosity to colour: 255 * min(1, exposure * B) per channel")
      ->check(number_range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_flag("--ascii", o->ascii, "Write ASCII PLY instead of binary little-endian");
  return cmd;
}

/// Scene mode: the vertex stage's limits, by default its documented bounds
/// (fxr/compare/vertex_bounds.hpp, the README's table).
void add_vertex_bound_options(CLI::App* cmd, fxr::tools::CompareOptions* o) {
  namespace c = fxr::compare;
  auto bound = [](double b64, double b32) {
    std::ostringstream text;
    text << " (default: the profile's documented bound, " << b64 << ", or " << b32
         << " with --profile 32)";
    return text.str();
  };
  struct Limit {
    const char* name;
    std::optional<double>* value;
    std::string help;
  };
  const Limit limits[] = {
      {"--max-position-error", &o->max_position_error,
       "Scene mode: largest vertex position error, subpixels" +
           bound(c::kVertexBounds64.position, c::kVertexBounds32.position)},
      {"--max-position-error-on-screen", &o->max_position_error_on_screen,
       "Scene mode: the same over vertices inside the frame" +
           bound(c::kVertexBounds64.position_on_screen, c::kVertexBounds32.position_on_screen)},
      {"--max-vertex-colour-error", &o->max_vertex_colour_error,
       "Scene mode: largest lit vertex colour error, LSB" +
           bound(c::kVertexBounds64.colour, c::kVertexBounds32.colour)},
      {"--max-vertex-depth-error", &o->max_vertex_depth_error,
       "Scene mode: largest vertex window depth error, D16 LSB" +
           bound(c::kVertexBounds64.depth, c::kVertexBounds32.depth)},
  };
  for (const Limit& l : limits) {
    std::optional<double>* value = l.value;
    cmd->add_option_function<double>(
           l.name, [value](double v) { *value = v; }, l.help)
        ->type_name("X")
        ->check(kThresholdCheck);
  }
}

/// compare's two modes exclude each other, and an option of one mode needs it: nothing given
/// on the command line is silently ignored.
void add_compare_conflicts(CLI::App* cmd) {
  CLI::Option* scene = cmd->get_option("--scene");
  for (const char* image_only : {"A", "B", "--heatmap"}) {
    cmd->get_option(image_only)->excludes(scene);
  }
  for (const char* scene_only :
       {"--frame", "--profile", "--max-position-error", "--max-position-error-on-screen",
        "--max-vertex-colour-error", "--max-vertex-depth-error", "--max-coverage-mismatch",
        "--max-depth-error", "--raycast"}) {
    cmd->get_option(scene_only)->needs(scene);
  }
  cmd->get_option("--max-raycast-mismatch")->needs(cmd->get_option("--raycast"));
  // --bit-exact sets every limit it knows to 0.
  CLI::Option* bit_exact = cmd->get_option("--bit-exact");
  for (const char* limit : {"--max-channel-error", "--max-coverage-mismatch", "--max-depth-error",
                            "--max-differing-pixels", "--min-psnr"}) {
    cmd->get_option(limit)->excludes(bit_exact);
  }
}

CLI::App* add_compare(CLI::App& app, fxr::tools::CompareOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "Compare two images, or the core against the reference on a scene");
  cmd->add_option("A", o->a, "First image (.png, .ppm, .pgm)");
  cmd->add_option("B", o->b, "Second image");
  cmd->add_option("--scene", o->scene,
                  scene_help("Core vs floating-point reference, stage by stage, on a scene") +
                      " (the pinwheel: its triangles through both rasterizers, 240x240)");
  cmd->add_option("--frame", o->frame, "Animation frame of --scene")->capture_default_str();
  add_profile_option(cmd, &o->subpixel_bits);
  cmd->add_option("--json", o->json, "Also write the report as JSON");
  cmd->add_option("--heatmap", o->heatmap, "Write a diff heat map (images)");
  // Thresholds are finite and >= 0 (kThresholdCheck): no value switches a check off; a
  // check is off only while its option is not given (the ones without a default).
  cmd->add_option("--max-channel-error", o->thresholds.max_channel_error,
                  "Largest allowed channel error, LSB (255: any)")
      ->check(kThresholdCheck)
      ->capture_default_str();
  cmd->add_option("--max-coverage-mismatch", o->thresholds.max_coverage_mismatches,
                  "Largest allowed count of coverage mismatches")
      ->check(kThresholdCheck)
      ->capture_default_str();
  cmd->add_option("--max-depth-error", o->thresholds.max_depth_error,
                  "Largest allowed D16 depth error, LSB")
      ->check(kThresholdCheck)
      ->capture_default_str();
  cmd->add_option("--max-differing-pixels", o->thresholds.max_differing_pixels,
                  "Largest allowed count of differing pixels (default: not checked)")
      ->check(kThresholdCheck);
  cmd->add_option("--min-psnr", o->thresholds.min_psnr_db,
                  "Smallest allowed PSNR in dB (default: not checked)")
      ->check(kThresholdCheck);
  add_vertex_bound_options(cmd, o);
  cmd->add_flag("--raycast", o->raycast,
                "Scene mode: also check the core's z-buffer visibility against ray casting "
                "(BVH, one ray per pixel centre): the triangle kept per pixel, allowed to "
                "differ only where the two depths are within 2 D16 LSB");
  cmd->add_option("--max-raycast-mismatch", o->max_raycast_mismatches,
                  "With --raycast: largest allowed count of unexplained visibility mismatches")
      ->check(kThresholdCheck)
      ->capture_default_str();
  cmd->add_flag("--bit-exact", o->thresholds.bit_exact, "Any difference fails");
  add_compare_conflicts(cmd);
  cmd->footer("Exit status: 0 within the thresholds, 1 beyond them, 2 on an error.");
  return cmd;
}

struct BenchRaw {
  std::string size;
  std::string shading;
  std::string format = fxr::tools::format_info(fxr::tools::BenchOptions{}.format).name;
};

CLI::App* add_bench(CLI::App& app, fxr::tools::BenchOptions* o, BenchRaw* raw) {
  CLI::App* cmd = app.add_subcommand(
      "bench", "Render a scene N times into memory only and print counts (for callgrind)");
  cmd->add_option("SCENE", o->scene, scene_help("Scene"))->required();
  cmd->add_option("--frames", o->frames, "Number of frames, 1..100000")
      ->check(CLI::Range(1, 100000).description(""))
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--first-frame", o->first_frame,
                  "Animation frame to start at (frames are numbered 0..4294967295)")
      ->type_name("K");
  cmd->add_option("--size", raw->size, "Override the scene's frame size")
      ->check(kFrameSizeCheck)
      ->type_name("WxH");
  cmd->add_option("--shading", raw->shading, "Override the scene's shading model")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}).description(""))
      ->type_name("flat|gouraud|phong");
  cmd->add_option("--format", raw->format, "Pixel format of the band buffers")
      ->check(CLI::IsMember(format_names()).description(""))
      ->type_name("F")
      ->capture_default_str();
  cmd->add_flag("--dither", o->dither, "Ordered 8x8 Bayer dithering");
  cmd->add_flag("--perspective", o->perspective_correct, "Perspective-correct interpolation");
  cmd->add_option("--band-height", o->band_height, "Render in bands of N rows (default: whole)")
      ->check(CLI::Range(1, 2048).description(""))
      ->type_name("N");
  cmd->add_flag("--compact", o->compact,
                "The compact banded renderer: per-vertex band bytes and a vertex cache "
                "(bands of 8 rows unless --band-height)");
  cmd->add_flag("--hash", o->hash, "Print a hash of every band's bytes (costs instructions)");
  add_profile_option(cmd, &o->subpixel_bits);
  return cmd;
}

void convert_bench(const BenchRaw& raw, fxr::tools::BenchOptions* o) {
  convert_scene_overrides(raw.size, raw.shading, o);
  static_cast<void>(fxr::tools::parse_format(raw.format, &o->format));
}

/// Both texts were validated by CLI11, so these conversions cannot fail.
void convert(const RawOptions& raw, FrameSize* size, FormatId* format) {
  static_cast<void>(fxr::tools::parse_frame_size(raw.size, size));
  static_cast<void>(fxr::tools::parse_format(raw.format, format));
}

/// The long option names of `cmd` ("--display", ...), --help included.
std::vector<std::string> long_option_names(const CLI::App* cmd) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : cmd->get_options()) {
    for (const std::string& n : opt->get_lnames()) {
      names.push_back("--" + n);
    }
  }
  return names;
}

/// After a usage error: the nearest subcommand to a misspelt one, and the nearest option to
/// each unknown one ("" when nothing is close), as the scene-file errors suggest keys.
std::string typo_hints(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') {
    return "";
  }
  const std::string given = argv[1];
  const CLI::App* cmd = nullptr;
  std::vector<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands({})) {
    commands.push_back(sub->get_name());
    if (sub->get_name() == given) {
      cmd = sub;
    }
  }
  if (cmd == nullptr) {
    const std::string near = fxr::tools::nearest_name(given, commands);
    return "fxr: '" + given + "' is not a command" +
           (near.empty() ? "" : "; did you mean '" + near + "'?") + "\n";
  }
  std::string hints;
  const std::vector<std::string> names = long_option_names(cmd);
  for (int i = 2; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--") {
      break;
    }
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      continue;
    }
    arg = arg.substr(0, arg.find('='));
    if (std::find(names.begin(), names.end(), arg) != names.end()) {
      continue;
    }
    const std::string near = fxr::tools::nearest_name(arg, names);
    hints.append("fxr ").append(given).append(": unknown option '").append(arg).append("'");
    if (near.empty()) {
      hints.append(" (fxr ").append(given).append(" --help lists them)\n");
    } else {
      hints.append("; did you mean '").append(near).append("'?\n");
    }
  }
  return hints;
}

/// The exit status once stdout and stderr are flushed: a write that failed on either (a full
/// disk, /dev/full, a closed pipe) makes a successful `status` `error_status`, with a message
/// (on stderr, if stderr still works). Without this, output lost at exit would exit 0.
int finish_output(int status, int error_status) {
  errno = 0;
  std::cout.flush();  // through to stdout's FILE (synced with stdio): its fflush reports
  const bool flush_failed = std::fflush(stdout) != 0 || !std::cout;
  const int flush_errno = errno;
  const bool out_failed = flush_failed || std::ferror(stdout) != 0;
  if (out_failed) {
    std::cerr << "fxr: cannot write to standard output"
              << (flush_errno != 0 ? std::string(": ") + std::strerror(flush_errno) : std::string())
              << "\n";
  }
  std::cerr.flush();
  const bool err_failed = std::fflush(stderr) != 0 || !std::cerr || std::ferror(stderr) != 0;
  return (out_failed || err_failed) && status == 0 ? error_status : status;
}

/// `*output_error_status`: the exit status of a failed write to stdout (compare: 2, its error
/// status; the other commands: 1).
int run_cli(int argc, char** argv, int* output_error_status) {
  CLI::App app("fxr: fixed-point triangle rasterizer for small displays (host tool)", "fxr");
  app.set_version_flag("--version", std::string("fxr ") + FXR_VERSION_STRING);
  app.require_subcommand(1);
  fxr::tools::RasterOptions raster_options;
  fxr::tools::RunOptions run_options;
  RawOptions raster_raw;
  RunRaw run_raw;
  CLI::App* raster = add_raster(app, &raster_options, &raster_raw);
  CLI::App* run = add_run(app, &run_options, &run_raw);
  fxr::tools::RenderOptions render_options;
  RenderRaw render_raw;
  CLI::App* render = add_render(app, &render_options, &render_raw);
  fxr::tools::ConvertOptions convert_options;
  CLI::App* convert_cmd = add_convert(app, &convert_options);
  fxr::tools::CompareOptions compare_options;
  CLI::App* compare_cmd = add_compare(app, &compare_options);
  fxr::tools::BenchOptions bench_options;
  BenchRaw bench_raw;
  CLI::App* bench_cmd = add_bench(app, &bench_options, &bench_raw);
  fxr::tools::BakeOptions bake_options;
  CLI::App* bake_cmd = add_bake(app, &bake_options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11's messages quote the values as given: each line escaped and cut like every echo
    // of user input (a value can be 128 KB of anything).
    std::ostringstream message;
    const int status = app.exit(e, std::cout, message);
    std::istringstream lines(message.str());
    for (std::string line; std::getline(lines, line);) {
      std::cerr << fxr::host_sim::echo_input(line, kCliMessageBytes) << "\n";
    }
    if (status == 0) {
      return 0;  // help and version
    }
    std::cerr << typo_hints(app, argc, argv);
    return 2;  // usage errors
  }
  if (raster->parsed()) {
    convert(raster_raw, &raster_options.size, &raster_options.format);
    return fxr::tools::run_raster(raster_options, std::cerr);
  }
  if (run->parsed()) {
    std::string config_error;
    if (!run_raw.config_file.empty() &&
        !fxr::tools::apply_config_file(run, run_raw.config_file, &config_error)) {
      std::cerr << "fxr run: --config " << config_error << "\n";
      return 1;
    }
    convert_run(run_raw, run, &run_options);
    return fxr::tools::run_main_job(run_options, std::cout, std::cerr, isatty(2) != 0);
  }
  if (render->parsed()) {
    convert_render(render_raw, render, &render_options);
    return fxr::tools::run_render(render_options, std::cout, std::cerr, isatty(2) != 0);
  }
  if (compare_cmd->parsed()) {
    *output_error_status = 2;
    return fxr::tools::run_compare(compare_options, std::cout, std::cerr);
  }
  if (bench_cmd->parsed()) {
    convert_bench(bench_raw, &bench_options);
    return fxr::tools::run_bench(bench_options, std::cout, std::cerr);
  }
  if (convert_cmd->parsed()) {
    return fxr::tools::run_convert(convert_options, std::cout, std::cerr);
  }
  if (bake_cmd->parsed()) {
    bake_options.progress_bar = isatty(2) != 0;
    return fxr::tools::run_bake(bake_options, std::cerr);
  }
  return 2;  // unreachable: require_subcommand(1)
}

}  // namespace

int main(int argc, char** argv) {
  // The commands report their errors as statuses; only running out of memory (or a bug)
  // throws, and that must still end in a message and an exit status, not std::terminate.
  int output_error_status = 1;
  try {
    const int status = run_cli(argc, argv, &output_error_status);
    return finish_output(status, output_error_status);
  } catch (const std::exception& e) {
    std::cerr << "fxr: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "fxr: internal error\n";
  }
  return finish_output(1, 1);
}
