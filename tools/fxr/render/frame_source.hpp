// What `fxr run` draws: a 3D scene through the mesh pipeline, or the firmware's screen-space
// pinwheel demo (firmware/app), which the bare-metal boards render too. A scene view for the
// core's band driver: prepare(frame) once per frame, then draw_band(target, stats) per band.
#ifndef FXR_TOOLS_FRAME_SOURCE_HPP
#define FXR_TOOLS_FRAME_SOURCE_HPP

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fxr/app/demo_scene.hpp"
#include "fxr/depth_buffer.hpp"
#include "fxr/host_sim/result.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/render_target.hpp"
#include "fxr/scan_conversion.hpp"
#include "fxr/scene/fixed_scene.hpp"
#include "fxr/scene/scene_renderer.hpp"

namespace fxr::tools {

class FrameSource {
 public:
  /// `name`: "pinwheel", a built-in scene or a .json scene file, drawn at width x height in
  /// the numeric profile of `subpixel_bits` (8 or 4; the pinwheel keeps its own).
  host_sim::Result load(const std::string& name, int32_t width, int32_t height,
                        int subpixel_bits = 8);

  /// The frame's vertex stage (the pinwheel: its vertices).
  void prepare(uint32_t frame);

  /// Vertices the prepared frame's vertex stage handles (every mesh vertex; the pinwheel: the
  /// frame's vertices), for the render-time model.
  uint32_t vertex_count() const;

  /// Clear the band and draw the prepared frame into it.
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

 private:
  int32_t width_ = 0;
  int32_t height_ = 0;
  std::unique_ptr<scene::FixedScene> fixed_;
  std::unique_ptr<scene::SceneRenderer> renderer_;
  std::vector<RasterVertex> vertices_;
  uint32_t count_ = 0;
};

}  // namespace fxr::tools

#endif  // FXR_TOOLS_FRAME_SOURCE_HPP
