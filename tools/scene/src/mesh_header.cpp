#include "fxr/scene/mesh_header.hpp"

#include <algorithm>
#include <cctype>
#include <locale>
#include <sstream>

#include "fxr/scene/fixed_scene.hpp"

namespace fxr::scene {
namespace {

// The C++ keywords and alternative tokens (C++20), each between spaces.
constexpr const char* kKeywords =
    " alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t "
    "char16_t char32_t class compl concept const consteval constexpr constinit const_cast "
    "continue co_await co_return co_yield decltype default delete do double dynamic_cast "
    "else enum explicit export extern false float for friend goto if inline int long "
    "mutable namespace new noexcept not not_eq nullptr operator or or_eq private "
    "protected public register reinterpret_cast requires return short signed sizeof "
    "static static_assert static_cast struct switch template this thread_local throw true "
    "try typedef typeid typename union unsigned using virtual void volatile wchar_t while "
    "xor xor_eq ";

std::string upper(const std::string& s) {
  std::string r = s;
  std::transform(r.begin(), r.end(), r.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return r;
}

}  // namespace

bool is_valid_namespace(const std::string& ns) {
  size_t start = 0;
  while (true) {
    const size_t end = ns.find("::", start);
    if (!is_valid_mesh_name(ns.substr(start, end == std::string::npos ? end : end - start))) {
      return false;
    }
    if (end == std::string::npos) {
      return true;
    }
    start = end + 2;
  }
}

std::string header_guard(const std::string& kind, const std::string& name_space,
                         const std::string& name) {
  const std::string guard = "FXR_" + kind + "_" +
                            (name_space.empty() ? "" : upper(name_space) + "_") + upper(name) +
                            "_HPP";
  std::string clean;
  for (const char c : guard) {
    clean += c == ':' ? '_' : c;
  }
  return clean;
}

bool is_valid_mesh_name(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) != 0) {
    return false;
  }
  for (const char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') {
      return false;
    }
  }
  if (name.find("__") != std::string::npos ||
      (name[0] == '_' && name.size() > 1 && std::isupper(static_cast<unsigned char>(name[1])))) {
    return false;
  }
  return std::string(kKeywords).find(" " + name + " ") == std::string::npos;
}

std::string mesh_name_from_path(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string stem = path.substr(slash == std::string::npos ? 0 : slash + 1);
  const size_t dot = stem.rfind('.');
  if (dot != std::string::npos && dot > 0) {
    stem.resize(dot);
  }
  std::string name;
  for (const char c : stem) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 && (c & 0x80) == 0;
    if (keep) {
      name += c;
    } else if (!name.empty() && name.back() != '_') {
      name += '_';  // '-', ' ', '.', '_' and bytes outside ASCII
    }
  }
  while (!name.empty() && name.back() == '_') {
    name.pop_back();
  }
  if (name.empty()) {
    return "mesh";
  }
  if (std::isdigit(static_cast<unsigned char>(name[0])) != 0) {
    name = "mesh_" + name;
  }
  if (!is_valid_mesh_name(name)) {
    name += "_mesh";  // a keyword: "class.obj" -> class_mesh
  }
  return name;
}

