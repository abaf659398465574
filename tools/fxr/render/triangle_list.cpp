#include "render/triangle_list.hpp"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <string_view>

#include "fxr/host_sim/atomic_file.hpp"
#include "fxr/triangle_setup.hpp"
#include "render/exact_decimal.hpp"

namespace fxr::tools {
namespace {

using Triangle = std::array<RasterVertex, 3>;
using TriangleExtras = std::array<ListVertexExtras, 3>;

/// The three forms of a line: 6 numbers a vertex, 9 with w, u and v, or 7 with alpha.
struct LineForm {
  int per_vertex;
  const char* const* names;
  const char* description;
};
constexpr const char* kPlainNames[] = {"x", "y", "z", "r", "g", "b"};
constexpr const char* kTexturedNames[] = {"x", "y", "z", "w", "r", "g", "b", "u", "v"};
constexpr const char* kTranslucentNames[] = {"x", "y", "z", "r", "g", "b", "a"};
constexpr LineForm kPlain{6, kPlainNames, "x y z r g b"};
constexpr LineForm kTextured{9, kTexturedNames, "x y z w r g b u v"};
constexpr LineForm kTranslucent{7, kTranslucentNames, "x y z r g b a"};

/// "v1.z": which vertex and field number `index` of a line is.
std::string field_label(const LineForm& form, int index) {
  return "v" + std::to_string(index / form.per_vertex) + "." + form.names[index % form.per_vertex];
}

/// Split a line into blank-separated tokens, dropping a '#' comment and a trailing '\r'.
std::vector<std::string_view> tokenize(std::string_view line) {
  const std::size_t hash = line.find('#');
  if (hash != std::string_view::npos) {
    line = line.substr(0, hash);
  }
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    const auto blank = [&](std::size_t k) {
      return line[k] == ' ' || line[k] == '\t' || line[k] == '\r' || line[k] == '\v' ||
             line[k] == '\f';
    };
    while (i < line.size() && blank(i)) {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && !blank(i)) {
      ++i;
    }
    if (i > start) {
      tokens.push_back(line.substr(start, i - start));
    }
  }
  return tokens;
}

/// Parses one line's fields into vertices; errors are "<what>" without the location.
class LineParser {
 public:
  explicit LineParser(int subpixel_bits) : subpixel_bits_(subpixel_bits) {}

  /// The line's form from its number count, or null when it has neither.
  static const LineForm* form_of(std::size_t tokens) {
    return tokens == 18   ? &kPlain
           : tokens == 27 ? &kTextured
           : tokens == 21 ? &kTranslucent
                          : nullptr;
  }

  Result parse(const std::vector<std::string_view>& tokens, const LineForm& form, Triangle* out,
               TriangleExtras* extras) const {
    for (int i = 0; i < 3 * form.per_vertex; ++i) {
      const auto vertex = static_cast<std::size_t>(i / form.per_vertex);
      Result s = parse_field(tokens[static_cast<std::size_t>(i)], form, i, &(*out)[vertex],
                             &(*extras)[vertex]);
      if (!s.ok()) {
        return s;
      }
    }
    return Result();
  }

 private:
  Result parse_field(std::string_view token, const LineForm& form, int index, RasterVertex* v,
                     ListVertexExtras* e) const {
    const std::string label = field_label(form, index) + " = '" + std::string(token) + "'";
    ExactDecimal value;
    switch (parse_exact_decimal(token, &value)) {
      case DecimalError::kOk:
        break;
      case DecimalError::kNanOrInfinity:
        return Result::error(label + ": NaN and infinity are not allowed");
      case DecimalError::kNotANumber:
        return Result::error(label + " is not a number");
    }
    const std::string_view name = form.names[index % form.per_vertex];
    if (name == "x") {
      return snap_position(value, label, &v->x);
    }
    if (name == "y") {
      return snap_position(value, label, &v->y);
    }
    if (name == "z") {
      return convert_depth(value, label, v);
    }
    if (name == "w") {
      return convert_w(value, label, &e->w);
    }
    if (name == "u" || name == "v") {
      return convert_texture_coordinate(value, label, name == "u" ? &e->u : &e->v);
    }
    if (name == "a") {
      return convert_alpha(value, label, &e->alpha);
    }
    return convert_channel(value, label, name == "r" ? 0 : name == "g" ? 1 : 2, v);
  }
  /// w > 0 after rounding to Q16.16.
  static Result convert_w(const ExactDecimal& value, const std::string& label, int64_t* out) {
    const int64_t raw = value.too_large ? 0 : round_half_even_to_fixed(value, 16);
    if (value.too_large || raw <= 0 || value.negative) {
      return Result::error(label + ": w must be positive, at least 2^-16 and below 10^9");
    }
    *out = raw;
    return Result();
  }
  /// a in [0, 1] exactly (the decimal value), then round(a * 255) half to even: 8 bits.
  static Result convert_alpha(const ExactDecimal& value, const std::string& label, uint8_t* out) {
    if (compare_with_integer(value, 0) < 0 || compare_with_integer(value, 1) > 0) {
      return Result::error(label + ": alpha must be in [0, 1]");
    }
    if (value.sticky) {  // the product with 255 is exact only for the digits kept
      return Result::error(label + ": alpha takes at most " +
                           std::to_string(ExactDecimal::kFractionDigits) +
                           " digits after the point");
    }
    *out = static_cast<uint8_t>(round_half_even_times(value, 255));
    return Result();
  }
  /// u, v to 2^-31 (|value| < 10^9 here; the texture's size limits it further).
  static Result convert_texture_coordinate(const ExactDecimal& value, const std::string& label,
                                           int64_t* out) {
    if (value.too_large) {
      return Result::error(label + ": texture coordinates must lie in (-32768, 32768)");
    }
    *out = round_half_even_to_fixed(value, 31);
    return Result();
  }
  /// Round to S subpixel bits; the snapped value must lie in the profile's guard band
  /// ([-2048, 2048) px, [-1024, 1024) at S = 4), so every accepted triangle is rasterized
  /// exactly (never dropped).
  Result snap_position(const ExactDecimal& value, const std::string& label, int32_t* out) const {
    const int32_t guard = guard_band_px(subpixel_bits_);
    const int64_t limit = int64_t{guard} << subpixel_bits_;
    const int64_t snapped =
        value.too_large ? limit : round_half_even_to_fixed(value, subpixel_bits_);
    if (snapped < -limit || snapped >= limit) {
      return Result::error(label + " is outside the guard band: positions must snap into [-" +
                           std::to_string(guard) + ", " + std::to_string(guard) + ") px");
    }
    *out = static_cast<int32_t>(snapped);
    return Result();
  }

