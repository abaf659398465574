// Whitted ray tracing of a scene frame on the BVH of bvh.hpp (`fxr render --raytrace`):
// primary rays, shadow rays (hard, or soft for area lights), mirror reflection and
// refraction. Everything happens in view space after the reference's vertex stage
// (pipeline.hpp): the camera sits at the origin looking down -z, and the primary ray of
// pixel (x, y) goes through its centre on the image plane,
//   d = (x_ndc * a / f, y_ndc / f, -1),  x_ndc = 2 (x + 1/2) / width - 1,
//   y_ndc = 1 - 2 (y + 1/2) / height, f = 1 / tan(fovy / 2), a = width / height,
// so t is the view depth and hits count between the near and far planes. Back faces are
// skipped when the scene culls them (the meshes' front faces are counter-clockwise).
//
// Direct light. At a hit the vertex normals are interpolated with the hit's barycentric
// weights (perspective-correct by construction) and normalized, and the lighting model of
// docs/contract.md rule 11 is evaluated there (light_at: the same formula as the Phong
// mode, whatever the scene's shading), each light's term scaled by the fraction of it that
// a shadow ray reaches. A point light (radius 0) and a directional light are reached or not
// by one shadow ray towards them (directional: along its direction; point and spot: up to
// its position). A point or spot light with a radius r > 0 is a disc of radius r about its
// position facing the hit point (a sphere's outline seen from there): its fraction is that
// of `shadow_samples` points on the disc (light_samples.hpp, seeded by the pixel, the ray's
// place in the pixel's ray tree and the light: the same bytes on every run and with any
// thread count) whose shadow rays get through; points below the surface's horizon count as
// blocked. A shadow ray passes a transmissive surface (straight, without refraction) with
// its weight times the transmissivity, and stops at an opaque one (with max_depth 0 every
// surface is opaque to it). Shadow rays leave from
// the hit point lifted onto the vertices' tangent planes where it lies below them (Hanika
// 2021: a smooth-shaded faceted mesh does not shadow itself near its terminator) and start
// 1e-4 view units along (a fraction 1e-4 of the way for point lights), so the hit triangle
// does not shadow itself.
//
// Secondary rays. With the material's reflectivity kr and transmissivity kt the colour is
//   (1 - kr - kt) direct + kr trace(reflected) + kt trace(refracted).
// The side of the geometric normal (counter-clockwise front = outside) tells entering from
// leaving: entering goes from index 1 into the material's ior, leaving the other way. The
// directions (ray_optics.hpp) use the interpolated normal turned to the ray's side, or the
// geometric one where that would send the ray to the wrong side of the triangle; total
// internal reflection gives kt to the reflected ray. Secondary rays leave from the hit
// point and start 1e-4 view units along (as shadow rays), hit back faces only inside a
// transmissive object (a refracted ray that entered; the scene's culling elsewhere) and
// take the clear colour when they miss. A ray is not cast past `max_depth` bounces or when
// its weight, the product of the kr / kt along its path, is below `min_contribution`; its
// weight then goes to the direct term, so max_depth 0 is the frame without secondary rays,
// bit for bit. The direct term always uses the interpolated normal as the rasterizer does
// (lighting is one-sided).
//
// Window depth is the primary hit's, written as D16 like the rasterizer's (rule 5). Rows run
// on std::threads.
//
// Without occluders, mirrors and glass this is the Phong, perspective-correct rendering the
// core draws, up to where the two disagree by design: edges (the core samples the snapped
// triangles) and the normal interpolated over snapped rather than exact positions.
#ifndef FXR_REFERENCE_RAYTRACE_HPP
#define FXR_REFERENCE_RAYTRACE_HPP

#include <cstdint>

#include "fxr/reference/bvh.hpp"
#include "fxr/reference/raster.hpp"
#include "fxr/scene/scene.hpp"

namespace fxr::reference {

struct RaytraceOptions {
  bool shadows = true;
  int threads = 0;  ///< 0: std::thread::hardware_concurrency(), at most 16
  /// Bounces of reflection / refraction after the primary ray, 0..kMaxRaytraceDepth.
  int max_depth = 5;
  /// A secondary ray whose weight (the product of kr / kt along its path) is below this is
  /// not cast.
  double min_contribution = 1.0 / 256;
  /// Shadow rays per area light (a light with a radius) and hit, 1..kMaxShadowSamples.
  int shadow_samples = 16;
};

constexpr int kMaxRaytraceDepth = 32;
constexpr int kMaxShadowSamples = 4096;

struct RaytraceFrame {
  RasterFrame raster;  ///< image (clear colour where no hit), D16 depth, covered
  ray::BvhStats bvh;
  uint64_t triangles = 0;  ///< in the BVH
  double build_ms = 0;
  double trace_ms = 0;
  uint64_t primary_rays = 0;
  uint64_t shadow_rays = 0;
  uint64_t shadowed = 0;  ///< shadow rays that met an opaque triangle
  uint64_t reflection_rays = 0;
  uint64_t refraction_rays = 0;
  int threads = 1;
};

RaytraceFrame raytrace_scene(const scene::Scene& scene, uint32_t frame,
                             const RaytraceOptions& options = {});

}  // namespace fxr::reference

#endif  // FXR_REFERENCE_RAYTRACE_HPP
