// Vertex normals from face normals with a crease angle, keeping "feature lines" sharp
// (contract rule 11).
//
// A vertex normal is the normalized, weighted sum of the unit face normals of the faces
// around the vertex. Faces are weighted by their corner angle at the vertex (Thuermer and
// Wuethrich, "Computing vertex normals from polygonal facets", 1998) by default, so the
// result does not depend on how a flat region happens to be triangulated; area weighting
// (the length of the unnormalized cross product) is available too.
//
// Feature lines stay sharp: around each vertex, two faces that share an edge through it
// belong to the same smooth group when the angle between their face normals is below the
// crease angle; the groups are the connected components of that relation. A vertex gets one
// normal per adjacent smooth group, i.e. it is split into as many output vertices.
//   crease 0    flat: every face is its own group, one normal per face corner
//   crease 60   the default: a cube keeps its 90-degree edges, a sphere is smooth
//   crease 180  fully smooth: one normal per position
// Adjacency is by position: input vertices with identical coordinates are one vertex, so a
// mesh that arrives already split (a cube with 24 vertices) is smoothed across the split when
// the crease angle allows it. Zero-area triangles carry no normal; their corners take the
// normal of a neighbouring group at the same position, or (0, 0, 1) when there is none.
#ifndef FXR_SCENE_VERTEX_NORMALS_HPP
#define FXR_SCENE_VERTEX_NORMALS_HPP

#include <cstdint>

#include "fxr/scene/mesh_data.hpp"

namespace fxr::scene {

constexpr double kDefaultCreaseAngleDegrees = 60;

enum class NormalWeighting : uint8_t {
  kAngle,  ///< by the face's corner angle at the vertex (default)
  kArea,   ///< by the face's area
};

/// Face normal of triangle (a, b, c), counter-clockwise front: (b - a) x (c - a), not
/// normalized (its length is twice the area).
Vec3d face_normal_raw(const Vec3d& a, const Vec3d& b, const Vec3d& c);

/// The mesh with positions and triangles of `mesh` (its normals are ignored) and new vertex
/// normals as described above. Vertices are welded by exact position and split per smooth
/// group; the output numbers them in order of first use by the triangles, and triangle t of
/// the output is triangle t of the input. Positions used by no triangle are dropped.
/// `crease_angle_degrees` is clamped to [0, 180] (NaN counts as 0). A mesh with an index out
/// of range gives an empty mesh (the importers check indices first, with a message); a
/// trailing partial triangle is ignored. Cost: O(corners * log(corners)).
MeshData compute_vertex_normals(const MeshData& mesh,
                                double crease_angle_degrees = kDefaultCreaseAngleDegrees,
                                NormalWeighting weighting = NormalWeighting::kAngle);

}  // namespace fxr::scene

#endif  // FXR_SCENE_VERTEX_NORMALS_HPP