  /// z in [0, 1] exactly (the decimal value, before rounding), then Q1.30 half to even.
  static Result convert_depth(const ExactDecimal& value, const std::string& label,
                              RasterVertex* v) {
    if (compare_with_integer(value, 0) < 0 || compare_with_integer(value, 1) > 0) {
      return Result::error(label + ": depth must be in [0, 1]");
    }
    const int64_t raw = round_half_even_to_fixed(value, WindowDepth::kFracBits);
    v->z = WindowDepth::from_raw(static_cast<int32_t>(raw));
    return Result();
  }

  /// r, g, b in [0, 255] exactly, then Q8.8 half to even (at most 255 * 256 = 65280).
  static Result convert_channel(const ExactDecimal& value, const std::string& label, int channel,
                                RasterVertex* v) {
    if (compare_with_integer(value, 0) < 0 || compare_with_integer(value, 255) > 0) {
      return Result::error(label + ": colour channels must be in [0, 255]");
    }
    const auto raw = static_cast<ChannelQ8_8>(round_half_even_to_fixed(value, 8));
    (channel == 0 ? v->r : channel == 1 ? v->g : v->b) = raw;
    return Result();
  }

  int subpixel_bits_;
};

}  // namespace

Result parse_triangle_list(std::istream& in, const std::string& name, int subpixel_bits,
                           TriangleList* out) {
  out->vertices.clear();
  out->extras.clear();
  out->alpha.clear();
  if (subpixel_bits < 4 || subpixel_bits > 8) {
    return Result::error("subpixel bits must be 4..8, got " + std::to_string(subpixel_bits));
  }
  const LineParser parser(subpixel_bits);
  std::vector<RasterVertex> vertices;
  std::vector<ListVertexExtras> extras;
  std::vector<uint8_t> alpha;
  const LineForm* list_form = nullptr;  // the first line's
  long first_line = 0;
  std::string line;
  line.reserve(kMaxTriangleListLineBytes + 1);
  std::streambuf* bytes = in.rdbuf();
  bool at_end = bytes == nullptr;
  for (long line_number = 1; !at_end; ++line_number) {
    // One line at a time, straight from the stream, never more than the limit.
    line.clear();
    for (;;) {
      const int c = bytes->sbumpc();
      if (c == std::char_traits<char>::eof()) {
        at_end = true;
        break;
      }
      if (c == '\n') {
        break;
      }
      if (line.size() == kMaxTriangleListLineBytes) {
        return Result::error(name + ":" + std::to_string(line_number) +
                             ": the line is longer than " +
                             std::to_string(kMaxTriangleListLineBytes) +
                             " bytes, the limit of a triangle list line");
      }
      line.push_back(static_cast<char>(c));
    }
    const std::vector<std::string_view> tokens = tokenize(line);
    if (tokens.empty()) {
      continue;  // blank or comment
    }
    const std::string where = name + ":" + std::to_string(line_number) + ": ";
    const LineForm* form = LineParser::form_of(tokens.size());
    if (form == nullptr) {
      return Result::error(where + "expected 18 numbers (3 vertices of x y z r g b), 21 (3 of " +
                           "x y z r g b a) or 27 (3 of x y z w r g b u v), found " +
                           std::to_string(tokens.size()));
    }
    if (list_form == nullptr) {
      list_form = form;
      first_line = line_number;
    } else if (form != list_form) {
      return Result::error(where + "a line of " + std::to_string(tokens.size()) +
                           " numbers, but line " + std::to_string(first_line) + " has " +
                           std::to_string(3 * list_form->per_vertex) +
                           ": a list holds lines of one form");
    }
    Triangle triangle{};
    TriangleExtras triangle_extras{};
    Result s = parser.parse(tokens, *form, &triangle, &triangle_extras);
    if (!s.ok()) {
      return Result::error(where + s.message());
    }
    vertices.insert(vertices.end(), triangle.begin(), triangle.end());
    if (form == &kTextured) {
      extras.insert(extras.end(), triangle_extras.begin(), triangle_extras.end());
    }
    if (form == &kTranslucent) {
      for (const ListVertexExtras& e : triangle_extras) {
        alpha.push_back(e.alpha);
      }
    }
  }
  out->vertices = std::move(vertices);
  out->extras = std::move(extras);
  out->alpha = std::move(alpha);
  return Result();
}

