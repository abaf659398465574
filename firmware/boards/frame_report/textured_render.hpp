// The textured golden frames' render path (fxr/textured_triangle.hpp into RGB888 + D16 bands)
// in a translation unit of its own, textured_render.cpp, so that the linker map shows the
// flash texturing takes.
#ifndef FXR_BOARDS_FRAME_REPORT_TEXTURED_RENDER_HPP
#define FXR_BOARDS_FRAME_REPORT_TEXTURED_RENDER_HPP

#include <stdint.h>

#include "golden_render.hpp"
#include "textured_frames.hpp"

namespace fxr::boards {

/// Frame `frame` of `scene` in bands of `band_rows` rows (the buffers hold that many rows
/// of the scene's width): each band cleared to black and depth 1.0, the triangles drawn as
/// `fxr raster --texture` draws them (depth LESS, no culling, Gouraud), then handed to
/// `sink`. False when the buffers make no valid target or the sink stops.
bool render_textured_frame(const TexturedScene& scene, const TexturedFrame& frame, uint8_t* colour,
                           uint16_t* depth, int32_t band_rows, const GoldenBandSink& sink,
                           RasterStats* stats);

}  // namespace fxr::boards

#endif  // FXR_BOARDS_FRAME_REPORT_TEXTURED_RENDER_HPP
