// The 3D pipeline over an indexed mesh: vertex stage once per frame (transform, per-vertex
// lighting, outcodes, projection of unclipped vertices), then per band: trivial reject, clip
// where needed, cull on snapped positions, scan conversion.
//
// Shading models: flat evaluates the lighting model once per face (at the centroid, with
// the face normal); Gouraud once per vertex and interpolates the colour; Phong interpolates
// the normal and the view-space position and evaluates per pixel (scan::PhongShader, in
// fxr/scan/span_shading.hpp).
// Optionally, colour (Gouraud) or normal and position (Phong) are interpolated
// perspective-correctly: a * q and q are affine in screen space, with q = 1 / w scaled per
// triangle to q_i = w_min / w_i in (0, 1] (Q1.30) so a * q keeps every bit.
//
// Namespace fxr::pipeline (here and in banded_mesh.hpp): the mesh loops' per-triangle steps,
// internal to the core: used by the mesh pipeline, the tools and the tests; not a stable
// user API (draw_shaded_mesh and draw_mesh_band are).
#ifndef FXR_MESH_PIPELINE_HPP
#define FXR_MESH_PIPELINE_HPP

#include <stdint.h>

#include "fxr/blended_triangle.hpp"
#include "fxr/clipping.hpp"
#include "fxr/lighting.hpp"
#include "fxr/scan/codegen_hints.hpp"
#include "fxr/scan_conversion.hpp"
#include "fxr/transform.hpp"

