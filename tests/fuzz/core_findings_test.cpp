// Core bugs the fuzz targets found, kept as regression tests after their fixes. A new finding
// goes in as a DISABLED_ test until its fix lands, with kAvoidKnownCoreFindings in
// raster_core_fuzz.cpp steering the fuzzer around it meanwhile.
#include <gtest/gtest.h>

#include <cstdint>

#include "fxr/core.hpp"
#include "fxr/textured_triangle.hpp"

namespace {

// Finding 1: clip_outcode() computes -v.w in int32_t; for w = INT32_MIN that overflows
// (UBSan: "negation of -2147483648 cannot be represented in type 'int32_t'", clipping.hpp,
// the kOutsideLeft / kOutsideBottom terms). Found by fuzz_raster_core, case 1 (clip-space
// vertices in the full 32-bit range). Mathematically -w = 2^31 > every int32 x, y, so the
// vertex is outside the left, right, bottom and top planes; with the wrap-around the left and
// bottom bits come out clear. The fix is to negate in 64 bits (x < -int64_t{w}).
TEST(CoreFindings, ClipOutcodeOfTheMostNegativeW) {
  const fxr::Viewport vp = fxr::make_viewport(64, 48);
  fxr::ClipVertex v{};
  v.w = INT32_MIN;
  const uint16_t code = fxr::clip_outcode(v, vp);
  EXPECT_NE(code & fxr::kOutsideLeft, 0) << "outcode 0x" << std::hex << code;
  EXPECT_NE(code & fxr::kOutsideRight, 0) << "outcode 0x" << std::hex << code;
  EXPECT_NE(code & fxr::kOutsideBottom, 0) << "outcode 0x" << std::hex << code;
  EXPECT_NE(code & fxr::kOutsideTop, 0) << "outcode 0x" << std::hex << code;
}

// Finding 2: mip_level() formed the doubled screen area of any three vertices in int64; a
// triangle outside the guard band (which the draw then refuses) has differences up to 2^32
// and products up to 2^64 (UBSan: "signed integer overflow: -6271208597105611038 -
// 3802955302980394300", textured_triangle.hpp). Found by fuzz_raster_core, case 4 (textured
// triangles, vertices in the full 32-bit range). The fix: level 0 outside the guard band.
TEST(CoreFindings, MipLevelOfATriangleOutsideTheGuardBand) {
  constexpr int S = fxr::kDefaultSubpixelBits;
  const fxr::RasterVertex v0{INT32_MIN, INT32_MIN, {}, 0, 0, 0};
  const fxr::RasterVertex v1{INT32_MAX, INT32_MIN, {}, 0, 0, 0};
  const fxr::RasterVertex v2{INT32_MIN, INT32_MAX, {}, 0, 0, 0};
  const fxr::TexturedVertex tex[3] = {
      {0, 0, 1 << 30}, {INT32_MAX, 0, 1 << 30}, {0, INT32_MAX, 1 << 30}};
  EXPECT_EQ(fxr::mip_level<S>(v0, v1, v2, tex, 8), 0u);
  EXPECT_EQ(fxr::mip_level<S>(v0, v1, v2, tex, 1), 0u);
}

}  // namespace
