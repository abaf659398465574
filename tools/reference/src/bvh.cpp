#include "fxr/reference/bvh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fxr::reference::ray {
namespace {

/// gamma_3 = 3 u / (1 - 3 u), u = 2^-53: the relative error bound of the slab test.
constexpr double kGamma3 = 3 * 1.1102230246251565e-16 / (1 - 3 * 1.1102230246251565e-16);

Aabb triangle_box(const Triangle3& t) {
  Aabb b;
  for (const Point3& p : t.v) {
    b.grow(p);
  }
  return b;
}

Point3 centroid(const Aabb& b) {
  return {0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1]), 0.5 * (b.lo[2] + b.hi[2])};
}

struct Bin {
  Aabb box;
  uint32_t count = 0;
};

struct Task {
  uint32_t node;
  uint32_t begin;
  uint32_t end;
  uint32_t depth;
};

struct Split {
  bool found = false;
  int axis = 0;
  int bin = 0;  ///< the left side takes bins 0..bin
  double cost = std::numeric_limits<double>::infinity();
};

int bin_of(double c, double lo, double scale, int bins) {
  const int b = static_cast<int>((c - lo) * scale);
  return std::clamp(b, 0, bins - 1);
}

/// Slab test; near/far entry and exit t, or false. Axes where the direction is 0 are a
/// containment test of the origin.
bool enter_box(const Aabb& b, const Ray& ray, const Point3& inv, double* near_t) {
  double t0 = ray.t_min;
  double t1 = ray.t_max;
  for (size_t a = 0; a < 3; ++a) {
    if (ray.direction[a] == 0) {
      if (ray.origin[a] < b.lo[a] || ray.origin[a] > b.hi[a]) {
        return false;
      }
      continue;
    }
    double ta = (b.lo[a] - ray.origin[a]) * inv[a];
    double tb = (b.hi[a] - ray.origin[a]) * inv[a];
    if (ta > tb) {
      std::swap(ta, tb);
    }
    // Widened by 2 gamma_3 on each side (Ize 2013): never miss a box the exact test enters.
    ta -= 2 * kGamma3 * std::fabs(ta);
    tb += 2 * kGamma3 * std::fabs(tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) {
    return false;
  }
  *near_t = t0;
  return true;
}

/// `candidate` (triangle i) replaces the best so far when nearer, or as near with a lower index.
bool better(const RayHit& candidate, uint32_t i, const ClosestHit& best) {
  return best.triangle == kNoHit || candidate.t < best.hit.t ||
         (candidate.t == best.hit.t && i < best.triangle);
}

void consider(const Triangle3& tri, uint32_t i, const Ray& ray, FaceCull cull, ClosestHit* best,
              std::vector<double>* rejected_t) {
  const RayHit h = intersect(tri, ray, cull);
  if (h.hit && better(h, i, *best)) {
    best->triangle = i;
    best->hit = h;
  } else if (h.edge_rejected) {
    rejected_t->push_back(h.t);
  }
}

void count_rejections(const std::vector<double>& rejected_t, ClosestHit* best) {
  for (double t : rejected_t) {
    if (best->triangle == kNoHit || t <= best->hit.t) {
      ++best->edge_rejections;
    }
  }
}

}  // namespace

void Aabb::grow(const Point3& p) {
  for (size_t a = 0; a < 3; ++a) {
    lo[a] = std::min(lo[a], p[a]);
    hi[a] = std::max(hi[a], p[a]);
  }
}

void Aabb::grow(const Aabb& b) {
  for (size_t a = 0; a < 3; ++a) {
    lo[a] = std::min(lo[a], b.lo[a]);
    hi[a] = std::max(hi[a], b.hi[a]);
  }
}

bool Aabb::contains(const Aabb& b) const {
  for (size_t a = 0; a < 3; ++a) {
    if (b.lo[a] < lo[a] || b.hi[a] > hi[a]) {
      return false;
    }
  }
  return true;
}

double Aabb::half_area() const {
  const double dx = hi[0] - lo[0];
  const double dy = hi[1] - lo[1];
  const double dz = hi[2] - lo[2];
  if (dx < 0 || dy < 0 || dz < 0) {
    return 0;
  }
  return dx * dy + dy * dz + dz * dx;
}

