// Soft shadows of the ray tracer (fxr/reference/raytrace.hpp): a point light with a radius
// casts an umbra (ambient only), a penumbra (between) and leaves the rest lit; the frames are
// the same bytes on every run and with any thread count; radius 0 is the hard shadow.
#include <gtest/gtest.h>

#include <iostream>

#include "fxr/reference/raytrace.hpp"
#include "fxr/scene/scene.hpp"
#include "raytrace_test_support.hpp"

namespace fxr::reference {
namespace {

constexpr double kLightRadius = 0.5;

/// A floor (y = 0), a unit cube floating above the origin (y in [1.5, 2.5]) and a point light
/// 4 above the floor. Seen from the light's disc (radius 0.5, at y = 4) the cube hides all of
/// it from floor points near x = 0, about half at x = 4/3 (the hard shadow's edge: the ray
/// from the light's centre grazes the cube's top edge x = 0.5, y = 2.5) and none beyond
/// x = 2.2 (the disc's edge a = -0.5: x = 0.375 X + 0.625 a >= 0.5 at the top).
scene::Scene floating_cube(double radius) {
  scene::Scene s;
  s.width = 160;
  s.height = 120;
  s.camera.eye = {0, 3, 6};
  s.camera.target = {0.8, 0.3, 0};
  s.camera.far_plane = 30;
  s.shading = ShadeModel::kPhong;
  scene::LightDesc bulb;
  bulb.type = LightType::kPoint;
  bulb.position = {0, 4, 0};
  bulb.radius = radius;
  s.lights.push_back(bulb);
  scene::ObjectDesc floor;
  floor.mesh = scene::make_plane(12, 12, 4, 4);
  floor.material.ambient = {0.1, 0.1, 0.1};
  floor.material.diffuse = {0.8, 0.8, 0.8};
  s.objects.push_back(std::move(floor));
  scene::ObjectDesc cube;
  cube.mesh = scene::make_cube(1);
  cube.translation = {0, 2, 0};
  s.objects.push_back(std::move(cube));
  return s;
}

size_t pixel_at(const scene::Scene& s, double floor_x) {
  const std::array<int, 2> p = test::project_to_pixel(s, {floor_x, 0, 0});
  EXPECT_TRUE(p[0] >= 0 && p[0] < s.width && p[1] >= 0 && p[1] < s.height)
      << "floor x " << floor_x << " at pixel (" << p[0] << ", " << p[1] << ")";
  return static_cast<size_t>(p[1]) * static_cast<size_t>(s.width) + static_cast<size_t>(p[0]);
}

TEST(RaytraceSoftShadow, UmbraPenumbraAndLight) {
  const scene::Scene s = floating_cube(kLightRadius);
  const RaytraceFrame soft = raytrace_scene(s, 0);
  const RaytraceFrame hard = raytrace_scene(floating_cube(0), 0);
  RaytraceOptions unshadowed;
  unshadowed.shadows = false;
  const RaytraceFrame open = raytrace_scene(s, 0, unshadowed);
  const uint8_t ambient = 26;  // 255 k_a I_a = 25.5, rounded half up
  auto green = [](const RaytraceFrame& f, size_t at) {
    return int{f.raster.image.rgb[3 * at + 1]};
  };
  const size_t umbra = pixel_at(s, 0.0);
  const size_t penumbra = pixel_at(s, 1.2);
  const size_t outside = pixel_at(s, 3.0);
  std::cout << "umbra " << green(soft, umbra) << ", penumbra " << green(soft, penumbra) << " (hard "
            << green(hard, penumbra) << ", unshadowed " << green(open, penumbra) << "), outside "
            << green(soft, outside) << "; " << soft.shadow_rays << " shadow rays, " << soft.shadowed
            << " blocked (hard: " << hard.shadow_rays << ")\n";
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(soft.raster.image.rgb[3 * umbra + c], ambient) << "channel " << c;
    EXPECT_EQ(soft.raster.image.rgb[3 * outside + c], open.raster.image.rgb[3 * outside + c]);
  }
  EXPECT_GT(green(open, outside), ambient + 100);
  // x = 1.2 lies just inside the hard shadow; the disc's far side still lights it.
  EXPECT_EQ(green(hard, penumbra), ambient);
  EXPECT_GT(green(soft, penumbra), ambient + 10);
  EXPECT_LT(green(soft, penumbra), green(open, penumbra) - 10);
  // 16 shadow rays per lit floor point where the hard shadow has one.
  EXPECT_GT(soft.shadow_rays, 10 * hard.shadow_rays);
}

TEST(RaytraceSoftShadow, TheSameBytesOnEveryRunAndThreadCount) {
  const scene::Scene s = floating_cube(kLightRadius);
  RaytraceOptions one;
  one.threads = 1;
  RaytraceOptions two;
  two.threads = 2;
  const RaytraceFrame a = raytrace_scene(s, 0, one);
  const RaytraceFrame b = raytrace_scene(s, 0, two);
  const RaytraceFrame c = raytrace_scene(s, 0, two);
  EXPECT_EQ(b.threads, 2);
  EXPECT_EQ(a.raster.image.rgb, b.raster.image.rgb);
  EXPECT_EQ(b.raster.image.rgb, c.raster.image.rgb);
  EXPECT_EQ(a.shadow_rays, b.shadow_rays);
  EXPECT_EQ(a.shadowed, b.shadowed);
  // The samples matter: another count gives another (but as deterministic) penumbra.
  RaytraceOptions more;
  more.shadow_samples = 64;
  EXPECT_NE(raytrace_scene(s, 0, more).raster.image.rgb, a.raster.image.rgb);
}

TEST(RaytraceSoftShadow, RadiusZeroIsTheHardShadow) {
  const scene::Scene s = floating_cube(0);
  RaytraceOptions one_sample;
  one_sample.shadow_samples = 1;
  const RaytraceFrame a = raytrace_scene(s, 0);
  const RaytraceFrame b = raytrace_scene(s, 0, one_sample);
  EXPECT_EQ(a.raster.image.rgb, b.raster.image.rgb) << "samples apply to area lights only";
  EXPECT_EQ(a.shadow_rays, b.shadow_rays);
  // One light, hard shadows: every blocked shadow ray leaves exactly the ambient term.
  RaytraceOptions unshadowed;
  unshadowed.shadows = false;
  const RaytraceFrame open = raytrace_scene(s, 0, unshadowed);
  size_t darker = 0;
  for (size_t at = 0; at < a.raster.covered.size(); ++at) {
    if (a.raster.image.rgb[3 * at + 1] != open.raster.image.rgb[3 * at + 1]) {
      ++darker;
      ASSERT_EQ(a.raster.image.rgb[3 * at + 1], 26) << "pixel " << at;
    }
  }
  EXPECT_EQ(darker, a.shadowed);
  EXPECT_GT(darker, 300u);
}

}  // namespace
}  // namespace fxr::reference
