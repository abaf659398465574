#include "compact_render.hpp"

#include "fxr/app/compiled_scene_banded.hpp"

bool fxr::boards::render_compact_frame(const app::CompiledFrame& frame, CompactWorkspace& ws,
                                       const GoldenBandSink& sink, RasterStats* stats) {
  GoldenBandSink s = sink;
  return app::render_compiled_frame_compact<FXR_SUBPIXEL_BITS>(frame, ws, s, stats);
}