namespace fxr {

/// An indexed triangle mesh in flash or RAM: counter-clockwise front faces (OpenGL's
/// convention), positions Q16.16 in model space, unit normals Q1.30, and optionally a colour
/// per vertex.
///
/// Vertex colours (contract rule 11) are the surface colour of an unlit draw (MeshDraw without
/// a lighting model or material): e.g. a radiosity solution baked on the host. Gouraud (and
/// Phong, which shades an unlit draw as Gouraud) interpolates them, perspective-correctly when
/// asked; flat shading gives a face the colour of its first vertex. A lit draw never reads
/// them: its colour is the lighting model's (the tools refuse a lit vertex-coloured object).
struct MeshView {
  const Vec3* positions = nullptr;
  const Unit3* normals = nullptr;
  uint32_t vertex_count = 0;
  const uint16_t* indices = nullptr;  ///< 3 per triangle
  uint32_t triangle_count = 0;
  /// Null (unlit vertices are white), or 3 bytes per vertex: red, green, blue (0..255).
  const uint8_t* colors = nullptr;
};

/// What the vertex stage leaves per vertex (caller-owned array of vertex_count entries).
/// place_vertices leaves the normal and the colour to draw_shaded_mesh (`finished` false):
/// only vertices of triangles that reach setup or clipping are then lit.
struct ShadedVertex {
  ClipVertex clip;   ///< clip coordinates, lit colour, view-space normal and position
  uint16_t outcode;  ///< ClipPlaneBit mask
  bool finished;     ///< clip.normal, clip.r/g/b and screen.r/g/b are set
  /// place_vertex projected `screen` and it lies inside the guard band, so the mesh loop's
  /// classification skips setup's guard-band test (false, e.g. value-initialized, is safe).
  bool in_guard_band;
  RasterVertex screen;  ///< projected and snapped, valid when (outcode & kClipMustClip) == 0
};

struct MeshDraw {
  Mat4 model_view = mat4_identity();
  Mat4 projection = mat4_identity();
  const LightingModel* lighting = nullptr;  ///< null: surfaces are white
  const Material* material = nullptr;
  ShadeModel shade = ShadeModel::kGouraud;
  bool cull_back_faces = true;
  bool perspective_correct = false;  ///< Gouraud colour / Phong varyings divided by w
};

/// The surface of a translucent draw (fxr/translucent_mesh.hpp, contract rule 15): its blend
/// and one alpha for every vertex (0 transparent .. 255 opaque).
struct TranslucentSurface {
  BlendState blend;
  uint8_t alpha = 255;
};

/// What the vertex stage computes once per draw, before its first vertex.
struct VertexStageSetup {
  Mat4 normal_matrix;
  bool lit;
  LightingCache cache;
  bool perspective;  ///< the projection has mat4_perspective's zeros (skip their products)
  bool affine;       ///< the model-view's last row is (0 0 0 s) (skip the w row's products)
};

inline VertexStageSetup make_vertex_stage(const MeshDraw& draw) {
  const bool lit = draw.lighting != nullptr && draw.material != nullptr;
  return VertexStageSetup{
      mat4_normal_matrix(draw.model_view), lit,
      lit && draw.shade == ShadeModel::kGouraud ? make_lighting_cache(*draw.lighting, draw.material)
                                                : LightingCache{},
      mat4_is_perspective_shaped(draw.projection), mat4_is_affine(draw.model_view)};
}

/// The vertex stage's geometry for vertex i: view and clip position, outcode and, when it
/// needs no clipping, its snapped screen position. Leaves the vertex unfinished.
template <int S>
void place_vertex(const MeshView& mesh, const MeshDraw& draw, const Viewport& vp,
                  const VertexStageSetup& setup, uint32_t i, ShadedVertex& sv) {
  const Vec4 view4 = setup.affine ? affine_transform_point(draw.model_view, mesh.positions[i])
                                  : mat4_transform_point(draw.model_view, mesh.positions[i]);
  Vec3 view{view4.x, view4.y, view4.z};
  if constexpr (kFastPaths && UINTPTR_MAX <= 0xFFFFFFFFu) {
    // Held as 32-bit words: GCC otherwise carries each coordinate on as the 64-bit row sum
    // shifted (in range it is the same number), and every product of the projection below
    // becomes a 64 x 64-bit one (three multiplies and a sign, not one SMULL).
    scan::keep_as_value(view.x);
    scan::keep_as_value(view.y);
    scan::keep_as_value(view.z);
  }
  const Vec4 clip = setup.perspective ? perspective_transform_point(draw.projection, view)
                                      : mat4_transform_point(draw.projection, view);
  // Stored field by field: no ClipVertex temporary.
  ClipVertex& cv = sv.clip;
  cv.x = clip.x;
  cv.y = clip.y;
  cv.z = clip.z;
  cv.w = clip.w;
  cv.view = view;
  sv.outcode = clip_outcode(cv, vp);
  sv.finished = false;
  // The colour is not known yet: finish_vertex fills it in.
  const bool projected = (sv.outcode & kClipMustClip) == 0 && sv.clip.w > 0;
  sv.screen = projected ? project_position<S>(sv.clip, vp) : RasterVertex{};
  // Not implied by the outcode: a tiny w can snap an unclipped vertex beyond the guard band.
  sv.in_guard_band = projected && inside_guard_band<S>(sv.screen);
}

/// The rest of the vertex stage for vertex i after place_vertex: the view-space normal and
/// (Gouraud) the lighting model, or (unlit) the mesh's vertex colour or white, into the clip
/// and the screen vertex.
inline void finish_vertex(const MeshView& mesh, const MeshDraw& draw, const VertexStageSetup& setup,
                          uint32_t i, ShadedVertex& sv) {
  ClipVertex& cv = sv.clip;
  cv.normal = transform_normal(setup.normal_matrix, mesh.normals[i]);
  ChannelQ8_8 colour[3] = {kChannelFull, kChannelFull, kChannelFull};
  if (setup.lit) {  // the lit path's tests as before: the colours are not looked at
    if (draw.shade == ShadeModel::kGouraud) {
      light_vertex(*draw.lighting, *draw.material, cv.view, cv.normal, colour, &setup.cache);
    }
  } else if (mesh.colors != nullptr) {
    // 8 bits to Q8.8: c << 8, so 255 is kChannelFull and a constant colour draws as given.
    const uint32_t at = 3 * i;  // 3 bytes a vertex; i < vertex_count < 2^32 / 3
    const uint8_t* const rgb = mesh.colors + at;
    colour[0] = static_cast<ChannelQ8_8>(rgb[0] << 8);
    colour[1] = static_cast<ChannelQ8_8>(rgb[1] << 8);
    colour[2] = static_cast<ChannelQ8_8>(rgb[2] << 8);
  }
  cv.r = colour[0];
  cv.g = colour[1];
  cv.b = colour[2];
  if ((sv.outcode & kClipMustClip) == 0 && cv.w > 0) {  // place_vertex projected it
    // As project_to_screen would copy them (a Q8.8 channel is at most kChannelFull: no clamping).
    sv.screen.r = colour[0];
    sv.screen.g = colour[1];
    sv.screen.b = colour[2];
  }
  sv.finished = true;
}

/// The whole vertex stage of vertex i: transform, light it (Gouraud), outcode and, when it
/// needs no clipping, its snapped screen position. Cost: two matrix-vector products, one
/// normalization, the lighting model (Gouraud only), three divides.
template <int S>
void shade_vertex(const MeshView& mesh, const MeshDraw& draw, const Viewport& vp,
                  const VertexStageSetup& setup, uint32_t i, ShadedVertex& sv) {
  place_vertex<S>(mesh, draw, vp, setup, i, sv);
  finish_vertex(mesh, draw, setup, i, sv);
}

/// Vertex stage: shade_vertex for every vertex of the mesh.
template <int S>
void shade_vertices(const MeshView& mesh, const MeshDraw& draw, const Viewport& vp,
                    ShadedVertex* out) {
  const VertexStageSetup setup = make_vertex_stage(draw);
  for (uint32_t i = 0; i < mesh.vertex_count; ++i) {
    shade_vertex<S>(mesh, draw, vp, setup, i, out[i]);
  }
}

/// Vertex stage without lighting: place_vertex for every vertex of the mesh. draw_shaded_mesh
/// finishes each vertex the first time a triangle that reaches setup or clipping uses it,
/// so vertices only of back faces and rejected triangles are never lit (about half of a
/// closed mesh). The bytes drawn are those of shade_vertices.
template <int S>
void place_vertices(const MeshView& mesh, const MeshDraw& draw, const Viewport& vp,
                    ShadedVertex* out) {
  const VertexStageSetup setup = make_vertex_stage(draw);
  for (uint32_t i = 0; i < mesh.vertex_count; ++i) {
    place_vertex<S>(mesh, draw, vp, setup, i, out[i]);
  }
}

namespace pipeline {

/// Flat shading: the lighting model once per face, at the centroid with the face normal.
/// Unlit, the colour finish_vertex gave the first vertex: white, or its vertex colour.
inline void light_face(const MeshDraw& draw, const ClipVertex& a, const ClipVertex& b,
                       const ClipVertex& c, ChannelQ8_8 out[3]) {
  if (draw.lighting == nullptr || draw.material == nullptr) {
    out[0] = static_cast<ChannelQ8_8>(a.r);  // finish_vertex's, at most kChannelFull
    out[1] = static_cast<ChannelQ8_8>(a.g);
    out[2] = static_cast<ChannelQ8_8>(a.b);
    return;
  }
  const Cross64 n = cross_raw(vec3_sub(b.view, a.view), vec3_sub(c.view, a.view));
  const Vec3 centroid{static_cast<int32_t>((int64_t{a.view.x} + b.view.x + c.view.x) / 3),
                      static_cast<int32_t>((int64_t{a.view.y} + b.view.y + c.view.y) / 3),
                      static_cast<int32_t>((int64_t{a.view.z} + b.view.z + c.view.z) / 3)};
  light_vertex(*draw.lighting, *draw.material, centroid, normalize_raw(n.x, n.y, n.z), out);
}

/// q_i = w_min / w_i in Q1.30 for the three vertices (w > 0).
inline void perspective_weights(const ClipVertex* const v[3], int64_t q[3]) {
  int64_t w_min = v[0]->w;
  for (int i = 1; i < 3; ++i) {
    w_min = v[i]->w < w_min ? v[i]->w : w_min;
  }
  for (int i = 0; i < 3; ++i) {
    q[i] = mul_div_round(w_min, int64_t{1} << 30, v[i]->w);
  }
}

constexpr int32_t weigh(int32_t a, int64_t q) {
  return static_cast<int32_t>(shift_round(int64_t{a} * q, 30));
}

/// Draw one (possibly clipped) triangle of the pipeline with the draw's shading model.
/// `area2` is its twice signed area when the caller classified it (dropped_on_snapped), so
/// the affine shading models' setup skips the classification; 0 when not.
template <int S, class Format, class Depth>
void draw_pipeline_triangle(const RenderTarget<Format, Depth>& target, const RasterState& state,
                            const MeshDraw& draw, const RasterVertex* const screen[3],
                            const ClipVertex* const clip[3], int64_t area2, RasterStats* stats) {
  const bool lit = draw.lighting != nullptr && draw.material != nullptr;
  if (draw.shade == ShadeModel::kPhong && lit) {
    if (draw.perspective_correct) {
      int64_t q[3];
      perspective_weights(clip, q);
      VertexVaryings<7> vv[3];
      for (int i = 0; i < 3; ++i) {
        const ClipVertex& c = *clip[i];
        vv[i] = VertexVaryings<7>{{weigh(c.normal.x, q[i]), weigh(c.normal.y, q[i]),
                                   weigh(c.normal.z, q[i]), weigh(c.view.x, q[i]),
                                   weigh(c.view.y, q[i]), weigh(c.view.z, q[i]),
                                   static_cast<int32_t>(q[i])}};
      }
      draw_triangle_varying<S>(target, state, *screen[0], *screen[1], *screen[2], vv[0], vv[1],
                               vv[2], scan::PhongShader<true>{*draw.lighting, *draw.material},
                               stats);
    } else {
      VertexVaryings<6> vv[3];
      for (int i = 0; i < 3; ++i) {
        const ClipVertex& c = *clip[i];
        vv[i] =
            VertexVaryings<6>{{c.normal.x, c.normal.y, c.normal.z, c.view.x, c.view.y, c.view.z}};
      }
      draw_triangle_varying<S>(target, state, *screen[0], *screen[1], *screen[2], vv[0], vv[1],
                               vv[2], scan::PhongShader<false>{*draw.lighting, *draw.material},
                               stats);
    }
    return;
  }
  if (draw.shade != ShadeModel::kFlat && draw.perspective_correct) {
    int64_t q[3];
    perspective_weights(clip, q);
    VertexVaryings<4> vv[3];
    for (int i = 0; i < 3; ++i) {
      const ClipVertex& c = *clip[i];
      vv[i] = VertexVaryings<4>{
          {weigh(c.r, q[i]), weigh(c.g, q[i]), weigh(c.b, q[i]), static_cast<int32_t>(q[i])}};
    }
    draw_triangle_varying<S>(target, state, *screen[0], *screen[1], *screen[2], vv[0], vv[1], vv[2],
                             scan::PerspectiveGouraudShader{}, stats);
    return;
  }
  if (area2 != 0) {
    // The pipeline's channels are lit colours, at most kChannelFull.
    scan::draw_classified_triangle<S, true>(target, state, *screen[0], *screen[1], *screen[2],
                                            area2, stats);
    return;
  }
  draw_triangle<S>(target, state, *screen[0], *screen[1], *screen[2], stats);
}

/// True when draw_pipeline_triangle draws a classified triangle (area2 != 0) with
/// draw_classified_triangle on its own screen vertices: affine Gouraud colour, i.e. Gouraud
/// (or Phong without lighting, which shades as Gouraud) without perspective correction.
/// The mesh loops then call draw_classified_triangle themselves, skipping the dispatch.
inline bool draws_classified_directly(const MeshDraw& draw) {
  const bool lit = draw.lighting != nullptr && draw.material != nullptr;
  return draw.shade != ShadeModel::kFlat && !draw.perspective_correct &&
         !(draw.shade == ShadeModel::kPhong && lit);
}

/// Back faces and zero-area triangles whose unclipped vertices lie in the guard band end
/// on the snapped positions, before any lighting or setup work: the same decision and count
/// setup_triangle would make (its classify_triangle). True when the triangle is dropped.
/// Otherwise *area2 is its twice signed area when setup may skip the classification
/// (setup_classified_triangle), or 0 when setup must classify it (outside the guard band).
/// `in_guard_band`: the caller knows all three lie inside the guard band (skips that test).
template <int S>
[[gnu::always_inline]] inline bool dropped_on_snapped(const RasterVertex& a, const RasterVertex& b,
                                                      const RasterVertex& c, CullMode cull,
                                                      RasterStats* stats, int64_t* area2,
                                                      bool in_guard_band = false) {
  *area2 = 0;
  // classify_triangle, whose guard-band test is skipped when the caller knows the answer.
  const bool inside = in_guard_band || (inside_guard_band<S>(a) && inside_guard_band<S>(b) &&
                                        inside_guard_band<S>(c));
  const TriangleResult result =
      inside ? classify_in_guard_band<S>(a, b, c, cull, area2) : TriangleResult::kOutsideGuardBand;
  if (result == TriangleResult::kDrawn || result == TriangleResult::kOutsideGuardBand) {
    return false;  // drawn, or refused by setup (which counts it); the caller clips
  }
  if (stats != nullptr) {  // one counter: the two adds of 0 or 1 were two loads and stores
    if (result == TriangleResult::kCulled) {
      ++stats->culled;
    } else {
      ++stats->degenerate;
    }
  }
  return true;
}

/// draw_pipeline_triangle, or (kTranslucent) the triangle blended by `surface`
/// (draw_triangle_blended) with its Gouraud or flat colour in screen space, whatever the
/// draw's shading model and perspective flag. (Kept apart from draw_pipeline_triangle: a
/// parameter more there changed GCC's inlining of the opaque path, 220 B more on the M0+.)
template <int S, bool kTranslucent, class Format, class Depth>
[[gnu::always_inline]] inline void draw_surface_triangle(
    const RenderTarget<Format, Depth>& target, const RasterState& state, const MeshDraw& draw,
    const RasterVertex* const screen[3], const ClipVertex* const clip[3], int64_t area2,
    RasterStats* stats, const TranslucentSurface* surface) {
  if constexpr (kTranslucent) {
    const uint8_t alpha[3] = {surface->alpha, surface->alpha, surface->alpha};
    draw_triangle_blended<S>(target, state, *screen[0], *screen[1], *screen[2], alpha,
                             surface->blend, stats);
  } else {
    static_cast<void>(surface);
    draw_pipeline_triangle<S>(target, state, draw, screen, clip, area2, stats);
  }
}

/// draw_shaded_mesh's sequence for one triangle from full vertex-stage output: flat face
/// colour, then the triangle or its clipped fan. Culling was decided by the caller, and
/// `area2` is dropped_on_snapped's (0 when clipped or not classified).
/// kTranslucent: each triangle blended by `surface` (draw_surface_triangle's). Out of line: it
/// is the rare path of the mesh loops (clipped, flat, perspective, Phong), and inlined into
/// the compact loop (banded_mesh.hpp) it cost the Cortex-M0+ build 220 B more.
template <int S, bool kTranslucent = false, class Format, class Depth>
[[gnu::noinline]] void draw_full_triangle(const RenderTarget<Format, Depth>& target,
                                          const RasterState& state, const MeshDraw& draw,
                                          const Viewport& vp, const ShadedVertex& a,
                                          const ShadedVertex& b, const ShadedVertex& c,
                                          bool unclipped, int64_t area2, RasterStats* stats,
                                          const TranslucentSurface* surface = nullptr) {
  ChannelQ8_8 face[3] = {0, 0, 0};
  if (draw.shade == ShadeModel::kFlat) {
    light_face(draw, a.clip, b.clip, c.clip, face);
  }
  auto with_face_colour = [&](RasterVertex v) {
    if (draw.shade == ShadeModel::kFlat) {
      v.r = face[0];
      v.g = face[1];
      v.b = face[2];
    }
    return v;
  };
  if (unclipped) {
    const RasterVertex first = with_face_colour(a.screen);
    const RasterVertex* const screen[3] = {&first, &b.screen, &c.screen};
    const ClipVertex* const clip[3] = {&a.clip, &b.clip, &c.clip};
    draw_surface_triangle<S, kTranslucent>(target, state, draw, screen, clip, area2, stats,
                                           surface);
    return;
  }
  ClipVertex poly[kMaxClippedVertices] = {a.clip, b.clip, c.clip};
  const uint16_t planes = (a.outcode | b.outcode | c.outcode) & kClipMustClip;
  const int n = clip_polygon(poly, 3, planes, vp);
  RasterVertex projected[kMaxClippedVertices];
  bool ok = n > 0;
  for (int k = 0; k < n && ok; ++k) {
    ok = poly[k].w > 0;
    projected[k] = ok ? with_face_colour(project_to_screen<S>(poly[k], vp)) : RasterVertex{};
  }
  for (int k = 1; ok && k + 1 < n; ++k) {
    const RasterVertex* const screen[3] = {&projected[0], &projected[k], &projected[k + 1]};
    const ClipVertex* const clip[3] = {&poly[0], &poly[k], &poly[k + 1]};
    draw_surface_triangle<S, kTranslucent>(target, state, draw, screen, clip, 0, stats, surface);
  }
}

/// True when no pixel centre of rows [first_centre, last_centre] (their Y, subpixels) lies
/// in the vertices' y extent: then the triangle covers nothing in those rows (a covered
/// centre lies inside the triangle, so between its lowest and highest vertex).
[[gnu::always_inline]] inline bool misses_rows(int32_t y0, int32_t y1, int32_t y2,
                                               int32_t first_centre, int32_t last_centre) {
  const int32_t lo = y0 < y1 ? (y0 < y2 ? y0 : y2) : (y1 < y2 ? y1 : y2);
  const int32_t hi = y0 > y1 ? (y0 > y2 ? y0 : y2) : (y1 > y2 ? y1 : y2);
  return hi < first_centre || lo > last_centre;
}

/// A band bin's entry is the triangle's index (other lists' entries overload this, found
/// by argument-dependent lookup where draw_mesh_triangles is instantiated).
[[gnu::always_inline]] inline uint32_t listed_triangle(uint16_t entry) { return entry; }

/// draw_shaded_mesh's loop. kBandRows: the target is a band of the frame, and an unclipped
/// triangle whose vertices lie above or below every pixel centre of the band is skipped
/// first, before culling and setup: every band meets all of the frame's triangles, and most
/// of them miss it (measured on the M4, torus-2304 in 16-row bands: 8.59 M -> 6.23 M
/// instructions). The same bytes (such a triangle covers nothing there); the counts then
/// leave out what such triangles would have added in the band (culled, outside_target). The
/// whole frame takes the loop without the test (kBandRows false).
/// kListed: only the triangles of list[0 .. list_count), in that order (listed_triangle(entry)
/// is an entry's index): ascending indices binned to this band by bin_mesh_triangles
/// (fxr/band_bins.hpp), which need no row test, or a translucent mesh's back-to-front order
/// (fxr/translucent_mesh.hpp); otherwise all of them in mesh order.
/// kTranslucent: every triangle blended by `surface` (draw_full_triangle's).
template <int S, bool kBandRows, class Format, class Depth, bool kListed = false,
          bool kTranslucent = false, class Entry = uint16_t>
[[gnu::always_inline]] inline void draw_mesh_triangles(
    const RenderTarget<Format, Depth>& target, const RasterState& base_state, const MeshView& mesh,
    const MeshDraw& draw, const Viewport& vp, ShadedVertex* shaded, RasterStats* stats,
    const Entry* list = nullptr, uint32_t list_count = 0,
    const TranslucentSurface* surface = nullptr) {
  RasterState state = base_state;
  // A front face, counter-clockwise in y-up clip space, still looks counter-clockwise on the
  // screen (y down, shown top row first); back faces look clockwise.
  state.cull = draw.cull_back_faces ? CullMode::kCw : CullMode::kNone;
  state.shade = draw.shade == ShadeModel::kFlat ? ShadeModel::kFlat : ShadeModel::kGouraud;
  if (!valid_in_profile<S>(target)) {
    return;  // every triangle would be refused before setup, and counted nowhere
  }
  // Held in locals: the stores through stats and the target could alias the mesh view, so
  // its fields would be reloaded for every triangle.
  const uint16_t* const indices = mesh.indices;
  const uint32_t vertex_count = mesh.vertex_count;
  const uint32_t triangle_count = kListed ? list_count : mesh.triangle_count;
  const VertexStageSetup setup = make_vertex_stage(draw);  // for unfinished vertices
  const bool direct = draws_classified_directly(draw);
  // The band's first and last pixel centre, subpixels: rows < 2^11, so < 2^(11+S) <= 2^19.
  const int32_t half = int32_t{1} << (S - 1);
  const int32_t first_centre = (target.band_y0 << S) + half;
  const int32_t last_centre = ((target.band_end() - 1) << S) + half;
  for (uint32_t n = 0; n < triangle_count; ++n) {
    const uint32_t t = kListed ? listed_triangle(list[n]) : n;
    const uint16_t i0 = indices[3 * t];
    const uint16_t i1 = indices[3 * t + 1];
    const uint16_t i2 = indices[3 * t + 2];
    if (i0 >= vertex_count || i1 >= vertex_count || i2 >= vertex_count) {
      continue;  // an index out of range draws nothing (importers reject such meshes)
    }
    ShadedVertex& a = shaded[i0];
    ShadedVertex& b = shaded[i1];
    ShadedVertex& c = shaded[i2];
    if ((a.outcode & b.outcode & c.outcode) != 0) {
      continue;  // all three outside the same plane
    }
    const bool unclipped = ((a.outcode | b.outcode | c.outcode) & kClipMustClip) == 0;
    if constexpr (kBandRows) {
      if (unclipped && misses_rows(a.screen.y, b.screen.y, c.screen.y, first_centre, last_centre)) {
        continue;
      }
    } else {
      static_cast<void>(first_centre);
      static_cast<void>(last_centre);
    }
    int64_t area2 = 0;
    if (unclipped && dropped_on_snapped<S>(a.screen, b.screen, c.screen, state.cull, stats, &area2,
                                           a.in_guard_band & b.in_guard_band & c.in_guard_band)) {
      continue;
    }
    if (!(a.finished & b.finished & c.finished)) {
      if (!a.finished) {
        finish_vertex(mesh, draw, setup, i0, a);
      }
      if (!b.finished) {
        finish_vertex(mesh, draw, setup, i1, b);
      }
      if (!c.finished) {
        finish_vertex(mesh, draw, setup, i2, c);
      }
    }
    if (!kTranslucent && direct && area2 != 0) {  // draw_full_triangle's, without its dispatch
      scan::draw_classified_triangle<S, true>(target, state, a.screen, b.screen, c.screen, area2,
                                              stats);
      continue;
    }
    draw_full_triangle<S, kTranslucent>(target, state, draw, vp, a, b, c, unclipped, area2, stats,
                                        surface);
  }
}

}  // namespace pipeline

/// Draw the mesh's triangles from the vertex stage's output (shade_vertices, or
/// place_vertices: unfinished vertices are finished here when first needed, once for all
/// bands) into the target (a frame or one band). Triangles entirely outside one side of
/// the view volume are skipped; those crossing the near, far or guard-band planes are
/// clipped and drawn as a fan.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
void draw_shaded_mesh(const RenderTarget<Format, Depth>& target, const RasterState& base_state,
                      const MeshView& mesh, const MeshDraw& draw, const Viewport& vp,
                      ShadedVertex* shaded, RasterStats* stats = nullptr) {
  // The whole frame's loop first: laid out the other way round, x86-64 measured 11,400
  // instructions a frame more for torus-2304 (2,000,305 against 1,988,870).
  if (target.band_y0 == 0 && target.band_rows == target.frame_height) {
    pipeline::draw_mesh_triangles<S, false>(target, base_state, mesh, draw, vp, shaded, stats);
  } else {
    pipeline::draw_mesh_triangles<S, true>(target, base_state, mesh, draw, vp, shaded, stats);
  }
}

}  // namespace fxr

#endif  // FXR_MESH_PIPELINE_HPP
