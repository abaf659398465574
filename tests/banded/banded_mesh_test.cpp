// The compact banded renderer against the full-frame pipeline: the same colour and depth
// bytes for every band height, shading model, cull mode and clipping case, the golden
// hashes through it, and the working memory of its 16 KB configuration; and the mesh
// loops' direct draw of classified triangles against the pipeline's dispatch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fxr/core.hpp"
#include "fxr/scene/banded_scene_renderer.hpp"
#include "fxr/scene/fixed_scene.hpp"
#include "fxr/scene/scene.hpp"
#include "fxr/scene/scene_renderer.hpp"
#include "golden_set.hpp"

namespace fxr {
namespace {

constexpr int kS = kDefaultSubpixelBits;

/// The 16 KB configuration: torus-2304 at 320 x 240, RGB565 + D16, bands of 8 rows.
using TorusWorkspace = BandedMeshWorkspace<FormatRgb565<>, DepthD16, 320, 8, 1152, 2304, 201>;

/// A whole frame's colour and depth, and the counts of the draw.
struct FrameBytes {
  std::vector<uint8_t> colour;
  std::vector<uint16_t> depth;
  RasterStats stats;
};

/// A w x h frame of zero bytes, rows `stride` bytes long.
FrameBytes zero_frame(int32_t w, int32_t h, uint32_t stride) {
  FrameBytes out;
  out.colour.assign(std::size_t{stride} * h, 0);
  out.depth.assign(static_cast<std::size_t>(w) * h, 0);
  return out;
}

scene::FixedScene load(const scene::Scene& desc) {
  scene::FixedScene fixed;
  std::string error;
  EXPECT_TRUE(fixed.load(desc, &error)) << error;
  return fixed;
}

scene::Scene builtin(const std::string& name) {
  const std::optional<scene::Scene> s = scene::builtin_scene(name);
  EXPECT_TRUE(s.has_value()) << name;
  return s.value_or(scene::Scene{});
}

/// Rows [y0, y0 + rows) of a w x h frame (cut at the frame's end) as a target over the
/// given colour rows (`stride` bytes apart) and depth values.
template <class Format>
RenderTarget<Format, DepthD16> band_target(int32_t w, int32_t h, int32_t y0, int32_t rows,
                                           uint8_t* colour, uint32_t stride, uint16_t* depth) {
  RenderTarget<Format, DepthD16> t;
  t.frame_width = w;
  t.frame_height = h;
  t.band_y0 = y0;
  t.band_rows = std::min(rows, h - y0);
  t.plane[0] = colour;
  t.plane_stride[0] = stride;
  t.depth = depth;
  return t;
}

/// The reference: shade_vertices + draw_shaded_mesh over the whole frame (SceneRenderer).
template <class Format>
FrameBytes render_full(const scene::FixedScene& fixed, uint32_t frame) {
  const int32_t w = fixed.desc().width;
  const int32_t h = fixed.desc().height;
  FrameBytes out = zero_frame(w, h, Format::row_bytes(w, 0));
  RenderTarget<Format, DepthD16> t;
  t.frame_width = w;
  t.frame_height = h;
  t.band_rows = h;
  t.plane[0] = out.colour.data();
  t.plane_stride[0] = Format::row_bytes(w, 0);
  t.depth = out.depth.data();
  scene::SceneRenderer renderer(fixed);
  renderer.prepare(frame);
  renderer.draw_band(t, &out.stats);
  return out;
}

/// The compact renderer through the core API alone: pass 1 per object, then per band of
/// `band_rows` rows a clear and draw_mesh_band per object, each band copied into the frame.
/// Without `use_blocks` every triangle goes through the per-triangle bucket test.
template <class Format, uint32_t kEntries>
FrameBytes render_compact(const scene::FixedScene& fixed, uint32_t frame, int32_t band_rows,
                          uint32_t* misses = nullptr, bool use_blocks = true) {
  const int32_t w = fixed.desc().width;
  const int32_t h = fixed.desc().height;
  const uint32_t stride = Format::row_bytes(w, 0);
  FrameBytes out = zero_frame(w, h, stride);
  // Band buffers filled with garbage first: nothing may depend on what they held.
  std::vector<uint8_t> colour(std::size_t{stride} * band_rows, 0xA5);
  std::vector<uint16_t> depth(static_cast<std::size_t>(w) * band_rows, 0x1234);
  scene::FramePlan plan;
  fixed.plan_frame(frame, &plan);
  const Viewport vp = fixed.viewport();
  const BandBuckets buckets = make_band_buckets(h, band_rows);
  std::vector<uint32_t> base;
  std::vector<uint32_t> block_base;
  uint32_t vertices = 0;
  uint32_t block_bytes = 0;
  for (const scene::FixedObject& obj : fixed.objects()) {
    base.push_back(vertices);
    block_base.push_back(block_bytes);
    vertices += static_cast<uint32_t>(obj.mesh.positions.size());
    block_bytes += triangle_block_bytes(static_cast<uint32_t>(obj.mesh.indices.size() / 3));
  }
  std::vector<uint8_t> bands(vertices);
  std::vector<uint8_t> blocks(block_bytes);
  auto cache = std::make_unique<VertexCache<kEntries>>();
  cache->clear();
  for (std::size_t o = 0; o < fixed.objects().size(); ++o) {
    const MeshView mesh = fixed.objects()[o].mesh.view();
    classify_vertex_bands<kS>(mesh, plan.draws[o], vp, buckets, bands.data() + base[o]);
    classify_triangle_blocks(mesh, bands.data() + base[o], blocks.data() + block_base[o]);
  }
  const auto& bg = fixed.desc().clear_colour;
  for (int32_t y0 = 0; y0 < h; y0 += band_rows) {
    const RenderTarget<Format, DepthD16> t =
        band_target<Format>(w, h, y0, band_rows, colour.data(), stride, depth.data());
    clear_target(t, Rgb8{bg[0], bg[1], bg[2]});
    for (std::size_t o = 0; o < fixed.objects().size(); ++o) {
      draw_mesh_band<kS>(t, RasterState{}, fixed.objects()[o].mesh.view(), plan.draws[o], vp,
                         buckets, bands.data() + base[o],
                         use_blocks ? blocks.data() + block_base[o] : nullptr, base[o], cache.get(),
                         &out.stats);
    }
    std::memcpy(out.colour.data() + std::size_t{stride} * y0, colour.data(),
                std::size_t{stride} * t.band_rows);
    std::memcpy(out.depth.data() + static_cast<std::size_t>(w) * y0, depth.data(),
                sizeof(uint16_t) * w * t.band_rows);
  }
  if (misses != nullptr) {
    *misses = cache->misses;
  }
  return out;
}

/// Index of the first differing element, or -1.
template <typename T>
long first_difference(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) {
    return 0;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i]) {
      return static_cast<long>(i);
    }
  }
  return -1;
}

