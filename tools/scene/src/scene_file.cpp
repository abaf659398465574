#include "fxr/scene/scene_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "fxr/lighting.hpp"
#include "fxr/scene/colour_models.hpp"
#include "fxr/scene/mesh_placement.hpp"

namespace fxr::scene {
namespace {

using nlohmann::json;

constexpr double kMaxCoordinate = 16384;  // FixedScene's bound on positions (Q16.16)
constexpr double kMaxCoefficient = 16;    // the core's bound on intensities and k_a, k_d, k_s
constexpr uint64_t kMaxMeshVertices = 65535;
static_assert(kMaxSceneLights == LightingCache::kLights, "the lights the core caches");

/// Thrown inside the parser, caught by parse_scene_text: `path` is the JSON path of the value.
struct FormatError {
  std::string path;
  std::string message;
};

[[noreturn]] void fail_at(const std::string& path, const std::string& message) {
  throw FormatError{path, message};
}

std::string member_path(const std::string& parent, const std::string& key) {
  // A key that is not a plain name is quoted as JSON, so messages stay on one line.
  const bool plain = !key.empty() && std::all_of(key.begin(), key.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '_' || c == '-';
  });
  const std::string shown = plain ? key : json(key).dump();
  return parent.empty() ? shown : parent + "." + shown;
}

std::string element_path(const std::string& parent, size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// An interval for a number, written as the message shows it: "(0, 180)", "[0, 16]".
struct Range {
  double low;
  double high;
  bool low_open;
  bool high_open;
  bool contains(double v) const {
    return (low_open ? v > low : v >= low) && (high_open ? v < high : v <= high);
  }
  std::string text() const {
    return std::string(low_open ? "(" : "[") + format_number(low) + ", " + format_number(high) +
           (high_open ? ")" : "]");
  }
};

constexpr Range kAnyCoordinate{-kMaxCoordinate, kMaxCoordinate, true, true};
constexpr Range kCoefficient{0, kMaxCoefficient, false, false};
constexpr Range kPositiveSize{0, kMaxCoordinate, true, false};

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

double number_value(const json& j, const std::string& path, const Range& range) {
  if (!j.is_number()) {
    fail_at(path, "expected a number");
  }
  const double v = j.get<double>();
  if (!std::isfinite(v) || !range.contains(v)) {
    fail_at(path, "expected a number in " + range.text() + ", got " + j.dump());
  }
  return v;
}

int64_t integer_value(const json& j, const std::string& path, int64_t low, int64_t high) {
  const std::string expected =
      "expected an integer in " + std::to_string(low) + ".." + std::to_string(high);
  if (!j.is_number()) {
    fail_at(path, expected);
  }
  if (j.is_number_unsigned()) {
    const auto u = j.get<uint64_t>();
    if (u > static_cast<uint64_t>(high) || static_cast<int64_t>(u) < low) {
      fail_at(path, expected + ", got " + j.dump());
    }
    return static_cast<int64_t>(u);
  }
  if (j.is_number_float()) {
    const double d = j.get<double>();
    // 3.0 is the integer 3 (JSON does not tell them apart); 3.5 is not an integer.
    if (!(d >= static_cast<double>(low) && d <= static_cast<double>(high)) || d != std::floor(d)) {
      fail_at(path, expected + ", got " + j.dump());
    }
    return static_cast<int64_t>(d);
  }
  const auto v = j.get<int64_t>();
  if (v < low || v > high) {
    fail_at(path, expected + ", got " + j.dump());
  }
  return v;
}

bool bool_value(const json& j, const std::string& path) {
  if (!j.is_boolean()) {
    fail_at(path, "expected true or false");
  }
  return j.get<bool>();
}

std::string string_value(const json& j, const std::string& path) {
  if (!j.is_string()) {
    fail_at(path, "expected a string");
  }
  return j.get<std::string>();
}

/// One of `choices`, by name; the index into the list.
size_t choice_value(const json& j, const std::string& path,
                    std::initializer_list<const char*> choices) {
  std::string list;
  for (const char* c : choices) {
    list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
  }
  if (!j.is_string()) {
    fail_at(path, "expected one of " + list);
  }
  const std::string s = j.get<std::string>();
  size_t i = 0;
  for (const char* c : choices) {
    if (s == c) {
      return i;
    }
    ++i;
  }
  fail_at(path, "expected one of " + list + ", got " + j.dump());
}

Vec3d vec3_value(const json& j, const std::string& path, const Range& range) {
  const std::string expected = "expected an array of 3 numbers";
  if (!j.is_array() || j.size() != 3) {
    fail_at(path, expected);
  }
  Vec3d v{};
  for (size_t i = 0; i < 3; ++i) {
    if (!j[i].is_number()) {
      fail_at(path, expected);
    }
    v[i] = j[i].get<double>();
    if (!std::isfinite(v[i]) || !range.contains(v[i])) {
      fail_at(element_path(path, i),
              "expected a number in " + range.text() + ", got " + j[i].dump());
    }
  }
  return v;
}

Vec3d direction_value(const json& j, const std::string& path) {
  const Vec3d v = vec3_value(j, path, kAnyCoordinate);
  if (v[0] == 0 && v[1] == 0 && v[2] == 0) {
    fail_at(path, "expected a non-zero direction");
  }
  return v;
}

const json* colour_value(const json& j, const std::string& path, std::string* rgb_path,
                         Rgbd* converted);

/// An object's members, checked against the keys it may have.
class ObjectReader {
 public:
  ObjectReader(const json& j, std::string path, std::initializer_list<const char*> allowed)
      : j_(j), path_(std::move(path)) {
    if (!j.is_object()) {
      fail_at(path_, "expected an object");
    }
    for (const auto& item : j.items()) {
      if (std::find_if(allowed.begin(), allowed.end(),
                       [&](const char* k) { return item.key() == k; }) != allowed.end()) {
        continue;
      }
      std::string hint;
      std::string list;
      for (const char* k : allowed) {
        list += (list.empty() ? "" : ", ") + std::string(k);
        if (hint.empty() && edit_distance(item.key(), k) <= 2) {
          hint = std::string(" (did you mean \"") + k + "\"?)";
        }
      }
      fail_at(member_path(path_, item.key()),
              "unknown key" + (hint.empty() ? "; expected one of: " + list : hint));
    }
  }

  const json* find(const char* key) const {
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  const json& require(const char* key) const {
    const json* v = find(key);
    if (v == nullptr) {
      fail_at(path_, std::string("missing key \"") + key + "\"");
    }
    return *v;
  }
  std::string path(const char* key) const { return member_path(path_, key); }
  const std::string& path() const { return path_; }

  void number(const char* key, const Range& range, double* out) const {
    if (const json* v = find(key)) {
      *out = number_value(*v, path(key), range);
    }
  }
  template <class Int>
  void integer(const char* key, int64_t low, int64_t high, Int* out) const {
    if (const json* v = find(key)) {
      *out = static_cast<Int>(integer_value(*v, path(key), low, high));
    }
  }
  void boolean(const char* key, bool* out) const {
    if (const json* v = find(key)) {
      *out = bool_value(*v, path(key));
    }
  }
  void vec3(const char* key, const Range& range, Vec3d* out) const {
    if (const json* v = find(key)) {
      *out = vec3_value(*v, path(key), range);
    }
  }
  void direction(const char* key, Vec3d* out) const {
    if (const json* v = find(key)) {
      *out = direction_value(*v, path(key));
    }
  }
  /// A colour coefficient or intensity: RGB in [0, 16], or a colour model (colour_value).
  void rgb(const char* key, Rgbd* out) const {
    if (const json* v = find(key)) {
      std::string p = path(key);
      Rgbd converted{};
      const json* rgb = colour_value(*v, p, &p, &converted);
      *out = rgb != nullptr ? vec3_value(*rgb, p, kCoefficient) : converted;
    }
  }

 private:
  const json& j_;
  std::string path_;
};

constexpr Range kUnitRange{0, 1, false, false};
constexpr Range kHueRange{0, 360, false, true};

/// The N numbers of a colour model, each in its range.
template <size_t N>
std::array<double, N> model_numbers(const json& j, const std::string& path,
                                    const std::array<Range, N>& ranges) {
  if (!j.is_array() || j.size() != N) {
    fail_at(path, "expected an array of " + std::to_string(N) + " numbers");
  }
  std::array<double, N> v{};
  for (size_t i = 0; i < N; ++i) {
    v[i] = number_value(j[i], element_path(path, i), ranges[i]);
  }
  return v;
}

/// A colour (SCENE_FORMAT.md, "Colours"): an RGB array, {"rgb": [...]}, {"hsv": [h, s, v]},
/// {"cmy": [c, m, y]} or {"cmyk": [c, m, y, k]}. For RGB, returns the array and its path in
/// `rgb_path` (the caller's range and kind apply); else converts to RGB in [0, 1] with the
/// formulas of colour_models.hpp and returns nullptr.
const json* colour_value(const json& j, const std::string& path, std::string* rgb_path,
                         Rgbd* converted) {
  *rgb_path = path;
  if (!j.is_object()) {
    return &j;
  }
  const ObjectReader r(j, path, {"rgb", "hsv", "cmy", "cmyk"});
  if (j.size() != 1) {
    fail_at(path, "expected one colour model: rgb, hsv, cmy or cmyk");
  }
  if (const json* rgb = r.find("rgb")) {
    *rgb_path = r.path("rgb");
    return rgb;
  }
  if (const json* hsv = r.find("hsv")) {
    const auto v = model_numbers<3>(*hsv, r.path("hsv"), {kHueRange, kUnitRange, kUnitRange});
    *converted = hsv_to_rgb(v[0], v[1], v[2]);
  } else if (const json* cmy = r.find("cmy")) {
    const auto v = model_numbers<3>(*cmy, r.path("cmy"), {kUnitRange, kUnitRange, kUnitRange});
    *converted = cmy_to_rgb(v[0], v[1], v[2]);
  } else {
    const auto v = model_numbers<4>(r.require("cmyk"), r.path("cmyk"),
                                    {kUnitRange, kUnitRange, kUnitRange, kUnitRange});
    *converted = cmyk_to_rgb(v[0], v[1], v[2], v[3]);
  }
  return nullptr;
}

const json& array_value(const json& j, const std::string& path) {
  if (!j.is_array()) {
    fail_at(path, "expected an array");
  }
  return j;
}

CameraDesc parse_camera(const json& j, const std::string& path) {
  const ObjectReader r(j, path, {"eye", "target", "up", "fovy", "near", "far"});
  CameraDesc c;
  r.vec3("eye", kAnyCoordinate, &c.eye);
  r.vec3("target", kAnyCoordinate, &c.target);
  r.direction("up", &c.up);
  r.number("fovy", Range{0, 180, true, true}, &c.fovy_degrees);
  r.number("near", Range{0, kMaxCoordinate, true, false}, &c.near_plane);
  r.number("far", Range{0, kMaxCoordinate, true, false}, &c.far_plane);
  if (!(c.far_plane > c.near_plane)) {
    fail_at(r.find("far") != nullptr ? r.path("far") : r.path("near"),
            "far (" + format_number(c.far_plane) + ") must be greater than near (" +
                format_number(c.near_plane) + ")");
  }
  const Vec3d d{c.target[0] - c.eye[0], c.target[1] - c.eye[1], c.target[2] - c.eye[2]};
  if (d[0] == 0 && d[1] == 0 && d[2] == 0) {
    fail_at(path, "eye and target must differ");
  }
  const Vec3d& u = c.up;
  const Vec3d cross{d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2],
                    d[0] * u[1] - d[1] * u[0]};
  if (cross[0] == 0 && cross[1] == 0 && cross[2] == 0) {
    fail_at(r.find("up") != nullptr ? r.path("up") : path,
            "up must not be parallel to the view direction (target - eye)");
  }
  return c;
}

/// An area light's radius (the ray tracer's soft shadows): 0 is a point light.
constexpr Range kLightRadius{0, kMaxCoordinate, false, false};
/// A material's reflection and refraction weights, and its index of refraction.
constexpr Range kWeight{0, 1, false, false};
constexpr Range kIndexOfRefraction{0, kMaxCoordinate, true, false};

LightDesc parse_light(const json& j, const std::string& path) {
  if (!j.is_object()) {
    fail_at(path, "expected an object");
  }
  const auto type_it = j.find("type");
  if (type_it == j.end()) {
    fail_at(path, "missing key \"type\"");
  }
  LightDesc l;
  switch (choice_value(*type_it, member_path(path, "type"), {"directional", "point", "spot"})) {
    case 0: {
      l.type = LightType::kDirectional;
      const ObjectReader r(j, path, {"type", "direction", "intensity"});
      r.direction("direction", &l.direction);
      r.rgb("intensity", &l.intensity);
      break;
    }
    case 1: {
      l.type = LightType::kPoint;
      const ObjectReader r(j, path, {"type", "position", "intensity", "radius"});
      r.vec3("position", kAnyCoordinate, &l.position);
      r.rgb("intensity", &l.intensity);
      r.number("radius", kLightRadius, &l.radius);
      break;
    }
    default: {
      l.type = LightType::kSpot;
      const ObjectReader r(
          j, path, {"type", "position", "direction", "cutoff", "falloff", "intensity", "radius"});
      r.vec3("position", kAnyCoordinate, &l.position);
      r.direction("direction", &l.direction);
      r.number("cutoff", Range{0, 180, true, false}, &l.spot_cutoff_degrees);
      r.integer("falloff", 0, 65535, &l.spot_falloff);
      r.rgb("intensity", &l.intensity);
      r.number("radius", kLightRadius, &l.radius);
      break;
    }
  }
  return l;
}

MaterialDesc parse_material(const json& j, const std::string& path) {
  const ObjectReader r(j, path,
                       {"ambient", "diffuse", "specular", "shininess", "emission", "vertex_colours",
                        "reflectivity", "transmissivity", "ior", "alpha", "blend", "alpha_test"});
  MaterialDesc m;
  r.boolean("vertex_colours", &m.vertex_colours);
  if (m.vertex_colours) {
    for (const char* key : {"ambient", "diffuse", "specular", "shininess", "emission",
                            "reflectivity", "transmissivity", "ior"}) {
      if (r.find(key) != nullptr) {
        fail_at(r.path(key),
                "does not apply to a vertex-coloured material (it is drawn unlit, in the mesh's "
                "vertex colours)");
      }
    }
  }
  r.rgb("ambient", &m.ambient);
  r.rgb("diffuse", &m.diffuse);
  r.rgb("specular", &m.specular);
  r.integer("shininess", 0, 65535, &m.shininess);
  r.rgb("emission", &m.emission);
  r.number("reflectivity", kWeight, &m.reflectivity);
  r.number("transmissivity", kWeight, &m.transmissivity);
  r.number("ior", kIndexOfRefraction, &m.ior);
  r.number("alpha", kWeight, &m.alpha);
  if (const json* blend = r.find("blend")) {
    constexpr BlendMode kModes[] = {BlendMode::kAlpha, BlendMode::kAdd, BlendMode::kMultiply};
    m.blend = kModes[choice_value(*blend, r.path("blend"), {"alpha", "add", "multiply"})];
  }
  r.number("alpha_test", kWeight, &m.alpha_test);
  // 1 - reflectivity - transmissivity is the lit colour's weight: it must not be negative.
  if (m.reflectivity + m.transmissivity > 1) {
    fail_at(r.path("transmissivity"), "reflectivity (" + format_number(m.reflectivity) +
                                          ") + transmissivity (" + format_number(m.transmissivity) +
                                          ") must be at most 1");
  }
  return m;
}

SpinDesc parse_spin(const json& j, const std::string& path) {
  const json& rotations = array_value(j, path);
  if (rotations.size() > 2) {
    fail_at(path, "at most 2 rotations (the first about one axis, then one about another)");
  }
  SpinDesc s;
  for (size_t i = 0; i < rotations.size(); ++i) {
    const std::string p = element_path(path, i);
    const ObjectReader r(rotations[i], p, {"axis", "degrees_per_frame"});
    const char axis = "xyz"[choice_value(r.require("axis"), r.path("axis"), {"x", "y", "z"})];
    double degrees = 0;
    r.number("degrees_per_frame", Range{-360, 360, false, false}, &degrees);
    if (r.find("degrees_per_frame") == nullptr) {
      fail_at(p, "missing key \"degrees_per_frame\"");
    }
    if (i == 0) {
      s.axis_first = axis;
      s.degrees_per_frame_first = degrees;
    } else {
      s.axis_second = axis;
      s.degrees_per_frame_second = degrees;
    }
  }
  return s;
}

/// An object's static placement: "pivot" ([x, y, z] or "centre"), "fit" and "rotation" (at
/// most 3 of {"axis", "degrees"}, applied in order).
MeshPlacement parse_placement(const ObjectReader& r) {
  MeshPlacement m;
  if (const json* pivot = r.find("pivot")) {
    if (pivot->is_string()) {
      if (pivot->get<std::string>() != "centre") {
        fail_at(r.path("pivot"),
                "expected \"centre\" or an array of 3 numbers, got " + pivot->dump());
      }
      m.pivot_at_centre = true;
    } else {
      m.pivot = vec3_value(*pivot, r.path("pivot"), kAnyCoordinate);
    }
  }
  r.number("fit", kPositiveSize, &m.fit);
  if (const json* rotation = r.find("rotation")) {
    const std::string path = r.path("rotation");
    const json& rotations = array_value(*rotation, path);
    if (rotations.size() > 3) {
      fail_at(path, "at most 3 rotations");
    }
    for (size_t i = 0; i < rotations.size(); ++i) {
      const std::string p = element_path(path, i);
      const ObjectReader one(rotations[i], p, {"axis", "degrees"});
      StaticRotation turn;
      turn.axis = "xyz"[choice_value(one.require("axis"), one.path("axis"), {"x", "y", "z"})];
      turn.degrees =
          number_value(one.require("degrees"), one.path("degrees"), Range{-360, 360, false, false});
      m.rotations.push_back(turn);
    }
  }
  return m;
}

/// "segments": [a, b] with a in low_a..65535 and b in low_b..65535.
std::pair<int, int> segment_pair(const ObjectReader& r, std::pair<int, int> fallback, int low_a,
                                 int low_b) {
  const json* v = r.find("segments");
  if (v == nullptr) {
    return fallback;
  }
  const std::string p = r.path("segments");
  if (!v->is_array() || v->size() != 2 || !(*v)[0].is_number() || !(*v)[1].is_number()) {
    fail_at(p, "expected an array of 2 integers");
  }
  return {static_cast<int>(integer_value((*v)[0], element_path(p, 0), low_a, 65535)),
          static_cast<int>(integer_value((*v)[1], element_path(p, 1), low_b, 65535))};
}

/// Checked before the mesh is generated, so a huge request allocates nothing.
void check_vertex_count(uint64_t count, const std::string& path, uint32_t budget) {
  if (count > kMaxMeshVertices) {
    fail_at(path, "the mesh would have " + std::to_string(count) +
                      " vertices, more than the 65535 16-bit indices can address");
  }
  if (count > budget) {
    fail_at(path, "the mesh would have " + std::to_string(count) +
                      " vertices, more than the vertex budget of " + std::to_string(budget));
  }
}

MeshData parse_procedural_mesh(const json& j, const std::string& path, uint32_t max_vertices) {
  if (!j.is_object()) {
    fail_at(path, "expected a mesh file name or an object with a \"type\"");
  }
  const auto type_it = j.find("type");
  if (type_it == j.end()) {
    fail_at(path, "missing key \"type\"");
  }
  const std::string type_path = member_path(path, "type");
  switch (choice_value(*type_it, type_path, {"cube", "plane", "sphere", "icosphere", "torus"})) {
    case 0: {
      const ObjectReader r(j, path, {"type", "size"});
      double size = 1;
      r.number("size", kPositiveSize, &size);
      check_vertex_count(24, path, max_vertices);
      return make_cube(size);
    }
    case 1: {
      const ObjectReader r(j, path, {"type", "width", "depth", "segments"});
      double width = 1;
      double depth = 1;
      r.number("width", kPositiveSize, &width);
      r.number("depth", kPositiveSize, &depth);
      const auto [nx, nz] = segment_pair(r, {1, 1}, 1, 1);
      check_vertex_count(static_cast<uint64_t>(nx + 1) * static_cast<uint64_t>(nz + 1),
                         r.path("segments"), max_vertices);
      return make_plane(width, depth, nx, nz);
    }
    case 2: {
      const ObjectReader r(j, path, {"type", "radius", "segments"});
      double radius = 1;
      r.number("radius", kPositiveSize, &radius);
      const auto [slices, stacks] = segment_pair(r, {32, 16}, 3, 2);
      check_vertex_count(static_cast<uint64_t>(slices + 1) * static_cast<uint64_t>(stacks + 1),
                         r.path("segments"), max_vertices);
      return make_uv_sphere(radius, slices, stacks);
    }
    case 3: {
      const ObjectReader r(j, path, {"type", "radius", "subdivisions"});
      double radius = 1;
      int subdivisions = 2;
      r.number("radius", kPositiveSize, &radius);
      r.integer("subdivisions", 0, 6, &subdivisions);  // 6: 40962 vertices, 7 would be 163842
      check_vertex_count(10 * (uint64_t{1} << (2 * subdivisions)) + 2, r.path("subdivisions"),
                         max_vertices);
      return make_icosphere(radius, subdivisions);
    }
    default: {
      const ObjectReader r(j, path, {"type", "major", "minor", "segments"});
      double major = 1;
      double minor = 0.4;
      r.number("major", kPositiveSize, &major);
      r.number("minor", kPositiveSize, &minor);
      const auto [major_segments, minor_segments] = segment_pair(r, {48, 24}, 3, 3);
      check_vertex_count(
          static_cast<uint64_t>(major_segments) * static_cast<uint64_t>(minor_segments),
          r.path("segments"), max_vertices);
      return make_torus(major, minor, major_segments, minor_segments);
    }
  }
}

struct Context {
  std::string base_dir;
  SceneFileOptions options;
};

ObjectDesc parse_object(const json& j, const std::string& path, const Context& ctx) {
  const ObjectReader r(j, path,
                       {"mesh", "crease_angle", "material", "pivot", "fit", "rotation",
                        "translation", "scale", "spin"});
  ObjectDesc o;
  const json& mesh = r.require("mesh");
  const json* crease = r.find("crease_angle");
  // Read before the mesh, which keeps its colours only for a vertex-coloured material (the
  // material's own checks come after the import).
  const json* material = r.find("material");
  const bool vertex_colours =
      material != nullptr && material->is_object() && material->contains("vertex_colours") &&
      material->at("vertex_colours").is_boolean() && material->at("vertex_colours").get<bool>();
  if (mesh.is_string()) {
    ImportOptions import;
    import.vertex_colours = vertex_colours;
    import.max_vertices = ctx.options.max_vertices;
    import.max_triangles = ctx.options.max_triangles;
    r.number("crease_angle", Range{0, 180, false, false}, &import.crease_angle_degrees);
    std::filesystem::path file(mesh.get<std::string>());
    if (file.empty()) {
      fail_at(r.path("mesh"), "expected a mesh file name, got an empty string");
    }
    if (file.is_relative() && !ctx.base_dir.empty()) {
      file = std::filesystem::path(ctx.base_dir) / file;
    }
    std::string error;
    if (!import_mesh(file.lexically_normal().string(), import, &o.mesh, &error)) {
      fail_at(r.path("mesh"), error);
    }
  } else {
    if (crease != nullptr) {
      fail_at(r.path("crease_angle"),
              "applies to meshes read from files only (procedural meshes have exact normals)");
    }
    if (vertex_colours) {
      fail_at(member_path(r.path("material"), "vertex_colours"),
              "needs a mesh file with vertex colours (procedural meshes have none)");
    }
    o.mesh = parse_procedural_mesh(mesh, r.path("mesh"), ctx.options.max_vertices);
    if (o.mesh.triangle_count() > ctx.options.max_triangles) {
      fail_at(r.path("mesh"), "the mesh has " + std::to_string(o.mesh.triangle_count()) +
                                  " triangles, more than the triangle budget of " +
                                  std::to_string(ctx.options.max_triangles));
    }
  }
  const MeshPlacement placement = parse_placement(r);
  std::string placement_error;
  if (!place_mesh(placement, &o.mesh, &placement_error)) {
    fail_at(path, placement_error);
  }
  if (material != nullptr) {
    o.material = parse_material(*material, r.path("material"));
  }
  r.vec3("translation", kAnyCoordinate, &o.translation);
  r.number("scale", Range{0, 256, true, true}, &o.scale);
  if (const json* s = r.find("spin")) {
    o.spin = parse_spin(*s, r.path("spin"));
  }
  return o;
}

Scene parse_scene(const json& root, const std::string& default_name, const Context& ctx) {
  if (!root.is_object()) {
    fail_at("", "expected a JSON object at the top level");
  }
  const ObjectReader r(root, "",
                       {"version", "name", "width", "height", "camera", "lights",
                        "ambient_intensity", "specular_model", "viewer_at_infinity", "shading",
                        "cull_back_faces", "perspective_correct", "clear_colour", "objects"});
  Scene s;
  int version = 1;
  r.integer("version", 1, 1, &version);
  s.name = default_name;
  if (const json* name = r.find("name")) {
    s.name = string_value(*name, r.path("name"));
  }
  r.integer("width", 1, kMaxFrameSide, &s.width);
  r.integer("height", 1, kMaxFrameSide, &s.height);
  if (const json* c = r.find("camera")) {
    s.camera = parse_camera(*c, r.path("camera"));
  }
  if (const json* lights = r.find("lights")) {
    const json& a = array_value(*lights, r.path("lights"));
    if (a.size() > kMaxSceneLights) {
      fail_at(r.path("lights"), std::to_string(a.size()) + " lights, more than the limit of " +
                                    std::to_string(kMaxSceneLights));
    }
    for (size_t i = 0; i < a.size(); ++i) {
      s.lights.push_back(parse_light(a[i], element_path(r.path("lights"), i)));
    }
  }
  r.rgb("ambient_intensity", &s.ambient_intensity);
  if (const json* m = r.find("specular_model")) {
    s.specular = choice_value(*m, r.path("specular_model"), {"phong", "blinn"}) == 0
                     ? SpecularModel::kPhong
                     : SpecularModel::kBlinn;
  }
  r.boolean("viewer_at_infinity", &s.viewer_at_infinity);
  if (const json* m = r.find("shading")) {
    const int model = choice_value(*m, r.path("shading"), {"flat", "gouraud", "phong"});
    s.shading = model == 0   ? ShadeModel::kFlat
                : model == 1 ? ShadeModel::kGouraud
                             : ShadeModel::kPhong;
  }
  r.boolean("perspective_correct", &s.perspective_correct);
  const std::string translucency = translucency_conflict(s.shading, s.perspective_correct);
  r.boolean("cull_back_faces", &s.cull_back_faces);
  if (const json* colour = r.find("clear_colour")) {
    std::string p;
    Rgbd converted{};
    const json* c = colour_value(*colour, r.path("clear_colour"), &p, &converted);
    if (c != nullptr && (!c->is_array() || c->size() != 3)) {
      fail_at(p, "expected an array of 3 integers in 0..255");
    }
    for (size_t i = 0; i < 3; ++i) {
      s.clear_colour[i] =
          c != nullptr ? static_cast<uint8_t>(integer_value((*c)[i], element_path(p, i), 0, 255))
                       : unit_to_8bit(converted[i]);
    }
  }
  if (const json* objects = r.find("objects")) {
    const json& a = array_value(*objects, r.path("objects"));
    // The scene's budgets bound the whole frame's work and memory, whatever the number of
    // objects; each object is already within the mesh budgets, so the overshoot is bounded.
    uint64_t vertices = 0;
    uint64_t triangles = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string p = element_path(r.path("objects"), i);
      s.objects.push_back(parse_object(a[i], p, ctx));
      if (s.objects.back().material.translucent() && !translucency.empty()) {
        fail_at(member_path(p, "material"), translucency);
      }
      vertices += s.objects.back().mesh.positions.size();
      triangles += s.objects.back().mesh.triangle_count();
      if (vertices > ctx.options.max_scene_vertices) {
        fail_at(p, "the objects so far have " + std::to_string(vertices) +
                       " vertices, more than the scene vertex budget of " +
                       std::to_string(ctx.options.max_scene_vertices));
      }
      if (triangles > ctx.options.max_scene_triangles) {
        fail_at(p, "the objects so far have " + std::to_string(triangles) +
                       " triangles, more than the scene triangle budget of " +
                       std::to_string(ctx.options.max_scene_triangles));
      }
    }
  }
  return s;
}

/// Tracks where the parser is, to report a key that appears twice in one object (nlohmann
/// would silently keep the last one).
class DuplicateKeyCheck {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        frames_.push_back(Frame{false, 0, {}, {}});
        break;
      case json::parse_event_t::array_start:
        frames_.push_back(Frame{true, 0, {}, {}});
        break;
      case json::parse_event_t::key: {
        Frame& top = frames_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second && first_duplicate_.empty()) {
          first_duplicate_ = current_path();
        }
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        next_element();
        break;
      case json::parse_event_t::value:
        next_element();
        break;
    }
    return true;
  }
  /// Path of the first duplicate key, or empty.
  const std::string& first_duplicate() const { return first_duplicate_; }

 private:
  struct Frame {
    bool is_array;
    size_t index;
    std::string key;
    std::set<std::string> keys;
  };
  void next_element() {
    if (!frames_.empty() && frames_.back().is_array) {
      ++frames_.back().index;
    }
  }
  std::string current_path() const {
    std::string path;
    for (const Frame& f : frames_) {
      path = f.is_array ? element_path(path, f.index) : member_path(path, f.key);
    }
    return path;
  }
  std::vector<Frame> frames_;
  std::string first_duplicate_;
};

