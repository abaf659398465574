// The ray tracer's secondary rays (fxr/reference/raytrace.hpp): a mirror floor shows the
// object above it, weighted as the material says; glass of index 1 is invisible; total
// internal reflection happens in glass and not in index-1 glass; max_depth 0 is the frame
// without secondary rays; the example scene file uses all of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "fxr/reference/ray_optics.hpp"
#include "fxr/reference/raytrace.hpp"
#include "fxr/scene/scene.hpp"
#include "fxr/scene/scene_file.hpp"
#include "raytrace_test_support.hpp"

namespace fxr::reference {
namespace {

using test::V3;

constexpr double kFloorKa = 0.1;
constexpr double kFloorKd = 0.5;
constexpr scene::Rgbd kCubeKa{0.1, 0.05, 0.02};
constexpr scene::Rgbd kCubeKd{0.8, 0.3, 0.1};
constexpr V3 kCubeLo{-0.5, 0.5, -0.5};
constexpr V3 kCubeHi{0.5, 1.5, 0.5};
constexpr double kFloorHalf = 4;

/// A diffuse floor (y = 0, 8 x 8) and a unit cube above it (y in [0.5, 1.5]), one
/// directional light, no specular term: every lit colour is 255 (k_a + k_d max(0, N.L)).
scene::Scene floor_and_cube(double floor_reflectivity) {
  scene::Scene s;
  s.width = 160;
  s.height = 120;
  s.camera.eye = {0.3, 1.6, 4};
  s.camera.target = {0, 0.4, 0};
  s.camera.far_plane = 30;
  scene::LightDesc sun;
  sun.direction = {0.3, 0.8, 1};
  s.lights.push_back(sun);
  s.shading = ShadeModel::kPhong;
  s.perspective_correct = true;
  scene::ObjectDesc floor;
  floor.mesh = scene::make_plane(2 * kFloorHalf, 2 * kFloorHalf, 1, 1);
  floor.material.ambient = {kFloorKa, kFloorKa, kFloorKa};
  floor.material.diffuse = {kFloorKd, kFloorKd, kFloorKd};
  floor.material.reflectivity = floor_reflectivity;
  s.objects.push_back(std::move(floor));
  scene::ObjectDesc cube;
  cube.mesh = scene::make_cube(1);
  cube.translation = {0, 1, 0};
  cube.material.ambient = kCubeKa;
  cube.material.diffuse = kCubeKd;
  s.objects.push_back(std::move(cube));
  return s;
}

double lit(double ka, double kd, double n_dot_l) {
  return std::min(1.0, ka + kd * std::max(0.0, n_dot_l)) * 255.0;
}

TEST(RaytraceSecondary, AMirrorFloorShowsTheCubeWeightedByItsReflectivity) {
  constexpr double kr = 0.4;
  const scene::Scene s = floor_and_cube(kr);
  const RaytraceFrame traced = raytrace_scene(s, 0);
  const V3 l = test::unit3(s.lights[0].direction);
  const V3 eye = s.camera.eye;
  constexpr double kMargin = 0.01;  // world units from any edge the exact answer changes at
  const V3 grow{kMargin, kMargin, kMargin};
  const V3 lo_out = test::sub3(kCubeLo, grow);
  const V3 hi_out{kCubeHi[0] + kMargin, kCubeHi[1] + kMargin, kCubeHi[2] + kMargin};
  const V3 lo_in{kCubeLo[0] + kMargin, kCubeLo[1] + kMargin, kCubeLo[2] + kMargin};
  const V3 hi_in = test::sub3(kCubeHi, grow);
  // Whether a ray clearly hits (1), clearly misses (0) or passes near an edge (-1).
  auto classify = [&](const V3& o, const V3& d) {
    const bool outer = test::hit_box(o, d, lo_out, hi_out).hit;
    const bool inner = test::hit_box(o, d, lo_in, hi_in).hit;
    return outer == inner ? (inner ? 1 : 0) : -1;
  };
  size_t cube_in_mirror = 0;
  size_t sky_in_mirror = 0;
  int worst = 0;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const V3 d = test::pixel_ray(s, x, y);
      if (d[1] >= 0 || classify(eye, d) != 0) {
        continue;  // not the floor, or the cube (or near its outline) in front of it
      }
      const double t = -eye[1] / d[1];
      const V3 p{eye[0] + t * d[0], 0, eye[2] + t * d[2]};
      if (std::abs(p[0]) > kFloorHalf - kMargin || std::abs(p[2]) > kFloorHalf - kMargin ||
          t > s.camera.far_plane * 0.99) {
        continue;
      }
      const int shadow = classify(p, l);
      const V3 r{d[0], -d[1], d[2]};  // mirrored by the floor's normal (0, 1, 0)
      const int mirrored = classify(p, r);
      if (shadow < 0 || mirrored < 0) {
        continue;
      }
      const double floor_direct = lit(kFloorKa, kFloorKd, shadow == 1 ? 0.0 : l[1]);
      double seen[3] = {0, 0, 0};  // the clear colour where the mirrored ray misses
      if (mirrored == 1) {
        const test::BoxHit h = test::hit_box(p, r, kCubeLo, kCubeHi);
        if (h.slack < kMargin) {
          continue;
        }
        // The cube's faces see the light unblocked (nothing is above or beside them).
        for (size_t c = 0; c < 3; ++c) {
          seen[c] = lit(kCubeKa[c], kCubeKd[c], test::dot3(h.normal, l));
        }
        ++cube_in_mirror;
      } else {
        ++sky_in_mirror;
      }
      const size_t at = static_cast<size_t>(y) * s.width + static_cast<size_t>(x);
      for (size_t c = 0; c < 3; ++c) {
        const double expected = (1 - kr) * floor_direct + kr * seen[c];
        const int got = traced.raster.image.rgb[3 * at + c];
        const int e = std::abs(got - static_cast<int>(std::floor(expected + 0.5)));
        worst = std::max(worst, e);
        ASSERT_LE(e, 1) << "pixel (" << x << ", " << y << ") channel " << c << ": got " << got
                        << ", expected " << expected << (mirrored == 1 ? " (cube" : " (sky")
                        << " in the mirror)";
      }
    }
  }
  std::cout << cube_in_mirror << " mirror pixels show the cube, " << sky_in_mirror
            << " the clear colour, worst error " << worst << " LSB; " << traced.reflection_rays
            << " reflection rays\n";
  EXPECT_GT(cube_in_mirror, 300u);
  EXPECT_GT(sky_in_mirror, 1000u);
  // One reflection ray per floor pixel, none from the cube (kr 0) and none past the first
  // bounce (a reflected ray that meets the cube stops there).
  EXPECT_EQ(traced.refraction_rays, 0u);
  EXPECT_GE(traced.reflection_rays, cube_in_mirror + sky_in_mirror);
}

