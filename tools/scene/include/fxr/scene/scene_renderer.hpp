// Renders frames of a FixedScene with the core: the vertex stage once per frame, then any
// number of bands (or the whole frame) through the mesh pipeline, in the numeric profile
// of the given subpixel bits (8, the 64-bit profile, by default; 4, the 32-bit one).
#ifndef FXR_SCENE_SCENE_RENDERER_HPP
#define FXR_SCENE_SCENE_RENDERER_HPP

#include <vector>

#include "fxr/core.hpp"
#include "fxr/scene/fixed_scene.hpp"

namespace fxr::scene {

class SceneRenderer {
 public:
  /// `subpixel_bits`: kProfile64 or kProfile32 (anything else is taken as kProfile64).
  /// The scene's frame must fit the profile (max_frame_side): a larger one draws nothing.
  explicit SceneRenderer(const FixedScene& scene, int subpixel_bits = kProfile64)
      : scene_(scene), narrow_(subpixel_bits == kProfile32) {}

  bool narrow() const { return narrow_; }

  /// The vertex stage of frame k for every object: geometry now, normals and lighting by
  /// the first band that draws the vertex (place_vertices); a translucent object's
  /// triangles ordered back to front.
  void prepare(uint32_t frame) {
    if (narrow_) {
      prepare_in<kProfile32>(frame);
    } else {
      prepare_in<kProfile64>(frame);
    }
  }

  /// Clear the band to the scene's background and far depth, then draw every object in the
  /// plan's drawing order, the translucent ones back to front (finishing the vertices each
  /// is the first to use).
  template <class Format, class Depth>
  void draw_band(const RenderTarget<Format, Depth>& band, RasterStats* stats) {
    const auto& bg = scene_.desc().clear_colour;
    clear_target(band, Rgb8{bg[0], bg[1], bg[2]});
    if (narrow_) {
      draw_in<kProfile32>(band, stats);
    } else {
      draw_in<kProfile64>(band, stats);
    }
  }

 private:
  template <int S>
  void prepare_in(uint32_t frame) {
    scene_.plan_frame(frame, &plan_);
    shaded_.resize(scene_.objects().size());
    const Viewport vp = make_viewport<S>(scene_.desc().width, scene_.desc().height);
    order_.resize(scene_.objects().size());
    for (size_t o = 0; o < scene_.objects().size(); ++o) {
      const MeshView mesh = scene_.objects()[o].mesh.view();
      shaded_[o].resize(mesh.vertex_count);
      place_vertices<S>(mesh, plan_.draws[o], vp, shaded_[o].data());
      if (scene_.objects()[o].translucent) {
        order_[o].resize(mesh.triangle_count);
        order_[o].resize(order_back_to_front(mesh, shaded_[o].data(), order_[o].data()));
      }
    }
  }

  template <int S, class Format, class Depth>
  void draw_in(const RenderTarget<Format, Depth>& band, RasterStats* stats) {
    const RasterState state;  // LESS, depth writes on; cull and shading come from the draw
    const Viewport vp = make_viewport<S>(scene_.desc().width, scene_.desc().height);
    for (const size_t o : plan_.drawing_order) {
      const FixedObject& object = scene_.objects()[o];
      if (object.translucent) {
        draw_translucent_mesh<S>(band, state, object.mesh.view(), plan_.draws[o], vp,
                                 shaded_[o].data(), order_[o].data(),
                                 static_cast<uint32_t>(order_[o].size()), object.surface, stats);
      } else {
        draw_shaded_mesh<S>(band, state, object.mesh.view(), plan_.draws[o], vp, shaded_[o].data(),
                            stats);
      }
    }
  }

  const FixedScene& scene_;
  bool narrow_;
  FramePlan plan_;
  std::vector<std::vector<ShadedVertex>> shaded_;
  /// Translucent objects' drawable triangles, back to front (empty for opaque objects).
  std::vector<std::vector<DepthOrderEntry>> order_;
};

}  // namespace fxr::scene

#endif  // FXR_SCENE_SCENE_RENDERER_HPP
