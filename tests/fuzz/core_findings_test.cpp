// Core bugs the fuzz targets found, kept as regression tests after their fixes. A new finding
// goes in as a DISABLED_ test until its fix lands, with kAvoidKnownCoreFindings in
// raster_core_fuzz.cpp steering the fuzzer around it meanwhile.
#include <gtest/gtest.h>

#include <cstdint>

#include "fxr/core.hpp"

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

}  // namespace