void expect_same_frame(const FrameBytes& full, const FrameBytes& banded, const std::string& what,
                       int32_t width) {
  const long c = first_difference(full.colour, banded.colour);
  EXPECT_EQ(c, -1) << what << ": colour differs first at byte " << c << " (row "
                   << (c < 0 ? -1 : c / (2L * width)) << ")";
  const long d = first_difference(full.depth, banded.depth);
  EXPECT_EQ(d, -1) << what << ": depth differs first at value " << d << " (row "
                   << (d < 0 ? -1 : d / width) << ")";
  // Every pixel centre is scanned in exactly one band.
  EXPECT_EQ(banded.stats.fragments, full.stats.fragments) << what;
  EXPECT_EQ(banded.stats.written, full.stats.written) << what;
}

TEST(BandedMesh, WorkingMemoryOfTheTorusConfigurationFits16KB) {
  constexpr uint32_t kBudget = 16384;
  EXPECT_EQ(TorusWorkspace::kColourBytes, 320u * 8 * 2);
  EXPECT_EQ(TorusWorkspace::kDepthBytes, 320u * 8 * 2);
  EXPECT_EQ(TorusWorkspace::kBucketBytes, 1152u);
  EXPECT_EQ(TorusWorkspace::kBlockBytes, 2u * 2304 / 32);
  EXPECT_EQ(TorusWorkspace::kCacheBytes, 201u * 24 + 4);
  EXPECT_EQ(sizeof(TorusWorkspace), TorusWorkspace::kBytes) << "padding in the workspace";
  EXPECT_LE(TorusWorkspace::kBytes, kBudget)
      << "working memory " << TorusWorkspace::kBytes << " B = colour "
      << TorusWorkspace::kColourBytes << " + D16 " << TorusWorkspace::kDepthBytes << " + buckets "
      << TorusWorkspace::kBucketBytes << " + blocks " << TorusWorkspace::kBlockBytes
      << " + vertex cache " << TorusWorkspace::kCacheBytes << " > " << kBudget;
  // The tool's renderer is the same configuration.
  EXPECT_EQ(sizeof(scene::BandedSceneRenderer::Cache), TorusWorkspace::kCacheBytes);
  const scene::FixedScene torus = load(builtin("torus-2304"));
  ASSERT_EQ(torus.objects().size(), 1u);
  EXPECT_EQ(torus.objects()[0].mesh.positions.size(), 1152u) << "torus-2304's vertex count";
  EXPECT_EQ(torus.desc().width, 320);
  EXPECT_EQ(torus.desc().height, 240);
}

