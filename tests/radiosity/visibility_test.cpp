// The visibility query the form factors cast (reference::ray::any_hit) against the closest-
// hit query it shortcuts, on the Cornell box's patches.
#include <gtest/gtest.h>

#include "fxr/radiosity/form_factors.hpp"
#include "fxr/radiosity/sample_pattern.hpp"
#include "fxr/scene/scene_file.hpp"

namespace fxr::radiosity {
namespace {

TEST(Visibility, AnyHitAgreesWithClosestHitOnSegments) {
  scene::Scene s;
  std::string error;
  ASSERT_TRUE(
      scene::load_scene_file(std::string(FXR_SCENE_EXAMPLES_DIR) + "/cornell-box.json", &s, &error))
      << error;
  PatchMesh mesh;
  ASSERT_TRUE(build_patches(s, PatchOptions{}, &mesh, &error)) << error;
  const FormFactorCaster caster(mesh, FormFactorOptions{});
  SplitMix64 rng(42);
  auto coordinate = [&]() { return -1.2 + 2.4 * rng.uniform(); };
  int blocked = 0;
  constexpr int kRays = 20000;
  for (int k = 0; k < kRays; ++k) {
    reference::ray::Ray ray;
    ray.origin = {coordinate(), coordinate(), coordinate()};
    // Every fourth ray runs along an axis (the exact containment case of the box test).
    if (k % 4 == 0) {
      ray.direction = {0, 0, 0};
      ray.direction[static_cast<size_t>(k / 4 % 3)] = coordinate();
    } else {
      ray.direction = {coordinate(), coordinate(), coordinate()};
    }
    ray.t_min = 0;
    ray.t_max = 1;
    const bool closest =
        reference::ray::closest_hit(caster.bvh(), ray).triangle != reference::ray::kNoHit;
    ASSERT_EQ(reference::ray::any_hit(caster.bvh(), ray), closest)
        << "ray " << k << " from (" << ray.origin[0] << ", " << ray.origin[1] << ", "
        << ray.origin[2] << ")";
    blocked += closest ? 1 : 0;
  }
  // Both outcomes are well represented (not a test of nothing).
  EXPECT_GT(blocked, kRays / 10);
  EXPECT_LT(blocked, kRays * 9 / 10);
}

}  // namespace
}  // namespace fxr::radiosity
