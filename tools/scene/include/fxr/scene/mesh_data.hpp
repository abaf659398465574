// Host-side meshes in double precision: what importers and the procedural generators
// produce, shared by the fixed-point renderer (after quantization) and the reference.
#ifndef FXR_SCENE_MESH_DATA_HPP
#define FXR_SCENE_MESH_DATA_HPP

#include <array>
#include <cstdint>
#include <vector>

namespace fxr::scene {

using Vec3d = std::array<double, 3>;

/// An 8-bit RGB vertex colour (a baked radiosity, or a mesh file's colours).
using Rgb8Colour = std::array<uint8_t, 3>;

/// An indexed triangle mesh with one unit normal per vertex; counter-clockwise front faces.
struct MeshData {
  std::vector<Vec3d> positions;
  std::vector<Vec3d> normals;
  std::vector<uint32_t> indices;  ///< 3 per triangle
  /// Empty, or one colour per vertex: the surface colour of an unlit (vertex-coloured) object.
  std::vector<Rgb8Colour> colours;
  uint32_t triangle_count() const { return static_cast<uint32_t>(indices.size() / 3); }
};

/// Axis-aligned cube of edge `size` centred at the origin, one normal per face (24 vertices).
MeshData make_cube(double size);

/// Plane in the x-z plane (normal +y), `width` x `depth`, split into nx x nz quads.
MeshData make_plane(double width, double depth, int nx, int nz);

/// UV sphere: `slices` around the y axis, `stacks` from pole to pole.
MeshData make_uv_sphere(double radius, int slices, int stacks);

/// Icosphere: an icosahedron subdivided `subdivisions` times, vertices pushed to the sphere.
MeshData make_icosphere(double radius, int subdivisions);

/// Torus around the z axis: ring radius `major`, tube radius `minor`, `major_segments`
/// around the ring, `minor_segments` around the tube; analytic normals. Vertex (i, j) is at
/// index i * minor_segments + j.
MeshData make_torus(double major, double minor, int major_segments, int minor_segments);

}  // namespace fxr::scene

#endif  // FXR_SCENE_MESH_DATA_HPP
