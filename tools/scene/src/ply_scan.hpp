// A PLY file checked against its own header before assimp reads it (internal to fxr_scene).
//
// assimp's PLY reader trusts the header: it reserves what the element counts claim (a 198-byte
// file claiming 999,999,999 vertices grows to gigabytes), repeats the last face when the body
// ends early, and keeps one triangle of a `tristrips` element. scan_ply() reads the file once,
// streaming, in constant memory: the header strictly, then every element the header declares,
// value by value (ASCII: one token each, binary: the type's size; a list's count first), so a
// count that the bytes cannot hold, a list that runs past the end, or bytes left over after the
// last element are refused before anything is allocated for them. It counts the triangles the
// faces make (so the triangle budget is checked before assimp), and turns triangle strips into
// faces (the only case where it keeps data: the vertices' x y z and the strips' triangles).
#ifndef FXR_SCENE_PLY_SCAN_HPP
#define FXR_SCENE_PLY_SCAN_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace fxr::scene::detail {

/// The longest ASCII token (a number) the scan accepts.
constexpr size_t kMaxPlyTokenBytes = 64;
/// The largest header.
constexpr size_t kMaxPlyHeaderBytes = 1u << 16;

struct PlyScan {
  uint64_t vertices = 0;        ///< the "vertex" element's count
  uint64_t faces = 0;           ///< the "face" element's count
  uint64_t face_triangles = 0;  ///< the triangles those faces make (n - 2 per n-gon)
  bool has_strips = false;      ///< a "tristrips" element: the file must be rewritten
  /// With has_strips only: the vertices' positions and the strips' triangles.
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<uint32_t, 3>> strip_triangles;
};

/// Scan a whole PLY file from `stream` (positioned at its first byte). `max_triangles` bounds the
/// triangles of faces and strips (the scan stops as soon as they exceed it). Returns an empty
/// string when the file matches its header, else what is wrong (one line).
std::string scan_ply(std::istream& stream, uint64_t max_triangles, PlyScan* scan);

/// An ASCII PLY of the scan's positions and strip triangles as faces, for assimp.
std::string ply_from_strips(const PlyScan& scan);

/// Scan a whole Wavefront OBJ from `stream`, line by line in constant memory: every statement
/// must be one fxr reads (v vt vn vp f l p o g s, materials and render attributes, which are
/// ignored); free-form geometry (curv, surf, ...) and unknown statements are refused, since
/// assimp drops them without a word. *triangles = the triangles the faces make (n - 2 per
/// n-gon). Returns an empty string or what is wrong ("line N: ...").
std::string scan_obj(std::istream& stream, uint64_t* triangles);

/// Scan an STL from `stream` for its triangle count: a binary file's count when the size is the
/// count's (84 + 50 per triangle), else an ASCII file's facets. Returns false when neither
/// (assimp gives the reason).
bool count_stl_triangles(std::istream& stream, uint64_t* triangles);

}  // namespace fxr::scene::detail

#endif  // FXR_SCENE_PLY_SCAN_HPP
