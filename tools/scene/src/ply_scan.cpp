#include "ply_scan.hpp"

#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

namespace fxr::scene::detail {
namespace {

/// Buffered bytes of a stream, with the offset for messages.
class Cursor {
 public:
  explicit Cursor(std::istream& in) : in_(in), buffer_(1u << 16) {}

  /// The next byte, or -1 at the end.
  int get() {
    if (pos_ == end_ && !fill()) {
      return -1;
    }
    ++offset_;
    return static_cast<unsigned char>(buffer_[pos_++]);
  }
  /// The next `n` bytes into `out`, or false at the end.
  bool read(unsigned char* out, size_t n) {
    for (size_t k = 0; k < n; ++k) {
      const int c = get();
      if (c < 0) {
        return false;
      }
      out[k] = static_cast<unsigned char>(c);
    }
    return true;
  }
  /// Skip `n` bytes; false if the stream ends first.
  bool skip(uint64_t n) {
    while (n > 0) {
      if (pos_ == end_ && !fill()) {
        return false;
      }
      const uint64_t step = std::min<uint64_t>(n, end_ - pos_);
      pos_ += static_cast<size_t>(step);
      offset_ += step;
      n -= step;
    }
    return true;
  }
  uint64_t offset() const { return offset_; }

 private:
  bool fill() {
    const std::streamsize got =
        in_.rdbuf()->sgetn(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    pos_ = 0;
    end_ = got > 0 ? static_cast<size_t>(got) : 0;
    return end_ > 0;
  }

  std::istream& in_;
  std::vector<char> buffer_;
  size_t pos_ = 0;
  size_t end_ = 0;
  uint64_t offset_ = 0;
};

enum class Kind { kInt, kUint, kFloat };

struct Type {
  int size = 0;
  Kind kind = Kind::kInt;
};

bool find_type(const std::string& name, Type* type) {
  static const std::map<std::string, Type> kTypes = {
      {"char", {1, Kind::kInt}},     {"uchar", {1, Kind::kUint}},   {"short", {2, Kind::kInt}},
      {"ushort", {2, Kind::kUint}},  {"int", {4, Kind::kInt}},      {"uint", {4, Kind::kUint}},
      {"float", {4, Kind::kFloat}},  {"double", {8, Kind::kFloat}}, {"int8", {1, Kind::kInt}},
      {"uint8", {1, Kind::kUint}},   {"int16", {2, Kind::kInt}},    {"uint16", {2, Kind::kUint}},
      {"int32", {4, Kind::kInt}},    {"uint32", {4, Kind::kUint}},  {"float32", {4, Kind::kFloat}},
      {"float64", {8, Kind::kFloat}}};
  const auto it = kTypes.find(name);
  if (it == kTypes.end()) {
    return false;
  }
  *type = it->second;
  return true;
}

struct Property {
  std::string name;
  bool list = false;
  Type count;  ///< lists only
  Type value;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

enum class Format { kAscii, kLittleEndian, kBigEndian };

struct Header {
  Format format = Format::kAscii;
  std::vector<Element> elements;
};

/// The header, strictly: "ply", then only format, comment, obj_info, element NAME COUNT and
/// property [list TYPE] TYPE NAME lines, then "end_header" (assimp 5.2's reader can loop
/// forever on a malformed header, e.g. one without end_header).
std::string parse_header(Cursor* in, Header* header) {
  bool have_format = false;
  for (int n = 1;; ++n) {
    std::string line;
    for (int c = in->get(); c != '\n'; c = in->get()) {
      if (c < 0 || in->offset() > kMaxPlyHeaderBytes) {
        return "the PLY header has no end_header line in its first " +
               std::to_string(kMaxPlyHeaderBytes) + " bytes";
      }
      line.push_back(static_cast<char>(c));
    }
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) {
      w.push_back(word);
    }
    const std::string where = "PLY header line " + std::to_string(n);
    if (n == 1) {
      if (line != "ply") {
        return "not a PLY file (the first line must be \"ply\")";
      }
      continue;
    }
    if (w.empty()) {
      return where + " is empty";
    }
    if (w[0] == "end_header" && w.size() == 1) {
      return have_format ? "" : "the PLY header has no format line";
    }
    std::string malformed = where + " is malformed: '" + line.substr(0, 60) + "'";
    if (w[0] == "comment" || w[0] == "obj_info") {
      continue;
    }
    if (w[0] == "format" && w.size() == 3) {
      if (w[1] == "ascii") {
        header->format = Format::kAscii;
      } else if (w[1] == "binary_little_endian") {
        header->format = Format::kLittleEndian;
      } else if (w[1] == "binary_big_endian") {
        header->format = Format::kBigEndian;
      } else {
        return where + ": unknown PLY format '" + w[1].substr(0, 40) + "'";
      }
      have_format = true;
      continue;
    }
    if (w[0] == "element") {
      if (w.size() != 3 || w[2].empty() ||
          w[2].find_first_not_of("0123456789") != std::string::npos || w[2].size() > 9) {
        return malformed;
      }
      header->elements.push_back(Element{w[1], std::stoull(w[2]), {}});
      continue;
    }
    if (w[0] == "property") {
      Property p;
      const bool scalar = w.size() == 3 && find_type(w[1], &p.value);
      const bool list =
          w.size() == 5 && w[1] == "list" && find_type(w[2], &p.count) && find_type(w[3], &p.value);
      if (!scalar && !list) {
        return malformed;
      }
      if (header->elements.empty()) {
        return where + ": a property before any element";
      }
      if (list && p.count.kind == Kind::kFloat) {
        return where + ": a list's count must have an integer type, not " + w[2];
      }
      p.list = list;
      p.name = w.back();
      header->elements.back().properties.push_back(p);
      continue;
    }
    return malformed;
  }
}

/// Reads the body's values one at a time, ASCII or binary.
class ValueReader {
 public:
  ValueReader(Cursor* in, Format format) : in_(in), format_(format) {}

