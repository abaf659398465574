// World-space camera geometry for the ray tracer's tests, written from the scene's camera
// (eye, target, up, fovy) without the reference's matrices: the ray through a pixel centre
// and the pixel a point projects to, plus a box (slab) test.
#ifndef FXR_TESTS_REFERENCE_RAYTRACE_TEST_SUPPORT_HPP
#define FXR_TESTS_REFERENCE_RAYTRACE_TEST_SUPPORT_HPP

#include <algorithm>
#include <array>
#include <cmath>

#include "fxr/scene/scene.hpp"

namespace fxr::reference::test {

using V3 = std::array<double, 3>;

inline double dot3(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline V3 sub3(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3 unit3(const V3& a) {
  const double l = std::sqrt(dot3(a, a));
  return {a[0] / l, a[1] / l, a[2] / l};
}
inline V3 cross3(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

struct CameraFrame {
  V3 forward;
  V3 right;
  V3 up;
  double tan_half;
  double aspect;
};

inline CameraFrame camera_frame(const scene::Scene& s) {
  CameraFrame c{};
  c.forward = unit3(sub3(s.camera.target, s.camera.eye));
  c.right = unit3(cross3(c.forward, s.camera.up));
  c.up = cross3(c.right, c.forward);
  c.tan_half = std::tan(s.camera.fovy_degrees * 3.14159265358979323846 / 360.0);
  c.aspect = static_cast<double>(s.width) / s.height;
  return c;
}

/// World direction of the ray through pixel (x, y)'s centre (not unit length).
inline V3 pixel_ray(const scene::Scene& s, int x, int y) {
  const CameraFrame c = camera_frame(s);
  const double xn = 2.0 * (x + 0.5) / s.width - 1.0;
  const double yn = 1.0 - 2.0 * (y + 0.5) / s.height;
  V3 d{};
  for (size_t a = 0; a < 3; ++a) {
    d[a] = c.forward[a] + xn * c.aspect * c.tan_half * c.right[a] + yn * c.tan_half * c.up[a];
  }
  return d;
}

/// The pixel whose centre is nearest to where world point p projects.
inline std::array<int, 2> project_to_pixel(const scene::Scene& s, const V3& p) {
  const CameraFrame c = camera_frame(s);
  const V3 v = sub3(p, s.camera.eye);
  const double z = dot3(v, c.forward);
  const double xn = dot3(v, c.right) / z / (c.aspect * c.tan_half);
  const double yn = dot3(v, c.up) / z / c.tan_half;
  return {static_cast<int>(std::floor((xn + 1) / 2 * s.width)),
          static_cast<int>(std::floor((1 - yn) / 2 * s.height))};
}

struct BoxHit {
  bool hit = false;
  double t = 0;
  V3 normal{};       ///< outward normal of the face entered
  double slack = 0;  ///< how far the entry is from the box's other slabs (edge distance)
};

/// Where the ray o + t d (t > 0) enters the box [lo, hi], by slabs.
inline BoxHit hit_box(const V3& o, const V3& d, const V3& lo, const V3& hi) {
  double t_in = -1e300;
  double t_out = 1e300;
  double second = -1e300;
  size_t axis = 0;
  for (size_t a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (o[a] < lo[a] || o[a] > hi[a]) {
        return {};
      }
      continue;
    }
    double t0 = (lo[a] - o[a]) / d[a];
    double t1 = (hi[a] - o[a]) / d[a];
    if (t0 > t1) {
      std::swap(t0, t1);
    }
    if (t0 > t_in) {
      second = t_in;
      t_in = t0;
      axis = a;
    } else {
      second = std::max(second, t0);
    }
    t_out = std::min(t_out, t1);
  }
  BoxHit h;
  if (!(t_in <= t_out) || t_out <= 0 || t_in <= 0) {
    return h;
  }
  h.hit = true;
  h.t = t_in;
  h.normal[axis] = d[axis] > 0 ? -1 : 1;
  h.slack = std::min(t_in - second, t_out - t_in) * std::sqrt(dot3(d, d));
  return h;
}

}  // namespace fxr::reference::test

#endif  // FXR_TESTS_REFERENCE_RAYTRACE_TEST_SUPPORT_HPP