TEST(BandedMesh, TorusFramesInTheWorkspaceEqualTheFullFrame) {
  // The firmware's loop: everything in one 16 KB workspace.
  const scene::FixedScene fixed = load(builtin("torus-2304"));
  auto ws = std::make_unique<TorusWorkspace>();
  const MeshView mesh = fixed.objects()[0].mesh.view();
  const Viewport vp = fixed.viewport();
  const BandBuckets buckets = make_band_buckets(240, 8);
  for (uint32_t frame = 0; frame < 8; ++frame) {
    const FrameBytes full = render_full<FormatRgb565<>>(fixed, frame);
    scene::FramePlan plan;
    fixed.plan_frame(frame, &plan);
    ws->cache.clear();
    classify_vertex_bands<kS>(mesh, plan.draws[0], vp, buckets, ws->buckets);
    classify_triangle_blocks(mesh, ws->buckets, ws->blocks);
    for (int32_t y0 = 0; y0 < 240; y0 += 8) {
      const RenderTarget<FormatRgb565<>, DepthD16> t = ws->band_buffers(320).band(320, 240, y0);
      ASSERT_TRUE(t.valid());
      clear_target(t, Rgb8{0, 0, 0});
      const auto& bg = fixed.desc().clear_colour;
      clear_target(t, Rgb8{bg[0], bg[1], bg[2]});
      draw_mesh_band<kS>(t, RasterState{}, mesh, plan.draws[0], vp, buckets, ws->buckets,
                         ws->blocks, 0, &ws->cache);
      ASSERT_EQ(
          std::memcmp(ws->colour, full.colour.data() + std::size_t{640} * y0, std::size_t{640} * 8),
          0)
          << "frame " << frame << " band at row " << y0 << ": colour";
      ASSERT_EQ(
          std::memcmp(ws->depth, full.depth.data() + std::size_t{320} * y0, std::size_t{640} * 8),
          0)
          << "frame " << frame << " band at row " << y0 << ": depth";
    }
    // Each vertex is shaded at least once; bands sharing vertices re-shade a few.
    EXPECT_GE(ws->cache.misses, 500u) << "frame " << frame;
    EXPECT_LE(ws->cache.misses, 3u * 1152) << "frame " << frame;
  }
}

