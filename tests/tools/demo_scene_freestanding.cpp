// Compile-only check (built with -ffreestanding -fno-exceptions -fno-rtti -nostdinc++ and,
// on x86-64/aarch64, -mgeneral-regs-only): the demo scene needs no libc, no C++ library and
// no floating point. A function with external linkage keeps demo_frame instantiated.
#include "fxr/app/demo_scene.hpp"

extern "C" uint32_t fxr_demo_scene_freestanding_probe(uint32_t frame, fxr::RasterVertex* out) {
  return fxr::app::demo_frame(frame, 240, 240, out, fxr::app::kDemoMaxVertices);
}