bool write_mesh_header(const MeshData& mesh, const std::string& name, std::ostream& out,
                       std::string* error, const MeshHeaderOptions& options) {
  auto fail = [&](const std::string& message) {
    *error = "mesh header \"" + name + "\": " + message;
    return false;
  };
  if (!is_valid_mesh_name(name)) {
    return fail("not a valid C++ identifier (letters, digits and '_', not a keyword)");
  }
  if (!options.name_space.empty() && !is_valid_namespace(options.name_space)) {
    return fail("namespace \"" + options.name_space + "\" is not a valid C++ namespace name");
  }
  if (options.description.find_first_of("\r\n") != std::string::npos) {
    return fail("the description must be one line");
  }
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) {
    return fail("the mesh has no triangles or an index count that is not a multiple of 3");
  }
  if (mesh.positions.size() > 65535) {
    return fail(std::to_string(mesh.positions.size()) +
                " vertices exceed the 65535 that 16-bit indices address");
  }
  if (mesh.normals.size() != mesh.positions.size()) {
    return fail("not one normal per vertex");
  }
  const bool coloured = !mesh.colours.empty();
  if (coloured && mesh.colours.size() != mesh.positions.size()) {
    return fail("not one colour per vertex");
  }
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.positions.size()) {
      return fail("index " + std::to_string(i) + " = " + std::to_string(mesh.indices[i]) +
                  " is out of range");
    }
  }
  // Quantize exactly as the host renderer does.
  Scene scene;
  ObjectDesc object;
  object.mesh = mesh;
  object.material.vertex_colours = coloured;
  scene.objects.push_back(std::move(object));
  FixedScene fixed;
  std::string why;
  if (!fixed.load(scene, &why)) {
    const std::string prefix = "object 0: ";
    return fail(why.rfind(prefix, 0) == 0 ? why.substr(prefix.size()) : why);
  }
  const FixedMesh& q = fixed.objects().front().mesh;

  std::ostringstream s;
  s.imbue(std::locale::classic());  // no digit grouping, whatever the global locale
  const size_t vertices = q.positions.size();
  const size_t triangles = q.indices.size() / 3;
  const std::string guard_clean = header_guard("MESH", options.name_space, name);
  s << "// " << name << ": a mesh for the fxr core, written by fxr::scene::write_mesh_header."
    << " Do not edit.\n";
  if (!options.description.empty()) {
    s << "// " << options.description << "\n";
  }
  s << "// Vertices: " << vertices << ", triangles: " << triangles
    << ". Positions Q16.16 in model space, unit normals Q1.30,\n"
    << "// 16-bit indices, counter-clockwise front faces"
    << (coloured ? ", 8-bit RGB vertex colours (draw it unlit:\n"
                   "// a MeshDraw without lighting)"
                 : "")
    << ": the formats of fxr::MeshView.\n"
    << "#ifndef " << guard_clean << "\n"
    << "#define " << guard_clean << "\n\n"
    << "#include <stdint.h>\n\n"
    << "#include \"fxr/mesh_pipeline.hpp\"\n\n";
  if (!options.name_space.empty()) {
    s << "namespace " << options.name_space << " {\n\n";
  }
  s << "inline constexpr uint32_t " << name << "_vertex_count = " << vertices << ";\n"
    << "inline constexpr uint32_t " << name << "_triangle_count = " << triangles << ";\n\n";
  s << "inline constexpr fxr::Vec3 " << name << "_positions[" << name << "_vertex_count] = {\n";
  for (const Vec3& p : q.positions) {
    s << "    {" << p.x << ", " << p.y << ", " << p.z << "},\n";
  }
  s << "};\n\n";
  s << "inline constexpr fxr::Unit3 " << name << "_normals[" << name << "_vertex_count] = {\n";
  for (const Unit3& n : q.normals) {
    s << "    {" << n.x << ", " << n.y << ", " << n.z << "},\n";
  }
  s << "};\n\n";
  s << "inline constexpr uint16_t " << name << "_indices[3 * " << name << "_triangle_count] = {\n";
  for (size_t t = 0; t < triangles; ++t) {
    s << "    " << q.indices[3 * t] << ", " << q.indices[3 * t + 1] << ", " << q.indices[3 * t + 2]
      << ",\n";
  }
  s << "};\n\n";
  if (coloured) {
    s << "inline constexpr uint8_t " << name << "_colors[3 * " << name << "_vertex_count] = {\n";
    for (size_t i = 0; i < vertices; ++i) {
      const size_t at = 3 * i;
      s << "    " << int{q.colours[at]} << ", " << int{q.colours[at + 1]} << ", "
        << int{q.colours[at + 2]} << ",\n";
    }
    s << "};\n\n";
  }
  s << "constexpr fxr::MeshView " << name << "_view() {\n"
    << "  return fxr::MeshView{" << name << "_positions, " << name << "_normals, " << name
    << "_vertex_count,\n"
    << "                       " << name << "_indices, " << name << "_triangle_count"
    << (coloured ? ", " + name + "_colors" : std::string()) << "};\n"
    << "}\n\n";
  if (options.subpixel_bits != 0) {
    s << "// The numeric profile to draw it in: pass as the core's S ("
      << (options.subpixel_bits == 4 ? "fxr::kProfile32, the 32-bit profile" : "fxr::kProfile64")
      << ").\n"
      << "inline constexpr int " << name << "_subpixel_bits = " << options.subpixel_bits << ";\n\n";
  }
  if (!options.name_space.empty()) {
    s << "}  // namespace " << options.name_space << "\n\n";
  }
  s << "#endif  // " << guard_clean << "\n";
  out << s.str();
  if (!out) {
    *error = "mesh header \"" + name + "\": write failed";
    return false;
  }
  return true;
}

}  // namespace fxr::scene
