#include "run_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>
#include <vector>

#include "frame_renderer.hpp"
#include "fxr/app/demo_scene.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "fxr/host_sim/panels/simulated_display.hpp"
#include "fxr/host_sim/y4m.hpp"
#include "progress_bar.hpp"
#include "render_command.hpp"
#include "run_display.hpp"
#include "scene_source.hpp"

namespace fxr::tools {
namespace {

using Clock = std::chrono::steady_clock;

Status make_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    return Status::error(dir + ": cannot create the directory: " + ec.message());
  }
  return Status();
}

/// What is drawn: a 3D scene through the mesh pipeline, or the firmware's screen-space
/// pinwheel demo (firmware/app), which the bare-metal boards render too.
class FrameSource {
 public:
  Status load(const std::string& name, int32_t width, int32_t height) {
    width_ = width;
    height_ = height;
    if (name == "pinwheel") {
      return Status();
    }
    scene::Scene desc;
    Status s = load_scene_by_name(name, &desc);
    if (!s.ok()) {
      return s;
    }
    desc.width = width;
    desc.height = height;
    std::string error;
    fixed_ = std::make_unique<scene::FixedScene>();
    if (!fixed_->load(desc, &error)) {
      return Status::error(name + ": " + error);
    }
    renderer_ = std::make_unique<scene::SceneRenderer>(*fixed_);
    return Status();
  }

  void prepare(uint32_t frame) {
    if (renderer_) {
      renderer_->prepare(frame);
    } else {
      vertices_.resize(app::kDemoMaxVertices);
      count_ = app::demo_frame(frame, width_, height_, vertices_.data(),
                               static_cast<uint32_t>(vertices_.size()));
    }
  }

  /// Clear the band and draw the frame into it.
  template <class Format>
  void draw_band(const RenderTarget<Format, DepthD16>& band, RasterStats* stats) const {
    if (renderer_) {
      renderer_->draw_band(band, stats);
      return;
    }
    clear_target(band, Rgb8{0, 0, 0});
    draw_triangles<app::kDemoSubpixelBits>(band, RasterState{}, vertices_.data(), count_ / 3,
                                           stats);
  }

  /// The whole frame for the `file` display, in any output format.
  Status render_file_frame(FormatId format, bool dither, int32_t band_height,
                           RenderedFrame* out) const {
    if (renderer_) {
      SceneRenderRequest r{renderer_.get(), width_, height_, format, dither, band_height};
      return render_scene_frame(r, out);
    }
    RenderRequest r;
    r.vertices = vertices_.data();
    r.vertex_count = count_;
    r.width = width_;
    r.height = height_;
    r.format = format;
    r.dither = dither;
    r.band_height = band_height;
    r.subpixel_bits = app::kDemoSubpixelBits;
    return render_frame(r, out);
  }

 private:
  int32_t width_ = 0;
  int32_t height_ = 0;
  std::unique_ptr<scene::FixedScene> fixed_;
  std::unique_ptr<scene::SceneRenderer> renderer_;
  std::vector<RasterVertex> vertices_;
  uint32_t count_ = 0;
};

/// Y4M frame (YCgCo 4:2:0) of an RGB888 or grey image, through the core's encoder.
std::vector<uint8_t> ycgco420_planes(const host_sim::Image& img) {
  const int32_t w = img.width;
  const int32_t h = img.height;
  const int32_t cw = (w + 1) / 2;
  const int32_t ch = (h + 1) / 2;
  std::vector<uint8_t> planes(static_cast<size_t>(w) * h + 2u * static_cast<size_t>(cw) * ch);
  std::vector<uint8_t> pending(3 * static_cast<size_t>(w));
  std::vector<uint8_t> row(3 * static_cast<size_t>(w));
  uint8_t* y = planes.data();
  uint8_t* cg = y + static_cast<size_t>(w) * h;
  uint8_t* co = cg + static_cast<size_t>(cw) * ch;
  Ycgco420Encoder enc(
      Ycgco420Planes{y, cg, co, static_cast<uint32_t>(w), static_cast<uint32_t>(cw)}, w, h,
      pending.data());
  for (int32_t j = 0; j < h; ++j) {
    for (int32_t i = 0; i < w; ++i) {
      for (int c = 0; c < 3; ++c) {
        row[3 * static_cast<size_t>(i) + c] =
            static_cast<uint8_t>(img.sample(i, j, img.channels == 3 ? c : 0));
      }
    }
    static_cast<void>(enc.push_row(j, row.data()));
  }
  return planes;
}

