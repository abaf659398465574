// fxr_bench_hot_paths: Google Benchmark of the core's hot paths, one at a time.
//
//   SpanFill/<format>    one 300 x 200 px quad (two triangles) drawn over a cleared frame
//                        with D16: the per-pixel loop through each output format
//   TriangleSetup        setup_triangle of a small triangle (edges, four planes)
//   VertexStage          shade_vertices over a 48 x 24 torus (1152 vertices): transforms,
//                        normal, Blinn lighting, outcode, projection
//   ClipNear             clip_polygon of a triangle crossing the near plane
//
// items_per_second counts pixels, triangles, vertices and polygons respectively.
#include <benchmark/benchmark.h>

#include <vector>

#include "fxr/core.hpp"

namespace {

constexpr int32_t kWidth = 320;
constexpr int32_t kHeight = 240;

template <class Format>
void BM_SpanFill(benchmark::State& state) {
  std::vector<uint8_t> planes[3];
  fxr::RenderTarget<Format, fxr::DepthD16> t;
  t.frame_width = kWidth;
  t.frame_height = kHeight;
  t.band_rows = kHeight;
  for (int p = 0; p < Format::kPlanes; ++p) {
    t.plane_stride[p] = Format::row_bytes(kWidth, p);
    planes[p].assign(static_cast<size_t>(t.plane_stride[p]) * kHeight, 0);
    t.plane[p] = planes[p].data();
  }
  std::vector<uint16_t> depth(static_cast<size_t>(kWidth) * kHeight);
  t.depth = depth.data();
  auto v = [](int32_t x, int32_t y, uint16_t r, uint16_t g) {
    return fxr::RasterVertex{x << 8, y << 8, fxr::WindowDepth::from_raw(1 << 29), r, g, 20000};
  };
  const fxr::RasterVertex a = v(10, 20, 1000, 60000);
  const fxr::RasterVertex b = v(310, 20, 50000, 2000);
  const fxr::RasterVertex c = v(310, 220, 30000, 30000);
  const fxr::RasterVertex d = v(10, 220, 64000, 9000);
  const fxr::RasterState rs;
  fxr::RasterStats stats;
  for (auto _ : state) {
    fxr::clear_target(t, fxr::Rgb8{0, 0, 0});
    fxr::draw_triangle(t, rs, a, b, c, &stats);
    fxr::draw_triangle(t, rs, a, c, d, &stats);
    benchmark::DoNotOptimize(planes[0].data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(stats.fragments));
}
BENCHMARK_TEMPLATE(BM_SpanFill, fxr::FormatRgb565<>)->Name("SpanFill/rgb565");
BENCHMARK_TEMPLATE(BM_SpanFill, fxr::FormatRgb565<fxr::ByteOrder::kBigEndian>)
    ->Name("SpanFill/rgb565be");
BENCHMARK_TEMPLATE(BM_SpanFill, fxr::FormatRgb565<fxr::ByteOrder::kNative, true>)
    ->Name("SpanFill/rgb565_dither");
BENCHMARK_TEMPLATE(BM_SpanFill, fxr::FormatRgb666<>)->Name("SpanFill/rgb666");
BENCHMARK_TEMPLATE(BM_SpanFill, fxr::FormatRgb888)->Name("SpanFill/rgb888");
BENCHMARK_TEMPLATE(BM_SpanFill, fxr::FormatXrgb8888)->Name("SpanFill/xrgb8888");
BENCHMARK_TEMPLATE(BM_SpanFill, fxr::FormatGray8)->Name("SpanFill/gray8");
BENCHMARK_TEMPLATE(BM_SpanFill, fxr::FormatGray4<>)->Name("SpanFill/gray4");
BENCHMARK_TEMPLATE(BM_SpanFill, fxr::FormatYcgco444)->Name("SpanFill/ycgco444");
BENCHMARK_TEMPLATE(BM_SpanFill, fxr::FormatYcgcoRe444)->Name("SpanFill/ycgco-re");

void BM_TriangleSetup(benchmark::State& state) {
  const fxr::RasterVertex a{1000, 2000, fxr::WindowDepth::from_raw(1 << 28), 100, 200, 300};
  const fxr::RasterVertex b{3500, 2300, fxr::WindowDepth::from_raw(1 << 29), 9000, 200, 300};
  const fxr::RasterVertex c{1800, 4400, fxr::WindowDepth::from_raw(3 << 28), 100, 9000, 300};
  const fxr::TargetBounds bounds{0, kWidth - 1, 0, kHeight - 1};
  fxr::TriangleSetup setup;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        fxr::setup_triangle<8, fxr::DepthD16>(a, b, c, fxr::CullMode::kNone, bounds, &setup));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_TriangleSetup);

/// A 48 x 24 torus (R = 1, r = 0.4) in the core's formats, from the core's own sin / cos.
struct TorusMesh {
  std::vector<fxr::Vec3> positions;
  std::vector<fxr::Unit3> normals;
  TorusMesh() {
    for (uint32_t i = 0; i < 48; ++i) {
      const fxr::Angle u = static_cast<fxr::Angle>((uint64_t{1} << 32) * i / 48);
      for (uint32_t j = 0; j < 24; ++j) {
        const fxr::Angle v = static_cast<fxr::Angle>((uint64_t{1} << 32) * j / 24);
        const int64_t cu = fxr::fixed_cos(u).raw();
        const int64_t su = fxr::fixed_sin(u).raw();
        const int64_t cv = fxr::fixed_cos(v).raw();
        const int64_t sv = fxr::fixed_sin(v).raw();
        const fxr::Unit3 n{static_cast<int32_t>((cv * cu) >> 30),
                           static_cast<int32_t>((cv * su) >> 30), static_cast<int32_t>(sv)};
        normals.push_back(n);
        // (R + r cos v) (cos u, sin u) and r sin v, Q1.30 -> Q16.16 with r = 0.4.
        auto q16 = [](int64_t q30) { return static_cast<int32_t>(q30 >> 14); };
        positions.push_back(fxr::Vec3{q16(cu + int64_t{n.x} * 2 / 5),
                                      q16(su + int64_t{n.y} * 2 / 5), q16(int64_t{n.z} * 2 / 5)});
      }
    }
  }
};

void BM_VertexStage(benchmark::State& state) {
  const TorusMesh torus;
  fxr::MeshView mesh;
  mesh.positions = torus.positions.data();
  mesh.normals = torus.normals.data();
  mesh.vertex_count = static_cast<uint32_t>(torus.positions.size());
  fxr::Light light;
  light.to_light = fxr::normalize(fxr::Vec3{1 << 16, 1 << 16, 1 << 16});
  fxr::LightingModel model;
  model.lights = &light;
  model.light_count = 1;
  fxr::Material material;
  material.diffuse[0] = 52429;
  material.diffuse[1] = 32768;
  material.diffuse[2] = 13107;
  material.ambient[0] = 5243;
  material.specular[0] = material.specular[1] = material.specular[2] = 32768;
  material.shininess = 16;
  fxr::MeshDraw draw;
  draw.model_view = fxr::mat4_mul(fxr::mat4_translate(fxr::Vec3{0, 0, -(16 << 16) / 5}),
                                  fxr::mat4_rotate_y(0x10000000u));
  draw.projection = fxr::mat4_perspective(0x2AAAAAABu, kWidth, kHeight, fxr::Q16_16::from_raw(6554),
                                          fxr::Q16_16::from_raw(10 << 16));
  draw.lighting = &model;
  draw.material = &material;
  const fxr::Viewport vp = fxr::make_viewport(kWidth, kHeight);
  std::vector<fxr::ShadedVertex> out(mesh.vertex_count);
  for (auto _ : state) {
    fxr::shade_vertices<8>(mesh, draw, vp, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * mesh.vertex_count);
}
BENCHMARK(BM_VertexStage);

void BM_ClipNear(benchmark::State& state) {
  const fxr::Viewport vp = fxr::make_viewport(kWidth, kHeight);
  auto cv = [](int32_t x, int32_t y, int32_t z, int32_t w) {
    return fxr::ClipVertex{
        x, y, z, w, 1000, 2000, 3000, fxr::Unit3{0, 0, 1 << 30}, fxr::Vec3{x, y, -w}};
  };
  const fxr::ClipVertex tri[3] = {cv(0, 0, -(2 << 16), 1 << 16), cv(1 << 16, 0, 1 << 16, 2 << 16),
                                  cv(0, 1 << 16, 1 << 16, 2 << 16)};
  for (auto _ : state) {
    fxr::ClipVertex poly[fxr::kMaxClippedVertices] = {tri[0], tri[1], tri[2]};
    benchmark::DoNotOptimize(fxr::clip_polygon(poly, 3, fxr::kClipNear, vp));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_ClipNear);

}  // namespace

BENCHMARK_MAIN();
