// The example scenes of tools/scene/examples: each loads, quantizes and renders; the torus
// example is the built-in torus-2304; the example OBJ is a closed, outward-facing solid.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "fxr/scene/fixed_scene.hpp"
#include "fxr/scene/mesh_import.hpp"
#include "fxr/scene/scene_file.hpp"
#include "fxr/scene/scene_renderer.hpp"
#include "scene_test_support.hpp"

namespace fxr::scene {
namespace {

const std::filesystem::path kExamples = FXR_SCENE_EXAMPLES_DIR;

std::vector<std::filesystem::path> example_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    if (entry.path().extension() == ".json") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Pixels of frame `frame` that differ from the clear colour.
size_t lit_pixels(const FixedScene& fixed, uint32_t frame) {
  const Scene& desc = fixed.desc();
  std::vector<uint8_t> colour(3u * static_cast<size_t>(desc.width) * desc.height);
  std::vector<uint16_t> depth(static_cast<size_t>(desc.width) * desc.height);
  RenderTarget<FormatRgb888, DepthD16> target;
  target.frame_width = desc.width;
  target.frame_height = desc.height;
  target.band_rows = desc.height;
  target.plane[0] = colour.data();
  target.plane_stride[0] = 3u * static_cast<uint32_t>(desc.width);
  target.depth = depth.data();
  SceneRenderer renderer(fixed);
  renderer.prepare(frame);
  RasterStats stats{};
  renderer.draw_band(target, &stats);
  size_t lit = 0;
  for (size_t i = 0; i < colour.size(); i += 3) {
    lit += colour[i] != desc.clear_colour[0] || colour[i + 1] != desc.clear_colour[1] ||
                   colour[i + 2] != desc.clear_colour[2]
               ? 1
               : 0;
  }
  return lit;
}

TEST(ExampleScenes, EveryExampleLoadsQuantizesAndRenders) {
  const auto files = example_files();
  ASSERT_GE(files.size(), 3u);
  for (const auto& file : files) {
    Scene s;
    std::string error;
    ASSERT_TRUE(load_scene_file(file.string(), &s, &error)) << error;
    EXPECT_EQ(s.name, file.stem().string()) << "example names match their files";
    FixedScene fixed;
    ASSERT_TRUE(fixed.load(s, &error)) << file << ": " << error;
    const size_t frame_pixels = static_cast<size_t>(s.width) * s.height;
    for (uint32_t frame : {0u, 7u}) {
      const size_t lit = lit_pixels(fixed, frame);
      EXPECT_GT(lit, frame_pixels / 20) << file << " frame " << frame << " is nearly empty";
    }
  }
}

void expect_same_mesh(const MeshData& a, const MeshData& b) {
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.indices, b.indices);
}

TEST(ExampleScenes, TorusExampleIsTheBuiltInTorus2304) {
  Scene file;
  std::string error;
  ASSERT_TRUE(load_scene_file((kExamples / "torus-2304.json").string(), &file, &error)) << error;
  const Scene builtin = *builtin_scene("torus-2304");
  EXPECT_EQ(file.name, builtin.name);
  EXPECT_EQ(file.width, builtin.width);
  EXPECT_EQ(file.height, builtin.height);
  EXPECT_EQ(file.camera.eye, builtin.camera.eye);
  EXPECT_EQ(file.camera.target, builtin.camera.target);
  EXPECT_EQ(file.camera.up, builtin.camera.up);
  EXPECT_EQ(file.camera.fovy_degrees, builtin.camera.fovy_degrees);
  EXPECT_EQ(file.camera.near_plane, builtin.camera.near_plane);
  EXPECT_EQ(file.camera.far_plane, builtin.camera.far_plane);
  ASSERT_EQ(file.lights.size(), builtin.lights.size());
  for (size_t i = 0; i < file.lights.size(); ++i) {
    EXPECT_EQ(file.lights[i].type, builtin.lights[i].type);
    EXPECT_EQ(file.lights[i].direction, builtin.lights[i].direction);
    EXPECT_EQ(file.lights[i].position, builtin.lights[i].position);
    EXPECT_EQ(file.lights[i].intensity, builtin.lights[i].intensity);
  }
  EXPECT_EQ(file.ambient_intensity, builtin.ambient_intensity);
  EXPECT_EQ(file.specular, builtin.specular);
  EXPECT_EQ(file.viewer_at_infinity, builtin.viewer_at_infinity);
  EXPECT_EQ(file.shading, builtin.shading);
  EXPECT_EQ(file.cull_back_faces, builtin.cull_back_faces);
  EXPECT_EQ(file.clear_colour, builtin.clear_colour);
  ASSERT_EQ(file.objects.size(), builtin.objects.size());
  const ObjectDesc& a = file.objects[0];
  const ObjectDesc& b = builtin.objects[0];
  expect_same_mesh(a.mesh, b.mesh);
  EXPECT_EQ(a.material.ambient, b.material.ambient);
  EXPECT_EQ(a.material.diffuse, b.material.diffuse);
  EXPECT_EQ(a.material.specular, b.material.specular);
  EXPECT_EQ(a.material.shininess, b.material.shininess);
  EXPECT_EQ(a.translation, b.translation);
  EXPECT_EQ(a.scale, b.scale);
  EXPECT_EQ(a.spin.axis_first, b.spin.axis_first);
  EXPECT_EQ(a.spin.degrees_per_frame_first, b.spin.degrees_per_frame_first);
  EXPECT_EQ(a.spin.axis_second, b.spin.axis_second);
  EXPECT_EQ(a.spin.degrees_per_frame_second, b.spin.degrees_per_frame_second);
}

TEST(ExampleScenes, HouseObjIsAClosedOutwardSolidWithFeatureLines) {
  const std::string path = (kExamples / "meshes" / "house.obj").string();
  ImportOptions sharp;
  sharp.crease_angle_degrees = 45;  // what house.json uses
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, sharp, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 16u) << "5 quads and 2 pentagons, triangulated";
  EXPECT_NEAR(test::signed_volume(m), 0.8, 1e-6);
  EXPECT_TRUE(test::edge_census(m).closed());
  // Every edge is a feature line at 45 degrees (the eaves are 51.3, the ridge 77.3, the rest
  // 90): 10 corners of 3 faces each.
  EXPECT_EQ(m.positions.size(), 30u);
  // At 60 degrees the eaves are smooth: their 4 corners have 2 normals each instead of 3.
  ImportOptions defaults;
  ASSERT_TRUE(import_mesh(path, defaults, &m, &error)) << error;
  EXPECT_EQ(m.positions.size(), 26u);
}

}  // namespace
}  // namespace fxr::scene
