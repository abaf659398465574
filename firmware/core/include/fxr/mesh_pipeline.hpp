// The 3D pipeline over an indexed mesh (lecture 4.9): vertex stage once per frame
// (transform, per-vertex lighting, outcodes, projection of unclipped vertices), then per
// band: trivial reject, clip where needed, cull on snapped positions, scan conversion.
#ifndef FXR_MESH_PIPELINE_HPP
#define FXR_MESH_PIPELINE_HPP

#include <stdint.h>

#include "fxr/clipping.hpp"
#include "fxr/lighting.hpp"
#include "fxr/scan_conversion.hpp"
#include "fxr/transform.hpp"

namespace fxr {

/// An indexed triangle mesh in flash or RAM: counter-clockwise front faces (OpenGL's
/// convention), positions Q16.16 in model space, unit normals Q1.30.
struct MeshView {
  const Vec3* positions = nullptr;
  const Unit3* normals = nullptr;
  uint32_t vertex_count = 0;
  const uint16_t* indices = nullptr;  ///< 3 per triangle
  uint32_t triangle_count = 0;
};

/// What the vertex stage leaves per vertex (caller-owned array of vertex_count entries).
struct ShadedVertex {
  ClipVertex clip;      ///< clip coordinates and lit colour
  Vec3 view;            ///< view-space position (flat shading)
  uint16_t outcode;     ///< ClipPlaneBit mask
  RasterVertex screen;  ///< projected and snapped, valid when (outcode & kClipMustClip) == 0
};

struct MeshDraw {
  Mat4 model_view = mat4_identity();
  Mat4 projection = mat4_identity();
  const LightingModel* lighting = nullptr;  ///< null: vertices are white
  const Material* material = nullptr;
  ShadeModel shade = ShadeModel::kGouraud;
  bool cull_back_faces = true;
};

/// Vertex stage: transform every vertex, light it (Gouraud), compute its outcode and, when
/// it needs no clipping, its snapped screen position. Cost per vertex: two matrix-vector
/// products, one normalization, the lighting model, three divides.
template <int S>
void shade_vertices(const MeshView& mesh, const MeshDraw& draw, const Viewport& vp,
                    ShadedVertex* out) {
  const Mat4 normal_matrix = mat4_normal_matrix(draw.model_view);
  for (uint32_t i = 0; i < mesh.vertex_count; ++i) {
    ShadedVertex& sv = out[i];
    const Vec4 view4 = mat4_transform_point(draw.model_view, mesh.positions[i]);
    sv.view = Vec3{view4.x, view4.y, view4.z};
    const Vec4 clip = mat4_transform_point(draw.projection, sv.view);
    ChannelQ8_8 colour[3] = {65280, 65280, 65280};
    if (draw.lighting != nullptr && draw.material != nullptr &&
        draw.shade == ShadeModel::kGouraud) {
      const Unit3 n = transform_normal(normal_matrix, mesh.normals[i]);
      light_vertex(*draw.lighting, *draw.material, sv.view, n, colour);
    }
    sv.clip = ClipVertex{clip.x, clip.y, clip.z, clip.w, colour[0], colour[1], colour[2]};
    sv.outcode = clip_outcode(sv.clip, vp);
    sv.screen = (sv.outcode & kClipMustClip) == 0 && sv.clip.w > 0
                    ? project_to_screen<S>(sv.clip, vp)
                    : RasterVertex{};
  }
}

namespace detail {

/// Flat shading: the lighting model once per face, at the centroid with the face normal.
inline void light_face(const MeshDraw& draw, const ShadedVertex& a, const ShadedVertex& b,
                       const ShadedVertex& c, ChannelQ8_8 out[3]) {
  if (draw.lighting == nullptr || draw.material == nullptr) {
    out[0] = out[1] = out[2] = 65280;
    return;
  }
  const Cross64 n = cross_raw(vec3_sub(b.view, a.view), vec3_sub(c.view, a.view));
  const Vec3 centroid{static_cast<int32_t>((int64_t{a.view.x} + b.view.x + c.view.x) / 3),
                      static_cast<int32_t>((int64_t{a.view.y} + b.view.y + c.view.y) / 3),
                      static_cast<int32_t>((int64_t{a.view.z} + b.view.z + c.view.z) / 3)};
  light_vertex(*draw.lighting, *draw.material, centroid, normalize_raw(n.x, n.y, n.z), out);
}

}  // namespace detail

/// Draw the mesh's triangles from the vertex stage's output into the target (a frame or
/// one band). Triangles entirely outside one side of the view volume are skipped; those
/// crossing the near, far or guard-band planes are clipped and drawn as a fan.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
void draw_shaded_mesh(const RenderTarget<Format, Depth>& target, const RasterState& base_state,
                      const MeshView& mesh, const MeshDraw& draw, const Viewport& vp,
                      const ShadedVertex* shaded, RasterStats* stats = nullptr) {
  RasterState state = base_state;
  // A front face, counter-clockwise in y-up clip space, still looks counter-clockwise on the
  // screen (y down, shown top row first); back faces look clockwise.
  state.cull = draw.cull_back_faces ? CullMode::kCw : CullMode::kNone;
  state.shade = draw.shade;
  for (uint32_t t = 0; t < mesh.triangle_count; ++t) {
    const uint16_t i0 = mesh.indices[3 * t];
    const uint16_t i1 = mesh.indices[3 * t + 1];
    const uint16_t i2 = mesh.indices[3 * t + 2];
    if (i0 >= mesh.vertex_count || i1 >= mesh.vertex_count || i2 >= mesh.vertex_count) {
      continue;  // an index out of range draws nothing (importers reject such meshes)
    }
    const ShadedVertex& a = shaded[i0];
    const ShadedVertex& b = shaded[i1];
    const ShadedVertex& c = shaded[i2];
    if ((a.outcode & b.outcode & c.outcode) != 0) {
      continue;  // all three outside the same plane
    }
    ChannelQ8_8 face[3] = {0, 0, 0};
    if (draw.shade == ShadeModel::kFlat) {
      detail::light_face(draw, a, b, c, face);
    }
    auto with_face_colour = [&](RasterVertex v) {
      if (draw.shade == ShadeModel::kFlat) {
        v.r = face[0];
        v.g = face[1];
        v.b = face[2];
      }
      return v;
    };
    if (((a.outcode | b.outcode | c.outcode) & kClipMustClip) == 0) {
      draw_triangle<S>(target, state, with_face_colour(a.screen), b.screen, c.screen, stats);
      continue;
    }
    ClipVertex poly[kMaxClippedVertices] = {a.clip, b.clip, c.clip};
    const uint16_t planes = (a.outcode | b.outcode | c.outcode) & kClipMustClip;
    const int n = clip_polygon(poly, 3, planes, vp);
    if (n == 0) {
      continue;
    }
    RasterVertex screen[kMaxClippedVertices];
    bool ok = true;
    for (int k = 0; k < n; ++k) {
      ok = ok && poly[k].w > 0;
      screen[k] = ok ? with_face_colour(project_to_screen<S>(poly[k], vp)) : RasterVertex{};
    }
    if (!ok) {
      continue;
    }
    for (int k = 1; k + 1 < n; ++k) {
      draw_triangle<S>(target, state, screen[0], screen[k], screen[k + 1], stats);
    }
  }
}

}  // namespace fxr

#endif  // FXR_MESH_PIPELINE_HPP
