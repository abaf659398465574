#include "fxr/scene/mesh_import.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "fxr/scene/vertex_colours.hpp"
#include "gltf_scan.hpp"
#include "ply_scan.hpp"

// Debian's libassimp is built with its internal assertions on (ASSIMP_BUILD_DEBUG), whose
// handler calls abort(): a malformed file (e.g. a PLY face list that TriangulateProcess
// miscounts) would kill the whole fxr process. libassimp calls this function through its
// PLT, so this definition takes its place and turns the assertion into an exception;
// import_mesh() catches it and refuses the file with the message.
namespace Assimp {
void aiAssertViolation(const char* expression, const char* file, int line);
void aiAssertViolation(const char* expression, const char* file, int line) {
  throw std::runtime_error(std::string("assimp internal check failed: ") + expression + " (" +
                           file + ":" + std::to_string(line) + ")");
}
}  // namespace Assimp

namespace fxr::scene {
namespace {

using Mat4d = std::array<std::array<double, 4>, 4>;

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

Mat4d to_mat4d(const aiMatrix4x4& m) {
  return Mat4d{{{m.a1, m.a2, m.a3, m.a4},
                {m.b1, m.b2, m.b3, m.b4},
                {m.c1, m.c2, m.c3, m.c4},
                {m.d1, m.d2, m.d3, m.d4}}};
}

Mat4d mul(const Mat4d& a, const Mat4d& b) {
  Mat4d r{};
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = 0; j < 4; ++j) {
      for (size_t k = 0; k < 4; ++k) {
        r[i][j] += a[i][k] * b[k][j];
      }
    }
  }
  return r;
}

bool is_identity(const Mat4d& m) {
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = 0; j < 4; ++j) {
      if (m[i][j] != (i == j ? 1.0 : 0.0)) {
        return false;
      }
    }
  }
  return true;
}

/// Point transform with the perspective divide (a node transform is affine in practice).
Vec3d transform_point(const Mat4d& m, const Vec3d& p) {
  Vec3d r{};
  for (size_t i = 0; i < 3; ++i) {
    r[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
  }
  const double w = m[3][0] * p[0] + m[3][1] * p[1] + m[3][2] * p[2] + m[3][3];
  if (w != 1.0) {
    for (double& c : r) {
      c /= w;
    }
  }
  return r;
}

std::string format_point(const Vec3d& p) {
  std::ostringstream s;
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}

struct MeshUse {
  unsigned mesh;
  Mat4d transform;
};

void collect_mesh_uses(const aiNode* node, const Mat4d& parent, std::vector<MeshUse>* uses,
                       int depth) {
  if (node == nullptr || depth > 256) {
    return;  // assimp validates the graph; the depth bound only guards the recursion
  }
  const Mat4d transform = mul(parent, to_mat4d(node->mTransformation));
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    uses->push_back(MeshUse{node->mMeshes[i], transform});
  }
  for (unsigned i = 0; i < node->mNumChildren; ++i) {
    collect_mesh_uses(node->mChildren[i], transform, uses, depth + 1);
  }
}

/// A std::streambuf over bytes in memory (no copy), for scanning them as a stream.
class MemoryBuffer : public std::streambuf {
 public:
  MemoryBuffer(const void* data, size_t size) {
    // std::streambuf takes char*; the bytes are only ever read through it.
    char* begin = const_cast<char*>(static_cast<const char*>(data));  // NOLINT

    setg(begin, begin, begin + size);
  }
};

/// What the file's own header says assimp must read (PLY only): checked on assimp's scene
/// before post-processing, so a reader that repeats or drops elements is caught.
struct ExpectedCounts {
  bool known = false;
  uint64_t vertices = 0;
  uint64_t faces = 0;
};