TEST(BandedMesh, TorusAndDemoEqualTheFullFrameAtEveryBandHeight) {
  for (const char* name : {"torus-2304", "demo"}) {
    const scene::FixedScene fixed = load(builtin(name));
    for (uint32_t frame = 0; frame < 6; ++frame) {
      const FrameBytes full = render_full<FormatRgb565<>>(fixed, frame);
      EXPECT_GT(full.stats.written, 10000u) << name << " frame " << frame;
      for (const int32_t rows : {1, 3, 4, 8, 16}) {
        const FrameBytes banded = render_compact<FormatRgb565<>, 201>(fixed, frame, rows);
        if (rows == 4) {  // and without the block skip: the per-triangle test alone
          expect_same_frame(
              full, render_compact<FormatRgb565<>, 201>(fixed, frame, 4, nullptr, false),
              std::string(name) + " frame " + std::to_string(frame) + " bands of 4 without blocks",
              fixed.desc().width);
        }
        expect_same_frame(full, banded,
                          std::string(name) + " frame " + std::to_string(frame) + " bands of " +
                              std::to_string(rows),
                          fixed.desc().width);
      }
    }
  }
}

TEST(BandedMesh, OneBandGivesDrawShadedMeshsCountsToo) {
  const scene::FixedScene fixed = load(builtin("torus-2304"));
  const FrameBytes full = render_full<FormatRgb565<>>(fixed, 3);
  const FrameBytes one = render_compact<FormatRgb565<>, 201>(fixed, 3, 240);
  expect_same_frame(full, one, "one band", 320);
  EXPECT_EQ(one.stats.drawn, full.stats.drawn);
  EXPECT_EQ(one.stats.culled, full.stats.culled);
  EXPECT_EQ(one.stats.degenerate, full.stats.degenerate);
  EXPECT_EQ(one.stats.outside_target, full.stats.outside_target);
}

TEST(BandedMesh, ShadingModelsAndCullModesEqualTheFullFrame) {
  struct Case {
    ShadeModel shade;
    bool cull;
    bool perspective;
  };
  const Case cases[] = {{ShadeModel::kFlat, true, false},     {ShadeModel::kFlat, false, false},
                        {ShadeModel::kGouraud, false, false}, {ShadeModel::kGouraud, true, true},
                        {ShadeModel::kPhong, true, false},    {ShadeModel::kPhong, false, true}};
  for (const Case& c : cases) {
    scene::Scene desc = builtin("torus-2304");
    desc.shading = c.shade;
    desc.cull_back_faces = c.cull;
    desc.perspective_correct = c.perspective;
    const scene::FixedScene fixed = load(desc);
    for (uint32_t frame : {0u, 7u}) {
      const FrameBytes full = render_full<FormatRgb565<>>(fixed, frame);
      for (const int32_t rows : {3, 8}) {
        expect_same_frame(full, render_compact<FormatRgb565<>, 201>(fixed, frame, rows),
                          "shade " + std::to_string(static_cast<int>(c.shade)) + " cull " +
                              (c.cull ? "on" : "off") + " perspective " +
                              (c.perspective ? "on" : "off") + " frame " + std::to_string(frame) +
                              " bands of " + std::to_string(rows),
                          320);
      }
    }
  }
}

/// The full-frame pipeline by hand in bands of `band_rows`: the vertex stage eager
/// (shade_vertices) or lazy (place_vertices, finished by draw_shaded_mesh); `vertices` gets
/// the vertex stage's output after the last band.
FrameBytes render_stage(const scene::FixedScene& fixed, uint32_t frame, int32_t band_rows,
                        bool lazy, std::vector<std::vector<ShadedVertex>>* vertices) {
  using Format = FormatRgb565<>;
  const int32_t w = fixed.desc().width;
  const int32_t h = fixed.desc().height;
  const uint32_t stride = Format::row_bytes(w, 0);
  FrameBytes out = zero_frame(w, h, stride);
  scene::FramePlan plan;
  fixed.plan_frame(frame, &plan);
  const Viewport vp = fixed.viewport();
  vertices->assign(fixed.objects().size(), {});
  for (std::size_t o = 0; o < fixed.objects().size(); ++o) {
    const MeshView mesh = fixed.objects()[o].mesh.view();
    (*vertices)[o].resize(mesh.vertex_count);
    if (lazy) {
      place_vertices<kS>(mesh, plan.draws[o], vp, (*vertices)[o].data());
    } else {
      shade_vertices<kS>(mesh, plan.draws[o], vp, (*vertices)[o].data());
    }
  }
  const auto& bg = fixed.desc().clear_colour;
  for (int32_t y0 = 0; y0 < h; y0 += band_rows) {
    const RenderTarget<Format, DepthD16> t =
        band_target<Format>(w, h, y0, band_rows, out.colour.data() + std::size_t{stride} * y0,
                            stride, out.depth.data() + static_cast<std::size_t>(w) * y0);
    clear_target(t, Rgb8{bg[0], bg[1], bg[2]});
    for (std::size_t o = 0; o < fixed.objects().size(); ++o) {
      draw_shaded_mesh<kS>(t, RasterState{}, fixed.objects()[o].mesh.view(), plan.draws[o], vp,
                           (*vertices)[o].data(), &out.stats);
    }
  }
  return out;
}