Bvh build_bvh(std::vector<Triangle3> triangles, const BvhBuildOptions& options) {
  Bvh bvh;
  bvh.triangles = std::move(triangles);
  const uint32_t n = static_cast<uint32_t>(bvh.triangles.size());
  if (n == 0) {
    return bvh;
  }
  const int bins = std::clamp(options.bins, 2, 256);
  const uint32_t max_leaf = std::max<uint32_t>(1, options.max_leaf);
  std::vector<Aabb> boxes(n);
  std::vector<Point3> centres(n);
  for (uint32_t i = 0; i < n; ++i) {
    boxes[i] = triangle_box(bvh.triangles[i]);
    centres[i] = centroid(boxes[i]);
  }
  bvh.order.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    bvh.order[i] = i;
  }
  bvh.nodes.reserve(2 * static_cast<size_t>(n));
  bvh.nodes.emplace_back();
  std::vector<Task> work{Task{0, 0, n, 1}};
  std::vector<Bin> bin(static_cast<size_t>(bins));
  std::vector<double> right_area(static_cast<size_t>(bins));
  std::vector<uint32_t> right_count(static_cast<size_t>(bins));
  double root_area = 0;
  double sah = 0;
  while (!work.empty()) {
    const Task task = work.back();
    work.pop_back();
    Aabb box;
    Aabb centre_box;
    for (uint32_t k = task.begin; k < task.end; ++k) {
      box.grow(boxes[bvh.order[k]]);
      centre_box.grow(centres[bvh.order[k]]);
    }
    const uint32_t count = task.end - task.begin;
    const double area = box.half_area();
    if (task.node == 0) {
      root_area = area;
    }
    bvh.nodes[task.node].box = box;
    bvh.stats.max_depth = std::max(bvh.stats.max_depth, task.depth);
    Split best;
    for (int axis = 0; axis < 3 && count > 1; ++axis) {
      const size_t ax = static_cast<size_t>(axis);
      const double extent = centre_box.hi[ax] - centre_box.lo[ax];
      if (!(extent > 0)) {
        continue;
      }
      const double scale = bins / extent;
      std::fill(bin.begin(), bin.end(), Bin{});
      for (uint32_t k = task.begin; k < task.end; ++k) {
        const uint32_t i = bvh.order[k];
        Bin& b = bin[static_cast<size_t>(bin_of(centres[i][ax], centre_box.lo[ax], scale, bins))];
        b.box.grow(boxes[i]);
        ++b.count;
      }
      Aabb acc;
      uint32_t acc_count = 0;
      for (int b = bins - 1; b > 0; --b) {
        acc.grow(bin[static_cast<size_t>(b)].box);
        acc_count += bin[static_cast<size_t>(b)].count;
        right_area[static_cast<size_t>(b)] = acc.half_area();
        right_count[static_cast<size_t>(b)] = acc_count;
      }
      acc = Aabb{};
      acc_count = 0;
      for (int b = 0; b + 1 < bins; ++b) {
        acc.grow(bin[static_cast<size_t>(b)].box);
        acc_count += bin[static_cast<size_t>(b)].count;
        const size_t next = static_cast<size_t>(b) + 1;
        const uint32_t rc = right_count[next];
        if (acc_count == 0 || rc == 0) {
          continue;
        }
        const double a = area > 0 ? area : 1.0;
        const double cost =
            options.traversal_cost +
            options.intersection_cost * (acc.half_area() * acc_count + right_area[next] * rc) / a;
        if (cost < best.cost) {
          best = Split{true, axis, b, cost};
        }
      }
    }
    const double leaf_cost = options.intersection_cost * count;
    const bool make_leaf =
        count == 1 || (count <= max_leaf && (!best.found || best.cost >= leaf_cost));
    if (make_leaf) {
      bvh.nodes[task.node].first = task.begin;
      bvh.nodes[task.node].count = count;
      ++bvh.stats.leaves;
      bvh.stats.max_leaf_size = std::max(bvh.stats.max_leaf_size, count);
      sah += options.intersection_cost * count * area;
      continue;
    }
    uint32_t mid = task.begin + count / 2;  // every centroid coincides: halve by index
    if (best.found) {
      const size_t ax = static_cast<size_t>(best.axis);
      const double extent = centre_box.hi[ax] - centre_box.lo[ax];
      const double scale = bins / extent;
      const double lo = centre_box.lo[ax];
      auto* first = bvh.order.data() + task.begin;
      auto* last = bvh.order.data() + task.end;
      auto* cut = std::partition(first, last, [&](uint32_t i) {
        return bin_of(centres[i][ax], lo, scale, bins) <= best.bin;
      });
      mid = static_cast<uint32_t>(cut - bvh.order.data());
    }
    sah += options.traversal_cost * area;
    const uint32_t left = static_cast<uint32_t>(bvh.nodes.size());
    bvh.nodes.emplace_back();
    bvh.nodes.emplace_back();
    bvh.nodes[task.node].first = left;
    bvh.nodes[task.node].count = 0;
    work.push_back(Task{left + 1, mid, task.end, task.depth + 1});
    work.push_back(Task{left, task.begin, mid, task.depth + 1});
  }
  bvh.stats.nodes = bvh.nodes.size();
  bvh.stats.sah_cost = root_area > 0 ? sah / root_area : sah;
  return bvh;
}

