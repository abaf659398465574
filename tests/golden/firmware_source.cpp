#include "firmware_source.hpp"

#include <map>
#include <sstream>

#include "fxr/scene/fixed_scene.hpp"

namespace fxr::golden {
namespace {

const char* light_type(LightType t) {
  switch (t) {
    case LightType::kPoint:
      return "fxr::LightType::kPoint";
    case LightType::kSpot:
      return "fxr::LightType::kSpot";
    default:
      return "fxr::LightType::kDirectional";
  }
}

const char* shade_model(ShadeModel s) {
  switch (s) {
    case ShadeModel::kFlat:
      return "fxr::ShadeModel::kFlat";
    case ShadeModel::kPhong:
      return "fxr::ShadeModel::kPhong";
    default:
      return "fxr::ShadeModel::kGouraud";
  }
}

template <class V>
std::string vec3(const V& v) {
  return "{" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + "}";
}

std::string triple(const int32_t (&v)[3]) {
  return "{" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]) +
         "}";
}

std::string mat4(const Mat4& m) {
  std::string s = "fxr::Mat4{{";
  for (int r = 0; r < 4; ++r) {
    s += r == 0 ? "{" : ", {";
    for (int c = 0; c < 4; ++c) {
      s += (c == 0 ? "" : ", ") + std::to_string(m.m[r][c]);
    }
    s += "}";
  }
  return s + "}}";
}

/// The arrays of one mesh under `name`; eight values a line.
std::string mesh_arrays(const scene::FixedMesh& m, const std::string& name) {
  std::ostringstream s;
  auto list = [&s](const auto& values, auto fmt) {
    size_t i = 0;
    for (const auto& v : values) {
      s << (i % 8 == 0 ? "\n    " : " ") << fmt(v) << ",";
      ++i;
    }
    s << "\n};\n";
  };
  s << "constexpr fxr::Vec3 " << name << "_positions[] = {";
  list(m.positions, [](const Vec3& v) { return vec3(v); });
  s << "constexpr fxr::Unit3 " << name << "_normals[] = {";
  list(m.normals, [](const Unit3& v) { return vec3(v); });
  s << "constexpr uint16_t " << name << "_indices[] = {";
  list(m.indices, [](uint16_t i) { return std::to_string(i); });
  if (!m.colours.empty()) {
    s << "constexpr uint8_t " << name << "_colors[] = {";
    list(m.colours, [](uint8_t c) { return std::to_string(c); });
  }
  return s.str();
}

}  // namespace