bool same_vertex(const ShadedVertex& a, const ShadedVertex& b) {
  const ClipVertex& p = a.clip;
  const ClipVertex& q = b.clip;
  return p.x == q.x && p.y == q.y && p.z == q.z && p.w == q.w && p.r == q.r && p.g == q.g &&
         p.b == q.b && p.normal.x == q.normal.x && p.normal.y == q.normal.y &&
         p.normal.z == q.normal.z && p.view.x == q.view.x && p.view.y == q.view.y &&
         p.view.z == q.view.z && a.outcode == b.outcode && a.screen.x == b.screen.x &&
         a.screen.y == b.screen.y && a.screen.z.raw() == b.screen.z.raw() &&
         a.screen.r == b.screen.r && a.screen.g == b.screen.g && a.screen.b == b.screen.b;
}

/// Vertices a triangle that reaches setup or clipping uses, from the eager stage's output:
/// not all outside one plane, and not (unclipped, in the guard band, zero area or culled).
std::vector<bool> vertices_of_drawn_triangles(const MeshView& mesh, bool cull,
                                              const std::vector<ShadedVertex>& v) {
  std::vector<bool> used(mesh.vertex_count, false);
  for (uint32_t t = 0; t < mesh.triangle_count; ++t) {
    const uint16_t* i = mesh.indices + std::size_t{3} * t;
    const ShadedVertex& a = v[i[0]];
    const ShadedVertex& b = v[i[1]];
    const ShadedVertex& c = v[i[2]];
    if ((a.outcode & b.outcode & c.outcode) != 0) {
      continue;
    }
    if (((a.outcode | b.outcode | c.outcode) & kClipMustClip) == 0 &&
        inside_guard_band<kS>(a.screen) && inside_guard_band<kS>(b.screen) &&
        inside_guard_band<kS>(c.screen)) {
      const int64_t area2 =
          (int64_t{b.screen.x} - a.screen.x) * (int64_t{c.screen.y} - a.screen.y) -
          (int64_t{c.screen.x} - a.screen.x) * (int64_t{b.screen.y} - a.screen.y);
      if (area2 == 0 || (cull && area2 > 0)) {
        continue;  // dropped: clockwise on the screen is a back face
      }
    }
    used[i[0]] = used[i[1]] = used[i[2]] = true;
  }
  return used;
}