TEST(RaytraceSecondary, DepthLimitZeroIsTheFrameWithoutSecondaryRays) {
  scene::Scene mirrored = floor_and_cube(0.6);
  mirrored.objects[1].material.transmissivity = 0.3;
  RaytraceOptions none;
  none.max_depth = 0;
  const RaytraceFrame limited = raytrace_scene(mirrored, 0, none);
  const RaytraceFrame plain = raytrace_scene(floor_and_cube(0), 0);
  EXPECT_EQ(limited.reflection_rays, 0u);
  EXPECT_EQ(limited.refraction_rays, 0u);
  EXPECT_EQ(limited.raster.image.rgb, plain.raster.image.rgb);
  EXPECT_EQ(limited.raster.depth, plain.raster.depth);
  EXPECT_EQ(limited.shadow_rays, plain.shadow_rays);
  // A contribution threshold above the mirror's weight stops its rays as well (glass would
  // still pass light to the shadow rays).
  RaytraceOptions faint;
  faint.min_contribution = 0.7;
  const RaytraceFrame stopped = raytrace_scene(floor_and_cube(0.6), 0, faint);
  EXPECT_EQ(stopped.reflection_rays, 0u);
  EXPECT_EQ(stopped.raster.image.rgb, plain.raster.image.rgb);
  // And with the rays the frame differs (the test above is not vacuous).
  const RaytraceFrame full = raytrace_scene(mirrored, 0);
  EXPECT_GT(full.reflection_rays, 1000u);
  EXPECT_GT(full.refraction_rays, 100u);
  EXPECT_NE(full.raster.image.rgb, plain.raster.image.rgb);
}

TEST(RaytraceSecondary, GlassOfIndexOneIsInvisible) {
  const scene::Scene without = floor_and_cube(0);
  scene::Scene with = without;
  scene::ObjectDesc slab;
  slab.mesh = scene::make_cube(0.8);
  slab.translation = {-0.3, 0.9, 1.6};  // between the camera and the cube's corner
  slab.material.transmissivity = 1;
  slab.material.ior = 1;
  with.objects.push_back(std::move(slab));
  const RaytraceFrame a = raytrace_scene(without, 0);
  const RaytraceFrame b = raytrace_scene(with, 0);
  size_t in_front = 0;  // pixels whose primary ray meets the slab first
  for (size_t at = 0; at < a.raster.depth.size(); ++at) {
    in_front += b.raster.depth[at] < a.raster.depth[at] ? 1u : 0u;
  }
  std::cout << "the slab is in front at " << in_front << " pixels; " << b.refraction_rays
            << " refraction rays\n";
  EXPECT_GT(in_front, 1000u) << "the slab is in view";
  // Into the slab and out again, but where a ray enters within the 1e-4 offset of an edge
  // and so starts past the face it would leave by (1 pixel here).
  EXPECT_GE(b.refraction_rays, 2 * in_front - in_front / 100) << "into the slab and out again";
  EXPECT_LE(b.refraction_rays, 2 * in_front);
  EXPECT_EQ(b.reflection_rays, 0u);
  size_t differ = 0;
  for (size_t i = 0; i < a.raster.image.rgb.size(); ++i) {
    differ += a.raster.image.rgb[i] != b.raster.image.rgb[i] ? 1u : 0u;
  }
  EXPECT_EQ(differ, 0u) << "channel values that differ";
}

