// A mesh as a C++17 header for firmware: constexpr arrays in the core's formats, so a board
// keeps the mesh in flash and draws it with fxr::MeshView, no import at run time.
//
// For a mesh called `torus` the header defines (in `options.name_space` if one is given):
//   inline constexpr uint32_t   torus_vertex_count, torus_triangle_count;
//   inline constexpr fxr::Vec3  torus_positions[torus_vertex_count];     // Q16.16
//   inline constexpr fxr::Unit3 torus_normals[torus_vertex_count];       // unit, Q1.30
//   inline constexpr uint16_t   torus_indices[3 * torus_triangle_count]; // CCW front faces
//   constexpr fxr::MeshView     torus_view();
//   inline constexpr int        torus_subpixel_bits;   // with options.subpixel_bits only
// The numbers are exactly those FixedScene loads for the same mesh (same rounding), so the
// firmware and the host renderer draw the same frame. The text is deterministic: the same
// mesh and options give the same bytes. The header includes only "fxr/mesh_pipeline.hpp" and
// <stdint.h> and compiles freestanding.
#ifndef FXR_SCENE_MESH_HEADER_HPP
#define FXR_SCENE_MESH_HEADER_HPP

#include <ostream>
#include <string>

#include "fxr/scene/mesh_data.hpp"

namespace fxr::scene {

struct MeshHeaderOptions {
  std::string name_space;   ///< e.g. "app::meshes"; empty: the global namespace
  std::string description;  ///< one line for the header's comment, e.g. the source file
  /// The numeric profile the firmware draws the mesh in, as its subpixel bits (8: the 64-bit
  /// profile, 4: the 32-bit one), written as <name>_subpixel_bits; 0: not written.
  int subpixel_bits = 0;
};

/// True when `name` can prefix the header's identifiers: [A-Za-z_][A-Za-z0-9_]*, not
/// reserved (no "__", no leading "_" + capital) and not a C++ keyword.
bool is_valid_mesh_name(const std::string& name);

/// True when `ns` is a C++ namespace name: valid names joined by "::".
bool is_valid_namespace(const std::string& ns);

/// The include guard of a generated header: FXR_<KIND>_<NAMESPACE>_<NAME>_HPP in capitals,
/// "::" as "__" (kind "MESH" or "TEXTURE").
std::string header_guard(const std::string& kind, const std::string& name_space,
                         const std::string& name);

/// A valid mesh name made from a file name's stem: "stanford-bunny.obj" -> "stanford_bunny".
/// Every character but [A-Za-z0-9_] becomes '_', runs of '_' become one, leading and trailing
/// '_' go; a name that starts with a digit gets "mesh_" before it, a keyword "_mesh" after it,
/// and a stem with nothing left is "mesh".
std::string mesh_name_from_path(const std::string& path);

/// Write the header for `mesh` to `out`. Fails (false, `error` set, nothing written) when the
/// name is not valid, the mesh has no triangles, more than 65535 vertices, not one normal
/// per vertex, an index out of range, or a coordinate that is not finite or beyond +-16384.
bool write_mesh_header(const MeshData& mesh, const std::string& name, std::ostream& out,
                       std::string* error, const MeshHeaderOptions& options = {});

}  // namespace fxr::scene

#endif  // FXR_SCENE_MESH_HEADER_HPP