TEST(PlacedVertices, DrawingFinishesExactlyTheVerticesOfDrawnTrianglesWithTheSameBytes) {
  struct Case {
    const char* scene;
    ShadeModel shade;
    bool cull;
    bool perspective;
  };
  const Case cases[] = {{"torus-2304", ShadeModel::kGouraud, true, false},
                        {"torus-2304", ShadeModel::kGouraud, false, true},
                        {"torus-2304", ShadeModel::kFlat, true, false},
                        {"torus-2304", ShadeModel::kPhong, true, false},
                        {"demo", ShadeModel::kGouraud, true, false}};
  for (const Case& c : cases) {
    scene::Scene desc = builtin(c.scene);
    if (std::string(c.scene) != "demo") {
      desc.shading = c.shade;
      desc.cull_back_faces = c.cull;
      desc.perspective_correct = c.perspective;
    }
    const scene::FixedScene fixed = load(desc);
    for (uint32_t frame : {0u, 5u}) {
      for (const int32_t rows : {16, 240}) {
        const std::string what = std::string(c.scene) + " shade " +
                                 std::to_string(static_cast<int>(c.shade)) + " cull " +
                                 (c.cull ? "on" : "off") + " frame " + std::to_string(frame) +
                                 " bands of " + std::to_string(rows);
        std::vector<std::vector<ShadedVertex>> eager;
        std::vector<std::vector<ShadedVertex>> lazy;
        const FrameBytes full = render_stage(fixed, frame, rows, false, &eager);
        const FrameBytes placed = render_stage(fixed, frame, rows, true, &lazy);
        expect_same_frame(full, placed, what, fixed.desc().width);
        EXPECT_EQ(placed.stats.drawn, full.stats.drawn) << what;
        EXPECT_EQ(placed.stats.culled, full.stats.culled) << what;
        scene::FramePlan plan;
        fixed.plan_frame(frame, &plan);
        for (std::size_t o = 0; o < eager.size(); ++o) {
          const MeshView mesh = fixed.objects()[o].mesh.view();
          const bool cull = plan.draws[o].cull_back_faces;
          const std::vector<bool> used = vertices_of_drawn_triangles(mesh, cull, eager[o]);
          uint32_t finished = 0;
          uint32_t wrong = 0;
          for (uint32_t i = 0; i < mesh.vertex_count; ++i) {
            EXPECT_TRUE(eager[o][i].finished);
            finished += lazy[o][i].finished ? 1u : 0u;
            const bool ok = lazy[o][i].finished == used[i] &&
                            (!used[i] || same_vertex(lazy[o][i], eager[o][i]));
            wrong += ok ? 0u : 1u;
          }
          EXPECT_EQ(wrong, 0u) << what << ": vertices finished wrongly or not as shade_vertex";
          if (cull && mesh.vertex_count > 100) {  // a closed mesh shows about half of them
            EXPECT_LT(finished, mesh.vertex_count * 3 / 4)
                << what << ": " << finished << " of " << mesh.vertex_count << " lit";
          }
        }
      }
    }
  }
}

/// draw_shaded_mesh as it was before its direct call of draw_classified_triangle: every
/// triangle it does not drop goes through draw_full_triangle's dispatch (shade_vertices'
/// output, so no vertex needs finishing). `unlit` draws without a lighting model.
FrameBytes render_dispatched(const scene::FixedScene& fixed, uint32_t frame, bool unlit,
                             bool direct) {
  using Format = FormatRgb565<>;
  const int32_t w = fixed.desc().width;
  const int32_t h = fixed.desc().height;
  FrameBytes out = zero_frame(w, h, Format::row_bytes(w, 0));
  const RenderTarget<Format, DepthD16> t =
      band_target<Format>(w, h, 0, h, out.colour.data(), Format::row_bytes(w, 0), out.depth.data());
  const auto& bg = fixed.desc().clear_colour;
  clear_target(t, Rgb8{bg[0], bg[1], bg[2]});
  scene::FramePlan plan;
  fixed.plan_frame(frame, &plan);
  const Viewport vp = fixed.viewport();
  for (std::size_t o = 0; o < fixed.objects().size(); ++o) {
    const MeshView mesh = fixed.objects()[o].mesh.view();
    MeshDraw draw = plan.draws[o];
    if (unlit) {
      draw.lighting = nullptr;
    }
    std::vector<ShadedVertex> v(mesh.vertex_count);
    shade_vertices<kS>(mesh, draw, vp, v.data());
    if (direct) {
      draw_shaded_mesh<kS>(t, RasterState{}, mesh, draw, vp, v.data(), &out.stats);
      continue;
    }
    RasterState state;
    state.cull = draw.cull_back_faces ? CullMode::kCw : CullMode::kNone;
    state.shade = draw.shade == ShadeModel::kFlat ? ShadeModel::kFlat : ShadeModel::kGouraud;
    for (uint32_t k = 0; k < mesh.triangle_count; ++k) {
      const uint16_t* i = mesh.indices + std::size_t{3} * k;
      const ShadedVertex& a = v[i[0]];
      const ShadedVertex& b = v[i[1]];
      const ShadedVertex& c = v[i[2]];
      if ((a.outcode & b.outcode & c.outcode) != 0) {
        continue;
      }
      const bool unclipped = ((a.outcode | b.outcode | c.outcode) & kClipMustClip) == 0;
      int64_t area2 = 0;
      if (unclipped && pipeline::dropped_on_snapped<kS>(a.screen, b.screen, c.screen, state.cull,
                                                        &out.stats, &area2)) {
        continue;
      }
      pipeline::draw_full_triangle<kS>(t, state, draw, vp, a, b, c, unclipped, area2, &out.stats);
    }
  }
  return out;
}

