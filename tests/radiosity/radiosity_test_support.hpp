// Scenes for the radiosity tests: rectangles and boxes built from corners, and the closed
// forms the form factors are checked against.
#ifndef FXR_TESTS_RADIOSITY_TEST_SUPPORT_HPP
#define FXR_TESTS_RADIOSITY_TEST_SUPPORT_HPP

#include "fxr/radiosity/patches.hpp"
#include "fxr/scene/scene.hpp"

namespace fxr::radiosity::test {

/// The parallelogram o, o + u, o + u + v, o + v as two triangles; its front (counter-
/// clockwise) side faces u x v.
scene::ObjectDesc rectangle(const Vec3d& o, const Vec3d& u, const Vec3d& v, double reflectance,
                            double emission);

/// The six faces of the box [0, size]^3 facing inwards, faces in the order -x, +x, -y, +y,
/// -z, +z (six objects); the +y face (the ceiling) emits `ceiling_emission`.
scene::Scene closed_box(double size, double reflectance, double ceiling_emission);

/// Two unit squares facing each other at distance d (object 0 at z = 0 facing +z, object 1
/// at z = d facing -z).
scene::Scene parallel_squares(double d);

/// Unit squares sharing the edge along x: object 0 the floor z = 0 facing +z, object 1 the
/// wall y = 0 facing +y.
scene::Scene perpendicular_squares();

/// The form factor of two parallel, directly opposed rectangles a x b at distance c.
double parallel_rectangles_form_factor(double a, double b, double c);

/// The form factor from rectangle 1 (w wide, l along the shared edge) to rectangle 2 (h
/// wide), perpendicular and sharing the edge of length l.
double perpendicular_rectangles_form_factor(double w, double h, double l);

/// The scene's patches at `max_edge` (a failure is a test failure, with the error).
PatchMesh patches_of(const scene::Scene& s, double max_edge);

/// F from the patches of object `from` to those of object `to`: sum_i A_i sum_j F_ij / A,
/// with row_of(i) a function of j giving F_ij.
template <typename RowOf>
double object_form_factor_with(const PatchMesh& mesh, uint32_t from, uint32_t to, RowOf row_of) {
  double weighted = 0;
  double area = 0;
  for (uint32_t i = 0; i < mesh.patches.size(); ++i) {
    if (mesh.patches[i].object != from) {
      continue;
    }
    area += mesh.patches[i].area;
    const auto f = row_of(i);
    for (uint32_t j = 0; j < mesh.patches.size(); ++j) {
      if (mesh.patches[j].object == to) {
        weighted += mesh.patches[i].area * f(j);
      }
    }
  }
  return weighted / area;
}

/// object_form_factor_with pair by pair (the ray caster casts only the pairs asked for).
template <typename Caster>
double object_form_factor(const PatchMesh& mesh, Caster* caster, uint32_t from, uint32_t to) {
  return object_form_factor_with(mesh, from, to, [caster](uint32_t i) {
    return [caster, i](uint32_t j) { return caster->pair(i, j); };
  });
}

/// object_form_factor_with from whole rows (FormFactorRows::row), as the hemicube gives them.
template <typename Rows>
double object_form_factor_by_rows(const PatchMesh& mesh, Rows* rows, uint32_t from, uint32_t to) {
  return object_form_factor_with(mesh, from, to, [rows](uint32_t i) {
    return [f = rows->row(i, {})](uint32_t j) { return f[j]; };
  });
}

}  // namespace fxr::radiosity::test

#endif  // FXR_TESTS_RADIOSITY_TEST_SUPPORT_HPP