/// The limits that hold before parsing (scene_file.hpp): size and nesting depth.
std::string shape_problem(const std::string& text) {
  if (text.size() > kMaxSceneFileBytes) {
    return "more than " + std::to_string(kMaxSceneFileBytes) + " bytes, the limit of a scene file";
  }
  int depth = 0;
  bool in_string = false;
  bool escaped = false;
  size_t line = 1;
  size_t column = 0;
  for (const char c : text) {
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
    }
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxSceneJsonDepth) {
        return "line " + std::to_string(line) + ", column " + std::to_string(column) +
               ": arrays and objects nested deeper than " + std::to_string(kMaxSceneJsonDepth) +
               " levels, the limit of a scene file";
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return "";
}

}  // namespace

bool parse_scene_text(const std::string& text, const std::string& source_name,
                      const std::string& base_dir, Scene* scene, std::string* error,
                      const SceneFileOptions& options) {
  const std::string shape = shape_problem(text);
  if (!shape.empty()) {
    *error = source_name + ": " + shape;
    return false;
  }
  json root;
  DuplicateKeyCheck duplicates;
  try {
    root = json::parse(text, std::ref(duplicates));
  } catch (const json::exception& e) {
    // what() is "[json.exception.parse_error.101] parse error at line 3, column 5: ..." or
    // "[json.exception.out_of_range.406] number overflow parsing '1e400'".
    std::string what = e.what();
    const size_t tag_end = what.find("] ");
    *error = source_name + ": " + (tag_end == std::string::npos ? what : what.substr(tag_end + 2));
    return false;
  }
  if (!duplicates.first_duplicate().empty()) {
    *error = source_name + ": " + duplicates.first_duplicate() + ": duplicate key";
    return false;
  }
  try {
    const Context ctx{base_dir, options};
    Scene parsed = parse_scene(root, std::filesystem::path(source_name).stem().string(), ctx);
    *scene = std::move(parsed);
    return true;
  } catch (const FormatError& e) {
    *error = source_name + ": " + (e.path.empty() ? "" : e.path + ": ") + e.message;
    return false;
  } catch (const json::exception& e) {
    *error = source_name + ": " + e.what();  // a check above missed a case: still an error
    return false;
  }
}

bool load_scene_file(const std::string& path, Scene* scene, std::string* error,
                     const SceneFileOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    *error = path + (std::filesystem::exists(path, ec) ? ": not a regular file" : ": no such file");
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in.is_open()) {
    *error = path + ": cannot be opened for reading";
    return false;
  }
  // Read up to the limit and no further (a file can be larger than it claims or grow).
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxSceneFileBytes) {
      *error = path + ": more than " + std::to_string(kMaxSceneFileBytes) +
               " bytes, the limit of a scene file";
      return false;
    }
  }
  if (in.bad()) {
    *error = path + ": cannot be read";
    return false;
  }
  return parse_scene_text(text, path, std::filesystem::path(path).parent_path().string(), scene,
                          error, options);
}

}  // namespace fxr::scene