/// The checks before assimp reads a file (ply_scan.hpp), streaming in constant memory: the
/// statements or elements must be ones fxr reads, a PLY body must match its header, and the
/// triangles the faces make must fit the budget. Returns an empty string, or the problem; for
/// a PLY with triangle strips *rewritten holds the same mesh as faces, for assimp to read.
std::string check_before_reading(std::istream& in, const std::string& format,
                                 const ImportOptions& options, ExpectedCounts* expected,
                                 std::string* rewritten) {
  uint64_t triangles = 0;
  if (format == "ply") {
    detail::PlyScan scan;
    std::string problem = detail::scan_ply(in, options.max_triangles, &scan);
    if (!problem.empty()) {
      return problem;
    }
    expected->known = true;
    if (scan.has_strips && options.vertex_colours) {
      return "vertex colours are not read with triangle strips (write the triangles as faces)";
    }
    if (scan.has_strips) {
      *rewritten = detail::ply_from_strips(scan);
      expected->vertices = scan.positions.size();
      expected->faces = scan.strip_triangles.size();
    } else {
      expected->vertices = scan.vertices;
      expected->faces = scan.faces;
    }
    return "";
  }
  if (format == "gltf" || format == "glb") {
    return detail::scan_gltf(in, format == "glb", options.max_triangles);
  }
  if (format == "obj") {
    std::string problem = detail::scan_obj(in, &triangles);
    if (!problem.empty()) {
      return problem;
    }
  } else if (!detail::count_stl_triangles(in, &triangles)) {
    return "";  // not a well-formed STL: assimp says why
  }
  if (triangles > options.max_triangles) {
    return std::to_string(triangles) + " triangles exceed the triangle budget of " +
           std::to_string(options.max_triangles);
  }
  return "";
}

std::string count_problem(const aiScene* scene, const ExpectedCounts& expected) {
  if (scene == nullptr || !expected.known) {
    return "";
  }
  uint64_t vertices = 0;
  uint64_t faces = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    vertices += scene->mMeshes[i] != nullptr ? scene->mMeshes[i]->mNumVertices : 0;
    faces += scene->mMeshes[i] != nullptr ? scene->mMeshes[i]->mNumFaces : 0;
  }
  if (vertices != expected.vertices || faces != expected.faces) {
    return "read as " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
           " faces, but the header declares " + std::to_string(expected.vertices) + " and " +
           std::to_string(expected.faces);
  }
  return "";
}

// Joining identical vertices is not among the read flags: assimp's join compares positions,
// and a NaN compares equal to anything there, so a NaN vertex would be merged away before the
// finite check. join_vertices() runs it after that check.
constexpr unsigned kImportFlags =
    aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_ValidateDataStructure;

/// Keep positions only, so JoinIdenticalVertices joins by position; and the colours when asked
/// (such meshes are not joined by assimp: join_vertices).
void configure_importer(Assimp::Importer* importer, const ImportOptions& options) {
  unsigned removed = aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                     aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                     aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS;
  if (!options.vertex_colours) {
    removed |= aiComponent_COLORS;
  }
  importer->SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, static_cast<int>(removed));  // < 2^12
}

/// An assimp colour channel in [0, 1] as 8 bits, nearest (a PLY's uchar c was read as c / 255).
uint8_t to_byte(float channel) {
  const double scaled = std::floor(static_cast<double>(channel) * 255.0 + 0.5);
  return static_cast<uint8_t>(scaled < 0 ? 0 : scaled > 255 ? 255 : scaled);
}

/// Refuses NaN and infinite positions, then joins identical vertices (see kImportFlags).
/// Returns the joined scene, or nullptr with *problem set (or with assimp's error string).
/// With vertex colours nothing is joined here: assimp 5.2's join merges vertices of one
/// position whatever their colours; compute_vertex_normals and attach_vertex_colours then
/// join by position and colour.
const aiScene* join_vertices(Assimp::Importer* importer, const aiScene* scene, bool keep_colours,
                             std::string* problem) {
  if (scene == nullptr) {
    return nullptr;
  }
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    for (unsigned v = 0; m != nullptr && v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        *problem =
            "vertex " + format_point(Vec3d{p.x, p.y, p.z}) + " has a NaN or infinite coordinate";
        return nullptr;
      }
    }
  }
  if (keep_colours) {
    return scene;
  }
  try {
    return importer->ApplyPostProcessing(aiProcess_JoinIdenticalVertices);
  } catch (const std::exception& e) {  // assimp's assertions throw (see aiAssertViolation)
    *problem = std::string("cannot be read as a mesh: ") + e.what();
    return nullptr;
  }
}

