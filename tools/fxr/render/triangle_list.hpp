// The screen-space triangle list read by `fxr raster`.
//
// Text, one triangle per line: 18 numbers, three vertices of `x y z r g b`; 21 numbers, three
// vertices of `x y z r g b a` (a the alpha in [0, 1], 0 transparent, for --blend); or 27
// numbers, three vertices of `x y z w r g b u v` (w > 0 the clip-space w, u v texture
// coordinates: texel (i, j) of a W x H texture centred at ((i + 1/2) / W, (j + 1/2) / H)),
// separated by blanks (spaces, tabs); a list holds lines of one form. x, y are pixels (y down,
// origin at the frame's top-left corner), z is window depth in [0, 1], r g b are 0..255; decimals
// and exponents
// ("1.5", "2e1") are allowed. '#' starts a comment that runs to the end of the line; blank lines
// are skipped.
//
// Conversion is exact (see exact_decimal.hpp): x, y snap to S subpixel bits and z to Q1.30,
// r, g, b to Q8.8, w to Q16.16 (it must be > 0 there), u, v to 2^-31 and a to 8 bits
// (a * 255, at most 64 digits after the point), all rounding half to even of the decimal value. x
// and y must snap into the guard band [-2048, 2048) px, the range the core rasterizes exactly. A
// line holds at most kMaxTriangleListLineBytes bytes (18 numbers need far fewer): the list is read
// line by line as it streams in, and a longer line is an error naming it before more is read.
#ifndef FXR_TOOLS_TRIANGLE_LIST_HPP
#define FXR_TOOLS_TRIANGLE_LIST_HPP

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "fxr/host_sim/result.hpp"
#include "fxr/raster_types.hpp"

namespace fxr::tools {

using host_sim::Result;

/// The longest line of a triangle list, in bytes (without the newline).
constexpr std::size_t kMaxTriangleListLineBytes = 4096;

/// What the 27-number form (w, u, v) or the 21-number form (alpha) adds to a vertex.
struct ListVertexExtras {
  int64_t w = 0;  ///< Q16.16, > 0
  int64_t u = 0;  ///< the normalised coordinate rounded to 2^-31
  int64_t v = 0;
  uint8_t alpha = 255;  ///< round(a * 255), half to even
};

struct TriangleList {
  std::vector<RasterVertex> vertices;
  std::vector<ListVertexExtras> extras;  ///< one per vertex for the 27-number form, else empty
  std::vector<uint8_t> alpha;            ///< one per vertex for the 21-number form, else empty
};

/// Parse a whole list. `name` is the file name used in errors, which read
/// "<name>:<line>: <what was wrong>". On error `out` is left empty.
Result parse_triangle_list(std::istream& in, const std::string& name, int subpixel_bits,
                           TriangleList* out);
/// The same, keeping the vertices only.
Result parse_triangle_list(std::istream& in, const std::string& name, int subpixel_bits,
                           std::vector<RasterVertex>* out);

/// Open `path` and parse it.
Result load_triangle_list(const std::string& path, int subpixel_bits, TriangleList* out);
Result load_triangle_list(const std::string& path, int subpixel_bits,
                          std::vector<RasterVertex>* out);

/// An alpha in [0, 1] given as text (a decimal, as in a list line) to 8 bits, round(a * 255)
/// half to even; fails with "<what> must be ..." for anything else (NaN, < 0, > 1).
Result parse_alpha(const std::string& text, const std::string& what, uint8_t* out);

/// The texel coordinate round(c * side * 2^16) (half to even) of a parsed coordinate c (2^-31
/// units) on a texture side of `side` texels; fails unless |c * side| < 32768 texels.
Result texel_coordinate(int64_t c, uint32_t side, int32_t* out);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_TRIANGLE_LIST_HPP
