// Renders frames of a FixedScene with the core: the vertex stage once per frame, then any
// number of bands (or the whole frame) through the mesh pipeline.
#ifndef FXR_SCENE_SCENE_RENDERER_HPP
#define FXR_SCENE_SCENE_RENDERER_HPP

#include <vector>

#include "fxr/core.hpp"
#include "fxr/scene/fixed_scene.hpp"

namespace fxr::scene {

class SceneRenderer {
 public:
  explicit SceneRenderer(const FixedScene& scene) : scene_(scene) {}

  /// The vertex stage of frame k for every object: geometry now, normals and lighting by
  /// the first band that draws the vertex (place_vertices).
  void prepare(uint32_t frame) {
    scene_.plan_frame(frame, &plan_);
    shaded_.resize(scene_.objects().size());
    const Viewport vp = scene_.viewport();
    for (size_t o = 0; o < scene_.objects().size(); ++o) {
      const MeshView mesh = scene_.objects()[o].mesh.view();
      shaded_[o].resize(mesh.vertex_count);
      place_vertices<kDefaultSubpixelBits>(mesh, plan_.draws[o], vp, shaded_[o].data());
    }
  }

  /// Clear the band to the scene's background and far depth, then draw every object
  /// (finishing the vertices it is the first to use).
  template <class Format, class Depth>
  void draw_band(const RenderTarget<Format, Depth>& band, RasterStats* stats) {
    const auto& bg = scene_.desc().clear_colour;
    clear_target(band, Rgb8{bg[0], bg[1], bg[2]});
    const RasterState state;  // LESS, depth writes on; cull and shading come from the draw
    const Viewport vp = scene_.viewport();
    for (size_t o = 0; o < scene_.objects().size(); ++o) {
      draw_shaded_mesh<kDefaultSubpixelBits>(band, state, scene_.objects()[o].mesh.view(),
                                             plan_.draws[o], vp, shaded_[o].data(), stats);
    }
  }

 private:
  const FixedScene& scene_;
  FramePlan plan_;
  std::vector<std::vector<ShadedVertex>> shaded_;
};

}  // namespace fxr::scene

#endif  // FXR_SCENE_SCENE_RENDERER_HPP
