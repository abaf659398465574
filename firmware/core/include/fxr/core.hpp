// fxr core: a freestanding fixed-point triangle rasterizer.
//
// Conventions (the numeric contract of the design, in short):
//  * Screen space: origin at the top-left corner of the frame, x right, y down. Pixel
//    (i, j) covers [i, i+1) x [j, j+1) and is sampled at its centre (i + 1/2, j + 1/2).
//  * Snapping: x and y are fixed point with S fractional bits (kDefaultSubpixelBits = 8;
//    compile-time 4..8), rounded half to even (snap.hpp). Every decision below uses the
//    snapped positions.
//  * Coverage: a pixel is covered when its centre is inside the snapped triangle; a centre
//    exactly on an edge belongs to a top edge (horizontal, triangle below) or a left edge
//    (triangle to its right) only: the Direct3D 10 top-left rule. Edge functions are exact
//    64-bit integers for vertices inside the guard band [-2048, 2048) px (bounds in
//    triangle_setup.hpp). Zero-area triangles cover nothing; both windings are drawn unless
//    culling (CW / CCW as seen on the screen) is on.
//  * Attributes: depth and colour are affine in the snapped screen position through the three
//    vertex values (screen-space Gouraud). The core evaluates them at each span start from
//    the plane and steps them by dA/dx along the span, in Q.16 of their output unit: colour
//    is within 1 LSB of 8 bits, depth within 1 LSB of the exact plane value.
//  * Depth: window z in [0, 1] (Q1.30) stored as round(z * 65535) (D16) or round(z * (2^24 - 1))
//    (D24 in 32-bit words); eight compare functions, write mask, clear to the far value.
//  * Pixel formats: RGB565 (native / big-endian), RGB666, RGB888, XRGB8888, Gray8, Gray4,
//    YCgCo 4:4:4 and 4:2:0, YCgCo-Re / -Ro 4:4:4 (pixel_formats.hpp, ycgco*.hpp); grey is
//    the Y of YCgCo; optional ordered dithering keyed to window coordinates.
//  * Bands: a target may be a horizontal band of the frame; any band height gives the frame's
//    bytes.
//  * Freestanding: no heap, no libc calls, no exceptions, no RTTI, no floating point. The
//    caller owns every buffer. Formats and subpixel bits are template parameters.
#ifndef FXR_CORE_HPP
#define FXR_CORE_HPP

#include "fxr/banded_mesh.hpp"
#include "fxr/clipping.hpp"
#include "fxr/depth_buffer.hpp"
#include "fxr/dither.hpp"
#include "fxr/fixed.hpp"
#include "fxr/lighting.hpp"
#include "fxr/mesh_pipeline.hpp"
#include "fxr/pixel_formats.hpp"
#include "fxr/raster_types.hpp"
#include "fxr/render_target.hpp"
#include "fxr/scan_conversion.hpp"
#include "fxr/snap.hpp"
#include "fxr/transform.hpp"
#include "fxr/triangle_setup.hpp"
#include "fxr/trig.hpp"
#include "fxr/vec_math.hpp"
#include "fxr/wide_math.hpp"
#include "fxr/ycgco.hpp"
#include "fxr/ycgco420.hpp"

#endif  // FXR_CORE_HPP
