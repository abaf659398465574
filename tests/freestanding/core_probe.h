/* C interface of the freestanding probe (core_probe.cpp): what a board's C code would call.
 * Every buffer belongs to the caller; nothing is allocated or kept between calls. */
#ifndef FXR_CORE_PROBE_H
#define FXR_CORE_PROBE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* One vertex: x, y snapped to 8 subpixel bits; z window depth Q1.30; r, g, b Q8.8. */
typedef struct fxr_probe_vertex {
  int32_t x;
  int32_t y;
  int32_t z;
  uint16_t r;
  uint16_t g;
  uint16_t b;
} fxr_probe_vertex;

/* A frame, or the band [band_y0, band_y0 + band_rows) of it, with band-sized buffers. */
typedef struct fxr_probe_target {
  int32_t frame_width;
  int32_t frame_height;
  int32_t band_y0;
  int32_t band_rows;
  uint8_t* colour;        /* band_rows rows of colour_stride bytes */
  uint32_t colour_stride;
  uint16_t* depth;        /* band_rows * frame_width D16 values */
} fxr_probe_target;

/* Clear the target (black, far depth), draw `count` triangles given as vertex triples with
 * depth test LESS, Gouraud (flat = 0) or flat shading; return the covered pixel count. */
uint32_t fxr_probe_rgb565_d16(const fxr_probe_target* target, const fxr_probe_vertex* vertices,
                              uint32_t count, int flat);
/* The same into RGB565 big-endian (wire order) with ordered dithering. */
uint32_t fxr_probe_rgb565be_dither_d16(const fxr_probe_target* target,
                                       const fxr_probe_vertex* vertices, uint32_t count,
                                       int flat);
/* The same into Gray4 (two pixels a byte) with ordered dithering. */
uint32_t fxr_probe_gray4_dither_d16(const fxr_probe_target* target,
                                    const fxr_probe_vertex* vertices, uint32_t count, int flat);

#ifdef __cplusplus
}
#endif

#endif /* FXR_CORE_PROBE_H */
