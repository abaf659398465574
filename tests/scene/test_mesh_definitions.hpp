// The meshes the header compile test generates at build time and compares against.
#ifndef FXR_TESTS_SCENE_TEST_MESH_DEFINITIONS_HPP
#define FXR_TESTS_SCENE_TEST_MESH_DEFINITIONS_HPP

#include "fxr/scene/mesh_data.hpp"
#include "fxr/scene/vertex_normals.hpp"

namespace fxr::scene::test {

inline MeshData torus_2304_mesh() { return make_torus(1, 0.4, 48, 24); }
inline MeshData ico_flat_mesh() { return compute_vertex_normals(make_icosphere(1, 1), 0); }

}  // namespace fxr::scene::test

#endif  // FXR_TESTS_SCENE_TEST_MESH_DEFINITIONS_HPP