/// The checks and the conversion after assimp has read a file (or memory).
template <class Fail>
bool convert_scene(Assimp::Importer* importer, const aiScene* read, const ImportOptions& options,
                   MeshData* mesh, const Fail& fail) {
  std::string problem;
  const aiScene* scene = join_vertices(importer, read, options.vertex_colours, &problem);
  if (!problem.empty()) {
    return fail(problem);
  }
  if (scene == nullptr) {
    std::string why = importer->GetErrorString();
    std::replace(why.begin(), why.end(), '\n', ' ');  // one line
    while (!why.empty() && std::isspace(static_cast<unsigned char>(why.back())) != 0) {
      why.pop_back();
    }
    if (why.find("contains no faces") != std::string::npos) {
      return fail("no triangles");  // assimp's validation of a file with only points
    }
    return fail(why.empty() ? "cannot be read as a mesh" : why);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    return fail("incomplete scene (no complete mesh in the file)");
  }

  std::vector<MeshUse> uses;
  collect_mesh_uses(scene->mRootNode, to_mat4d(aiMatrix4x4()), &uses, 0);
  uint64_t triangle_count = 0;
  for (const MeshUse& use : uses) {
    if (use.mesh >= scene->mNumMeshes || scene->mMeshes[use.mesh] == nullptr) {
      return fail("a node refers to a missing mesh");
    }
    const aiMesh* m = scene->mMeshes[use.mesh];
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      triangle_count += m->mFaces[f].mNumIndices == 3 ? 1 : 0;
    }
  }
  if (triangle_count == 0) {
    return fail("no triangles");
  }
  if (triangle_count > options.max_triangles) {
    return fail(std::to_string(triangle_count) + " triangles exceed the triangle budget of " +
                std::to_string(options.max_triangles));
  }

  MeshData raw;
  raw.indices.reserve(3 * triangle_count);
  for (const MeshUse& use : uses) {
    const aiMesh* m = scene->mMeshes[use.mesh];
    const auto base = static_cast<uint64_t>(raw.positions.size());
    const bool identity = is_identity(use.transform);
    if (options.vertex_colours && !m->HasVertexColors(0)) {
      return fail("no vertex colours (a vertex-coloured object needs a colour per vertex)");
    }
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      if (options.vertex_colours) {
        const aiColor4D& c = m->mColors[0][v];
        raw.colours.push_back(Rgb8Colour{to_byte(c.r), to_byte(c.g), to_byte(c.b)});
      }
      const aiVector3D& p = m->mVertices[v];
      const Vec3d file_point{p.x, p.y, p.z};
      const Vec3d point = identity ? file_point : transform_point(use.transform, file_point);
      if (!std::isfinite(point[0]) || !std::isfinite(point[1]) || !std::isfinite(point[2])) {
        return fail("vertex " + format_point(file_point) + " has a NaN or infinite coordinate");
      }
      raw.positions.push_back(point);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) {
        continue;  // points and lines
      }
      for (unsigned k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= m->mNumVertices) {
          return fail("vertex index " + std::to_string(face.mIndices[k]) +
                      " is out of range (the mesh has " + std::to_string(m->mNumVertices) +
                      " vertices)");
        }
        raw.indices.push_back(static_cast<uint32_t>(base + face.mIndices[k]));
      }
    }
    if (raw.positions.size() > UINT32_MAX) {
      return fail("more than 2^32 vertices");
    }
  }

  MeshData result = compute_vertex_normals(raw, options.crease_angle_degrees, options.weighting);
  if (options.vertex_colours && !attach_vertex_colours(raw.colours, raw.indices, &result)) {
    return fail("the vertex colours do not match the vertices");
  }
  if (result.positions.size() > options.max_vertices) {
    std::ostringstream s;
    s << result.positions.size() << " vertices (after splitting at creases of "
      << options.crease_angle_degrees << " degrees) exceed the vertex budget of "
      << options.max_vertices;
    return fail(s.str());
  }
  *mesh = std::move(result);
  return true;
}

}  // namespace