/// Render into the display's frame buffer, band by band in its wire format (present() sends).
template <class Format>
Status render_to_display(const FrameSource& source, hal::Display& display, int32_t band_height,
                         RasterStats* stats) {
  const int32_t w = display.width();
  const int32_t h = display.height();
  const int32_t rows = band_height <= 0 ? h : std::min(band_height, h);
  const uint32_t stride = Format::row_bytes(w, 0);
  std::vector<uint8_t> colour(static_cast<size_t>(stride) * rows);
  std::vector<uint16_t> depth(static_cast<size_t>(w) * rows);
  for (int32_t y0 = 0; y0 < h; y0 += rows) {
    RenderTarget<Format, DepthD16> band;
    band.frame_width = w;
    band.frame_height = h;
    band.band_y0 = y0;
    band.band_rows = std::min(rows, h - y0);
    band.plane[0] = colour.data();
    band.plane_stride[0] = stride;
    band.depth = depth.data();
    source.draw_band(band, stats);
    const hal::Status s =
        display.write_rect(hal::Rect{0, y0, w, band.band_rows}, colour.data(), stride);
    if (!s.ok()) {
      return Status::error(host_sim::describe(s, "write_rect"));
    }
  }
  return Status();
}

Status render_to_display(const FrameSource& source, hal::Display& display, int32_t band_height,
                         bool dither, RasterStats* stats) {
  switch (display.pixel_format()) {
    case hal::PixelFormat::kRgb565:
      return dither ? render_to_display<FormatRgb565<ByteOrder::kBigEndian, true>>(
                          source, display, band_height, stats)
                    : render_to_display<FormatRgb565<ByteOrder::kBigEndian, false>>(
                          source, display, band_height, stats);
    case hal::PixelFormat::kRgb666:
      return dither ? render_to_display<FormatRgb666<true>>(source, display, band_height, stats)
                    : render_to_display<FormatRgb666<false>>(source, display, band_height, stats);
    case hal::PixelFormat::kGray4:
    default:
      return dither ? render_to_display<FormatGray4<true>>(source, display, band_height, stats)
                    : render_to_display<FormatGray4<false>>(source, display, band_height, stats);
  }
}

constexpr uint32_t kMaxFailuresInARow = 3;

/// present(); on failure report it, recover() and send the same frame again (whole).
Status present_with_recovery(RunDisplay& display, std::ostream& err, uint32_t* failures) {
  for (;;) {
    Status s = display.present();
    if (s.ok()) {
      *failures = 0;
      return s;
    }
    err << s.message() << "\n";
    if (++*failures >= kMaxFailuresInARow) {
      return Status::error("fxr run: " + display.name() + ": " +
                           std::to_string(kMaxFailuresInARow) +
                           " failed frames in a row; giving up");
    }
    s = display.recover(err);
    if (!s.ok()) {
      return s;
    }
  }
}

/// The display the settings name (`file` is handled by the caller).
Status make_display(const std::string& name, const RunOptions& o, const DisplaySettings& settings,
                    std::unique_ptr<RunDisplay>* out) {
  if (name == "gud") {
    if (settings.spi) {
      return Status::error("fxr run: --spi is for SPI panels, not --display gud");
    }
    return make_gud_display(settings, o.tuning, out);
  }
  if (settings.usb) {
    return Status::error("fxr run: --usb selects a GUD display: use it with --display gud");
  }
  if (settings.spi) {
    return make_spi_panel_display(name, settings, o.full_frames, o.tuning, out);
  }
  if (settings.dc || settings.reset || settings.backlight || settings.cs || settings.spi_mode) {
    return Status::error(
        "fxr run: --dc, --reset, --backlight, --cs and --spi-mode drive a real panel: add "
        "--spi /dev/spidevB.C (without it the panel is simulated)");
  }
  return make_simulated_display(name, settings, o.full_frames, out);
}

std::string fps_text(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", fps);
  return buf;
}

}  // namespace

std::string demo_frame_file_name(uint32_t frame) { return numbered_file_name("frame.png", frame); }