std::string check_bvh(const Bvh& bvh) {
  const size_t n = bvh.triangles.size();
  if (n == 0) {
    return bvh.nodes.empty() ? "" : "nodes without triangles";
  }
  if (bvh.order.size() != n) {
    return "order holds " + std::to_string(bvh.order.size()) + " indices for " + std::to_string(n) +
           " triangles";
  }
  std::vector<uint32_t> seen(n, 0);
  uint64_t leaves = 0;
  uint32_t max_depth = 0;
  uint32_t max_leaf = 0;
  struct Item {
    uint32_t node;
    uint32_t depth;
  };
  std::vector<Item> stack{Item{0, 1}};
  std::vector<uint8_t> visited(bvh.nodes.size(), 0);
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    if (it.node >= bvh.nodes.size()) {
      return "node index " + std::to_string(it.node) + " beyond " +
             std::to_string(bvh.nodes.size()) + " nodes";
    }
    if (visited[it.node] != 0) {
      return "node " + std::to_string(it.node) + " reached twice";
    }
    visited[it.node] = 1;
    max_depth = std::max(max_depth, it.depth);
    const BvhNode& node = bvh.nodes[it.node];
    const std::string at = "node " + std::to_string(it.node);
    if (node.count == 0) {
      for (uint32_t c = node.first; c < node.first + 2; ++c) {
        if (c >= bvh.nodes.size() || c <= it.node) {
          return at + ": child " + std::to_string(c) + " out of order";
        }
        if (!node.box.contains(bvh.nodes[c].box)) {
          return at + ": box does not contain child " + std::to_string(c) + "'s box";
        }
        stack.push_back(Item{c, it.depth + 1});
      }
      continue;
    }
    ++leaves;
    max_leaf = std::max(max_leaf, node.count);
    if (size_t{node.first} + node.count > n) {
      return at + ": leaf range " + std::to_string(node.first) + "+" + std::to_string(node.count) +
             " beyond " + std::to_string(n);
    }
    for (uint32_t k = node.first; k < node.first + node.count; ++k) {
      const uint32_t i = bvh.order[k];
      if (i >= n) {
        return at + ": triangle index " + std::to_string(i) + " beyond " + std::to_string(n);
      }
      ++seen[i];
      Aabb tb;
      for (const Point3& p : bvh.triangles[i].v) {
        tb.grow(p);
      }
      if (!node.box.contains(tb)) {
        return at + ": box does not contain triangle " + std::to_string(i);
      }
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if (seen[i] != 1) {
      return "triangle " + std::to_string(i) + " is in " + std::to_string(seen[i]) +
             " leaves (expected 1)";
    }
  }
  for (size_t k = 0; k < visited.size(); ++k) {
    if (visited[k] == 0) {
      return "node " + std::to_string(k) + " is not reachable from the root";
    }
  }
  if (leaves != bvh.stats.leaves || bvh.nodes.size() != bvh.stats.nodes ||
      max_depth != bvh.stats.max_depth || max_leaf != bvh.stats.max_leaf_size) {
    return "stats disagree with the tree: leaves " + std::to_string(leaves) + " vs " +
           std::to_string(bvh.stats.leaves) + ", depth " + std::to_string(max_depth) + " vs " +
           std::to_string(bvh.stats.max_depth);
  }
  return "";
}

