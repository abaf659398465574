// fxr core: a freestanding fixed-point triangle rasterizer.
//
// Conventions: the numeric contract, in full in docs/contract.md; by rule, in short:
//  1. Screen space: origin top-left, x right, y down; pixel (i, j) is sampled at its centre
//     (i + 1/2, j + 1/2).
//  2. Snapping: x, y to S subpixel bits (kDefaultSubpixelBits = 8; 4..8 at compile time),
//     round half to even (snap.hpp); every later decision uses the snapped positions.
//  3. Coverage: centre inside the snapped triangle; on an edge only for a top or left edge
//     (the Direct3D 10 top-left rule); exact 64-bit edge functions inside the guard band
//     [-2048, 2048) px, 32-bit ones in [-1024, 1024) px at S = 4 (bounds in
//     triangle_setup.hpp); zero-area triangles cover nothing.
//  4. Attributes: depth and colour affine in the snapped screen position, evaluated at each
//     span start and stepped by d/dx in Q.16: colour and depth within 1 LSB.
//  5. Depth: round(z * 65535) (D16) or round(z * (2^24 - 1)) (D24); eight compare
//     functions, write mask, clear to far (depth_buffer.hpp).
//  6. Pixel formats: one exact integer formula each (pixel_formats.hpp, ycgco*.hpp); grey is
//     the Y of YCgCo.
//  7. Dithering: 8x8 Bayer keyed to window coordinates (dither.hpp).
//  8. Bands: any band height gives the whole frame's bytes (render_target.hpp).
//  9. Determinism: the same bytes on every target; integers only.
// 10-12. The vertex stage's formats and error bounds, the shading model, the two profiles
//     (profile.hpp: S = 5..8 the 64-bit one, S = 4 the 32-bit one for 32-bit cores).
// Freestanding: no heap, no libc calls, no exceptions, no RTTI, no floating point; the caller
// owns every buffer; formats and subpixel bits are template parameters.
#ifndef FXR_CORE_HPP
#define FXR_CORE_HPP

#include "fxr/band_bins.hpp"
#include "fxr/band_driver.hpp"
#include "fxr/banded_mesh.hpp"
#include "fxr/clipping.hpp"
#include "fxr/depth_buffer.hpp"
#include "fxr/dither.hpp"
#include "fxr/fixed.hpp"
#include "fxr/lighting.hpp"
#include "fxr/mesh_pipeline.hpp"
#include "fxr/pixel_formats.hpp"
#include "fxr/profile.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/render_target.hpp"
#include "fxr/scan_conversion.hpp"
#include "fxr/snap.hpp"
#include "fxr/transform.hpp"
#include "fxr/translucent_mesh.hpp"
#include "fxr/triangle_setup.hpp"
#include "fxr/trig.hpp"
#include "fxr/vec_math.hpp"
#include "fxr/wide_math.hpp"
#include "fxr/ycgco.hpp"
#include "fxr/ycgco420.hpp"

#endif  // FXR_CORE_HPP
