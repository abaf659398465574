// Compile-only check (built with -ffreestanding -fno-exceptions -fno-rtti -nostdinc++ and,
// where the compiler can, -mgeneral-regs-only): generated mesh headers need nothing but the
// core. A function with external linkage keeps the arrays referenced.
#include "ico_coloured_mesh.hpp"
#include "ico_flat_mesh.hpp"
#include "texture_index4.hpp"
#include "texture_rgb565.hpp"
#include "torus_2304_mesh.hpp"

extern "C" const void* fxr_mesh_header_freestanding_probe(uint32_t which) {
  constexpr fxr::MeshView torus = torus_2304_view();
  constexpr fxr::MeshView ico = fxr_test::meshes::ico_flat_view();
  static_assert(torus.triangle_count == 2304 && ico.triangle_count == 80);
  switch (which) {
    case 0:
      return torus.positions;
    case 1:
      return torus.normals;
    case 2:
      return torus.indices;
    case 3:
      return ico.positions;
    case 4:
      return ico.normals;
    case 5:
      return fxr_test::textures::texture_rgb565_texture.texels;
    case 6:
      return fxr_test::textures::texture_index4_texture.palette;
    case 7:
      return fxr_test::meshes::ico_coloured_view().colors;
    default:
      return ico.indices;
  }
}