bool is_importable_mesh_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".obj" || ext == ".stl" || ext == ".ply" || ext == ".gltf" || ext == ".glb";
}

bool import_mesh(const std::string& path, const ImportOptions& options, MeshData* mesh,
                 std::string* error) {
  auto fail = [&](const std::string& message) {
    *error = path + ": " + message;
    return false;
  };
  if (!is_importable_mesh_path(path)) {
    return fail("unsupported mesh format (expected a .obj, .stl, .ply, .gltf or .glb file)");
  }
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    return fail("no such file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    return fail("not a regular file");
  }
  if (!std::ifstream(path, std::ios::binary).is_open()) {
    return fail("cannot be opened for reading");
  }

  ExpectedCounts expected;
  std::string rewritten;
  {
    std::ifstream in(path, std::ios::binary);
    const std::string problem =
        check_before_reading(in, lower_extension(path).substr(1), options, &expected, &rewritten);
    if (!problem.empty()) {
      return fail(problem);
    }
  }
  Assimp::Importer importer;
  configure_importer(&importer, options);
  const aiScene* scene = nullptr;
  try {
    scene = rewritten.empty()
                ? importer.ReadFile(path, 0)
                : importer.ReadFileFromMemory(rewritten.data(), rewritten.size(), 0, "ply");
    const std::string problem = count_problem(scene, expected);
    if (!problem.empty()) {
      return fail(problem);
    }
    scene = scene == nullptr ? nullptr : importer.ApplyPostProcessing(kImportFlags);
  } catch (const std::exception& e) {
    return fail(std::string("cannot be read as a mesh: ") + e.what());
  }
  return convert_scene(&importer, scene, options, mesh, fail);
}

bool import_mesh_from_memory(const void* data, size_t size, const std::string& format,
                             const std::string& name, const ImportOptions& options, MeshData* mesh,
                             std::string* error) {
  auto fail = [&](const std::string& message) {
    *error = name + ": " + message;
    return false;
  };
  if (format != "obj" && format != "stl" && format != "ply" && format != "gltf" &&
      format != "glb") {
    return fail("unsupported mesh format '" + format + "' (expected obj, stl, ply, gltf or glb)");
  }
  if (data == nullptr || size == 0) {
    return fail("empty mesh data");
  }
  ExpectedCounts expected;
  std::string rewritten;
  {
    MemoryBuffer buffer(data, size);
    std::istream in(&buffer);
    const std::string problem = check_before_reading(in, format, options, &expected, &rewritten);
    if (!problem.empty()) {
      return fail(problem);
    }
  }
  Assimp::Importer importer;
  configure_importer(&importer, options);
  const aiScene* scene = nullptr;
  try {
    scene = rewritten.empty()
                ? importer.ReadFileFromMemory(data, size, 0, format.c_str())
                : importer.ReadFileFromMemory(rewritten.data(), rewritten.size(), 0, "ply");
    const std::string problem = count_problem(scene, expected);
    if (!problem.empty()) {
      return fail(problem);
    }
    scene = scene == nullptr ? nullptr : importer.ApplyPostProcessing(kImportFlags);
  } catch (const std::exception& e) {
    return fail(std::string("cannot be read as a mesh: ") + e.what());
  }
  return convert_scene(&importer, scene, options, mesh, fail);
}

}  // namespace fxr::scene
