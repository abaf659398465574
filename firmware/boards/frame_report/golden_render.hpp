// The golden frames' render path (fxr/app/compiled_scene.hpp in RGB888 + D16) in a
// translation unit of its own, golden_render.cpp, so that the linker map shows the flash
// the core's 3D pipeline takes apart from the board code and the scene tables.
#ifndef FXR_BOARDS_FRAME_REPORT_GOLDEN_RENDER_HPP
#define FXR_BOARDS_FRAME_REPORT_GOLDEN_RENDER_HPP

#include <stdint.h>

#include "fxr/app/compiled_scene.hpp"

// FXR_SUBPIXEL_BITS: the profile the board renders in (8, the 64-bit one, unless the build
// asks for 4, the 32-bit one: docs/contract.md rule 12).
#ifndef FXR_SUBPIXEL_BITS
#define FXR_SUBPIXEL_BITS 8
#endif

namespace fxr::boards {

using GoldenBuffers = app::CompiledFrameBuffers<FormatRgb888, DepthD16>;
using GoldenBand = RenderTarget<FormatRgb888, DepthD16>;

/// Called after each band: return false to stop.
struct GoldenBandSink {
  bool (*band)(void* context, const GoldenBand& band);
  void* context;
  bool operator()(const GoldenBand& b) const { return band(context, b); }
};

/// render_compiled_frame() for RGB888 + D16.
bool render_golden_frame(const app::CompiledFrame& frame, const GoldenBuffers& buffers,
                         const GoldenBandSink& sink, RasterStats* stats);

}  // namespace fxr::boards

#endif  // FXR_BOARDS_FRAME_REPORT_GOLDEN_RENDER_HPP