  /// Read one value of `type`; *value is its number when `want` (else it is only skipped).
  /// Returns an empty string or what is wrong.
  std::string next(const Type& type, bool want, double* value) {
    if (format_ != Format::kAscii) {
      if (!want) {
        return in_->skip(static_cast<uint64_t>(type.size)) ? "" : end_message();
      }
      std::array<unsigned char, 8> bytes{};
      if (!in_->read(bytes.data(), static_cast<size_t>(type.size))) {
        return end_message();
      }
      *value = decode(bytes.data(), type);
      return "";
    }
    std::array<char, kMaxPlyTokenBytes + 1> token{};
    size_t length = 0;
    int c = in_->get();
    while (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f') {
      c = in_->get();
    }
    while (c >= 0 && !(c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f')) {
      if (length == kMaxPlyTokenBytes) {
        return "a value of more than " + std::to_string(kMaxPlyTokenBytes) +
               " characters at byte offset " + std::to_string(in_->offset());
      }
      token[length++] = static_cast<char>(c);
      c = in_->get();
    }
    if (length == 0) {
      return end_message();
    }
    if (want) {
      token[length] = '\0';
      char* end = nullptr;
      *value = std::strtod(token.data(), &end);
      if (end != token.data() + length) {
        return "'" + std::string(token.data(), length) + "' is not a number (byte offset " +
               std::to_string(in_->offset()) + ")";
      }
    }
    return "";
  }

  /// What follows the last element: an empty string if nothing (ASCII: only blanks).
  std::string rest() {
    for (int c = in_->get(); c >= 0; c = in_->get()) {
      if (format_ != Format::kAscii ||
          !(c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f')) {
        return "the body holds more than its header declares (byte offset " +
               std::to_string(in_->offset() - 1) + " is past the last element)";
      }
    }
    return "";
  }

 private:
  std::string end_message() const {
    return "the body ends before the values its header declares (at byte offset " +
           std::to_string(in_->offset()) + ")";
  }

  double decode(const unsigned char* b, const Type& type) const {
    uint64_t bits = 0;
    for (int k = 0; k < type.size; ++k) {
      const int from = format_ == Format::kLittleEndian ? type.size - 1 - k : k;
      bits = (bits << 8) | b[from];
    }
    if (type.kind == Kind::kFloat) {
      if (type.size == 4) {
        float f = 0;
        const auto u = static_cast<uint32_t>(bits);
        std::memcpy(&f, &u, 4);
        return f;
      }
      double d = 0;
      std::memcpy(&d, &bits, 8);
      return d;
    }
    if (type.kind == Kind::kUint) {
      return static_cast<double>(bits);
    }
    const int shift = 64 - 8 * type.size;
    return static_cast<double>(static_cast<int64_t>(bits << shift) >> shift);
  }

  Cursor* in_;
  Format format_;
};

bool is_integer(double v) {
  return v > -9.2e18 && v < 9.2e18 && v == static_cast<double>(static_cast<int64_t>(v));
}

/// A value for a message: "-3", "1.5", "4294967296".
std::string number_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

std::string scan_ply(std::istream& stream, uint64_t max_triangles, PlyScan* scan) {
  Cursor in(stream);
  Header header;
  std::string problem = parse_header(&in, &header);
  if (!problem.empty()) {
    return problem;
  }
  bool has_faces = false;
  for (const Element& e : header.elements) {
    has_faces = has_faces || e.name == "face";
    scan->has_strips = scan->has_strips || e.name == "tristrips";
  }
  if (has_faces && scan->has_strips) {
    return "a PLY file with both faces and triangle strips is not supported";
  }
  // What assimp would drop without a word is refused: other elements, a vertex without a
  // coordinate, faces or strips without their index lists.
  for (const Element& e : header.elements) {
    if (e.name != "vertex" && e.name != "face" && e.name != "tristrips") {
      return "element '" + e.name.substr(0, 40) +
             "' is not supported (fxr reads vertex, face and tristrips)";
    }
    for (const char* needed : {"x", "y", "z"}) {
      bool found = false;
      for (const Property& p : e.properties) {
        found = found || (p.name == needed && !p.list);
      }
      if (e.name == "vertex" && !found) {
        return std::string("the vertex element has no ") + needed + " property";
      }
    }
    bool indices = false;
    for (const Property& p : e.properties) {
      indices = indices || (p.list && (p.name == "vertex_indices" || p.name == "vertex_index"));
    }
    if (e.name != "vertex" && !indices) {
      return "the " + e.name + " element has no vertex_indices list";
    }
  }
  ValueReader values(&in, header.format);
  uint64_t strip_triangles = 0;
  for (const Element& e : header.elements) {
    const bool vertex = e.name == "vertex";
    const bool face = e.name == "face";
    const bool strips = e.name == "tristrips";
    if (vertex) {
      scan->vertices += e.count;
    }
    if (face) {
      scan->faces += e.count;
    }
    const bool keep_positions = vertex && scan->has_strips;
    int axis_of[3] = {-1, -1, -1};  // property index of x, y, z
    for (size_t p = 0; p < e.properties.size(); ++p) {
      for (int axis = 0; axis < 3; ++axis) {
        if (e.properties[p].name == std::string(1, static_cast<char>('x' + axis)) &&
            !e.properties[p].list) {
          axis_of[axis] = static_cast<int>(p);
        }
      }
    }
    for (uint64_t i = 0; i < e.count; ++i) {
      std::array<double, 3> position{};
      for (size_t p = 0; p < e.properties.size(); ++p) {
        const Property& prop = e.properties[p];
        // Built only for a message: "face 12".
        const auto item = [&e, i] { return e.name + " " + std::to_string(i); };
        double value = 0;
        if (!prop.list) {
          const bool want = keep_positions && (static_cast<int>(p) == axis_of[0] ||
                                               static_cast<int>(p) == axis_of[1] ||
                                               static_cast<int>(p) == axis_of[2]);
          problem = values.next(prop.value, want, &value);
          if (!problem.empty()) {
            return item().append(": ").append(problem);
          }
          for (int axis = 0; axis < 3; ++axis) {
            position[static_cast<size_t>(axis)] =
                static_cast<int>(p) == axis_of[axis] ? value : position[static_cast<size_t>(axis)];
          }
          continue;
        }
        double count = 0;
        problem = values.next(prop.count, true, &count);
        if (!problem.empty()) {
          return item().append(": ").append(problem);
        }
        if (!(count >= 0 && count <= 4294967295.0 && is_integer(count))) {
          return item() + ": the list count " + number_text(count) +
                 " is not an integer in [0, 4294967295]";
        }
        const auto n = static_cast<uint64_t>(count);
        const bool indices = prop.name == "vertex_indices" || prop.name == "vertex_index";
        if (face && indices && n >= 3) {
          scan->face_triangles += n - 2;
        }
        const bool want = strips && indices;
        if (header.format != Format::kAscii && !want) {
          // Skipped whole: a count of 0xFFFFFFFF ends here instead of in an allocation.
          if (!in.skip(n * static_cast<uint64_t>(prop.value.size))) {
            return item() + ": a list of " + std::to_string(n) +
                   " values runs past the end of the file";
          }
          continue;
        }
        // A strip: (0 1 2), (2 1 3), (2 3 4), ... (odd triangles turned), -1 restarts.
        uint64_t run = 0;
        uint32_t a = 0;
        uint32_t b = 0;
        for (uint64_t k = 0; k < n; ++k) {
          problem = values.next(prop.value, want, &value);
          if (!problem.empty()) {
            return item().append(": a list of " + std::to_string(n) + " values: ").append(problem);
          }
          if (!want) {
            continue;
          }
          if (value == -1) {
            run = 0;
            continue;
          }
          if (!(value >= 0 && value < 4294967296.0 && is_integer(value))) {
            return item() + ": vertex index " + number_text(value) + " is not valid";
          }
          const auto c = static_cast<uint32_t>(value);
          if (run >= 2 && a != b && b != c && a != c) {  // degenerate joints are dropped
            ++strip_triangles;
            if (strip_triangles <= max_triangles) {
              scan->strip_triangles.push_back(run % 2 == 0 ? std::array<uint32_t, 3>{a, b, c}
                                                           : std::array<uint32_t, 3>{b, a, c});
            }
          }
          a = b;
          b = c;
          ++run;
        }
      }
      if (keep_positions) {
        scan->positions.push_back(position);
      }
    }
  }
  problem = values.rest();
  if (!problem.empty()) {
    return problem;
  }
  const uint64_t triangles = scan->face_triangles + strip_triangles;
  if (triangles > max_triangles) {
    return std::to_string(triangles) + " triangles exceed the triangle budget of " +
           std::to_string(max_triangles);
  }
  for (const auto& t : scan->strip_triangles) {
    for (uint32_t index : t) {
      if (index >= scan->positions.size()) {
        return "vertex index " + std::to_string(index) + " of a triangle strip is out of range " +
               "(the mesh has " + std::to_string(scan->positions.size()) + " vertices)";
      }
    }
  }
  if (scan->has_strips && strip_triangles == 0) {
    return "no triangles";
  }
  return "";
}

std::string ply_from_strips(const PlyScan& scan) {
  std::ostringstream out;
  out.precision(17);
  out << "ply\nformat ascii 1.0\nelement vertex " << scan.positions.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
      << scan.strip_triangles.size() << "\nproperty list uchar uint vertex_indices\nend_header\n";
  for (const auto& p : scan.positions) {
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  for (const auto& t : scan.strip_triangles) {
    out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  }
  return out.str();
}

namespace {

bool is_blank(int c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/// The first word of each line and the count of words on it, without storing the line.
class LineWords {
 public:
  explicit LineWords(Cursor* in) : in_(in) {}

  /// Reads one line; false at the end of the stream. *first holds at most 32 characters.
  bool next(std::string* first, uint64_t* words) {
    first->clear();
    *words = 0;
    int c = in_->get();
    if (c < 0) {
      return false;
    }
    bool in_word = false;
    for (; c >= 0 && c != '\n'; c = in_->get()) {
      if (is_blank(c)) {
        in_word = false;
        continue;
      }
      if (!in_word) {
        ++*words;
        in_word = true;
      }
      if (*words == 1 && first->size() < 32) {
        first->push_back(static_cast<char>(c));
      }
    }
    return true;
  }
  uint64_t offset() const { return in_->offset(); }

 private:
  Cursor* in_;
};

}  // namespace

std::string scan_obj(std::istream& stream, uint64_t* triangles) {
  static const std::set<std::string> kRead = {"v", "vt", "vn", "vp", "f", "l", "p", "o", "g", "s"};
  static const std::set<std::string> kIgnored = {
      "mtllib",   "usemtl",   "usemap", "maplib", "mg",         "lod",      "bevel",
      "c_interp", "d_interp", "ctech",  "stech",  "shadow_obj", "trace_obj"};
  static const std::set<std::string> kFreeForm = {"cstype", "deg",  "bmat", "step", "curv",
                                                  "curv2",  "surf", "parm", "trim", "hole",
                                                  "scrv",   "sp",   "end",  "con"};
  Cursor in(stream);
  LineWords lines(&in);
  std::string first;
  uint64_t words = 0;
  *triangles = 0;
  for (uint64_t n = 1; lines.next(&first, &words); ++n) {
    if (words == 0 || first[0] == '#') {
      continue;
    }
    if (first == "f" && words >= 4) {
      *triangles += words - 3;  // n - 2 triangles for the n indices after "f"
    }
    if (kRead.count(first) != 0 || kIgnored.count(first) != 0) {
      continue;
    }
    std::string shown;
    for (char c : first) {
      shown.push_back(c >= 0x20 && c < 0x7f ? c : '?');
    }
    if (kFreeForm.count(first) != 0) {
      return "line " + std::to_string(n) + ": '" + shown +
             "' (free-form geometry) is not supported: only polygons, lines and points";
    }
    return "line " + std::to_string(n) + ": unknown OBJ statement '" + shown + "'";
  }
  return "";
}

bool count_stl_triangles(std::istream& stream, uint64_t* triangles) {
  Cursor in(stream);
  std::array<unsigned char, 84> head{};
  size_t got = 0;
  for (int c = 0; got < head.size() && (c = in.get()) >= 0;) {
    head[got++] = static_cast<unsigned char>(c);
  }
  const uint64_t count = uint64_t{head[80]} | uint64_t{head[81]} << 8 | uint64_t{head[82]} << 16 |
                         uint64_t{head[83]} << 24;
  // The ASCII facets, counted while the size is measured.
  uint64_t facets = 0;
  const bool ascii = got >= 5 && std::memcmp(head.data(), "solid", 5) == 0;
  std::string word;
  bool line_start = true;
  auto take = [&](int c) {
    if (c == '\n') {
      line_start = true;
      word.clear();
    } else if (is_blank(c)) {
      if (!word.empty()) {
        facets += word == "facet" ? 1 : 0;
        line_start = false;
        word.clear();
      }
    } else if (line_start && word.size() < 8) {
      word.push_back(static_cast<char>(c));
    }
  };
  for (size_t k = 0; ascii && k < got; ++k) {
    take(head[k]);
  }
  for (int c = in.get(); c >= 0; c = in.get()) {
    if (ascii) {
      take(c);
    }
  }
  if (got == head.size() && in.offset() == 84 + 50 * count) {
    *triangles = count;
    return true;
  }
  *triangles = facets;
  return ascii;
}

}  // namespace fxr::scene::detail
