// Band storage and frame assembly for the tool's band loops (frame_renderer.cpp, the run
// command's displays, bench).
//
// The core renders into band-sized colour and depth buffers (as on a microcontroller with
// little RAM); an assembler collects each finished band into the whole frame's planes and
// finally decodes the frame to RGB888 for viewing.
#ifndef FXR_TOOLS_FRAME_ASSEMBLY_HPP
#define FXR_TOOLS_FRAME_ASSEMBLY_HPP

#include <cstdint>
#include <cstring>
#include <vector>

#include "fxr/band_driver.hpp"
#include "fxr/depth_buffer.hpp"
#include "fxr/render_target.hpp"
#include "fxr/ycgco420.hpp"
#include "render/format_dispatch.hpp"
#include "render/frame_renderer.hpp"

namespace fxr::tools {

/// Owns the colour planes and the D16 buffer of one band of `rows` rows of a `width`-pixel
/// frame; buffers() lends them to the core's band driver (fxr::render_bands).
template <class Format>
class BandStorage {
 public:
  BandStorage(int32_t width, int32_t rows)
      : rows_(rows), depth_(static_cast<std::size_t>(width) * rows) {
    for (int p = 0; p < Format::kPlanes; ++p) {
      stride_[p] = Format::row_bytes(width, p);
      plane_[p].assign(static_cast<std::size_t>(stride_[p]) * static_cast<std::size_t>(rows), 0);
    }
  }

  /// The band buffers over this storage, valid while it lives.
  BandBuffers<Format, DepthD16> buffers() {
    BandBuffers<Format, DepthD16> b;
    for (int p = 0; p < Format::kPlanes; ++p) {
      b.plane[p] = plane_[p].data();
      b.plane_stride[p] = stride_[p];
    }
    b.depth = depth_.data();
    b.band_rows = rows_;
    return b;
  }

  /// Bytes of one band's colour planes and of its depth buffer.
  std::size_t colour_bytes() const {
    std::size_t n = 0;
    for (int p = 0; p < Format::kPlanes; ++p) {
      n += plane_[p].size();
    }
    return n;
  }
  std::size_t depth_bytes() const { return sizeof(uint16_t) * depth_.size(); }

 private:
  int32_t rows_;
  std::vector<uint8_t> plane_[3];
  uint32_t stride_[3] = {0, 0, 0};
  std::vector<uint16_t> depth_;
};

/// The frame of a format the core stores directly: whole-frame planes.
template <class Format>
class PlanarAssembler {
 public:
  PlanarAssembler(int32_t width, int32_t height) : width_(width), height_(height) {
    for (int p = 0; p < Format::kPlanes; ++p) {
      stride_[p] = Format::row_bytes(width, p);
      plane_[p].assign(static_cast<std::size_t>(stride_[p]) * static_cast<std::size_t>(height), 0);
    }
  }

  void take_band(const RenderTarget<Format, DepthD16>& band) {
    for (int32_t row = 0; row < band.band_rows; ++row) {
      const PlaneRows src = band.rows_at(row);
      const PlaneRows dst = frame_rows(band.band_y0 + row);
      for (int p = 0; p < Format::kPlanes; ++p) {
        std::memcpy(dst.row[p], src.row[p], stride_[p]);
      }
    }
  }

  void finish(RenderedFrame* out) {
    out->raw.clear();
    for (int p = 0; p < Format::kPlanes; ++p) {
      out->raw.insert(out->raw.end(), plane_[p].begin(), plane_[p].end());
    }
    out->rgb = host_sim::Image::make(width_, height_, 3, 8);
    for (int32_t y = 0; y < height_; ++y) {
      const PlaneRows rows = frame_rows(y);
      for (int32_t x = 0; x < width_; ++x) {
        const Rgb8 c = Format::load(rows, x);
        out->rgb.set_sample(x, y, 0, c.r);
        out->rgb.set_sample(x, y, 1, c.g);
        out->rgb.set_sample(x, y, 2, c.b);
      }
    }
  }

