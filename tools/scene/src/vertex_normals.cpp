#include "fxr/scene/vertex_normals.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

namespace fxr::scene {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Beyond this many faces on one (non-manifold) edge, only neighbours in the sorted run are
/// compared, so a pathological fan costs O(n) instead of O(n^2).
constexpr size_t kMaxAllPairsFacesPerEdge = 16;

Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double length(const Vec3d& v) { return std::sqrt(dot(v, v)); }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
bool finite3(const Vec3d& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

/// Angle at `p` between the edges towards `q` and `r`; atan2 stays accurate near 0 and pi.
double corner_angle(const Vec3d& p, const Vec3d& q, const Vec3d& r) {
  const Vec3d u = sub(q, p);
  const Vec3d v = sub(r, p);
  return std::atan2(length(cross(u, v)), dot(u, v));
}

class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  size_t find(size_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];  // path halving
      x = parent_[x];
    }
    return x;
  }
  /// The smaller index becomes the root, so roots do not depend on the order of joins.
  void join(size_t a, size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) {
      parent_[std::max(a, b)] = std::min(a, b);
    }
  }

 private:
  std::vector<size_t> parent_;
};

/// Welded position ids, one per input vertex: equal coordinates give equal ids (+0 and -0
/// are equal); a non-finite position is never welded.
std::vector<uint32_t> weld_positions(const std::vector<Vec3d>& positions) {
  std::vector<uint32_t> id(positions.size());
  std::map<Vec3d, uint32_t> seen;
  uint32_t next = 0;
  for (size_t v = 0; v < positions.size(); ++v) {
    if (!finite3(positions[v])) {
      id[v] = next++;
      continue;
    }
    const auto inserted = seen.emplace(positions[v], next);
    id[v] = inserted.first->second;
    if (inserted.second) {
      ++next;
    }
  }
  return id;
}

}  // namespace

Vec3d face_normal_raw(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  return cross(sub(b, a), sub(c, a));
}

