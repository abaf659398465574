// Freestanding probe: instantiates the core in the configurations a small board ships, as
// extern "C" entry points that render into caller-provided buffers. It declares no global
// or static data at all, so any .data, .bss or .init_array in its link comes from the core.
//
// check_freestanding.sh compiles this file with arm-none-eabi-g++ (-ffreestanding -nostdlib,
// Cortex-M0+ and M4) and checks every symbol the link needs against allowed_symbols.txt.
// The host build compiles it too (fxr_freestanding_probe), so it keeps compiling with -Werror.
#include "core_probe.h"

#include "fxr/core.hpp"

namespace {

constexpr int kS = 8;  // subpixel bits (the default)

/// A render target over caller buffers; nullptr and bad sizes are rejected by valid().
template <class Format, class Depth>
fxr::RenderTarget<Format, Depth> make_target(const fxr_probe_target* t) {
  fxr::RenderTarget<Format, Depth> rt;
  rt.frame_width = t->frame_width;
  rt.frame_height = t->frame_height;
  rt.band_y0 = t->band_y0;
  rt.band_rows = t->band_rows;
  rt.plane[0] = t->colour;
  rt.plane_stride[0] = t->colour_stride;
  rt.depth = t->depth;
  return rt;
}

fxr::RasterState make_state(int flat) {
  fxr::RasterState state;
  state.depth_func = fxr::DepthFunc::kLess;
  state.depth_write = true;
  state.cull = fxr::CullMode::kNone;
  state.shade = flat != 0 ? fxr::ShadeModel::kFlat : fxr::ShadeModel::kGouraud;
  return state;
}

fxr::RasterVertex to_vertex(const fxr_probe_vertex& v) {
  fxr::RasterVertex out{};
  out.x = v.x;
  out.y = v.y;
  out.z = fxr::WindowDepth::from_raw(v.z);
  out.r = v.r;
  out.g = v.g;
  out.b = v.b;
  return out;
}

/// Clear the target, then draw `count` triangles (vertex triples); returns covered pixels.
template <class Format, class Depth>
uint32_t render(const fxr_probe_target* target, const fxr_probe_vertex* vertices,
                uint32_t count, int flat) {
  if (target == nullptr || vertices == nullptr) {
    return 0;
  }
  const fxr::RenderTarget<Format, Depth> rt = make_target<Format, Depth>(target);
  const fxr::RasterState state = make_state(flat);
  fxr::clear_target(rt, fxr::Rgb8{0, 0, 0});
  fxr::RasterStats stats;
  for (uint32_t i = 0; i < count; ++i) {
    const fxr::RasterVertex v0 = to_vertex(vertices[3 * i]);
    const fxr::RasterVertex v1 = to_vertex(vertices[3 * i + 1]);
    const fxr::RasterVertex v2 = to_vertex(vertices[3 * i + 2]);
    fxr::draw_triangle<kS>(rt, state, v0, v1, v2, &stats);
  }
  return stats.fragments;
}

}  // namespace

extern "C" uint32_t fxr_probe_rgb565_d16(const fxr_probe_target* target,
                                         const fxr_probe_vertex* vertices, uint32_t count,
                                         int flat) {
  return render<fxr::FormatRgb565<fxr::ByteOrder::kNative>, fxr::DepthD16>(target, vertices,
                                                                          count, flat);
}

extern "C" uint32_t fxr_probe_rgb565be_dither_d16(const fxr_probe_target* target,
                                                  const fxr_probe_vertex* vertices,
                                                  uint32_t count, int flat) {
  return render<fxr::FormatRgb565<fxr::ByteOrder::kBigEndian, true>, fxr::DepthD16>(
      target, vertices, count, flat);
}

extern "C" uint32_t fxr_probe_gray4_dither_d16(const fxr_probe_target* target,
                                               const fxr_probe_vertex* vertices, uint32_t count,
                                               int flat) {
  return render<fxr::FormatGray4<true>, fxr::DepthD16>(target, vertices, count, flat);
}