 private:
  PlaneRows frame_rows(int32_t y) {
    PlaneRows r{{nullptr, nullptr, nullptr}};
    for (int p = 0; p < Format::kPlanes; ++p) {
      r.row[p] = plane_[p].data() + static_cast<std::size_t>(y) * stride_[p];
    }
    return r;
  }

  int32_t width_;
  int32_t height_;
  std::vector<uint8_t> plane_[3];
  uint32_t stride_[3] = {0, 0, 0};
};

/// YCgCo 4:2:0: RGB888 bands streamed row by row through the core's encoder.
class Ycgco420Assembler {
 public:
  Ycgco420Assembler(int32_t width, int32_t height)
      : width_(width),
        height_(height),
        chroma_width_((width + 1) / 2),
        chroma_height_((height + 1) / 2),
        y_(static_cast<std::size_t>(width) * height),
        cg_(static_cast<std::size_t>(chroma_width_) * chroma_height_),
        co_(cg_.size()),
        pending_(3 * static_cast<std::size_t>(width)),
        encoder_(Ycgco420Planes{y_.data(), cg_.data(), co_.data(), static_cast<uint32_t>(width),
                                static_cast<uint32_t>(chroma_width_)},
                 width, height, pending_.data()) {}
  // The encoder points into the vectors: the object must stay where it was built.
  Ycgco420Assembler(const Ycgco420Assembler&) = delete;
  Ycgco420Assembler& operator=(const Ycgco420Assembler&) = delete;
  Ycgco420Assembler(Ycgco420Assembler&&) = delete;
  Ycgco420Assembler& operator=(Ycgco420Assembler&&) = delete;
  ~Ycgco420Assembler() = default;

  void take_band(const RenderTarget<FormatRgb888, DepthD16>& band) {
    for (int32_t row = 0; row < band.band_rows; ++row) {
      // Rows arrive in frame order because bands do, so push_row cannot fail here.
      static_cast<void>(encoder_.push_row(band.band_y0 + row, band.rows_at(row).row[0]));
    }
  }

  /// The view upsamples chroma by nearest neighbour: pixel (x, y) uses sample (x/2, y/2).
  void finish(RenderedFrame* out) {
    out->raw.clear();
    out->raw.insert(out->raw.end(), y_.begin(), y_.end());
    out->raw.insert(out->raw.end(), cg_.begin(), cg_.end());
    out->raw.insert(out->raw.end(), co_.begin(), co_.end());
    out->rgb = host_sim::Image::make(width_, height_, 3, 8);
    for (int32_t y = 0; y < height_; ++y) {
      for (int32_t x = 0; x < width_; ++x) {
        const std::size_t c = static_cast<std::size_t>(y / 2) * chroma_width_ + x / 2;
        const Rgb8 rgb =
            ycgco_to_rgb(Ycgco8{y_[static_cast<std::size_t>(y) * width_ + x], cg_[c], co_[c]});
        out->rgb.set_sample(x, y, 0, rgb.r);
        out->rgb.set_sample(x, y, 1, rgb.g);
        out->rgb.set_sample(x, y, 2, rgb.b);
      }
    }
  }

 private:
  int32_t width_;
  int32_t height_;
  int32_t chroma_width_;
  int32_t chroma_height_;
  std::vector<uint8_t> y_;
  std::vector<uint8_t> cg_;
  std::vector<uint8_t> co_;
  std::vector<uint8_t> pending_;
  Ycgco420Encoder encoder_;
};

/// What the core renders into and which assembler collects it, per dispatch tag.
template <class Tag>
struct OutputTraits;

template <class F>
struct OutputTraits<DirectOutput<F>> {
  using RasterFormat = F;
  using Assembler = PlanarAssembler<F>;
};

template <>
struct OutputTraits<Ycgco420Output> {
  using RasterFormat = FormatRgb888;
  using Assembler = Ycgco420Assembler;
};

}  // namespace fxr::tools

#endif  // FXR_TOOLS_FRAME_ASSEMBLY_HPP