Result parse_triangle_list(std::istream& in, const std::string& name, int subpixel_bits,
                           std::vector<RasterVertex>* out) {
  TriangleList list;
  Result s = parse_triangle_list(in, name, subpixel_bits, &list);
  *out = std::move(list.vertices);
  return s;
}

Result parse_alpha(const std::string& text, const std::string& what, uint8_t* out) {
  ExactDecimal value;
  if (parse_exact_decimal(text, &value) != DecimalError::kOk ||
      compare_with_integer(value, 0) < 0 || compare_with_integer(value, 1) > 0) {
    return Result::error(what + " must be a number in [0, 1], got '" + text + "'");
  }
  if (value.sticky) {
    return Result::error(what + " takes at most " + std::to_string(ExactDecimal::kFractionDigits) +
                         " digits after the point");
  }
  *out = static_cast<uint8_t>(round_half_even_times(value, 255));
  return Result();
}

Result texel_coordinate(int64_t c, uint32_t side, int32_t* out) {
  // |c| < 2^46 / side keeps c * side inside int64; the result must be below 2^31 anyway.
  const int64_t limit = (int64_t{1} << 46) / side;
  if (c <= -limit || c >= limit) {
    return Result::error("texture coordinate times the texture side must lie in (-32768, 32768)");
  }
  // c * side / 2^15, half to even: c * side in units of 2^-31 texel, to 2^-16.
  const int64_t n = c * static_cast<int64_t>(side);
  const int64_t q = n >> 15;                       // floor
  const int64_t r = n & ((int64_t{1} << 15) - 1);  // n - 2^15 q, in [0, 2^15)
  const int64_t half = int64_t{1} << 14;
  const int64_t rounded = r > half || (r == half && (q & 1) != 0) ? q + 1 : q;
  if (rounded <= -(int64_t{1} << 31) || rounded >= (int64_t{1} << 31)) {
    return Result::error("texture coordinate times the texture side must lie in (-32768, 32768)");
  }
  *out = static_cast<int32_t>(rounded);
  return Result();
}

namespace {

/// A read-only stream buffer over a file descriptor, so a list is parsed as it is read.
class FdBuffer : public std::streambuf {
 public:
  explicit FdBuffer(int fd) : fd_(fd) {}
  int error() const { return errno_; }

 protected:
  int_type underflow() override {
    for (;;) {
      const ssize_t n = read(fd_, buffer_.data(), buffer_.size());
      if (n < 0 && errno == EINTR) {
        continue;
      }
      if (n <= 0) {
        errno_ = n < 0 ? errno : 0;
        return traits_type::eof();
      }
      setg(buffer_.data(), buffer_.data(), buffer_.data() + n);
      return traits_type::to_int_type(buffer_[0]);
    }
  }

 private:
  int fd_;
  int errno_ = 0;
  std::array<char, 65536> buffer_{};
};

}  // namespace

Result load_triangle_list(const std::string& path, int subpixel_bits,
                          std::vector<RasterVertex>* out) {
  TriangleList list;
  Result s = load_triangle_list(path, subpixel_bits, &list);
  *out = std::move(list.vertices);
  return s;
}

Result load_triangle_list(const std::string& path, int subpixel_bits, TriangleList* out) {
  out->vertices.clear();
  out->extras.clear();
  out->alpha.clear();
  int fd = -1;
  Result s = host_sim::open_regular_file(path, &fd);  // rejects directories and FIFOs
  if (!s.ok()) {
    return s;
  }
  FdBuffer buffer(fd);
  std::istream in(&buffer);
  s = parse_triangle_list(in, path, subpixel_bits, out);
  const int errnum = buffer.error();
  static_cast<void>(close(fd));
  if (s.ok() && errnum != 0) {
    out->vertices.clear();
    out->extras.clear();
    out->alpha.clear();
    return host_sim::os_error(path, "cannot read", errnum);
  }
  return s;
}

}  // namespace fxr::tools
