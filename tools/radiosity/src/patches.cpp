#include "fxr/radiosity/patches.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace fxr::radiosity {
namespace {

Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double length(const Vec3d& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/// a + t (b - a), per coordinate.
Vec3d lerp(const Vec3d& a, const Vec3d& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

/// Splits of one mesh triangle: 0 when it is degenerate (dropped).
struct TrianglePlan {
  std::array<uint32_t, 3> mesh_vertices{};
  std::array<Vec3d, 3> corners{};  ///< world space
  uint32_t splits = 0;
};

/// A lattice point shared between triangles: a mesh vertex {0, v, 0, 0}, or the step-th
/// point from mesh vertex lo towards hi of an edge cut into n {n, lo, hi, step}.
using SharedKey = std::array<uint64_t, 4>;

class ObjectPatcher {
 public:
  ObjectPatcher(PatchMesh* mesh, const scene::ObjectDesc& object, uint32_t object_index)
      : mesh_(mesh), object_(object), object_index_(object_index) {}

  void add(const TrianglePlan& t) {
    const uint32_t n = t.splits;
    // Lattice point (i, j), i + j <= n, is A + i/n (B - A) + j/n (C - A); row j starts at
    // row_start[j] in `points`.
    std::vector<uint32_t> points;
    std::vector<size_t> row_start;
    for (uint32_t j = 0; j <= n; ++j) {
      row_start.push_back(points.size());
      for (uint32_t i = 0; i + j <= n; ++i) {
        points.push_back(lattice_vertex(t, i, j));
      }
    }
    auto at = [&](uint32_t i, uint32_t j) { return points[row_start[j] + i]; };
    for (uint32_t j = 0; j < n; ++j) {
      for (uint32_t i = 0; i + j < n; ++i) {
        add_patch(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j + 1 < n) {
          add_patch(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
        }
      }
    }
  }

 private:
  uint32_t new_vertex(const Vec3d& p) {
    mesh_->positions.push_back(p);
    return static_cast<uint32_t>(mesh_->positions.size() - 1);
  }

  uint32_t shared_vertex(const SharedKey& key, const Vec3d& p) {
    const auto found = shared_.find(key);
    if (found != shared_.end()) {
      return found->second;
    }
    const uint32_t index = new_vertex(p);
    shared_.emplace(key, index);
    return index;
  }

  /// The point `step` of `n` along the mesh edge (u, v), computed from its lower mesh index
  /// so both triangles of the edge get the same coordinates.
  uint32_t edge_vertex(const TrianglePlan& t, int u, int v, uint32_t step) {
    const uint32_t n = t.splits;
    int lo = u;
    int hi = v;
    if (t.mesh_vertices[u] > t.mesh_vertices[v]) {
      std::swap(lo, hi);
      step = n - step;
    }
    const SharedKey key{n, t.mesh_vertices[lo], t.mesh_vertices[hi], step};
    return shared_vertex(key, lerp(t.corners[lo], t.corners[hi], static_cast<double>(step) / n));
  }

  uint32_t lattice_vertex(const TrianglePlan& t, uint32_t i, uint32_t j) {
    const uint32_t n = t.splits;
    const uint32_t k = n - i - j;  // the weight of corner A, in steps
    if (i == 0 && j == 0) {
      return shared_vertex({0, t.mesh_vertices[0], 0, 0}, t.corners[0]);
    }
    if (i == n) {
      return shared_vertex({0, t.mesh_vertices[1], 0, 0}, t.corners[1]);
    }
    if (j == n) {
      return shared_vertex({0, t.mesh_vertices[2], 0, 0}, t.corners[2]);
    }
    if (j == 0) {
      return edge_vertex(t, 0, 1, i);
    }
    if (i == 0) {
      return edge_vertex(t, 0, 2, j);
    }
    if (k == 0) {
      return edge_vertex(t, 1, 2, j);
    }
    const double fi = static_cast<double>(i) / n;
    const double fj = static_cast<double>(j) / n;
    const Vec3d& a = t.corners[0];
    const Vec3d& b = t.corners[1];
    const Vec3d& c = t.corners[2];
    return new_vertex({a[0] + fi * (b[0] - a[0]) + fj * (c[0] - a[0]),
                       a[1] + fi * (b[1] - a[1]) + fj * (c[1] - a[1]),
                       a[2] + fi * (b[2] - a[2]) + fj * (c[2] - a[2])});
  }

  void add_patch(uint32_t a, uint32_t b, uint32_t c) {
    const Vec3d& pa = mesh_->positions[a];
    const Vec3d& pb = mesh_->positions[b];
    const Vec3d& pc = mesh_->positions[c];
    const Vec3d n = cross(sub(pb, pa), sub(pc, pa));
    const double twice_area = length(n);
    Patch p;
    p.vertices = {a, b, c};
    p.area = 0.5 * twice_area;
    for (int k = 0; k < 3; ++k) {
      p.centre[k] = (pa[k] + pb[k] + pc[k]) / 3;
      p.normal[k] = n[k] / twice_area;  // the mesh triangle is not degenerate, nor its parts
    }
    p.reflectance = object_.material.diffuse;
    p.emission = object_.material.emission;
    p.object = object_index_;
    mesh_->patches.push_back(p);
  }

  PatchMesh* mesh_;
  const scene::ObjectDesc& object_;
  uint32_t object_index_;
  std::map<SharedKey, uint32_t> shared_;
};

Vec3d world_position(const scene::ObjectDesc& o, const Vec3d& p) {
  return {o.translation[0] + o.scale * p[0], o.translation[1] + o.scale * p[1],
          o.translation[2] + o.scale * p[2]};
}

}  // namespace

bool build_patches(const scene::Scene& scene, const PatchOptions& options, PatchMesh* mesh,
                   std::string* error) {
  if (!(options.max_edge > 0) || !std::isfinite(options.max_edge)) {
    std::ostringstream s;
    s << "the patch edge length must be a number > 0, got " << options.max_edge;
    *error = s.str();
    return false;
  }
  // Plan every triangle first, so a subdivision beyond the budget is refused before any
  // patch is allocated. Splits are capped at 2^16 (n^2 <= 2^32 fits the double count).
  constexpr double kMaxSplits = 65536;
  std::vector<std::vector<TrianglePlan>> plans(scene.objects.size());
  double total = 0;
  for (size_t o = 0; o < scene.objects.size(); ++o) {
    const scene::ObjectDesc& object = scene.objects[o];
    const scene::MeshData& m = object.mesh;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      TrianglePlan plan;
      double longest = 0;
      for (int k = 0; k < 3; ++k) {
        plan.mesh_vertices[k] = m.indices[t + k];
        plan.corners[k] = world_position(object, m.positions[m.indices[t + k]]);
      }
      for (int k = 0; k < 3; ++k) {
        longest = std::max(longest, length(sub(plan.corners[(k + 1) % 3], plan.corners[k])));
      }
      const double twice_area = length(
          cross(sub(plan.corners[1], plan.corners[0]), sub(plan.corners[2], plan.corners[0])));
      if (!(twice_area > 2 * kDegenerateAreaRatio * longest * longest)) {
        continue;
      }
      const double splits = std::max(1.0, std::ceil(longest / options.max_edge));
      total += splits > kMaxSplits ? kMaxSplits * kMaxSplits : splits * splits;
      if (splits > kMaxSplits || total > options.max_patches) {
        std::ostringstream s;
        s << "patches of at most " << options.max_edge << " units would be more than "
          << options.max_patches << " (" << total << " by object " << o << "): use a longer edge";
        *error = s.str();
        return false;
      }
      plan.splits = static_cast<uint32_t>(splits);
      plans[o].push_back(plan);
    }
  }
  PatchMesh out;
  out.patches.reserve(static_cast<size_t>(total));
  for (size_t o = 0; o < scene.objects.size(); ++o) {
    ObjectPatcher patcher(&out, scene.objects[o], static_cast<uint32_t>(o));
    for (const TrianglePlan& plan : plans[o]) {
      patcher.add(plan);
    }
  }
  *mesh = std::move(out);
  return true;
}

}  // namespace fxr::radiosity
