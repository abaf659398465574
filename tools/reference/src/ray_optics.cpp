#include "fxr/reference/ray_optics.hpp"

#include <cmath>

namespace fxr::reference::optics {
namespace {

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

Vec3 reflect(const Vec3& d, const Vec3& n) {
  const double k = 2 * dot(d, n);
  return Vec3{d[0] - k * n[0], d[1] - k * n[1], d[2] - k * n[2]};
}

bool refract(const Vec3& d, const Vec3& n, double eta, Vec3* t) {
  if (eta == 1) {
    *t = d;
    return true;
  }
  const double cos_i = -dot(d, n);
  const double cos_t2 = 1 - eta * eta * (1 - cos_i * cos_i);
  if (cos_t2 < 0) {
    return false;
  }
  const double k = eta * cos_i - std::sqrt(cos_t2);
  *t = Vec3{eta * d[0] + k * n[0], eta * d[1] + k * n[1], eta * d[2] + k * n[2]};
  return true;
}

}  // namespace fxr::reference::optics
