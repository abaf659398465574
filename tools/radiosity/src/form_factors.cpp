#include "fxr/radiosity/form_factors.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "fxr/radiosity/sample_pattern.hpp"

namespace fxr::radiosity {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Visibility rays start and end this fraction of the scene's bounding-box diagonal off
/// their patches: far above the rounding of the hit test (about 1e-16 relative), far below
/// any gap a scene models.
constexpr double kSurfaceOffsetRatio = 1e-7;

Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double length(const Vec3d& v) { return std::sqrt(dot(v, v)); }
Vec3d lifted(const Vec3d& p, const Vec3d& n, double d) {
  return {p[0] + d * n[0], p[1] + d * n[1], p[2] + d * n[2]};
}

/// True when some corner of `corners` is strictly in front of the plane (p, n).
bool any_in_front(const std::array<Vec3d, 3>& corners, const Vec3d& p, const Vec3d& n) {
  return std::any_of(corners.begin(), corners.end(),
                     [&](const Vec3d& v) { return dot(n, sub(v, p)) > 0; });
}

}  // namespace

double point_to_triangle_form_factor(const Vec3d& x, const Vec3d& n,
                                     const std::array<Vec3d, 3>& triangle) {
  // Clip to the half-space n.(v - x) >= 0 (Sutherland-Hodgman, one plane): at most 4
  // corners, relative to x.
  std::array<Vec3d, 4> poly{};
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    const Vec3d a = sub(triangle[k], x);
    const Vec3d b = sub(triangle[(k + 1) % 3], x);
    const double da = dot(n, a);
    const double db = dot(n, b);
    if (da >= 0) {
      poly[count++] = a;
    }
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      poly[count++] = {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
                       a[2] + t * (b[2] - a[2])};
    }
  }
  if (count < 3) {
    return 0;
  }
  // Lambert: F = 1/(2 pi) |sum_k gamma_k n . (R_k x R_k+1) / |R_k x R_k+1||, gamma_k the
  // angle between R_k and R_k+1.
  double sum = 0;
  for (int k = 0; k < count; ++k) {
    const Vec3d& a = poly[k];
    const Vec3d& b = poly[(k + 1) % count];
    const Vec3d c = cross(a, b);
    const double c_length = length(c);
    if (c_length > 0) {
      sum += std::atan2(c_length, dot(a, b)) * dot(n, c) / c_length;
    }
  }
  return std::fabs(sum) / (2 * kPi);
}

FormFactorCaster::FormFactorCaster(const PatchMesh& mesh, const FormFactorOptions& options)
    : mesh_(mesh), options_(options) {
  options_.source_samples = std::clamp(options_.source_samples, 1, 64);
  options_.target_samples = std::clamp(options_.target_samples, 1, 64);
  std::vector<reference::ray::Triangle3> triangles;
  triangles.reserve(mesh.patches.size());
  reference::ray::Aabb box;
  for (uint32_t p = 0; p < mesh.patches.size(); ++p) {
    reference::ray::Triangle3 t;
    t.v = corners(p);
    for (const Vec3d& v : t.v) {
      box.grow(v);
    }
    triangles.push_back(t);
  }
  bvh_ = reference::ray::build_bvh(std::move(triangles));
  const double diagonal = mesh.patches.empty() ? 0 : length(sub(box.hi, box.lo));
  surface_offset_ = kSurfaceOffsetRatio * diagonal;
  source_points_.resize(mesh.patches.size());
  target_points_.resize(mesh.patches.size());
  for (uint32_t p = 0; p < mesh.patches.size(); ++p) {
    const Vec3d& n = mesh.patches[p].normal;
    source_points_[p] = triangle_samples(corners(p), options_.source_samples, options_.jitter,
                                         options_.seed, uint64_t{2} * p);
    target_points_[p] = triangle_samples(corners(p), options_.target_samples, options_.jitter,
                                         options_.seed, uint64_t{2} * p + 1);
    for (Vec3d& v : source_points_[p]) {
      v = lifted(v, n, surface_offset_);
    }
    for (Vec3d& v : target_points_[p]) {
      v = lifted(v, n, surface_offset_);
    }
  }
}