TEST(RaytraceSecondary, TotalInternalReflectionOnlyInDenserGlass) {
  // Snell at the glass-to-air face (eta = 1.5): sin 30 deg * 1.5 = 0.75 passes, bent to
  // sin 48.59 deg; sin 45 deg * 1.5 = 1.06 > 1 is reflected whole.
  const double s30 = 0.5;
  optics::Vec3 t{};
  ASSERT_TRUE(optics::refract({s30, -std::sqrt(1 - s30 * s30), 0}, {0, 1, 0}, 1.5, &t));
  EXPECT_NEAR(t[0], 0.75, 1e-15);
  EXPECT_NEAR(t[1], -std::sqrt(1 - 0.75 * 0.75), 1e-15);
  EXPECT_EQ(t[2], 0);
  const double s45 = std::sqrt(0.5);
  EXPECT_FALSE(optics::refract({s45, -s45, 0}, {0, 1, 0}, 1.5, &t));
  EXPECT_TRUE(optics::refract({s45, -s45, 0}, {0, 1, 0}, 1 / 1.5, &t)) << "air into glass";
  const optics::Vec3 r = optics::reflect({s45, -s45, 0}, {0, 1, 0});
  EXPECT_EQ(r[0], s45);
  EXPECT_EQ(r[1], s45);

  // A glass cube turned 45 degrees about y, seen edge on: rays bent into a face meet the
  // next face beyond the critical angle (41.8 deg) and reflect. No material reflects (kr 0),
  // so every reflection ray is a total internal reflection.
  scene::Scene s = floor_and_cube(0);
  s.objects[1].material.transmissivity = 1;
  s.objects[1].material.ior = 1.5;
  s.objects[1].spin = scene::SpinDesc{'y', 45, 'x', 0};
  const RaytraceFrame glass = raytrace_scene(s, 1);
  s.objects[1].material.ior = 1;
  const RaytraceFrame clear = raytrace_scene(s, 1);
  std::cout << "ior 1.5: " << glass.reflection_rays << " total internal reflections, "
            << glass.refraction_rays << " refraction rays; ior 1: " << clear.reflection_rays
            << " and " << clear.refraction_rays << "\n";
  EXPECT_GT(glass.reflection_rays, 500u);
  EXPECT_EQ(clear.reflection_rays, 0u) << "index 1 never reflects internally";
  EXPECT_GT(clear.refraction_rays, 2000u);
}

TEST(RaytraceSecondary, TheMirrorAndGlassExampleReflectsAndRefracts) {
  scene::Scene s;
  std::string error;
  ASSERT_TRUE(scene::load_scene_file(
      std::string(FXR_SOURCE_DIR) + "/tools/scene/examples/mirror-and-glass.json", &s, &error))
      << error;
  s.width = 80;  // a quarter of each side: the same picture, 16 times fewer rays
  s.height = 60;
  const RaytraceFrame whitted = raytrace_scene(s, 0);
  RaytraceOptions none;
  none.max_depth = 0;
  const RaytraceFrame direct = raytrace_scene(s, 0, none);
  std::cout << "mirror-and-glass at 80x60: " << whitted.reflection_rays << " reflection, "
            << whitted.refraction_rays << " refraction, " << whitted.shadow_rays
            << " shadow rays\n";
  EXPECT_GT(whitted.reflection_rays, 500u) << "the mirror and the glass";
  EXPECT_GT(whitted.refraction_rays, 300u) << "the glass sphere, in and out";
  EXPECT_GT(whitted.shadow_rays, 16 * direct.primary_rays / 2) << "the area light's samples";
  EXPECT_NE(whitted.raster.image.rgb, direct.raster.image.rgb);
  EXPECT_EQ(whitted.raster.depth, direct.raster.depth) << "depth is the primary hit's";
}

}  // namespace
}  // namespace fxr::reference
