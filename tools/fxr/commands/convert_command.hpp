// `fxr convert MESH --header OUT.hpp`: a mesh file (OBJ, STL, PLY, glTF) or a procedural mesh
// as a header of constexpr fixed-point arrays that a firmware build compiles into flash; or
// `fxr convert IMAGE --header OUT.hpp --texel-format F`: an image (PNG, PPM, PGM) as a texture
// in one of the core's texel formats (fxr/scene/texture_header.hpp).
#ifndef FXR_TOOLS_CONVERT_COMMAND_HPP
#define FXR_TOOLS_CONVERT_COMMAND_HPP

#include <ostream>
#include <string>

namespace fxr::tools {

struct ConvertOptions {
  std::string mesh;    ///< .obj / .stl / .ply, or torus-2304 (the benchmark torus)
  std::string header;  ///< the output .hpp
  std::string name;    ///< identifier prefix; default: the mesh file's stem
  std::string name_space;
  double crease_angle_degrees = 60;
  bool vertex_colours = false;  ///< keep the mesh file's vertex colours (written to the header)
  int subpixel_bits = 0;  ///< --profile: written into the header as <name>_subpixel_bits (0: not)
  std::string texel_format = "rgb565";  ///< images: the texel format's name
};

/// Returns the process exit status: 0 on success, 1 on any error (one line on `err`).
int run_convert(const ConvertOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_CONVERT_COMMAND_HPP
