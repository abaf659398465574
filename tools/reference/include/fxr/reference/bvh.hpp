// A bounding-volume hierarchy over triangles, built with the binned surface-area heuristic
// (Wald, "On fast Construction of SAH-based Bounding Volume Hierarchies", 2007), and the
// closest-hit query through it with ray_triangle.hpp's watertight test. Part of the
// ray-casting visibility reference; no code shared with scan conversion.
//
// Build: a node's triangles are binned by centroid into `bins` equal slices of the
// centroid box along each axis; the split between slices with the lowest SAH cost
//   C = traversal + (A_left N_left + A_right N_right) / A_node * intersection
// (A = half the box's surface area) is taken when it is cheaper than a leaf (N *
// intersection) or the node holds more than `max_leaf` triangles; when every centroid
// coincides the node is halved by index. Boxes are the exact min / max of the vertices.
//
// Query: nearest hit, ties in t broken by the lower triangle index (the draw order: the
// z-buffer with LESS keeps the first of two equal depths). Children are visited near first;
// a box is skipped when it is entered beyond the best t, with a margin of 2 gamma_3 of the
// entry (Ize, "Robust BVH Ray Traversal", JCGT 2(2), 2013) for the rounding of the slab
// test; axes where the direction is 0 are a containment test (no 0 * inf). For rays along
// an axis the skip is exact: hits are clamped into their triangle's box (ray_triangle.hpp),
// so it returns the same triangle as testing every one (closest_hit_brute_force).
#ifndef FXR_REFERENCE_BVH_HPP
#define FXR_REFERENCE_BVH_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/reference/ray_triangle.hpp"

namespace fxr::reference::ray {

struct Aabb {
  Point3 lo{1e300, 1e300, 1e300};
  Point3 hi{-1e300, -1e300, -1e300};
  void grow(const Point3& p);
  void grow(const Aabb& b);
  bool contains(const Aabb& b) const;
  double half_area() const;  ///< 0 for an empty box
};

struct BvhNode {
  Aabb box;
  uint32_t first = 0;  ///< leaf: first slot of `order`; inner: the left child (right = +1)
  uint32_t count = 0;  ///< leaf: triangles; 0 for an inner node
};

struct BvhBuildOptions {
  int bins = 16;          ///< per axis, 2..256
  uint32_t max_leaf = 8;  ///< larger nodes are always split
  double traversal_cost = 1.0;
  double intersection_cost = 1.0;
};

struct BvhStats {
  uint64_t nodes = 0;
  uint64_t leaves = 0;
  uint32_t max_depth = 0;  ///< root = 1
  uint32_t max_leaf_size = 0;
  double sah_cost = 0;  ///< of the whole tree, relative to the root's box
};

struct Bvh {
  std::vector<Triangle3> triangles;  ///< as given; indices below refer to them
  std::vector<uint32_t> order;       ///< triangle indices, leaves own contiguous ranges
  std::vector<BvhNode> nodes;        ///< root first; empty when there are no triangles
  BvhStats stats;
};

Bvh build_bvh(std::vector<Triangle3> triangles, const BvhBuildOptions& options = {});

/// "" when every triangle index appears in exactly one leaf, every box contains its
/// children's boxes (leaves: their triangles' vertices) and the stats match the tree; else
/// the first broken invariant, with the node and the numbers.
std::string check_bvh(const Bvh& bvh);

constexpr uint32_t kNoHit = UINT32_MAX;

struct ClosestHit {
  uint32_t triangle = kNoHit;
  RayHit hit;
  uint32_t edge_rejections = 0;  ///< candidates refused only by the tie rule
};

struct TraversalCounts {
  uint64_t nodes_visited = 0;
  uint64_t triangle_tests = 0;
};

ClosestHit closest_hit(const Bvh& bvh, const Ray& ray, FaceCull cull = FaceCull::kNone,
                       TraversalCounts* counts = nullptr);

/// Whether any triangle is hit with t in [t_min, t_max] (the tie rule applies as in
/// closest_hit): closest_hit(...).triangle != kNoHit, but it stops at the first hit found
/// (shadow and visibility rays, e.g. tools/radiosity's form factors).
bool any_hit(const Bvh& bvh, const Ray& ray, FaceCull cull = FaceCull::kNone);

/// The same query testing every triangle in index order (what the BVH must reproduce).
ClosestHit closest_hit_brute_force(const std::vector<Triangle3>& triangles, const Ray& ray,
                                   FaceCull cull = FaceCull::kNone);

}  // namespace fxr::reference::ray

#endif  // FXR_REFERENCE_BVH_HPP
