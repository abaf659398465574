// Build-time generator for the header compile test: writes the torus of torus-2304 and a
// flat-shaded icosphere (in a namespace) as mesh headers into the folder given as argv[1].
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "fxr/scene/mesh_header.hpp"
#include "fxr/scene/texture_header.hpp"
#include "fxr/scene/vertex_normals.hpp"
#include "test_mesh_definitions.hpp"

namespace {

bool write(const std::string& path, const fxr::scene::MeshData& mesh, const std::string& name,
           const fxr::scene::MeshHeaderOptions& options) {
  std::ostringstream text;
  std::string error;
  if (!fxr::scene::write_mesh_header(mesh, name, text, &error, options)) {
    std::cerr << error << "\n";
    return false;
  }
  std::ofstream out(path, std::ios::binary);
  out << text.str();
  return static_cast<bool>(out);
}

/// texture_<format>.hpp: texture_source() in that format, named texture_<format>.
bool write_texture(const std::string& dir, const std::string& format_name) {
  fxr::TexelFormat format{};
  fxr::scene::EncodedTexture texture;
  std::ostringstream text;
  std::string error;
  fxr::scene::MeshHeaderOptions options;
  options.name_space = "fxr_test::textures";
  options.description = "texture_source() of tests/scene/test_mesh_definitions.hpp";
  if (!fxr::scene::parse_texel_format(format_name, &format) ||
      !fxr::scene::encode_texture(fxr::scene::test::texture_source(), format, &texture, &error) ||
      !fxr::scene::write_texture_header(texture, "texture_" + format_name, text, &error, options)) {
    std::cerr << format_name << ": " << error << "\n";
    return false;
  }
  std::ofstream out(dir + "/texture_" + format_name + ".hpp", std::ios::binary);
  out << text.str();
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: gen_test_mesh_headers <output folder>\n";
    return 2;
  }
  const std::string dir = argv[1];
  fxr::scene::MeshHeaderOptions torus;
  torus.description = "make_torus(1, 0.4, 48, 24): the mesh of the built-in scene torus-2304";
  fxr::scene::MeshHeaderOptions ico;
  ico.name_space = "fxr_test::meshes";
  ico.description = "make_icosphere(1, 1), crease angle 0 (flat)";
  const bool ok =
      write(dir + "/torus_2304_mesh.hpp", fxr::scene::test::torus_2304_mesh(), "torus_2304",
            torus) &&
      write(dir + "/ico_flat_mesh.hpp", fxr::scene::test::ico_flat_mesh(), "ico_flat", ico) &&
      write(dir + "/ico_coloured_mesh.hpp", fxr::scene::test::ico_coloured_mesh(), "ico_coloured",
            ico);
  bool textures = true;
  for (const char* format : fxr::scene::test::kTextureFormats) {
    textures = write_texture(dir, format) && textures;
  }
  return ok && textures ? 0 : 1;
}
