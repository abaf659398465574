// Translucent meshes (contract rule 15): a mesh drawn with a blend (fxr/blend.hpp) and one
// alpha for the whole surface, its triangles back to front. The order is a key per triangle,
// the sum of its three vertices' view-space z (Q16.16, exact in int64): the camera looks down
// -z, so the smallest sum, the farthest centroid, is drawn first; equal sums keep the mesh's
// order (the smaller triangle index first). A key and its index order every triangle totally,
// so any correct sort gives the same sequence, and every target and band height the same bytes.
//
// Use, per frame: the vertex stage (place_vertices or shade_vertices), then
// order_back_to_front once, then draw_translucent_mesh into each band (or the whole frame)
// after the opaque meshes, which wrote the depth the translucent triangles are tested against.
// Translucent triangles never write depth. Their colour is the draw's Gouraud or flat colour,
// interpolated in screen space (a Phong draw is shaded as Gouraud, and perspective correction
// is not applied).
#ifndef FXR_TRANSLUCENT_MESH_HPP
#define FXR_TRANSLUCENT_MESH_HPP

#include <stdint.h>

#include "fxr/blend.hpp"
#include "fxr/mesh_pipeline.hpp"

namespace fxr {

/// One triangle of a translucent mesh in drawing order: its key (the sum of its vertices'
/// view-space z, Q16.16: |z| < 2^31 each, so |key| < 2^33) and its index in the mesh.
struct DepthOrderEntry {
  int64_t key;
  uint32_t triangle;
};

/// True when `a` is drawn before `b`: the smaller key (farther), then the smaller index.
constexpr bool drawn_before(const DepthOrderEntry& a, const DepthOrderEntry& b) {
  return a.key < b.key || (a.key == b.key && a.triangle < b.triangle);
}

/// The triangle an entry stands for (draw_mesh_triangles' listed_triangle).
constexpr uint32_t listed_triangle(const DepthOrderEntry& entry) { return entry.triangle; }

namespace detail {

/// Sifts order[root] down the max-heap order[0 .. n) (by drawn_before).
inline void sift_down(DepthOrderEntry* order, uint32_t root, uint32_t n) {
  for (;;) {
    uint32_t largest = root;
    const uint32_t left = 2 * root + 1;  // root < n < 2^31 (16 bytes an entry): no wrap
    const uint32_t right = left + 1;
    if (left < n && drawn_before(order[largest], order[left])) {
      largest = left;
    }
    if (right < n && drawn_before(order[largest], order[right])) {
      largest = right;
    }
    if (largest == root) {
      return;
    }
    const DepthOrderEntry held = order[root];
    order[root] = order[largest];
    order[largest] = held;
    root = largest;
  }
}

}  // namespace detail

/// Writes the mesh's drawable triangles (indices in range, not all three vertices outside one
/// plane of the view volume) into order[0 .. count) back to front, from the vertex stage's
/// output, and returns count. `order` holds mesh.triangle_count entries (the caller's
/// memory: 16 bytes a triangle). Culling is left to the draw (it needs the snapped vertices).
/// Cost: a heap sort, O(n log n) compares, no allocation.
inline uint32_t order_back_to_front(const MeshView& mesh, const ShadedVertex* shaded,
                                    DepthOrderEntry* order) {
  uint32_t count = 0;
  const uint16_t* corner = mesh.indices;  // stepped 3 a triangle: no index product to widen
  for (uint32_t t = 0; t < mesh.triangle_count; ++t, corner += 3) {
    const uint16_t i0 = corner[0];
    const uint16_t i1 = corner[1];
    const uint16_t i2 = corner[2];
    if (i0 >= mesh.vertex_count || i1 >= mesh.vertex_count || i2 >= mesh.vertex_count) {
      continue;  // draws nothing, as in draw_shaded_mesh
    }
    const ShadedVertex& a = shaded[i0];
    const ShadedVertex& b = shaded[i1];
    const ShadedVertex& c = shaded[i2];
    if ((a.outcode & b.outcode & c.outcode) != 0) {
      continue;
    }
    order[count++] = DepthOrderEntry{
        int64_t{a.clip.view.z} + int64_t{b.clip.view.z} + int64_t{c.clip.view.z}, t};
  }
  // Heap sort: build a max-heap, then move its largest entry to the end, count - 1 times.
  for (uint32_t root = count / 2; root-- > 0;) {
    detail::sift_down(order, root, count);
  }
  for (uint32_t end = count; end > 1; --end) {
    const DepthOrderEntry last = order[end - 1];
    order[end - 1] = order[0];
    order[0] = last;
    detail::sift_down(order, 0, end - 1);
  }
  return count;
}

/// Draws the ordered triangles order[0 .. count) of the mesh (order_back_to_front's) into the
/// target (a frame or one band), each blended by `surface`: culled, clipped and shaded as
/// draw_shaded_mesh does, depth-tested as `base_state` says, never writing depth.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
void draw_translucent_mesh(const RenderTarget<Format, Depth>& target, const RasterState& base_state,
                           const MeshView& mesh, const MeshDraw& draw, const Viewport& vp,
                           ShadedVertex* shaded, const DepthOrderEntry* order, uint32_t count,
                           const TranslucentSurface& surface, RasterStats* stats = nullptr) {
  if (target.band_y0 == 0 && target.band_rows == target.frame_height) {
    pipeline::draw_mesh_triangles<S, false, Format, Depth, true, true>(
        target, base_state, mesh, draw, vp, shaded, stats, order, count, &surface);
  } else {
    pipeline::draw_mesh_triangles<S, true, Format, Depth, true, true>(
        target, base_state, mesh, draw, vp, shaded, stats, order, count, &surface);
  }
}

}  // namespace fxr

#endif  // FXR_TRANSLUCENT_MESH_HPP