TEST(MeshLoop, DirectClassifiedDrawsEqualThePipelineDispatch) {
  struct Case {
    ShadeModel shade;
    bool perspective;
    bool unlit;
    bool direct;  ///< draws_classified_directly's expected answer
  };
  const Case cases[] = {
      {ShadeModel::kGouraud, false, false, true}, {ShadeModel::kGouraud, false, true, true},
      {ShadeModel::kGouraud, true, false, false}, {ShadeModel::kPhong, false, true, true},
      {ShadeModel::kPhong, false, false, false},  {ShadeModel::kPhong, true, true, false},
      {ShadeModel::kFlat, false, false, false},   {ShadeModel::kFlat, false, true, false}};
  for (const Case& c : cases) {
    scene::Scene desc = builtin("torus-2304");
    desc.shading = c.shade;
    desc.perspective_correct = c.perspective;
    const scene::FixedScene fixed = load(desc);
    const std::string what = "shade " + std::to_string(static_cast<int>(c.shade)) +
                             " perspective " + (c.perspective ? "on" : "off") +
                             (c.unlit ? " unlit" : " lit");
    scene::FramePlan plan;
    fixed.plan_frame(3, &plan);
    MeshDraw draw = plan.draws[0];
    if (c.unlit) {
      draw.lighting = nullptr;
    }
    EXPECT_EQ(pipeline::draws_classified_directly(draw), c.direct) << what;
    for (uint32_t frame : {0u, 3u}) {
      const FrameBytes dispatched = render_dispatched(fixed, frame, c.unlit, false);
      const FrameBytes direct = render_dispatched(fixed, frame, c.unlit, true);
      const std::string at = what + " frame " + std::to_string(frame);
      expect_same_frame(dispatched, direct, at, fixed.desc().width);
      EXPECT_EQ(direct.stats.drawn, dispatched.stats.drawn) << at;
      EXPECT_EQ(direct.stats.culled, dispatched.stats.culled) << at;
      EXPECT_EQ(direct.stats.outside_target, dispatched.stats.outside_target) << at;
      EXPECT_GT(direct.stats.written, 1000u) << at << ": the frame must show the torus";
    }
  }
}

TEST(BandedMesh, TinyCachesWithSharedSlotsStillGiveTheSameBytes) {
  // One entry: the three vertices of every triangle evict each other; three entries: some
  // triangles map two vertices to one slot.
  const scene::FixedScene fixed = load(builtin("demo"));
  const FrameBytes full = render_full<FormatRgb565<>>(fixed, 2);
  uint32_t misses1 = 0;
  uint32_t misses201 = 0;
  expect_same_frame(full, render_compact<FormatRgb565<>, 1>(fixed, 2, 8, &misses1), "1 entry", 240);
  expect_same_frame(full, render_compact<FormatRgb565<>, 3>(fixed, 2, 8), "3 entries", 240);
  expect_same_frame(full, render_compact<FormatRgb565<>, 201>(fixed, 2, 8, &misses201),
                    "201 entries", 240);
  EXPECT_GT(misses1, misses201) << "a larger cache must miss less";
}

