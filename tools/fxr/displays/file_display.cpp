// `fxr run --display file [--size WxH] [--format F]`: no panel, the bands are assembled into
// the whole frame in the output format and decoded to RGB888 for the PNG frames and video.
#include <memory>

#include "displays/host_timing.hpp"
#include "displays/run_display.hpp"
#include "render/frame_assembly.hpp"

namespace fxr::tools {
namespace {

/// The whole frame of one output format, assembled from its bands.
class FrameAssembly {
 public:
  FrameAssembly() = default;
  FrameAssembly(const FrameAssembly&) = delete;
  FrameAssembly& operator=(const FrameAssembly&) = delete;
  FrameAssembly(FrameAssembly&&) = delete;
  FrameAssembly& operator=(FrameAssembly&&) = delete;
  virtual ~FrameAssembly() = default;
  /// A new frame: nothing of the last one is kept (the 4:2:0 encoder starts afresh).
  virtual void begin() = 0;
  virtual void take_band(const Band& band) = 0;
  /// The frame decoded to RGB888 (what a panel would show).
  virtual host_sim::Image finish() = 0;
};

template <class Tag>
class FrameAssemblyOf final : public FrameAssembly {
 public:
  FrameAssemblyOf(int32_t width, int32_t height) : width_(width), height_(height) {}

  void begin() override { assembler_ = std::make_unique<Assembler>(width_, height_); }

  void take_band(const Band& band) override {
    RenderTarget<Format, DepthD16> target;
    target.frame_width = width_;
    target.frame_height = height_;
    target.band_y0 = band.y0;
    target.band_rows = band.rows;
    for (int p = 0; p < 3; ++p) {
      target.plane[p] = band.plane[p];
      target.plane_stride[p] = band.stride[p];
    }
    assembler_->take_band(target);
  }

  host_sim::Image finish() override {
    RenderedFrame frame;
    assembler_->finish(&frame);
    return std::move(frame.rgb);
  }

 private:
  using Format = typename OutputTraits<Tag>::RasterFormat;
  using Assembler = typename OutputTraits<Tag>::Assembler;
  int32_t width_;
  int32_t height_;
  std::unique_ptr<Assembler> assembler_;
};

class FileRunDisplay final : public RunDisplay {
 public:
  FileRunDisplay(FrameSize size, FormatId format, bool dither) : size_(size), format_(format) {
    dispatch_format(format, dither, [&](auto tag) {
      assembly_ = std::make_unique<FrameAssemblyOf<decltype(tag)>>(size.width, size.height);
    });
  }

  int32_t width() const override { return size_.width; }
  int32_t height() const override { return size_.height; }
  FormatId format() const override { return format_; }
  void begin_frame() override {
    clock_.start();
    assembly_->begin();
  }
  Result take_band(const Band& band) override {
    assembly_->take_band(band);
    return Result();
  }
  Result present(std::ostream& /*err*/) override {
    shown_ = assembly_->finish();
    render_seconds_ += clock_.lap();
    return Result();
  }
  const host_sim::Image* shown() const override { return &shown_; }
  std::string name() const override { return "files"; }
  std::string figures_text(uint32_t frames, uint64_t fragments_per_frame) const override {
    return rendered_text(frames, render_seconds_, fragments_per_frame) + "\n";
  }

 private:
  FrameSize size_;
  FormatId format_;
  std::unique_ptr<FrameAssembly> assembly_;
  host_sim::Image shown_;
  Stopwatch clock_;
  double render_seconds_ = 0;
};

}  // namespace

Result make_file_display(FrameSize size, FormatId format, bool dither,
                         std::unique_ptr<RunDisplay>* out) {
  if (size.width < 1 || size.width > kMaxFrameSide || size.height < 1 ||
      size.height > kMaxFrameSide) {
    return Result::error("frame size must be 1..2048 on each side, got " +
                         std::to_string(size.width) + "x" + std::to_string(size.height));
  }
  *out = std::make_unique<FileRunDisplay>(size, format, dither);
  return Result();
}

}  // namespace fxr::tools
