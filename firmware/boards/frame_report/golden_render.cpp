#include "golden_render.hpp"

bool fxr::boards::render_golden_frame(const app::CompiledFrame& frame, const GoldenBuffers& buffers,
                                      const GoldenBandSink& sink, RasterStats* stats) {
  const GoldenBandSink s = sink;
  return app::render_compiled_frame<FXR_SUBPIXEL_BITS>(frame, buffers, s, stats);
}
