// Clipping keeps a closed mesh watertight (contract rules 3 and 10): the mesh pipeline
// (shade_vertices + draw_shaded_mesh, the core's clipping against the near and guard-band planes)
// draws closed meshes into a hit-counting target, once with back faces culled (front hits F per
// pixel) and once without (all hits; back hits B = all - F). A ray through a pixel centre enters a
// closed surface as often as it leaves it, so every pixel must have F == B; for a convex
// mesh F, B <= 1. Exact counts, expected 0:
//   holes       = pixels where one layer is missing (F + B odd, or F != B),
//   double hits = pixels hit twice in one layer (F > 1 or B > 1, convex meshes only).
// Cases: (a) the mesh crosses the near plane — the surface left after clipping is open
// along the near plane, so the test closes it with a cap built from the core's own clipped
// polygons (their edges on the near plane, fanned); (b) the camera inside the mesh — every
// pixel sees exactly one back face (F = 0, B = 1), the triangles around and behind the
// camera are cut by the near plane; (c) a huge mesh right in front of the camera, whose
// triangles cross the guard-band planes far outside the viewport.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <sstream>
#include <vector>

#include "fxr/core.hpp"
#include "fxr/scene/fixed_scene.hpp"
#include "fxr/scene/scene.hpp"

namespace {

constexpr int kS = fxr::kDefaultSubpixelBits;
constexpr int32_t kWidth = 128;
constexpr int32_t kHeight = 96;
constexpr size_t kPixels = size_t{kWidth} * kHeight;

/// One byte per pixel counting the core's stores.
struct CountFormat {
  static constexpr int kPlanes = 1;
  static constexpr uint32_t row_bytes(int32_t width, int /*plane*/) {
    return static_cast<uint32_t>(width);
  }
  static void store(const fxr::PlaneRows& rows, int32_t x, int32_t /*wy*/, uint32_t /*r*/,
                    uint32_t /*g*/, uint32_t /*b*/) {
    uint8_t& c = rows.row[0][x];
    c = c == 255 ? c : static_cast<uint8_t>(c + 1);
  }
  static fxr::Rgb8 load(const fxr::PlaneRows& rows, int32_t x) {
    const uint8_t c = rows.row[0][x];
    return fxr::Rgb8{c, c, c};
  }
};

using CountTarget = fxr::RenderTarget<CountFormat, fxr::DepthNone>;

struct Counts {
  std::vector<uint8_t> front;
  std::vector<uint8_t> all;
  Counts() : front(kPixels, 0), all(kPixels, 0) {}
};

CountTarget target(std::vector<uint8_t>* buffer) {
  CountTarget t;
  t.frame_width = kWidth;
  t.frame_height = kHeight;
  t.band_y0 = 0;
  t.band_rows = kHeight;
  t.plane[0] = buffer->data();
  t.plane_stride[0] = kWidth;
  return t;
}

/// A camera, one object and nothing else, quantized by the host scene code.
struct PipelineSetup {
  fxr::scene::FixedScene fixed;
  fxr::MeshDraw draw;
  fxr::Viewport vp{};
  std::vector<fxr::ShadedVertex> shaded;
  fxr::MeshView mesh;
};

void make_setup(fxr::scene::MeshData mesh, const fxr::scene::Vec3d& eye,
                const fxr::scene::Vec3d& target_point, double near_plane, double far_plane,
                PipelineSetup* s) {
  fxr::scene::Scene scene;
  scene.width = kWidth;
  scene.height = kHeight;
  scene.camera.eye = eye;
  scene.camera.target = target_point;
  scene.camera.fovy_degrees = 60;
  scene.camera.near_plane = near_plane;
  scene.camera.far_plane = far_plane;
  scene.cull_back_faces = false;
  fxr::scene::ObjectDesc obj;
  obj.mesh = std::move(mesh);
  scene.objects.push_back(std::move(obj));
  std::string error;
  ASSERT_TRUE(s->fixed.load(scene, &error)) << error;
  fxr::scene::FramePlan plan;
  s->fixed.plan_frame(0, &plan);
  s->draw = plan.draws[0];
  s->draw.lighting = nullptr;  // white: only coverage counts here
  s->draw.material = nullptr;
  s->vp = s->fixed.viewport();
  s->mesh = s->fixed.objects()[0].mesh.view();
  s->shaded.resize(s->mesh.vertex_count);
  fxr::shade_vertices<kS>(s->mesh, s->draw, s->vp, s->shaded.data());
}

/// Which planes the mesh's triangles are clipped against (OR over the drawn triangles).
struct ClipCensus {
  uint32_t clipped_near = 0;   ///< triangles cut by the near plane
  uint32_t clipped_guard = 0;  ///< triangles cut by a guard-band plane
};

ClipCensus census(const PipelineSetup& s) {
  ClipCensus c;
  for (uint32_t t = 0; t < s.mesh.triangle_count; ++t) {
    const uint16_t a = s.shaded[s.mesh.indices[size_t{3} * t]].outcode;
    const uint16_t b = s.shaded[s.mesh.indices[size_t{3} * t + 1]].outcode;
    const uint16_t d = s.shaded[s.mesh.indices[size_t{3} * t + 2]].outcode;
    if ((a & b & d) != 0) {
      continue;
    }
    const uint16_t planes = (a | b | d) & fxr::kClipMustClip;
    c.clipped_near += (planes & fxr::kClipNear) != 0 ? 1u : 0u;
    c.clipped_guard += (planes & (fxr::kClipGuardLeft | fxr::kClipGuardRight |
                                  fxr::kClipGuardBottom | fxr::kClipGuardTop)) != 0
                           ? 1u
                           : 0u;
  }
  return c;
}

/// The mesh through the pipeline, with and without back-face culling.
void draw_mesh(const PipelineSetup& s, Counts* counts) {
  fxr::MeshDraw d = s.draw;
  const fxr::RasterState state;
  std::vector<fxr::ShadedVertex> shaded = s.shaded;  // drawing may finish vertices
  d.cull_back_faces = true;
  fxr::draw_shaded_mesh<kS>(target(&counts->front), state, s.mesh, d, s.vp, shaded.data());
  d.cull_back_faces = false;
  fxr::draw_shaded_mesh<kS>(target(&counts->all), state, s.mesh, d, s.vp, shaded.data());
}

bool same_vertex(const fxr::ClipVertex& a, const fxr::ClipVertex& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Close the surface the near plane left open. For every triangle straddling the near plane,
/// clip it against that plane (clip_polygon on the same clip vertices gives the polygon the
/// pipeline draws), take its edge between the two new vertices (on the near plane, in the
/// surface's winding a -> b) and draw the cap triangle (P, b, a) with P a fixed point, so
/// the cap's edges run against the surface's and the cap's layers add up to the cross
/// section. Triangles the pipeline rejects because they lie beside the view still give
/// their edge (the cap's outline is closed). Returns the cap triangles.
uint32_t draw_near_cap(const PipelineSetup& s, Counts* counts, std::string* problem) {
  std::vector<std::pair<fxr::RasterVertex, fxr::RasterVertex>> edges;
  for (uint32_t t = 0; t < s.mesh.triangle_count; ++t) {
    const fxr::ShadedVertex* v[3] = {&s.shaded[s.mesh.indices[size_t{3} * t]],
                                     &s.shaded[s.mesh.indices[size_t{3} * t + 1]],
                                     &s.shaded[s.mesh.indices[size_t{3} * t + 2]]};
    const uint16_t all = v[0]->outcode & v[1]->outcode & v[2]->outcode;
    const uint16_t any = v[0]->outcode | v[1]->outcode | v[2]->outcode;
    const uint16_t planes = any & fxr::kClipMustClip;
    if (all == 0 && planes != 0 && planes != fxr::kClipNear) {
      *problem = "triangle " + std::to_string(t) + " is clipped by more than the near plane";
      return 0;
    }
    if ((any & fxr::kClipNear) == 0 || (all & fxr::kClipNear) != 0) {
      continue;  // wholly in front of or wholly behind the near plane
    }
    fxr::ClipVertex poly[fxr::kMaxClippedVertices] = {v[0]->clip, v[1]->clip, v[2]->clip};
    const int n = fxr::clip_polygon(poly, 3, fxr::kClipNear, s.vp);
    std::vector<int> fresh;
    for (int k = 0; k < n; ++k) {
      bool original = false;
      for (const fxr::ShadedVertex* sv : v) {
        original = original || same_vertex(poly[k], sv->clip);
      }
      if (!original) {
        fresh.push_back(k);
      }
    }
    if (n == 0) {
      continue;
    }
    if (fresh.size() != 2) {
      *problem = "triangle " + std::to_string(t) + ": " + std::to_string(fresh.size()) +
                 " new vertices after the near cut (a vertex on the plane?)";
      return 0;
    }
    // The two new vertices are neighbours; the surface runs from the first to the second in
    // polygon order (cyclically: fresh = {0, n - 1} runs n - 1 -> 0).
    int a = fresh[0];
    int b = fresh[1];
    if (b != a + 1) {
      std::swap(a, b);
    }
    edges.emplace_back(fxr::project_to_screen<kS>(poly[a], s.vp),
                       fxr::project_to_screen<kS>(poly[b], s.vp));
  }
  if (edges.empty()) {
    return 0;
  }
  const fxr::RasterVertex p = edges[0].first;
  fxr::RasterState front;
  front.cull = fxr::CullMode::kCw;
  const fxr::RasterState all;
  for (const auto& e : edges) {
    fxr::draw_triangle<kS>(target(&counts->front), front, p, e.second, e.first);
    if (fxr::draw_triangle<kS>(target(&counts->all), all, p, e.second, e.first) ==
        fxr::TriangleResult::kOutsideGuardBand) {
      *problem = "a cap triangle leaves the guard band: move the camera";
      return 0;
    }
  }
  return static_cast<uint32_t>(edges.size());
}

struct Verdict {
  uint64_t holes = 0;
  uint64_t double_hits = 0;
  uint64_t covered = 0;  ///< pixels with the expected non-zero layers
  std::string first;
};

/// expect_front_back: F == B everywhere (outside) or F == 0, B == 1 everywhere (inside).
Verdict judge(const Counts& c, bool camera_inside, bool convex) {
  Verdict v;
  std::ostringstream first;
  int listed = 0;
  for (int32_t y = 0; y < kHeight; ++y) {
    for (int32_t x = 0; x < kWidth; ++x) {
      const size_t i = static_cast<size_t>(y) * kWidth + static_cast<size_t>(x);
      const int f = c.front[i];
      const int b = c.all[i] - f;
      bool hole = false;
      bool twice = false;
      if (camera_inside) {
        hole = b - f < 1;
        twice = b - f > 1 || (convex && f > 0);
      } else {
        hole = f != b;
        twice = convex && (f > 1 || b > 1);
      }
      v.holes += hole ? 1u : 0u;
      v.double_hits += twice ? 1u : 0u;
      v.covered += !hole && !twice && b > 0 ? 1u : 0u;
      if ((hole || twice) && listed < 8) {
        first << " (" << x << ", " << y << "): front " << f << ", back " << b << ";";
        ++listed;
      }
    }
  }
  v.first = first.str();
  return v;
}

std::string describe(const char* what, const Verdict& v, const ClipCensus& c, uint32_t cap) {
  std::ostringstream s;
  s << what << ": " << v.holes << " holes, " << v.double_hits << " double hits, " << v.covered
    << " of " << kWidth * kHeight << " pixels covered as expected; " << c.clipped_near
    << " triangles cut by the near plane, " << c.clipped_guard << " by guard-band planes, " << cap
    << " cap triangles." << v.first;
  return s.str();
}

struct MeshCase {
  const char* name;
  fxr::scene::MeshData mesh;
  bool convex;
  fxr::scene::Vec3d eye;
  fxr::scene::Vec3d target;
};

/// A camera `distance` in front of the centroid of triangle `t`, looking at it head-on:
/// the triangle and its neighbours fill the view, their far corners way off to the sides.
void face_camera(const fxr::scene::MeshData& m, uint32_t t, double distance, fxr::scene::Vec3d* eye,
                 fxr::scene::Vec3d* target_point) {
  const auto& a = m.positions[m.indices[size_t{3} * t]];
  const auto& b = m.positions[m.indices[size_t{3} * t + 1]];
  const auto& c = m.positions[m.indices[size_t{3} * t + 2]];
  fxr::scene::Vec3d centroid{};
  for (int i = 0; i < 3; ++i) {
    centroid[i] = (a[i] + b[i] + c[i]) / 3;
  }
  const fxr::scene::Vec3d u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const fxr::scene::Vec3d v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  fxr::scene::Vec3d n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                      u[0] * v[1] - u[1] * v[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int i = 0; i < 3; ++i) {
    n[i] /= len;
    (*eye)[i] = centroid[i] + distance * n[i];
    // Off the centroid a little, so no pixel centre sits on the face's symmetry lines.
    (*target_point)[i] = centroid[i] + 0.013 * u[i] / 1000 + 0.007 * v[i] / 1000;
  }
}

/// Each mesh with a camera for case (a) (unit size) or (c) (huge: 1.5 units in front of a
/// face, so the faces around the camera reach far beyond the guard band).
std::vector<MeshCase> meshes(double scale) {
  const bool huge = scale > 1;
  std::vector<MeshCase> m;
  m.push_back({"icosphere",
               fxr::scene::make_icosphere(scale, huge ? 1 : 3),
               true,
               {0.13, 0.07, 1.55},
               {0, 0, 0}});
  m.push_back({"cube", fxr::scene::make_cube(2 * scale), true, {0.7, 0.6, 1.4}, {0, 0, 0}});
  // Over the tube: the near plane cuts its top.
  m.push_back({"torus",
               fxr::scene::make_torus(0.8 * scale, 0.35 * scale, 32, 16),
               false,
               {0.8, 0.05, 0.85},
               {0.8, 0, 0}});
  if (huge) {
    for (MeshCase& c : m) {
      face_camera(c.mesh, 5, 1.5, &c.eye, &c.target);
    }
  }
  return m;
}

/// Coarse convex meshes around the camera: their big triangles straddle the eye's plane.
std::vector<MeshCase> enclosing_meshes() {
  std::vector<MeshCase> m;
  m.push_back({"icosahedron", fxr::scene::make_icosphere(1.0, 0), true, {}, {}});
  m.push_back({"cube", fxr::scene::make_cube(2.0), true, {}, {}});
  return m;
}

TEST(ClipWatertight, MeshesCrossingTheNearPlaneAreClosedByTheirCap) {
  for (MeshCase& mc : meshes(1.0)) {
    // The near plane, 0.6 in front of the eye, cuts the mesh.
    PipelineSetup s;
    make_setup(mc.mesh, mc.eye, mc.target, 0.6, 10, &s);
    Counts counts;
    draw_mesh(s, &counts);
    std::string problem;
    const uint32_t cap = draw_near_cap(s, &counts, &problem);
    ASSERT_TRUE(problem.empty()) << mc.name << ": " << problem;
    const ClipCensus c = census(s);
    const Verdict v = judge(counts, false, mc.convex);
    const std::string text = describe(mc.name, v, c, cap);
    std::cout << "[golden] near plane, " << text << "\n";
    EXPECT_EQ(v.holes, 0u) << text;
    EXPECT_EQ(v.double_hits, 0u) << text;
    EXPECT_GE(c.clipped_near, 2u) << text;
    EXPECT_GE(cap, 3u) << text;
    EXPECT_GT(v.covered, uint64_t{kWidth} * kHeight / 4) << text;
  }
}

TEST(ClipWatertight, CameraInsideSeesExactlyOneBackFacePerPixel) {
  for (MeshCase& mc : enclosing_meshes()) {
    PipelineSetup s;
    make_setup(mc.mesh, {0.1, 0.05, 0.2}, {0.3, -0.2, -1}, 0.1, 10, &s);  // inside both
    Counts counts;
    draw_mesh(s, &counts);
    const ClipCensus c = census(s);
    const Verdict v = judge(counts, true, true);
    const std::string text = describe(mc.name, v, c, 0);
    std::cout << "[golden] camera inside, " << text << "\n";
    EXPECT_EQ(v.holes, 0u) << text;
    EXPECT_EQ(v.double_hits, 0u) << text;
    EXPECT_EQ(v.covered, uint64_t{kWidth} * kHeight) << text;
    EXPECT_GE(c.clipped_near, 1u) << text;
  }
}

TEST(ClipWatertight, HugeMeshesCrossingTheGuardBandStayClosed) {
  // A mesh 2000 units across with its surface 1.5 units in front of the eye: its nearby
  // triangles reach far beyond the guard band (+-2040 px) and are cut there.
  for (MeshCase& mc : meshes(1000.0)) {
    PipelineSetup s;
    make_setup(mc.mesh, mc.eye, mc.target, 0.1, 4000, &s);
    Counts counts;
    draw_mesh(s, &counts);
    const ClipCensus c = census(s);
    const Verdict v = judge(counts, false, mc.convex);
    const std::string text = describe(mc.name, v, c, 0);
    std::cout << "[golden] guard band, " << text << "\n";
    EXPECT_EQ(v.holes, 0u) << text;
    EXPECT_EQ(v.double_hits, 0u) << text;
    EXPECT_GT(c.clipped_guard, 0u) << text;  // (faces around the eye's plane are cut by the
                                             // near plane too, outside the view)
    EXPECT_GT(v.covered, uint64_t{kWidth} * kHeight / 2) << text;
  }
}

}  // namespace
