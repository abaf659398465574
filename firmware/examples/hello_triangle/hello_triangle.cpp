// hello_triangle: the smallest complete fxr program. One triangle is lit per vertex (a
// white light over the viewer's shoulder, Blinn-Phong), drawn by the core band by band into
// one 16-row band buffer (6 KB with its depth), and each finished band handed to a sink: here
// a hash, on a board the panel's write_rect. Builds for the host and for Cortex-M.
#include "example_output.hpp"
#include "fxr/app/frame_hash.hpp"
#include "fxr/core.hpp"

using Format = fxr::FormatRgb565<>;  // what the panel takes
using Depth = fxr::DepthD16;
constexpr int32_t kWidth = 96, kHeight = 64, kBandRows = 16;
uint8_t g_colour[kBandRows * kWidth * 2];
Depth::value_type g_depth[kBandRows * kWidth];

// Model space is clip space here (identity matrices): x, y in [-1, 1], Q16.16. The
// normals (Q1.30, unit length) fan out, so the colour changes across the triangle.
constexpr fxr::Vec3 kPositions[3] = {{-52429, -45875, 0}, {52429, -45875, 0}, {0, 52429, 0}};
constexpr fxr::Unit3 kNormals[3] = {{-536870912, -268435456, 890299688},
                                    {536870912, -268435456, 890299688},
                                    {0, 536870912, 929887697}};
constexpr uint16_t kIndices[3] = {0, 1, 2};

int main() {
  fxr::Light light;
  light.to_light = fxr::Unit3{379625062, 379625062, 929887697};  // up, right, towards us
  fxr::LightingModel lighting;
  lighting.lights = &light;
  lighting.light_count = 1;
  fxr::Material material;  // orange: ambient, diffuse and a white highlight (Q16.16)
  material.ambient[0] = material.ambient[1] = 6554;
  material.diffuse[0] = 58982, material.diffuse[1] = 32768, material.diffuse[2] = 6554;
  material.specular[0] = material.specular[1] = material.specular[2] = 32768;
  material.shininess = 16;
  fxr::MeshDraw draw;
  draw.lighting = &lighting;
  draw.material = &material;
  const fxr::MeshView mesh{kPositions, kNormals, 3, kIndices, 1};
  const fxr::Viewport viewport = fxr::make_viewport(kWidth, kHeight);
  fxr::ShadedVertex shaded[3];  // the vertex stage's output, once per frame
  fxr::shade_vertices<fxr::kDefaultSubpixelBits>(mesh, draw, viewport, shaded);

  struct Scene {  // what each band draws: the background, then the mesh
    const fxr::MeshView& mesh;
    const fxr::MeshDraw& draw;
    fxr::Viewport viewport;
    fxr::ShadedVertex* shaded;
    void draw_band(const fxr::RenderTarget<Format, Depth>& band, fxr::RasterStats* stats) {
      fxr::clear_target(band, fxr::Rgb8{16, 24, 48});
      fxr::draw_shaded_mesh(band, fxr::RasterState{}, mesh, draw, viewport, shaded, stats);
    }
  } scene{mesh, draw, viewport, shaded};
  struct Sink {  // what each finished band goes to
    fxr::app::FrameHash hash;
    bool operator()(const fxr::RenderTarget<Format, Depth>& band) {
      hash.add_band(band);
      return true;
    }
  } sink;
  const auto buffers =
      fxr::BandBuffers<Format, Depth>::single_plane(g_colour, kWidth * 2, g_depth, kBandRows);
  const bool ok = fxr::render_bands(kWidth, kHeight, buffers, scene, sink);
  return example_finish("hello_triangle", ok, sink.hash.value);
}