std::array<Vec3d, 3> FormFactorCaster::corners(uint32_t p) const {
  const Patch& patch = mesh_.patches[p];
  return {mesh_.positions[patch.vertices[0]], mesh_.positions[patch.vertices[1]],
          mesh_.positions[patch.vertices[2]]};
}

bool FormFactorCaster::visible(const Vec3d& from, const Vec3d& to, uint64_t* rays) const {
  if (!options_.visibility) {
    return true;
  }
  reference::ray::Ray ray;
  ray.origin = from;
  ray.direction = sub(to, from);
  ray.t_min = 0;
  ray.t_max = 1;
  ++*rays;
  return !reference::ray::any_hit(bvh_, ray);
}

double FormFactorCaster::pair(uint32_t i, uint32_t j) { return pair_counted(i, j, &rays_); }

double FormFactorCaster::pair_counted(uint32_t i, uint32_t j, uint64_t* rays) const {
  if (i == j) {
    return 0;
  }
  const Patch& pi = mesh_.patches[i];
  const Patch& pj = mesh_.patches[j];
  const std::array<Vec3d, 3> ci = corners(i);
  const std::array<Vec3d, 3> cj = corners(j);
  if (!any_in_front(cj, pi.centre, pi.normal) || !any_in_front(ci, pj.centre, pj.normal)) {
    return 0;  // one faces away from the other, or they are coplanar
  }
  const std::vector<Vec3d>& xs = source_points_[i];
  const std::vector<Vec3d>& ys = target_points_[j];
  double sum = 0;
  if (options_.kernel == FormFactorKernel::kPointToPatch) {
    for (const Vec3d& x : xs) {
      const double f = point_to_triangle_form_factor(x, pi.normal, cj);
      if (f <= 0) {
        continue;
      }
      // Rays go to the points of j in front of x's tangent plane (the clipped polygon);
      // when none is, j is taken as unoccluded (a sliver: its f is small).
      int seen = 0;
      int in_front = 0;
      for (const Vec3d& y : ys) {
        if (dot(pi.normal, sub(y, x)) > 0) {
          ++in_front;
          seen += visible(x, y, rays) ? 1 : 0;
        }
      }
      sum += in_front > 0 ? f * seen / in_front : f;
    }
    return sum / static_cast<double>(xs.size());
  }
  for (const Vec3d& x : xs) {
    for (const Vec3d& y : ys) {
      const Vec3d d = sub(y, x);
      const double r2 = dot(d, d);
      const double cos_i = dot(pi.normal, d);
      const double cos_j = -dot(pj.normal, d);
      if (cos_i <= 0 || cos_j <= 0 || r2 <= 0 || !visible(x, y, rays)) {
        continue;
      }
      sum += cos_i * cos_j / (kPi * r2 * r2);  // the cosines carry one r each
    }
  }
  return sum * pj.area / static_cast<double>(xs.size() * ys.size());
}

std::vector<double> FormFactorCaster::row(uint32_t i, const std::vector<bool>& skip) {
  const auto n = static_cast<uint32_t>(mesh_.patches.size());
  std::vector<double> f(n, 0.0);
  int threads = options_.threads;
  if (threads <= 0) {
    threads = static_cast<int>(std::min(8u, std::max(1u, std::thread::hardware_concurrency())));
  }
  threads = std::clamp(threads, 1, 64);
  // Interleaved j (j = t, t + threads, ...): neighbouring patches cost alike, so the
  // workers finish together.
  std::vector<uint64_t> rays(static_cast<size_t>(threads), 0);
  auto work = [&](int t) {
    for (uint32_t j = static_cast<uint32_t>(t); j < n; j += static_cast<uint32_t>(threads)) {
      if (skip.empty() || !skip[j]) {
        f[j] = pair_counted(i, j, &rays[static_cast<size_t>(t)]);
      }
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) {
    workers.emplace_back(work, t);
  }
  work(0);
  for (std::thread& w : workers) {
    w.join();
  }
  for (uint64_t r : rays) {
    rays_ += r;
  }
  return f;
}

}  // namespace fxr::radiosity
