// Helpers shared by the scene tests: a scratch folder per test, file writers, and mesh
// checks (signed volume, edges by position, face normals).
#ifndef FXR_TESTS_SCENE_TEST_SUPPORT_HPP
#define FXR_TESTS_SCENE_TEST_SUPPORT_HPP

#include <filesystem>
#include <string>
#include <vector>

#include "fxr/scene/mesh_data.hpp"

namespace fxr::scene::test {

/// A fresh, empty folder for the running test (removed when the object goes away).
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  /// Write `bytes` to `name` inside the folder; returns the file's path.
  std::string write(const std::string& name, const std::string& bytes) const;

 private:
  std::filesystem::path path_;
};

/// Sum over triangles of a . (b x c) / 6: the enclosed volume, positive when the faces turn
/// counter-clockwise seen from outside.
double signed_volume(const MeshData& mesh);

/// Position ids: vertices with equal coordinates share an id.
std::vector<uint32_t> position_ids(const MeshData& mesh);

/// Edge census by position: `closed` when every directed edge appears exactly once and its
/// reverse exactly once (each edge shared by two triangles with opposite directions).
struct EdgeCensus {
  size_t directed_edges = 0;
  size_t unmatched = 0;   ///< directed edges whose reverse is missing (the boundary)
  size_t repeated = 0;    ///< directed edges used more than once (winding or non-manifold)
  size_t degenerate = 0;  ///< triangles with two corners at one position
  bool closed() const { return unmatched == 0 && repeated == 0 && degenerate == 0; }
};
EdgeCensus edge_census(const MeshData& mesh);

/// Unit face normal of triangle t (zero when degenerate).
Vec3d unit_face_normal(const MeshData& mesh, size_t t);

double dot3(const Vec3d& a, const Vec3d& b);
double length3(const Vec3d& a);

/// A little-endian binary STL of the given triangles (facet normals left zero).
std::string binary_stl(const std::vector<std::array<Vec3d, 3>>& triangles);

}  // namespace fxr::scene::test

#endif  // FXR_TESTS_SCENE_TEST_SUPPORT_HPP
