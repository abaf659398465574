// Fuzz target: the screen-space triangle list of `fxr raster` (tools/fxr/render/triangle_list).
// Input: byte 0 picks the subpixel bits (4..8, other values must be refused), the rest is
// the file's text.
// Properties: an error leaves the output empty and names "fuzz.tris:"; an accepted list
// holds whole triangles with positions in the guard band, depth in [0, 1] and channels in
// 0..255; and printing every accepted value back as an exact decimal and parsing that text
// again gives the same raw values (the conversion is exact, so it must be idempotent).
#include <cinttypes>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "fxr/triangle_setup.hpp"
#include "render/triangle_list.hpp"

namespace {

using fxr::RasterVertex;

std::string describe(const RasterVertex& v) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "x=%" PRId32 " y=%" PRId32 " z=%" PRId32 " r=%u g=%u b=%u", v.x,
                v.y, v.z.raw(), unsigned{v.r}, unsigned{v.g}, unsigned{v.b});
  return buf;
}

/// raw / 2^bits as an exact decimal (every such value has at most `bits` fraction digits;
/// the doubles hold them exactly, and glibc prints the exact expansion).
std::string exact(int64_t raw, int bits) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f", bits,
                static_cast<double>(raw) / static_cast<double>(int64_t{1} << bits));
  return buf;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fxr_fuzz::ByteReader in(data, size);
  const int bits_byte = in.u8();
  // Mostly valid precisions, sometimes an invalid one.
  const int subpixel_bits = bits_byte < 250 ? 4 + bits_byte % 5 : bits_byte - 250;
  std::istringstream text(in.rest());
  std::vector<RasterVertex> out{RasterVertex{}};  // must be cleared whatever happens
  const fxr::host_sim::Result s =
      fxr::tools::parse_triangle_list(text, "fuzz.tris", subpixel_bits, &out);
  if (!s.ok()) {
    FXR_FUZZ_CHECK(out.empty(), "an error left " + std::to_string(out.size()) + " vertices");
    FXR_FUZZ_CHECK(
        s.message().rfind("fuzz.tris:", 0) == 0 || subpixel_bits < 4 || subpixel_bits > 8,
        "error without the file name: " + s.message());
    return 0;
  }
  FXR_FUZZ_CHECK(subpixel_bits >= 4 && subpixel_bits <= 8,
                 "accepted subpixel bits " + std::to_string(subpixel_bits));
  FXR_FUZZ_CHECK(out.size() % 3 == 0, "vertex count " + std::to_string(out.size()));
  const int64_t limit = int64_t{fxr::guard_band_px(subpixel_bits)} << subpixel_bits;
  std::string again;
  for (size_t i = 0; i < out.size(); ++i) {
    const RasterVertex& v = out[i];
    FXR_FUZZ_CHECK(v.x >= -limit && v.x < limit && v.y >= -limit && v.y < limit,
                   "outside the guard band: " + describe(v));
    FXR_FUZZ_CHECK(v.z.raw() >= 0 && v.z.raw() <= (1 << 30), "depth: " + describe(v));
    FXR_FUZZ_CHECK(v.r <= 65280 && v.g <= 65280 && v.b <= 65280, "channel: " + describe(v));
    again += exact(v.x, subpixel_bits) + " " + exact(v.y, subpixel_bits) + " " +
             exact(v.z.raw(), 30) + " " + exact(v.r, 8) + " " + exact(v.g, 8) + " " +
             exact(v.b, 8) + (i % 3 == 2 ? "\n" : " ");
  }
  std::istringstream again_text(again);
  std::vector<RasterVertex> reparsed;
  const fxr::host_sim::Result s2 =
      fxr::tools::parse_triangle_list(again_text, "again.tris", subpixel_bits, &reparsed);
  FXR_FUZZ_CHECK(s2.ok(), "printed values do not parse again: " + s2.message());
  FXR_FUZZ_CHECK(reparsed.size() == out.size(), "reparsed count differs");
  for (size_t i = 0; i < out.size(); ++i) {
    const RasterVertex& a = out[i];
    const RasterVertex& b = reparsed[i];
    FXR_FUZZ_CHECK(
        a.x == b.x && a.y == b.y && a.z.raw() == b.z.raw() && a.r == b.r && a.g == b.g &&
            a.b == b.b,
        "vertex " + std::to_string(i) + " " + describe(a) + " reparsed as " + describe(b));
  }
  return 0;
}
