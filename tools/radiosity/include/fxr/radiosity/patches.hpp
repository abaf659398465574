// Patches: the scene's surfaces cut into small triangles, each with one radiosity (per
// channel). Every mesh triangle of an object is split into n x n congruent triangles, n the
// smallest count that brings its longest edge to at most the target length; vertices on an
// edge two mesh triangles share are one vertex when both triangles use the same n (a
// neighbour with another n leaves a T-junction). Mesh vertices that are split in the mesh
// (creases, a cube's 24 corners) stay split, so averaging never crosses a crease.
//
// Positions are in world space at frame 0 (translation + scale * mesh position; the spin is
// the identity there). The patch normal is the geometric one of its triangle (counter-
// clockwise front), reflectance the material's diffuse coefficient, emission its emission.
#ifndef FXR_RADIOSITY_PATCHES_HPP
#define FXR_RADIOSITY_PATCHES_HPP

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/scene/scene.hpp"

namespace fxr::radiosity {

using Vec3d = scene::Vec3d;
using Rgbd = scene::Rgbd;

struct Patch {
  std::array<uint32_t, 3> vertices{};  ///< into PatchMesh::positions, counter-clockwise
  double area = 0;
  Vec3d centre{0, 0, 0};  ///< the centroid
  Vec3d normal{0, 0, 1};  ///< unit, geometric
  Rgbd reflectance{0, 0, 0};
  Rgbd emission{0, 0, 0};  ///< radiant exitance per unit area
  uint32_t object = 0;     ///< index into Scene::objects
};

struct PatchMesh {
  std::vector<Vec3d> positions;
  std::vector<Patch> patches;
};

struct PatchOptions {
  double max_edge = 0.25;        ///< target edge length, scene units, > 0
  uint32_t max_patches = 20000;  ///< refuse finer subdivisions (the solver is O(patches^2))
};

/// Triangles whose area is below this fraction of their longest edge squared are dropped
/// (the degenerate pole triangles of a UV sphere): they carry no power and no normal.
constexpr double kDegenerateAreaRatio = 1e-12;

/// Every object's mesh cut into patches. False (and one line in `error`) when the options are
/// out of range or the patches would be more than options.max_patches (counted before any is
/// made).
bool build_patches(const scene::Scene& scene, const PatchOptions& options, PatchMesh* mesh,
                   std::string* error);

}  // namespace fxr::radiosity

#endif  // FXR_RADIOSITY_PATCHES_HPP