ClosestHit closest_hit(const Bvh& bvh, const Ray& ray, FaceCull cull, TraversalCounts* counts) {
  ClosestHit best;
  if (bvh.nodes.empty()) {
    return best;
  }
  Point3 inv{};
  for (size_t a = 0; a < 3; ++a) {
    inv[a] = ray.direction[a] != 0 ? 1.0 / ray.direction[a] : 0.0;
  }
  struct Entry {
    uint32_t node;
    double near_t;
  };
  // Depth-first with at most one pending sibling per level: max_depth + 1 entries. One
  // buffer per thread, so a ray allocates nothing.
  thread_local std::vector<Entry> stack;
  stack.clear();
  stack.reserve(size_t{bvh.stats.max_depth} + 2);
  std::vector<double> rejected_t;
  double root_near = 0;
  if (!enter_box(bvh.nodes[0].box, ray, inv, &root_near)) {
    return best;
  }
  stack.push_back(Entry{0, root_near});
  uint64_t visited = 0;
  uint64_t tests = 0;
  while (!stack.empty()) {
    const Entry e = stack.back();
    stack.pop_back();
    if (best.triangle != kNoHit && e.near_t > best.hit.t) {
      continue;
    }
    ++visited;
    const BvhNode& node = bvh.nodes[e.node];
    if (node.count != 0) {
      for (uint32_t k = node.first; k < node.first + node.count; ++k) {
        ++tests;
        const uint32_t i = bvh.order[k];
        consider(bvh.triangles[i], i, ray, cull, &best, &rejected_t);
      }
      continue;
    }
    double t_left = 0;
    double t_right = 0;
    const bool left = enter_box(bvh.nodes[node.first].box, ray, inv, &t_left);
    const bool right = enter_box(bvh.nodes[node.first + 1].box, ray, inv, &t_right);
    Entry near_child{node.first, t_left};
    Entry far_child{node.first + 1, t_right};
    if (left && right && t_right < t_left) {
      std::swap(near_child, far_child);
    }
    auto push = [&](const Entry& x) { stack.push_back(x); };
    if (left && right) {
      push(far_child);
      push(near_child);
    } else if (left) {
      push(Entry{node.first, t_left});
    } else if (right) {
      push(Entry{node.first + 1, t_right});
    }
  }
  count_rejections(rejected_t, &best);
  if (counts != nullptr) {
    counts->nodes_visited += visited;
    counts->triangle_tests += tests;
  }
  return best;
}

bool any_hit(const Bvh& bvh, const Ray& ray, FaceCull cull) {
  if (bvh.nodes.empty()) {
    return false;
  }
  Point3 inv{};
  for (size_t a = 0; a < 3; ++a) {
    inv[a] = ray.direction[a] != 0 ? 1.0 / ray.direction[a] : 0.0;
  }
  thread_local std::vector<uint32_t> stack;  // pending nodes; at most max_depth + 1
  stack.clear();
  double near_t = 0;
  if (!enter_box(bvh.nodes[0].box, ray, inv, &near_t)) {
    return false;
  }
  stack.push_back(0);
  while (!stack.empty()) {
    const BvhNode& node = bvh.nodes[stack.back()];
    stack.pop_back();
    if (node.count != 0) {
      for (uint32_t k = node.first; k < node.first + node.count; ++k) {
        if (intersect(bvh.triangles[bvh.order[k]], ray, cull).hit) {
          return true;
        }
      }
      continue;
    }
    for (uint32_t child : {node.first, node.first + 1}) {
      if (enter_box(bvh.nodes[child].box, ray, inv, &near_t)) {
        stack.push_back(child);
      }
    }
  }
  return false;
}

ClosestHit closest_hit_brute_force(const std::vector<Triangle3>& triangles, const Ray& ray,
                                   FaceCull cull) {
  ClosestHit best;
  std::vector<double> rejected_t;
  for (size_t i = 0; i < triangles.size(); ++i) {
    consider(triangles[i], static_cast<uint32_t>(i), ray, cull, &best, &rejected_t);
  }
  count_rejections(rejected_t, &best);
  return best;
}

}  // namespace fxr::reference::ray