MeshData compute_vertex_normals(const MeshData& mesh, double crease_angle_degrees,
                                NormalWeighting weighting) {
  const size_t triangles = mesh.indices.size() / 3;
  const size_t corners = 3 * triangles;
  for (size_t c = 0; c < corners; ++c) {
    if (mesh.indices[c] >= mesh.positions.size()) {
      return MeshData{};
    }
  }
  const std::vector<uint32_t> weld = weld_positions(mesh.positions);
  auto position_of = [&](size_t corner) { return weld[mesh.indices[corner]]; };
  auto point_of = [&](size_t corner) -> const Vec3d& {
    return mesh.positions[mesh.indices[corner]];
  };

  // Unit face normals (zero for a degenerate face) and per-corner weights.
  std::vector<Vec3d> face_unit(triangles, Vec3d{0, 0, 0});
  std::vector<bool> face_ok(triangles, false);
  std::vector<double> corner_weight(corners, 0);
  for (size_t t = 0; t < triangles; ++t) {
    const Vec3d& a = point_of(3 * t);
    const Vec3d& b = point_of(3 * t + 1);
    const Vec3d& c = point_of(3 * t + 2);
    const Vec3d n = face_normal_raw(a, b, c);
    const double len = length(n);
    if (!(len > 0) || !std::isfinite(len)) {
      continue;
    }
    face_ok[t] = true;
    face_unit[t] = {n[0] / len, n[1] / len, n[2] / len};
    if (weighting == NormalWeighting::kArea) {
      corner_weight[3 * t] = corner_weight[3 * t + 1] = corner_weight[3 * t + 2] = len;
    } else {
      corner_weight[3 * t] = corner_angle(a, b, c);
      corner_weight[3 * t + 1] = corner_angle(b, c, a);
      corner_weight[3 * t + 2] = corner_angle(c, a, b);
    }
  }

  // Smooth groups: corners at one position joined across shared edges that are not creases.
  double crease = crease_angle_degrees;
  if (!(crease > 0)) {
    crease = 0;  // also NaN
  }
  const bool all_smooth = crease >= 180;
  const double cos_crease = std::cos(crease * kPi / 180);
  auto smooth = [&](size_t t1, size_t t2) {
    return crease > 0 && (all_smooth || dot(face_unit[t1], face_unit[t2]) > cos_crease);
  };
  DisjointSets groups(corners);
  if (crease > 0) {
    // Every edge of every proper face, sorted by its (low, high) position ids.
    struct Edge {
      uint32_t low;
      uint32_t high;
      uint32_t triangle;
      uint8_t low_slot;  ///< corner of the triangle at `low` (0..2)
      uint8_t high_slot;
      bool operator<(const Edge& o) const {
        return std::tie(low, high, triangle, low_slot) <
               std::tie(o.low, o.high, o.triangle, o.low_slot);
      }
    };
    std::vector<Edge> edges;
    edges.reserve(corners);
    for (size_t t = 0; t < triangles; ++t) {
      if (!face_ok[t]) {
        continue;
      }
      for (uint8_t k = 0; k < 3; ++k) {
        const auto k1 = static_cast<uint8_t>((k + 1) % 3);
        const uint32_t p = position_of(3 * t + k);
        const uint32_t q = position_of(3 * t + k1);
        const auto tri = static_cast<uint32_t>(t);
        edges.push_back(p < q ? Edge{p, q, tri, k, k1} : Edge{q, p, tri, k1, k});
      }
    }
    std::sort(edges.begin(), edges.end());
    // Joins the corners of two faces at both ends of their shared edge.
    auto join_across = [&](const Edge& e1, const Edge& e2) {
      if (e1.triangle == e2.triangle || !smooth(e1.triangle, e2.triangle)) {
        return;
      }
      const size_t c1 = 3 * size_t{e1.triangle};
      const size_t c2 = 3 * size_t{e2.triangle};
      groups.join(c1 + e1.low_slot, c2 + e2.low_slot);
      groups.join(c1 + e1.high_slot, c2 + e2.high_slot);
    };
    for (size_t run = 0; run < edges.size();) {
      size_t end = run + 1;
      while (end < edges.size() && edges[end].low == edges[run].low &&
             edges[end].high == edges[run].high) {
        ++end;
      }
      if (end - run <= kMaxAllPairsFacesPerEdge) {
        for (size_t i = run; i < end; ++i) {
          for (size_t j = i + 1; j < end; ++j) {
            join_across(edges[i], edges[j]);
          }
        }
      } else {
        for (size_t i = run; i + 1 < end; ++i) {
          join_across(edges[i], edges[i + 1]);
        }
      }
      run = end;
    }
  }

  // Corners of degenerate faces join the first proper corner at their position (in corner
  // order), or else each other.
  {
    std::vector<size_t> first_proper(
        weld.empty() ? 0 : *std::max_element(weld.begin(), weld.end()) + 1, corners);
    std::vector<size_t> first_degenerate(first_proper.size(), corners);
    for (size_t c = 0; c < corners; ++c) {
      size_t& first =
          face_ok[c / 3] ? first_proper[position_of(c)] : first_degenerate[position_of(c)];
      if (first == corners) {
        first = c;
      }
    }
    for (size_t c = 0; c < corners; ++c) {
      if (!face_ok[c / 3]) {
        const uint32_t p = position_of(c);
        groups.join(c, first_proper[p] != corners ? first_proper[p] : first_degenerate[p]);
      }
    }
  }

  // Group normals, then output vertices in order of first use.
  std::vector<Vec3d> sum(corners, Vec3d{0, 0, 0});
  std::vector<size_t> first_face(corners, triangles);
  for (size_t c = 0; c < corners; ++c) {
    const size_t t = c / 3;
    if (!face_ok[t]) {
      continue;
    }
    const size_t root = groups.find(c);
    for (int i = 0; i < 3; ++i) {
      sum[root][i] += corner_weight[c] * face_unit[t][i];
    }
    first_face[root] = std::min(first_face[root], t);
  }
  MeshData out;
  out.indices.assign(corners, 0);
  std::vector<uint32_t> out_vertex(corners, UINT32_MAX);
  for (size_t c = 0; c < corners; ++c) {
    const size_t root = groups.find(c);
    if (out_vertex[root] == UINT32_MAX) {
      out_vertex[root] = static_cast<uint32_t>(out.positions.size());
      out.positions.push_back(point_of(c));
      const double len = length(sum[root]);
      if (len > 0 && std::isfinite(len)) {
        out.normals.push_back({sum[root][0] / len, sum[root][1] / len, sum[root][2] / len});
      } else if (first_face[root] < triangles) {
        out.normals.push_back(face_unit[first_face[root]]);  // the weighted normals cancelled
      } else {
        out.normals.push_back({0, 0, 1});  // only degenerate faces here
      }
    }
    out.indices[c] = out_vertex[root];
  }
  return out;
}

}  // namespace fxr::scene
