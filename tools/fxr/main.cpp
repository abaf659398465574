// The `fxr` command: CLI wiring only. Each subcommand lives in its own file and takes a
// plain options struct, so the commands are usable (and testable) without CLI11.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "format_dispatch.hpp"
#include "frame_size.hpp"
#include "fxr_tools/version.hpp"
#include "raster_command.hpp"
#include "run_command.hpp"

namespace {

using fxr::tools::FormatId;
using fxr::tools::FrameSize;

const CLI::Validator kFrameSizeCheck(
    [](std::string& text) {
      FrameSize size;
      return fxr::tools::parse_frame_size(text, &size)
                 ? std::string()
                 : "expected WxH with each side 1..2048, got '" + text + "'";
    },
    "", "frame size");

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

/// Option texts that main() converts once CLI11 has validated them.
struct RawOptions {
  std::string size = "240x240";
  std::string format = "rgb565";
};

void add_format_options(CLI::App* cmd, RawOptions* raw, bool* dither) {
  cmd->add_option("--format", raw->format, "Output pixel format (see the list below)")
      ->check(CLI::IsMember(format_names()).description(""))
      ->type_name("F")
      ->capture_default_str();
  cmd->add_flag("--dither", *dither, "Ordered 8x8 Bayer dithering (no effect on 8-bit formats)");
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
  cmd->add_option("--subpixel-bits", o->subpixel_bits, "Snap x, y to S fraction bits, 4..8")
      ->check(CLI::Range(4, 8).description(""))
      ->type_name("S")
      ->capture_default_str();
  cmd->add_flag("-v,--verbose", o->verbose, "Print a one-line summary to stderr");
  cmd->footer(
      "Triangle list: '#' starts a comment; every other non-blank line holds three vertices\n"
      "of 'x y z r g b': x, y in pixels (y down, origin top-left; they must snap into\n"
      "[-2048, 2048)), z window depth in [0, 1], r g b in 0..255; decimals and exponents\n"
      "are exact (round half to even: x, y to S bits, z to Q1.30, r g b to Q8.8).\n"
      "Depth test LESS against a cleared depth of 1.0 (D16), no culling, black background,\n"
      "Gouraud shading.\n\n" +
      format_list());
  return cmd;
}

CLI::App* add_run(CLI::App& app, fxr::tools::RunOptions* o, RawOptions* raw) {
  CLI::App* cmd = app.add_subcommand("run", "Render the demo animation into PNG files");
  cmd->add_option("--frames", o->frames, "Number of frames, 1..100000")
      ->check(CLI::Range(1, 100000).description(""))
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--out", o->out_dir, "Output directory (created if missing)")
      ->type_name("DIR")
      ->capture_default_str();
  cmd->add_option("--size", raw->size, "Frame size in pixels, each side 1..2048")
      ->check(kFrameSizeCheck)
      ->type_name("WxH")
      ->capture_default_str();
  add_format_options(cmd, raw, &o->dither);
  cmd->footer(format_list());
  return cmd;
}

/// Both texts were validated by CLI11, so these conversions cannot fail.
void convert(const RawOptions& raw, FrameSize* size, FormatId* format) {
  static_cast<void>(fxr::tools::parse_frame_size(raw.size, size));
  static_cast<void>(fxr::tools::parse_format(raw.format, format));
}

int run_cli(int argc, char** argv) {
  CLI::App app("fxr: fixed-point triangle rasterizer for small displays (host tool)", "fxr");
  app.set_version_flag("--version", std::string("fxr ") + FXR_VERSION_STRING);
  app.require_subcommand(1);
  fxr::tools::RasterOptions raster_options;
  fxr::tools::RunOptions run_options;
  RawOptions raster_raw;
  RawOptions run_raw;
  CLI::App* raster = add_raster(app, &raster_options, &raster_raw);
  CLI::App* run = add_run(app, &run_options, &run_raw);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // help and version exit 0, usage errors 2
  }
  if (raster->parsed()) {
    convert(raster_raw, &raster_options.size, &raster_options.format);
    return fxr::tools::run_raster(raster_options, std::cerr);
  }
  if (run->parsed()) {
    convert(run_raw, &run_options.size, &run_options.format);
    return fxr::tools::run_demo(run_options, std::cout, std::cerr);
  }
  return 2;  // unreachable: require_subcommand(1)
}

}  // namespace

int main(int argc, char** argv) {
  // The commands report their errors as statuses; only running out of memory (or a bug)
  // throws, and that must still end in a message and an exit status, not std::terminate.
  try {
    return run_cli(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "fxr: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "fxr: internal error\n";
  }
  return 1;
}
