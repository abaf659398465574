// The cross-target frame set: frames whose bytes must be identical on every target the
// host code builds for (x86-64, armhf, aarch64). Each case renders one frame in one output
// format, whole and in bands, and is summarised by FNV-1a 64-bit hashes of the format's
// bytes and of the D16 depth buffer. The expected hashes are committed in
// frame_hashes.txt, so a target agrees with x86-64 by construction: the file was written
// on one machine and every other target's test run compares against it.
//
// Sources: the built-in scenes through the core's scene path (`fxr render`), a generated
// screen-space triangle list through the core's raster path (`fxr raster`), and both
// through the double-precision reference (`--reference`), whose results are rounded to
// integers and so must not depend on the target's floating-point code generation either.
#ifndef FXR_TESTS_CROSS_HASHES_FRAME_SET_HPP
#define FXR_TESTS_CROSS_HASHES_FRAME_SET_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/raster_types.hpp"
#include "render/format_dispatch.hpp"

namespace fxr::cross {

uint64_t fnv1a64(const std::vector<uint8_t>& bytes);

enum class Source : uint8_t { kCoreScene, kCoreTriangles, kReferenceScene, kReferenceTriangles };

struct FrameCase {
  Source source = Source::kCoreScene;
  std::string scene;               ///< built-in scene (scene sources)
  uint32_t frame = 0;              ///< animation frame (scene sources)
  bool phong_perspective = false;  ///< override: Phong shading, perspective-correct
  int subpixel_bits = 8;           ///< triangle sources
  tools::FormatId format = tools::FormatId::kRgb565;
  bool dither = false;
  std::vector<int> band_heights;  ///< each must give the bytes of the whole frame (0)

  /// "core-scene/torus-2304/f37/rgb565+dither": the key in frame_hashes.txt.
  std::string id() const;
};

/// Every case, in the order frame_hashes.txt lists them.
std::vector<FrameCase> frame_set();

struct FrameHashes {
  std::string error;   ///< non-empty: the case could not be rendered
  uint64_t raw = 0;    ///< the format's bytes, planes concatenated
  uint64_t depth = 0;  ///< the D16 image (16-bit samples big-endian, as in a PGM file)
  uint64_t bytes = 0;  ///< size of the raw buffer
  /// Band heights whose bytes differed from the whole frame (empty when all agree).
  std::vector<int> band_mismatches;
};

FrameHashes render_case(const FrameCase& c);

/// "<id> raw=<16 hex> depth=<16 hex> bytes=<n>", the line of frame_hashes.txt.
std::string hash_line(const std::string& id, const FrameHashes& h);

/// The 200-triangle list of the triangle sources (integer generator, so it is the same
/// list on every target), snapped to `subpixel_bits`, in a 97 x 61 frame.
std::vector<RasterVertex> generated_triangles(int subpixel_bits);
constexpr int32_t kTrianglesWidth = 97;
constexpr int32_t kTrianglesHeight = 61;

}  // namespace fxr::cross

#endif  // FXR_TESTS_CROSS_HASHES_FRAME_SET_HPP
