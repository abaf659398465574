// Fuzz target: scene files (tools/scene scene_file, JSON through nlohmann), then the scene
// quantized and rendered by the core's mesh pipeline.
// Input: byte 0 = band height for the band check (1..32), the rest is the JSON text. Mesh
// file names resolve against a folder that does not exist.
// Properties: a refusal leaves the scene as it was, with one line naming the file; an
// accepted scene keeps the budgets; when it quantizes, frame 0 rendered (at most 48 x 40
// pixels) band by band gives exactly the bytes of the whole frame, and no store lands
// outside the canary-guarded buffers.
#include <algorithm>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "fxr/scene/fixed_scene.hpp"
#include "fxr/scene/scene_file.hpp"
#include "fxr/scene/scene_renderer.hpp"

namespace {

constexpr uint8_t kCanary = 0xA5;
constexpr size_t kGuard = 64;

using Format = fxr::FormatRgb565<>;
using Depth = fxr::DepthD16;

/// Render rows [y0, y0 + rows) of frame 0 into `frame` (the whole frame's bytes), with a
/// canary before and after the band's buffers.
void render_band(fxr::scene::SceneRenderer& renderer, int32_t w, int32_t h, int32_t y0,
                 int32_t rows, std::vector<uint8_t>* frame) {
  const uint32_t stride = Format::row_bytes(w, 0);
  std::vector<uint8_t> colour(kGuard * 2 + size_t{stride} * rows, kCanary);
  std::vector<uint16_t> depth(kGuard * 2 + size_t(w) * rows, 0xA5A5);
  fxr::RenderTarget<Format, Depth> t;
  t.frame_width = w;
  t.frame_height = h;
  t.band_y0 = y0;
  t.band_rows = rows;
  t.plane[0] = colour.data() + kGuard;
  t.plane_stride[0] = stride;
  t.depth = depth.data() + kGuard;
  renderer.draw_band(t, nullptr);
  for (size_t i = 0; i < kGuard; ++i) {
    FXR_FUZZ_CHECK(colour[i] == kCanary && colour[colour.size() - 1 - i] == kCanary &&
                       depth[i] == 0xA5A5 && depth[depth.size() - 1 - i] == 0xA5A5,
                   "a store outside the band buffers (band " + std::to_string(y0) + "+" +
                       std::to_string(rows) + ")");
  }
  std::copy(colour.begin() + kGuard, colour.end() - kGuard,
            frame->begin() + static_cast<ptrdiff_t>(size_t{stride} * y0));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 16384) {
    return 0;
  }
  const int32_t band_height = 1 + data[0] % 32;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  fxr::scene::SceneFileOptions options;
  options.max_vertices = 8192;  // small budgets keep each run fast
  options.max_triangles = 16384;
  options.max_scene_vertices = 20000;
  options.max_scene_triangles = 40000;
  fxr::scene::Scene scene;
  scene.name = "untouched";
  std::string error;
  const bool ok = fxr::scene::parse_scene_text(text, "fuzz.json", "/nonexistent-fxr-fuzz", &scene,
                                               &error, options);
  if (!ok) {
    FXR_FUZZ_CHECK(scene.name == "untouched" && scene.objects.empty(),
                   "a refused scene changed the output");
    FXR_FUZZ_CHECK(error.rfind("fuzz.json: ", 0) == 0, "message: " + error);
    FXR_FUZZ_CHECK(error.find('\n') == std::string::npos, "a message of several lines: " + error);
    return 0;
  }
  uint64_t vertices = 0;
  uint64_t triangles = 0;
  for (const auto& o : scene.objects) {
    FXR_FUZZ_CHECK(o.mesh.positions.size() <= options.max_vertices, "object over the budget");
    vertices += o.mesh.positions.size();
    triangles += o.mesh.triangle_count();
  }
  FXR_FUZZ_CHECK(
      vertices <= options.max_scene_vertices && triangles <= options.max_scene_triangles,
      std::to_string(vertices) + " vertices, " + std::to_string(triangles) + " triangles accepted");
  scene.width = std::min(scene.width, 48);
  scene.height = std::min(scene.height, 40);
  fxr::scene::FixedScene fixed;
  if (!fixed.load(scene, &error)) {
    FXR_FUZZ_CHECK(!error.empty(), "quantization refused without a message");
    return 0;
  }
  fxr::scene::SceneRenderer renderer(fixed);
  renderer.prepare(0);
  const int32_t w = scene.width;
  const int32_t h = scene.height;
  std::vector<uint8_t> whole(size_t{Format::row_bytes(w, 0)} * h);
  std::vector<uint8_t> banded(whole.size());
  render_band(renderer, w, h, 0, h, &whole);
  for (int32_t y0 = 0; y0 < h; y0 += band_height) {
    render_band(renderer, w, h, y0, std::min(band_height, h - y0), &banded);
  }
  FXR_FUZZ_CHECK(whole == banded,
                 "bands of " + std::to_string(band_height) + " rows differ from the frame");
  return 0;
}
