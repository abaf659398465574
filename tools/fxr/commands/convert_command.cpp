#include "commands/convert_command.hpp"

#include <sstream>

#include "fxr/host_sim/atomic_file.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "fxr/scene/mesh_header.hpp"
#include "fxr/scene/mesh_import.hpp"
#include "fxr/scene/texture_header.hpp"
#include "render/texture_file.hpp"

namespace fxr::tools {

namespace {

bool is_image_path(const std::string& path) {
  host_sim::ImageFileType type{};
  return host_sim::image_file_type(path, &type).ok();
}

/// Write `text` to the header atomically; one line on `err` on failure.
bool write_header(const std::string& path, const std::string& text, std::ostream& err) {
  const host_sim::Result s =
      host_sim::write_file_atomic(path, reinterpret_cast<const uint8_t*>(text.data()), text.size());
  if (!s.ok()) {
    err << s.message() << "\n";
  }
  return s.ok();
}

int run_convert_texture(const ConvertOptions& o, std::ostream& out, std::ostream& err) {
  TexelFormat format{};
  if (!scene::parse_texel_format(o.texel_format, &format)) {
    err << "--texel-format '" << host_sim::echo_input(o.texel_format)
        << "' is not a texel format\n";
    return 1;
  }
  TextureFile file;  // the texels `fxr raster --texture` reads: RGB888 or Gray8
  const host_sim::Result read = load_texture_file(o.mesh, &file);
  if (!read.ok()) {
    err << read.message() << "\n";
    return 1;
  }
  scene::TextureSource source;
  source.width = file.texture.width;
  source.height = file.texture.height;
  source.channels = file.texture.format == TexelFormat::kGray8 ? 1 : 3;
  source.samples = file.texels;
  scene::EncodedTexture texture;
  std::string error;
  const std::string name = o.name.empty() ? scene::mesh_name_from_path(o.mesh) : o.name;
  std::ostringstream text;
  scene::MeshHeaderOptions options;
  options.name_space = o.name_space;
  options.description = "from " + o.mesh;
  if (!scene::encode_texture(source, format, &texture, &error) ||
      !scene::write_texture_header(texture, name, text, &error, options)) {
    err << host_sim::echo_path(o.mesh) << ": " << error << "\n";
    return 1;
  }
  if (!write_header(o.header, text.str(), err)) {
    return 1;
  }
  out << "fxr convert: " << o.header << ": " << name << "_texture (" << texture.width << "x"
      << texture.height << " " << scene::texel_format_name(format) << ", "
      << texture.texels.size() + texture.palette.size() << " bytes)\n";
  return 0;
}

}  // namespace

int run_convert(const ConvertOptions& o, std::ostream& out, std::ostream& err) {
  if (is_image_path(o.mesh)) {
    return run_convert_texture(o, out, err);
  }
  scene::MeshData mesh;
  std::string name = o.name;
  if (o.mesh == "torus-2304") {
    if (o.vertex_colours) {
      err << "torus-2304: --vertex-colours: the procedural torus has no vertex colours\n";
      return 1;
    }
    mesh = scene::make_torus(1.0, 0.4, 48, 24);
    name = name.empty() ? "torus_2304" : name;
  } else {
    scene::ImportOptions import;
    import.crease_angle_degrees = o.crease_angle_degrees;
    import.vertex_colours = o.vertex_colours;
    std::string error;
    if (!scene::import_mesh(o.mesh, import, &mesh, &error)) {
      err << error << "\n";
      return 1;
    }
    name = name.empty() ? scene::mesh_name_from_path(o.mesh) : name;
  }
  if (!scene::is_valid_mesh_name(name)) {  // only a --name can be invalid
    err << o.mesh << ": --name '" << host_sim::echo_input(name)
        << "' is not a C++ identifier (letters, digits and '_', not starting with a digit, no "
           "'__', not a keyword)\n";
    return 1;
  }
  std::ostringstream text;
  std::string error;
  scene::MeshHeaderOptions options;
  options.name_space = o.name_space;
  options.description = "from " + o.mesh;
  options.subpixel_bits = o.subpixel_bits;
  if (!scene::write_mesh_header(mesh, name, text, &error, options)) {
    err << o.mesh << ": " << error << "\n";
    return 1;
  }
  if (!write_header(o.header, text.str(), err)) {
    return 1;
  }
  out << "fxr convert: " << o.header << ": " << name << " (" << mesh.positions.size()
      << " vertices, " << mesh.triangle_count() << " triangles"
      << (mesh.colours.empty() ? "" : ", vertex colours") << ")\n";
  return 0;
}

}  // namespace fxr::tools
