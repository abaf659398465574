#include "textured_render.hpp"

bool fxr::boards::render_textured_frame(const TexturedScene& scene, const TexturedFrame& frame,
                                        uint8_t* colour, uint16_t* depth, int32_t band_rows,
                                        const GoldenBandSink& sink, RasterStats* stats) {
  const RasterState state{};  // LESS, depth writes, no culling, Gouraud
  for (int32_t y0 = 0; y0 < scene.height; y0 += band_rows) {
    GoldenBand band;
    band.frame_width = scene.width;
    band.frame_height = scene.height;
    band.band_y0 = y0;
    band.band_rows = band_rows < scene.height - y0 ? band_rows : scene.height - y0;
    band.plane[0] = colour;
    band.plane_stride[0] = FormatRgb888::row_bytes(scene.width, 0);
    band.depth = depth;
    if (!band.valid()) {
      return false;
    }
    clear_target(band, Rgb8{0, 0, 0});
    for (uint32_t i = 0; i + 3 <= scene.vertex_count; i += 3) {
      RasterVertex v[3];
      for (uint32_t k = 0; k < 3; ++k) {
        const int32_t* a = scene.vertices[i + k];
        v[k] = RasterVertex{a[0],
                            a[1],
                            WindowDepth::from_raw(a[2]),
                            static_cast<ChannelQ8_8>(a[3]),
                            static_cast<ChannelQ8_8>(a[4]),
                            static_cast<ChannelQ8_8>(a[5])};
      }
      const TexturedVertex tex[3] = {frame.textured[i], frame.textured[i + 1],
                                     frame.textured[i + 2]};
      if (frame.mipmap) {
        draw_triangle_mipmapped<FXR_SUBPIXEL_BITS>(band, state, v[0], v[1], v[2], tex,
                                                   *frame.texture, frame.sampler, frame.perspective,
                                                   stats);
      } else {
        draw_triangle_textured<FXR_SUBPIXEL_BITS>(band, state, v[0], v[1], v[2], tex,
                                                  frame.texture->levels[0], frame.sampler,
                                                  frame.perspective, stats);
      }
    }
    if (!sink(band)) {
      return false;
    }
  }
  return true;
}
