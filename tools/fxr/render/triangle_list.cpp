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

constexpr int kNumbersPerLine = 18;
constexpr int kNumbersPerVertex = 6;
constexpr const char* kFieldNames[kNumbersPerVertex] = {"x", "y", "z", "r", "g", "b"};

/// "v1.z": which vertex and field number `index` (0..17) of a line is.
std::string field_label(int index) {
  return "v" + std::to_string(index / kNumbersPerVertex) + "." +
         kFieldNames[index % kNumbersPerVertex];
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

  Result parse(const std::vector<std::string_view>& tokens, Triangle* out) const {
    if (tokens.size() != kNumbersPerLine) {
      return Result::error("expected 18 numbers (3 vertices of x y z r g b), found " +
                           std::to_string(tokens.size()));
    }
    for (int i = 0; i < kNumbersPerLine; ++i) {
      const auto vertex = static_cast<std::size_t>(i / kNumbersPerVertex);
      Result s = parse_field(tokens[static_cast<std::size_t>(i)], i, &(*out)[vertex]);
      if (!s.ok()) {
        return s;
      }
    }
    return Result();
  }

 private:
  Result parse_field(std::string_view token, int index, RasterVertex* v) const {
    const std::string label = field_label(index) + " = '" + std::string(token) + "'";
    ExactDecimal value;
    switch (parse_exact_decimal(token, &value)) {
      case DecimalError::kOk:
        break;
      case DecimalError::kNanOrInfinity:
        return Result::error(label + ": NaN and infinity are not allowed");
      case DecimalError::kNotANumber:
        return Result::error(label + " is not a number");
    }
    switch (index % kNumbersPerVertex) {
      case 0:
        return snap_position(value, label, &v->x);
      case 1:
        return snap_position(value, label, &v->y);
      case 2:
        return convert_depth(value, label, v);
      default:
        return convert_channel(value, label, index % kNumbersPerVertex - 3, v);
    }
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
                           std::vector<RasterVertex>* out) {
  out->clear();
  if (subpixel_bits < 4 || subpixel_bits > 8) {
    return Result::error("subpixel bits must be 4..8, got " + std::to_string(subpixel_bits));
  }
  const LineParser parser(subpixel_bits);
  std::vector<RasterVertex> vertices;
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
    Triangle triangle{};
    Result s = parser.parse(tokens, &triangle);
    if (!s.ok()) {
      return Result::error(name + ":" + std::to_string(line_number) + ": " + s.message());
    }
    vertices.insert(vertices.end(), triangle.begin(), triangle.end());
  }
  *out = std::move(vertices);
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
  out->clear();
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
    out->clear();
    return host_sim::os_error(path, "cannot read", errnum);
  }
  return s;
}

}  // namespace fxr::tools
