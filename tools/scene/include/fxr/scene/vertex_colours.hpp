// Vertex colours carried through compute_vertex_normals(), which welds vertices by position
// alone: a position where two colours meet (the corner of a red and a white wall in a baked
// radiosity) must stay two vertices, or one colour would bleed into the other face.
#ifndef FXR_SCENE_VERTEX_COLOURS_HPP
#define FXR_SCENE_VERTEX_COLOURS_HPP

#include <cstdint>
#include <vector>

#include "fxr/scene/mesh_data.hpp"

namespace fxr::scene {

/// `mesh` is compute_vertex_normals() of a mesh with `input_indices` (its triangle t is input
/// triangle t) whose vertex v had colour input_colours[v]. Gives `mesh` one colour per vertex:
/// each output vertex is split into one vertex per colour its corners had, numbered in order
/// of first use by the triangles (positions and normals copied). Returns false (mesh
/// untouched) when the index counts differ or an input index has no colour.
bool attach_vertex_colours(const std::vector<Rgb8Colour>& input_colours,
                           const std::vector<uint32_t>& input_indices, MeshData* mesh);

}  // namespace fxr::scene

#endif  // FXR_SCENE_VERTEX_COLOURS_HPP
