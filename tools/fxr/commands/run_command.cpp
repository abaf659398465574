#include "commands/run_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <system_error>
#include <vector>

#include "commands/progress_bar.hpp"
#include "commands/render_command.hpp"
#include "displays/run_display.hpp"
#include "fxr/app/demo_scene.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "fxr/host_sim/panels/simulated_display.hpp"
#include "fxr/host_sim/y4m.hpp"
#include "render/frame_renderer.hpp"
#include "render/scene_source.hpp"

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

/// What happens to a band once it is drawn and written to the display (the simulated panel
/// sends it at once); null: nothing until present().
using BandDone = std::function<Status(int32_t y0, int32_t rows, uint32_t fragments)>;

/// Render into the display's frame buffer, band by band in its wire format, into `buffers`
/// band buffers in turn, as a firmware does while DMA sends the band before; the depth buffer
/// is one (it is not on the bus). present() or `done` sends.
template <class Format>
Status render_to_display(const FrameSource& source, hal::Display& display, int32_t band_height,
                         uint32_t buffers, const BandDone& done, RasterStats* stats) {
  const int32_t w = display.width();
  const int32_t h = display.height();
  const int32_t rows = band_height <= 0 ? h : std::min(band_height, h);
  const uint32_t stride = Format::row_bytes(w, 0);
  std::vector<std::vector<uint8_t>> colour(std::max(buffers, 1u));
  for (std::vector<uint8_t>& c : colour) {
    c.resize(static_cast<size_t>(stride) * rows);
  }
  std::vector<uint16_t> depth(static_cast<size_t>(w) * rows);
  for (int32_t y0 = 0, k = 0; y0 < h; y0 += rows, ++k) {
    uint8_t* buffer = colour[static_cast<size_t>(k) % colour.size()].data();
    RenderTarget<Format, DepthD16> band;
    band.frame_width = w;
    band.frame_height = h;
    band.band_y0 = y0;
    band.band_rows = std::min(rows, h - y0);
    band.plane[0] = buffer;
    band.plane_stride[0] = stride;
    band.depth = depth.data();
    const uint32_t fragments_before = stats->fragments;
    source.draw_band(band, stats);
    const hal::Status s = display.write_rect(hal::Rect{0, y0, w, band.band_rows}, buffer, stride);
    if (!s.ok()) {
      return Status::error(host_sim::describe(s, "write_rect"));
    }
    if (done) {
      Status sent = done(y0, band.band_rows, stats->fragments - fragments_before);
      if (!sent.ok()) {
        return sent;
      }
    }
  }
  return Status();
}

Status render_to_display(const FrameSource& source, hal::Display& display, int32_t band_height,
                         bool dither, uint32_t buffers, const BandDone& done, RasterStats* stats) {
  auto run = [&](auto format) {
    using Format = decltype(format);
    return render_to_display<Format>(source, display, band_height, buffers, done, stats);
  };
  switch (display.pixel_format()) {
    case hal::PixelFormat::kRgb565:
      return dither ? run(FormatRgb565<ByteOrder::kBigEndian, true>{})
                    : run(FormatRgb565<ByteOrder::kBigEndian, false>{});
    case hal::PixelFormat::kRgb666:
      return dither ? run(FormatRgb666<true>{}) : run(FormatRgb666<false>{});
    case hal::PixelFormat::kGray4:
    default:
      return dither ? run(FormatGray4<true>{}) : run(FormatGray4<false>{});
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

/// The band pipeline's figures: two lines, without a final newline.
std::string pipeline_text(const host_sim::PipelineFigures& f, const host_sim::RenderCost& cost) {
  const unsigned long long bands = f.frames == 0 ? 0 : f.bands / f.frames;
  char buf[512];
  const int n = std::snprintf(
      buf, sizeof buf,
      "  band pipeline: %u band buffer%s, %llu band%s/frame, render cost %llu ns/band + %llu "
      "ns/pixel + %llu ns/fragment\n"
      "  render %.2f fps, link %.2f fps, display %.2f fps, bus busy %.2f %%",
      f.buffers, f.buffers == 1 ? "" : "s", bands, bands == 1 ? "" : "s",
      static_cast<unsigned long long>(cost.per_band_ns),
      static_cast<unsigned long long>(cost.per_pixel_ns),
      static_cast<unsigned long long>(cost.per_fragment_ns), f.render_fps, f.link_fps,
      f.display_fps, f.bus_busy_percent);
  return n > 0 ? std::string(buf) : std::string();
}

}  // namespace

std::string demo_frame_file_name(uint32_t frame) { return numbered_file_name("frame.png", frame); }

bool parse_render_cost(const std::string& text, host_sim::RenderCost* cost, std::string* error) {
  constexpr uint64_t kMaxCostNs = 10'000'000;  // 10 ms: RenderCost::band_ns stays < 2^57
  uint64_t v[3] = {0, 0, 0};
  size_t at = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t end = i < 2 ? text.find(',', at) : text.size();
    const std::string part = end == std::string::npos ? std::string() : text.substr(at, end - at);
    bool ok = !part.empty() && part.size() <= 8 &&
              part.find_first_not_of("0123456789") == std::string::npos;
    v[i] = ok ? std::stoull(part) : 0;
    if (!ok || v[i] > kMaxCostNs) {
      *error = "'" + text +
               "' is not PER_BAND,PER_PIXEL,PER_FRAGMENT: three whole numbers of nanoseconds "
               "in 0..10000000 (e.g. 20000,10,100)";
      return false;
    }
    at = end + 1;
  }
  *cost = host_sim::RenderCost{v[0], v[1], v[2]};
  return true;
}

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
  // Simulated panels: each band goes on the link once drawn and the pipeline times it.
  host_sim::SimulatedDisplay* sim = device ? device->simulated() : nullptr;
  host_sim::BandPipeline pipeline(o.band_buffers);
  BandDone send_band;
  if (sim != nullptr) {
    send_band = [&](int32_t y0, int32_t rows, uint32_t fragments) {
      const Clock::time_point start = Clock::now();
      const uint64_t busy_before = sim->link().counters().busy_ns;
      Status sent = sim->present_rows(y0, rows);
      const uint64_t link_ns = sim->link().counters().busy_ns - busy_before;
      const uint64_t pixels = uint64_t{static_cast<uint32_t>(rows)} * static_cast<uint32_t>(width);
      pipeline.add_band(o.render_cost.band_ns(pixels, fragments), link_ns);
      present_seconds += std::chrono::duration<double>(Clock::now() - start).count();
      return sent;
    };
  }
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
    } else if (sim != nullptr) {
      const double sent_before = present_seconds;
      s = render_to_display(source, device->display(), o.band_height, o.dither, o.band_buffers,
                            send_band, &stats);
      pipeline.end_frame();
      render_seconds += std::chrono::duration<double>(Clock::now() - start).count() -
                        (present_seconds - sent_before);
      if (s.ok()) {
        shown = *device->glass();
      }
    } else {
      s = render_to_display(source, device->display(), o.band_height, o.dither, o.band_buffers,
                            nullptr, &stats);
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
  if (sim != nullptr) {
    out << pipeline_text(pipeline.figures(), o.render_cost) << "\n";
  }
  return 0;
}

}  // namespace fxr::tools
