// The reference pipeline in double precision: the same scene description the core renders
// (fxr::scene::Scene, read as given, never quantized), through an independent vertex stage
// (docs/contract.md rule 10), homogeneous clipping, culling and the exact rasterizer (raster.hpp).
//
// Vertex stage, per object and frame k:
//   model       = T(translation) * S(scale) * R_second(k * deg_second) * R_first(k * deg_first)
//   view        = gluLookAt(eye, target, up): rows s = f x up / |f x up|, u = s x f, -f, with
//                 f = (target - eye) / |target - eye|, and translation -R eye
//   projection  = gluPerspective(fovy, width / height, near, far) (OpenGL clip space)
//   normals     = the inverse transpose of the model-view's upper 3x3 (applied as its
//                 cofactor matrix times the sign of its determinant), then normalized
//   viewport    x_s = (x / w + 1) * width / 2, y_s = (1 - y / w) * height / 2 (y down),
//               z_w = (z / w + 1) / 2
// Lighting per vertex in view space (docs/contract.md rule 11), per channel c:
//   I_c = k_a,c I_a,c + sum_i s_i I_i,c (k_d,c max(0, L.N) + k_s,c spec),
//   spec = max(0, N.H)^n with H = (L + V) / |L + V| (Blinn) or max(0, R.V)^n with
//   R = 2 (L.N) N - L (Phong), only where L.N > 0; s_i = 1, or for a spot light
//   max(0, -L.D)^falloff when -L.D >= cos(cutoff) and 0 outside the cone; V = (0, 0, 1) with
//   the viewer at infinity, else -P / |P|; I_c clamped to [0, 1] and scaled to 0..255.
//   Directional lights and spot directions are carried to view space by the view matrix's
//   rotation, point and spot positions by the view matrix. No distance attenuation.
//   Flat shading lights each face once, at the centroid of its view-space vertices with the
//   normal (b - a) x (c - a) normalized; the vertices are then white.
// A vertex-coloured object (MaterialDesc::vertex_colours) is unlit: each vertex's colour is
// its mesh colour (0..255); Gouraud and Phong interpolate it as Gouraud does, flat shading
// gives each face the colour of its first vertex.
// Clipping: a triangle whose three vertices lie outside one plane (near z + w >= 0, far
// w - z >= 0, the frustum's sides |x|, |y| <= w, or the guard band) is dropped; one that
// crosses near, far or a guard-band plane is clipped (Sutherland-Hodgman, each cut computed
// from the inside vertex towards the outside one, position and colour interpolated linearly
// in clip space) and drawn as a fan from its first vertex. The guard-band planes are
// |x| <= g_x w, |y| <= g_y w with g = (2 E - side) / side, E = clip_edge_pixels(S) (2040 px
// in the 64-bit profile, 1016 px in the 32-bit one, S = 4): the band's edges lie E px right
// of and below the frame's origin and E px left of and above its far corner.
// Then snap, cull back faces (clockwise on the screen), and rasterize with depth LESS.
// Translucent objects (MaterialDesc::translucent, contract rule 15) come after the opaque
// frame, farthest origin first, each one's triangles back to front by the sum of their
// vertices' view-space z, blended as blend.hpp says (alpha 255 x the material's, Gouraud or
// flat colour), depth-tested and writing no depth.
// Shading (docs/contract.md rule 11): flat lights each face once (above); Gouraud interpolates the
// vertex colours affinely in screen space; Phong interpolates the view-space normal and position
// and lights every pixel centre (the normal normalized first). With perspective_correct,
// colour (Gouraud) or normal and position (Phong) are interpolated as a / w and 1 / w and
// divided. Depth is always affine in screen space.
#ifndef FXR_REFERENCE_PIPELINE_HPP
#define FXR_REFERENCE_PIPELINE_HPP

#include <array>
#include <cstdint>
#include <vector>

#include "fxr/reference/blend.hpp"
#include "fxr/reference/raster.hpp"
#include "fxr/scene/scene.hpp"

namespace fxr::reference {

using Mat4d = std::array<std::array<double, 4>, 4>;  ///< m[row][column], v' = M v
using Vec4d = std::array<double, 4>;
using scene::Vec3d;

/// Bits of the clip outcode.
enum OutcodeBit : uint16_t {
  kOutNear = 1u << 0,
  kOutFar = 1u << 1,
  kOutGuardLeft = 1u << 2,
  kOutGuardRight = 1u << 3,
  kOutGuardBottom = 1u << 4,
  kOutGuardTop = 1u << 5,
  kMustClip = 0x3Fu,
  kOutLeft = 1u << 6,
  kOutRight = 1u << 7,
  kOutBottom = 1u << 8,
  kOutTop = 1u << 9,
};

/// The vertex stage's result for one vertex.
struct StageVertex {
  Vec3d view{0, 0, 0};                          ///< view-space position
  Vec3d normal{0, 0, 0};                        ///< view-space unit normal
  Vec4d clip{0, 0, 0, 1};                       ///< clip coordinates
  std::array<double, 3> colour{255, 255, 255};  ///< lit colour, 0..255 (white when unlit, or
                                                ///< the vertex colour of a vertex-coloured object)
  uint16_t outcode = 0;                         ///< OutcodeBit mask
  bool projected = false;                       ///< w > 0: screen_x/y and window_z are defined
  double screen_x = 0;                          ///< pixels, before snapping
  double screen_y = 0;
  double window_z = 0;
};

struct ObjectStage {
  Mat4d model_view{};
  std::vector<StageVertex> vertices;
};

struct VertexStage {
  Mat4d view{};
  Mat4d projection{};
  std::vector<ObjectStage> objects;  ///< in scene order
};

/// Matrices (exposed for tests).
Mat4d look_at(const Vec3d& eye, const Vec3d& target, const Vec3d& up);
Mat4d perspective(double fovy_degrees, double aspect, double near_plane, double far_plane);
Mat4d rotation(char axis, double degrees);
Mat4d multiply(const Mat4d& a, const Mat4d& b);

/// The lighting model above at view-space point p with unit normal n (lights carried to
/// view space by `view`), 0..255 per channel, unrounded. `visible` (the ray tracer's
/// shadows): per light, the fraction of it that reaches p, which scales its term; 0 (hard
/// shadow) adds nothing, 1 (or no entry) the whole term, bit for bit. The ambient term
/// always counts.
std::array<double, 3> light_at(const scene::Scene& scene, const Mat4d& view,
                               const scene::MaterialDesc& material, const Vec3d& p, const Vec3d& n,
                               const std::vector<double>* visible = nullptr);

/// The vertex stage of frame k, clipped for the profile of `subpixel_bits`.
VertexStage run_vertex_stage(const scene::Scene& scene, uint32_t frame, int subpixel_bits = 8);

struct SceneFrame {
  VertexStage stage;
  std::vector<SnappedTriangle> triangles;  ///< opaque, after clipping and snapping, before culling
  /// Translucent objects' triangles in drawing order (contract rule 15), drawn blended over
  /// the opaque frame after it.
  std::vector<SnappedTriangle> translucent;
  RasterFrame raster;  ///< image, D16 depth, counts
};

/// Render frame k of the scene: image (RGB888, the scene's clear colour behind) and D16
/// depth cleared to 1.0.
SceneFrame render_scene(const scene::Scene& scene, uint32_t frame, int subpixel_bits = 8);

}  // namespace fxr::reference

#endif  // FXR_REFERENCE_PIPELINE_HPP