TEST(BandedMesh, TallFramesUseCoarserBucketsAndStayIdentical) {
  // 600 rows in bands of 1: more bands than bucket bytes can number, so buckets of 3 rows.
  EXPECT_EQ(make_band_buckets(600, 1).rows, 3);
  EXPECT_EQ(make_band_buckets(240, 1).rows, 1);
  EXPECT_EQ(make_band_buckets(240, 8).rows, 8);
  EXPECT_EQ(pipeline::bucket_rows(BandBuckets{1, 600}), 3) << "hand-made buckets are widened";
  EXPECT_EQ(pipeline::bucket_rows(BandBuckets{0, 240}), 1);
  scene::Scene desc = builtin("demo");
  desc.width = 160;
  desc.height = 600;
  const scene::FixedScene fixed = load(desc);
  expect_same_frame(render_full<FormatRgb565<>>(fixed, 1),
                    render_compact<FormatRgb565<>, 201>(fixed, 1, 1), "160x600 bands of 1", 160);
}

TEST(BandedMesh, BucketsOfAnotherFrameHeightDrawNothing) {
  // Pass 1 clamps rows to its own frame: a target of another height is refused, not misdrawn.
  const scene::FixedScene fixed = load(builtin("torus-2304"));
  scene::FramePlan plan;
  fixed.plan_frame(0, &plan);
  const MeshView mesh = fixed.objects()[0].mesh.view();
  std::vector<uint8_t> bands(mesh.vertex_count);
  const BandBuckets buckets = make_band_buckets(200, 8);
  classify_vertex_bands<kS>(mesh, plan.draws[0], fixed.viewport(), buckets, bands.data());
  auto ws = std::make_unique<TorusWorkspace>();
  ws->cache.clear();
  RasterStats stats;
  draw_mesh_band<kS>(ws->band_buffers(320).band(320, 240, 0), RasterState{}, mesh, plan.draws[0],
                     fixed.viewport(), buckets, bands.data(), nullptr, 0, &ws->cache, &stats);
  EXPECT_EQ(stats.drawn + stats.culled + stats.fragments, 0u);
  EXPECT_EQ(ws->cache.misses, 0u);
}

TEST(BandedMesh, GoldenFramesThroughTheCompactRenderer) {
  // Every golden frame (flat, Gouraud, Phong, perspective, culling, near plane, camera
  // inside the mesh, guard band, torus-2304, demo) in RGB888 bands of 8 rows through the
  // tool's BandedSceneRenderer: the manifest's hash.
  std::vector<golden::Entry> entries;
  std::string error;
  ASSERT_TRUE(golden::read_manifest(golden::golden_dir() + "/manifest.txt", &entries, &error))
      << error;
  ASSERT_GE(entries.size(), 21u);
  for (const golden::Entry& e : entries) {
    scene::Scene desc;
    ASSERT_TRUE(golden::load_entry_scene(golden::golden_dir(), e, &desc, &error)) << error;
    const scene::FixedScene fixed = load(desc);
    scene::BandedSceneRenderer renderer(fixed, 8);
    renderer.prepare(e.frame);
    const int32_t w = desc.width;
    const int32_t h = desc.height;
    const uint32_t stride = FormatRgb888::row_bytes(w, 0);
    std::vector<uint8_t> rgb;
    std::vector<uint8_t> colour(std::size_t{stride} * 8);
    std::vector<uint16_t> depth(static_cast<std::size_t>(w) * 8);
    for (int32_t y0 = 0; y0 < h; y0 += 8) {
      RenderTarget<FormatRgb888, DepthD16> t;
      t.frame_width = w;
      t.frame_height = h;
      t.band_y0 = y0;
      t.band_rows = std::min(8, h - y0);
      t.plane[0] = colour.data();
      t.plane_stride[0] = stride;
      t.depth = depth.data();
      renderer.draw_band(t, nullptr);
      rgb.insert(rgb.end(), colour.begin(),
                 colour.begin() + static_cast<std::ptrdiff_t>(stride) * t.band_rows);
    }
    EXPECT_EQ(golden::hex64(golden::hash_rgb(rgb)), golden::hex64(e.hash)) << e.name;
  }
}

}  // namespace
}  // namespace fxr