int run_main_job(const RunOptions& o, std::ostream& out, std::ostream& err, bool progress) {
  auto fail = [&err](const Status& s) {
    err << s.message() << "\n";
    return 1;
  };
  DisplaySettings settings;
  if (!o.config_file.empty()) {
    std::string error;
    if (!load_display_settings(o.config_file, &settings, &error)) {
      return fail(Status::error("fxr run: --config " + error));
    }
  }
  overlay(o.display, &settings);
  const std::string display_name = settings.display.value_or(kDefaultRunDisplay);
  const bool to_file = display_name == "file";
  if (o.frames == 0 || o.out_dir.empty()) {
    return fail(Status::error("fxr run: --frames must be at least 1 and --out must name a folder"));
  }
  if (!to_file && (o.size || o.format)) {
    return fail(
        Status::error("fxr run: --size and --format apply to --display file; a panel "
                      "has its own size and pixel format"));
  }
  if (to_file && (settings.spi || settings.usb)) {
    return fail(Status::error("fxr run: --display file renders into images: no --spi or --usb"));
  }
  std::unique_ptr<RunDisplay> device;
  int32_t width = o.size ? o.size->width : 240;
  int32_t height = o.size ? o.size->height : 240;
  if (!to_file) {
    Status s = make_display(display_name, o, settings, &device);
    if (!s.ok()) {
      return fail(s);
    }
    width = device->display().width();
    height = device->display().height();
  }
  // Images come from files and simulated glass; a real display's glass is out of reach.
  const bool images = to_file || device->glass().has_value();
  FrameSource source;
  Status s = source.load(o.scene, width, height);
  if (!s.ok()) {
    return fail(s);
  }
  if (images) {
    s = make_directory(o.out_dir);
    if (!s.ok()) {
      return fail(s);
    }
  }
  const std::string prefix = o.out_dir.back() == '/' ? o.out_dir : o.out_dir + "/";
  std::unique_ptr<host_sim::Y4mVideo> video;
  std::vector<host_sim::Image> frames;
  RasterStats stats{};
  double render_seconds = 0;
  double present_seconds = 0;
  uint32_t failures = 0;
  for (uint32_t i = 0; s.ok() && i < o.frames; ++i) {
    const Clock::time_point start = Clock::now();
    source.prepare(i);
    host_sim::Image shown;
    if (to_file) {
      RenderedFrame frame;
      s = source.render_file_frame(o.format.value_or(FormatId::kRgb565), o.dither, o.band_height,
                                   &frame);
      stats.fragments += frame.stats.fragments;
      shown = std::move(frame.rgb);
      render_seconds += std::chrono::duration<double>(Clock::now() - start).count();
    } else {
      s = render_to_display(source, device->display(), o.band_height, o.dither, &stats);
      const Clock::time_point sent = Clock::now();
      render_seconds += std::chrono::duration<double>(sent - start).count();
      if (s.ok()) {
        s = present_with_recovery(*device, err, &failures);
      }
      present_seconds += std::chrono::duration<double>(Clock::now() - sent).count();
      if (s.ok() && images) {
        shown = *device->glass();
      }
    }
    if (!s.ok()) {
      break;
    }
    if (images && o.video) {
      if (!video) {
        video = std::make_unique<host_sim::Y4mVideo>(shown.width, shown.height,
                                                     host_sim::Y4mChroma::k420, 25);
      }
      s = video->add_frame(ycgco420_planes(shown));
    }
    if (images) {
      frames.push_back(std::move(shown));
    }
    if (progress && o.frames > 1) {
      print_progress(err, "fxr run", i + 1, o.frames);
    }
  }
  for (uint32_t i = 0; s.ok() && i < frames.size(); ++i) {
    s = host_sim::write_image(prefix + demo_frame_file_name(i), frames[i]);
  }
  if (s.ok() && video) {
    s = video->write(prefix + "video.y4m");
  }
  if (!s.ok()) {
    return fail(s);
  }
  out << "fxr run: " << o.frames << (o.frames == 1 ? " frame" : " frames") << " of '" << o.scene
      << "' on " << (to_file ? std::string("files") : device->name()) << " (" << width << "x"
      << height << ")";
  if (images) {
    out << " -> " << prefix << demo_frame_file_name(0);
    if (o.frames > 1) {
      out << " ... " << prefix << demo_frame_file_name(o.frames - 1);
    }
    out << (video ? ", " + prefix + "video.y4m" : "");
  }
  out << "\n";
  out << "  rendered " << fps_text(render_seconds > 0 ? o.frames / render_seconds : 0)
      << " fps on this host, " << stats.fragments / o.frames << " fragments/frame";
  if (device && !images) {
    out << "; sent " << fps_text(present_seconds > 0 ? o.frames / present_seconds : 0) << " fps";
  }
  out << "\n";
  if (device) {
    out << "  " << device->summary_text() << "\n";
  }
  return 0;
}

}  // namespace fxr::tools