bool write_firmware_source(const std::vector<Entry>& entries, const std::string& dir,
                           std::ostream& out, std::string* error) {
  std::ostringstream body;
  std::map<std::string, std::string> meshes;  // arrays text (named "@") -> name
  std::ostringstream table;
  for (size_t e = 0; e < entries.size(); ++e) {
    const Entry& entry = entries[e];
    scene::Scene desc;
    scene::FixedScene fixed;
    if (!load_entry_scene(dir, entry, &desc, error) || !fixed.load(desc, error)) {
      *error = entry.name + ": " + *error;
      return false;
    }
    // CompiledObject has no blend yet: refuse a translucent object, never draw it opaque.
    if (scene::first_translucent_object(desc)) {
      *error = entry.name + ": a translucent object (the firmware tables hold opaque ones)";
      return false;
    }
    scene::FramePlan plan;
    fixed.plan_frame(entry.frame, &plan);
    const std::string p = "e" + std::to_string(e);
    body << "\n// " << entry.name << ": " << entry.scene << " frame " << entry.frame << "\n";
    // The lights and the lighting model only where an object is lit (an unused constant is an
    // error under clang's -Wunused-const-variable).
    bool any_lit = false;
    for (const MeshDraw& d : plan.draws) {
      any_lit = any_lit || d.lighting != nullptr;
    }
    if (any_lit && !plan.lights.empty()) {
      body << "constexpr fxr::Light " << p << "_lights[] = {\n";
      for (const Light& l : plan.lights) {
        body << "    {" << light_type(l.type) << ", " << vec3(l.to_light) << ", "
             << vec3(l.position) << ", " << vec3(l.spot_direction) << ", " << l.spot_cos_cutoff
             << ", " << l.spot_falloff << ", " << triple(l.intensity) << "},\n";
      }
      body << "};\n";
    }
    const LightingModel& lm = plan.lighting;
    if (any_lit) {
      body << "constexpr fxr::LightingModel " << p << "_lighting{"
           << (plan.lights.empty() ? std::string("nullptr") : p + "_lights") << ", "
           << lm.light_count << ", " << triple(lm.ambient_intensity) << ", "
           << (lm.specular == SpecularModel::kBlinn ? "fxr::SpecularModel::kBlinn"
                                                    : "fxr::SpecularModel::kPhong")
           << ", " << (lm.viewer_at_infinity ? "true" : "false") << "};\n";
    }
    std::ostringstream objects;
    uint32_t vertices = 0;
    for (size_t o = 0; o < fixed.objects().size(); ++o) {
      const scene::FixedObject& obj = fixed.objects()[o];
      const std::string arrays = mesh_arrays(obj.mesh, "@");
      auto found = meshes.find(arrays);
      if (found == meshes.end()) {
        const std::string name = "mesh" + std::to_string(meshes.size());
        found = meshes.emplace(arrays, name).first;
        std::string text = arrays;
        for (size_t at = text.find('@'); at != std::string::npos; at = text.find('@', at)) {
          text.replace(at, 1, name);
        }
        body << text;
      }
      const std::string& mesh = found->second;
      const Material& m = obj.material;
      const std::string mat = p + "_material" + std::to_string(o);
      const MeshDraw& d = plan.draws[o];
      if (d.material != nullptr) {  // none for an unlit (vertex-coloured) object
        body << "constexpr fxr::Material " << mat << "{" << triple(m.ambient) << ", "
             << triple(m.diffuse) << ", " << triple(m.specular) << ", " << m.shininess << "};\n";
      }
      const MeshView v = obj.mesh.view();
      objects << "    {fxr::MeshView{" << mesh << "_positions, " << mesh << "_normals, "
              << v.vertex_count << ", " << mesh << "_indices, " << v.triangle_count
              << (v.colors != nullptr ? ", " + mesh + "_colors" : std::string()) << "},\n"
              << "     fxr::MeshDraw{" << mat4(d.model_view) << ",\n                   "
              << mat4(d.projection) << ",\n                   "
              << (d.lighting != nullptr ? "&" + p + "_lighting" : std::string("nullptr")) << ", "
              << (d.material != nullptr ? "&" + mat : std::string("nullptr")) << ", "
              << shade_model(d.shade) << ", " << (d.cull_back_faces ? "true" : "false") << ", "
              << (d.perspective_correct ? "true" : "false") << "}},\n";
      vertices += v.vertex_count;
    }
    if (vertices > kFirmwareMaxVertices) {
      *error = entry.name + ": " + std::to_string(vertices) +
               " vertices, more than the firmware's " + std::to_string(kFirmwareMaxVertices);
      return false;
    }
    if (fixed.objects().empty()) {
      *error = entry.name + ": a golden scene needs at least one object";
      return false;
    }
    body << "constexpr fxr::app::CompiledObject " << p << "_objects[] = {\n"
         << objects.str() << "};\n";
    const auto& bg = desc.clear_colour;
    table << "    {\"" << entry.name << "\", " << desc.width << ", " << desc.height << ", {"
          << int{bg[0]} << ", " << int{bg[1]} << ", " << int{bg[2]} << "}, " << p << "_objects, "
          << fixed.objects().size() << ", " << vertices << "},\n";
  }
  out << "// Generated by `fxr_golden firmware-source` from tests/golden/manifest.txt: do not\n"
         "// edit. Every object is constexpr, so it lies in flash and needs no start-up code.\n"
         "#include \"golden_frames.hpp\"\n\nnamespace {\n"
      << body.str() << "\nconstexpr fxr::app::CompiledFrame kFrames[] = {\n"
      << table.str() << "};\n\n}  // namespace\n\n"
      << "const fxr::app::CompiledFrame* fxr::boards::golden_frames(uint32_t* count) {\n"
      << "  *count = " << entries.size() << ";\n  return kFrames;\n}\n";
  return true;
}

}  // namespace fxr::golden
