#include "radiosity_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace fxr::radiosity::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

scene::ObjectDesc rectangle(const Vec3d& o, const Vec3d& u, const Vec3d& v, double reflectance,
                            double emission) {
  scene::ObjectDesc d;
  d.mesh.positions = {o,
                      {o[0] + u[0], o[1] + u[1], o[2] + u[2]},
                      {o[0] + u[0] + v[0], o[1] + u[1] + v[1], o[2] + u[2] + v[2]},
                      {o[0] + v[0], o[1] + v[1], o[2] + v[2]}};
  d.mesh.indices = {0, 1, 2, 0, 2, 3};
  d.material.diffuse = {reflectance, reflectance, reflectance};
  d.material.emission = {emission, emission, emission};
  return d;
}

scene::Scene closed_box(double s, double reflectance, double ceiling_emission) {
  scene::Scene box;
  const double r = reflectance;
  // Each face's (u, v) turns so u x v points into the box.
  box.objects.push_back(rectangle({0, 0, 0}, {0, s, 0}, {0, 0, s}, r, 0));  // x = 0, +x
  box.objects.push_back(rectangle({s, 0, 0}, {0, 0, s}, {0, s, 0}, r, 0));  // x = s, -x
  box.objects.push_back(rectangle({0, 0, 0}, {0, 0, s}, {s, 0, 0}, r, 0));  // y = 0, +y
  box.objects.push_back(rectangle({0, s, 0}, {s, 0, 0}, {0, 0, s}, r, ceiling_emission));
  box.objects.push_back(rectangle({0, 0, 0}, {s, 0, 0}, {0, s, 0}, r, 0));  // z = 0, +z
  box.objects.push_back(rectangle({0, 0, s}, {0, s, 0}, {s, 0, 0}, r, 0));  // z = s, -z
  return box;
}

scene::Scene parallel_squares(double d) {
  scene::Scene s;
  s.objects.push_back(rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 0));
  s.objects.push_back(rectangle({0, 0, d}, {0, 1, 0}, {1, 0, 0}, 0, 0));
  return s;
}

scene::Scene perpendicular_squares() {
  scene::Scene s;
  s.objects.push_back(rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 0));
  s.objects.push_back(rectangle({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 0, 0));
  return s;
}

double parallel_rectangles_form_factor(double a, double b, double c) {
  const double x = a / c;
  const double y = b / c;
  const double x2 = 1 + x * x;
  const double y2 = 1 + y * y;
  return 2 / (kPi * x * y) *
         (std::log(std::sqrt(x2 * y2 / (x2 + y2 - 1))) +
          x * std::sqrt(y2) * std::atan(x / std::sqrt(y2)) +
          y * std::sqrt(x2) * std::atan(y / std::sqrt(x2)) - x * std::atan(x) - y * std::atan(y));
}

double perpendicular_rectangles_form_factor(double w, double h, double l) {
  const double ww = w / l;
  const double hh = h / l;
  const double w2 = ww * ww;
  const double h2 = hh * hh;
  const double d = std::sqrt(w2 + h2);
  const double log_term = std::log((1 + w2) * (1 + h2) / (1 + w2 + h2)) +
                          w2 * std::log(w2 * (1 + w2 + h2) / ((1 + w2) * (w2 + h2))) +
                          h2 * std::log(h2 * (1 + h2 + w2) / ((1 + h2) * (h2 + w2)));
  return 1 / (kPi * ww) *
         (ww * std::atan(1 / ww) + hh * std::atan(1 / hh) - d * std::atan(1 / d) + log_term / 4);
}

PatchMesh patches_of(const scene::Scene& s, double max_edge) {
  PatchMesh mesh;
  std::string error;
  PatchOptions options;
  options.max_edge = max_edge;
  EXPECT_TRUE(build_patches(s, options, &mesh, &error)) << error;
  return mesh;
}

}  // namespace fxr::radiosity::test
