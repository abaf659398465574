// The directions of a Whitted ray tracer's secondary rays (raytrace.hpp): the mirror
// reflection and the refraction by Snell's law, for unit vectors in double.
#ifndef FXR_REFERENCE_RAY_OPTICS_HPP
#define FXR_REFERENCE_RAY_OPTICS_HPP

#include <array>

namespace fxr::reference::optics {

using Vec3 = std::array<double, 3>;

/// d mirrored about the unit normal n: d - 2 (d . n) n (the same length as d).
Vec3 reflect(const Vec3& d, const Vec3& n);

/// The unit direction d refracted through a surface with unit normal n on d's side
/// (d . n <= 0), from a medium of index n1 into one of index n2, eta = n1 / n2 (Snell:
/// n1 sin theta_i = n2 sin theta_t):
///   t = eta d + (eta cos_i - cos_t) n,  cos_i = -d . n,  cos_t^2 = 1 - eta^2 (1 - cos_i^2).
/// False on total internal reflection (cos_t^2 < 0: sin theta_t would exceed 1). eta == 1
/// returns d itself, exactly (no bending; the formula would round it by an ulp or two).
bool refract(const Vec3& d, const Vec3& n, double eta, Vec3* t);

}  // namespace fxr::reference::optics

#endif  // FXR_REFERENCE_RAY_OPTICS_HPP
