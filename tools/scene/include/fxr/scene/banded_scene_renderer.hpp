// Renders frames of a FixedScene in bands with the compact banded renderer (banded_mesh.hpp):
// pass 1 once per frame (one bucket byte per vertex), then per band only the triangles that
// can touch it, their vertices from a small cache. The bytes equal SceneRenderer's.
#ifndef FXR_SCENE_BANDED_SCENE_RENDERER_HPP
#define FXR_SCENE_BANDED_SCENE_RENDERER_HPP

#include <cstddef>
#include <memory>
#include <vector>

#include "fxr/core.hpp"
#include "fxr/scene/fixed_scene.hpp"

namespace fxr::scene {

/// Vertex cache entries of the 16 KB configuration (torus-2304, 320 px, bands of 8 rows):
/// 16384 - 10240 band bytes - 1152 vertex bucket bytes - 144 block bytes leaves 4848: 201
/// entries of 24 B and the 4-byte miss counter (4828 B).
constexpr uint32_t kCompactCacheEntries = 201;

class BandedSceneRenderer {
 public:
  using Cache = VertexCache<kCompactCacheEntries>;

  /// `subpixel_bits`: kProfile64 or kProfile32, as SceneRenderer's.
  BandedSceneRenderer(const FixedScene& scene, int32_t band_rows, int subpixel_bits = kProfile64)
      : scene_(scene),
        narrow_(subpixel_bits == kProfile32),
        buckets_(make_band_buckets(scene.desc().height, band_rows)) {
    std::size_t vertices = 0;
    std::size_t block_bytes = 0;
    for (const FixedObject& obj : scene_.objects()) {
      base_.push_back(static_cast<uint32_t>(vertices));
      block_base_.push_back(block_bytes);
      vertices += obj.mesh.positions.size();
      block_bytes += triangle_block_bytes(static_cast<uint32_t>(obj.mesh.indices.size() / 3));
    }
    bands_.resize(vertices);
    blocks_.resize(block_bytes);
    cache_ = std::make_unique<Cache>();
  }

  /// Pass 1 of frame k for every object; forgets the cached vertices of the last frame.
  void prepare(uint32_t frame) {
    if (narrow_) {
      prepare_in<kProfile32>(frame);
    } else {
      prepare_in<kProfile64>(frame);
    }
  }

  /// Clear the band to the scene's background and far depth, then draw every object.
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

  /// Total vertices of the scene: ids must stay below 65535.
  std::size_t vertex_count() const { return bands_.size(); }
  /// The renderer's own working memory: vertex bucket and block bytes, the cache.
  std::size_t own_bytes() const { return bands_.size() + blocks_.size() + sizeof(Cache); }
  std::size_t block_bytes() const { return blocks_.size(); }
  uint32_t cache_misses() const { return cache_->misses; }

 private:
  template <int S>
  void prepare_in(uint32_t frame) {
    scene_.plan_frame(frame, &plan_);
    cache_->clear();
    const Viewport vp = make_viewport<S>(scene_.desc().width, scene_.desc().height);
    for (std::size_t o = 0; o < scene_.objects().size(); ++o) {
      const MeshView mesh = scene_.objects()[o].mesh.view();
      classify_vertex_bands<S>(mesh, plan_.draws[o], vp, buckets_, bands_.data() + base_[o]);
      classify_triangle_blocks(mesh, bands_.data() + base_[o], blocks_.data() + block_base_[o]);
    }
  }

  template <int S, class Format, class Depth>
  void draw_in(const RenderTarget<Format, Depth>& band, RasterStats* stats) {
    const RasterState state;
    const Viewport vp = make_viewport<S>(scene_.desc().width, scene_.desc().height);
    for (std::size_t o = 0; o < scene_.objects().size(); ++o) {
      draw_mesh_band<S>(band, state, scene_.objects()[o].mesh.view(), plan_.draws[o], vp, buckets_,
                        bands_.data() + base_[o], blocks_.data() + block_base_[o], base_[o],
                        cache_.get(), stats);
    }
  }

  const FixedScene& scene_;
  bool narrow_;
  BandBuckets buckets_;
  FramePlan plan_;
  std::vector<uint32_t> base_;
  std::vector<uint8_t> bands_;
  std::vector<std::size_t> block_base_;
  std::vector<uint8_t> blocks_;
  std::unique_ptr<Cache> cache_;
};

}  // namespace fxr::scene

#endif  // FXR_SCENE_BANDED_SCENE_RENDERER_HPP
