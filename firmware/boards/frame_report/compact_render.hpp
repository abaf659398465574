// The golden frames through the compact banded renderer (fxr/app/compiled_scene_banded.hpp in
// RGB888 + D16, bands of 4 rows) in a translation unit of its own, compact_render.cpp, so
// that the linker map shows the flash this path of the core takes (as golden_render.cpp does
// for the whole-vertex-stage path).
//
// The workspace's limits come from the board's build (FXR_COMPACT_VERTICES,
// FXR_COMPACT_TRIANGLES, FXR_COMPACT_CACHE): the MPS2 and RISC-V builds take the defaults,
// the micro:bit (16 KiB of RAM) the golden set's largest frame. The cache size changes only
// the misses, never a byte of the frames.
#ifndef FXR_BOARDS_FRAME_REPORT_COMPACT_RENDER_HPP
#define FXR_BOARDS_FRAME_REPORT_COMPACT_RENDER_HPP

#include <stdint.h>

#include "fxr/app/compiled_scene.hpp"
#include "fxr/banded_mesh.hpp"
#include "golden_render.hpp"

#ifndef FXR_COMPACT_VERTICES
#define FXR_COMPACT_VERTICES 2048  // fxr::golden::kFirmwareMaxVertices
#endif
#ifndef FXR_COMPACT_TRIANGLES
#define FXR_COMPACT_TRIANGLES 4096
#endif
#ifndef FXR_COMPACT_CACHE
#define FXR_COMPACT_CACHE 201
#endif

namespace fxr::boards {

/// The compact renderer's whole working memory (besides the stack): 320 px RGB888 + D16
/// bands of 4 rows, one bucket byte a vertex, two block bytes per 32 triangles, the cached
/// vertices (24 bytes each).
using CompactWorkspace = BandedMeshWorkspace<FormatRgb888, DepthD16, 320, 4, FXR_COMPACT_VERTICES,
                                             FXR_COMPACT_TRIANGLES, FXR_COMPACT_CACHE>;
static_assert(CompactWorkspace::kBytes <= 16384, "the compact renderer's 16 KB budget");

/// render_compiled_frame_compact() for RGB888 + D16 in `ws`.
bool render_compact_frame(const app::CompiledFrame& frame, CompactWorkspace& ws,
                          const GoldenBandSink& sink, RasterStats* stats);

}  // namespace fxr::boards

#endif  // FXR_BOARDS_FRAME_REPORT_COMPACT_RENDER_HPP
