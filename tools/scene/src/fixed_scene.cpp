#include "fxr/scene/fixed_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fxr/scene/colour_models.hpp"

namespace fxr::scene {
namespace {

constexpr double kMaxCoordinate = 16384.0;  // |Q16.16 value| kept below 2^30 raw

bool finite3(const Vec3d& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

bool in_range3(const Vec3d& v, double limit) {
  return finite3(v) && std::fabs(v[0]) < limit && std::fabs(v[1]) < limit &&
         std::fabs(v[2]) < limit;
}

Vec3 to_vec3_q16(const Vec3d& v) { return Vec3{to_q16(v[0]), to_q16(v[1]), to_q16(v[2])}; }

Unit3 to_unit(const Vec3d& v) {
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(len > 0) || !std::isfinite(len)) {
    return Unit3{0, 0, 0};
  }
  return Unit3{to_q30(v[0] / len), to_q30(v[1] / len), to_q30(v[2] / len)};
}

Mat4 rotation(char axis, double degrees) {
  // Reduce to [0, 360) in double, then to the core's binary angle, so long animations
  // do not lose precision.
  double d = std::fmod(degrees, 360.0);
  if (d < 0) {
    d += 360.0;
  }
  const Angle a = angle_from_degrees(Q16_16::from_raw(to_q16(d)));
  switch (axis) {
    case 'x':
      return mat4_rotate_x(a);
    case 'z':
      return mat4_rotate_z(a);
    default:
      return mat4_rotate_y(a);
  }
}

Material to_material(const MaterialDesc& m) {
  Material out;
  for (int c = 0; c < 3; ++c) {
    out.ambient[c] = to_q16(m.ambient[static_cast<size_t>(c)]);
    out.diffuse[c] = to_q16(m.diffuse[static_cast<size_t>(c)]);
    out.specular[c] = to_q16(m.specular[static_cast<size_t>(c)]);
  }
  out.shininess = static_cast<uint16_t>(m.shininess);
  return out;
}

bool valid_material(const MaterialDesc& m) {
  for (size_t c = 0; c < 3; ++c) {
    for (double v : {m.ambient[c], m.diffuse[c], m.specular[c]}) {
      if (!std::isfinite(v) || v < 0 || v > 16) {
        return false;
      }
    }
  }
  return m.shininess >= 0 && m.shininess <= 65535;
}

}  // namespace

int32_t to_q16(double v) { return static_cast<int32_t>(std::lround(v * 65536.0)); }
int32_t to_q30(double v) { return static_cast<int32_t>(std::lround(v * 1073741824.0)); }

bool FixedScene::load(const Scene& scene, std::string* error) {
  auto fail = [error](const std::string& message) {
    *error = message;
    return false;
  };
  if (scene.width < 1 || scene.height < 1 || scene.width > kMaxFrameSide ||
      scene.height > kMaxFrameSide) {
    return fail("frame size must be 1..2048 pixels per side");
  }
  const CameraDesc& cam = scene.camera;
  if (!in_range3(cam.eye, kMaxCoordinate) || !in_range3(cam.target, kMaxCoordinate) ||
      !finite3(cam.up) || !(cam.fovy_degrees > 0 && cam.fovy_degrees < 180) ||
      !(cam.near_plane > 0) || !(cam.far_plane > cam.near_plane) || cam.far_plane > 16384) {
    return fail("camera: need fovy in (0, 180) degrees and 0 < near < far <= 16384");
  }
  objects_.clear();
  for (size_t o = 0; o < scene.objects.size(); ++o) {
    const ObjectDesc& obj = scene.objects[o];
    const std::string where = "object " + std::to_string(o) + ": ";
    const MeshData& m = obj.mesh;
    if (m.positions.empty() || m.indices.empty() || m.indices.size() % 3 != 0) {
      return fail(where + "empty mesh or index count not a multiple of 3");
    }
    if (m.positions.size() > 65535 || m.normals.size() != m.positions.size()) {
      return fail(where + "more than 65535 vertices, or not one normal per vertex");
    }
    if (!valid_material(obj.material)) {
      return fail(where + "material coefficients must be in [0, 16], shininess 0..65535");
    }
    if (!in_range3(obj.translation, kMaxCoordinate) || !(obj.scale > 0 && obj.scale < 256)) {
      return fail(where + "translation beyond +-16384 or scale outside (0, 256)");
    }
    // The uniform scale is applied before quantizing (it commutes with the spin), so a
    // vertex's Q16.16 step is 2^-16 in world units whatever units the mesh is in: a mesh in
    // metres scaled x12 is as precise as the same mesh written in world units. The model
    // matrix then scales by 1 (exact in Q16.16, so unscaled objects are unchanged).
    FixedObject fo;
    for (size_t i = 0; i < m.positions.size(); ++i) {
      const Vec3d& p = m.positions[i];
      const Vec3d scaled{p[0] * obj.scale, p[1] * obj.scale, p[2] * obj.scale};
      if (!in_range3(p, kMaxCoordinate) || !in_range3(scaled, kMaxCoordinate) ||
          !finite3(m.normals[i])) {
        return fail(where + "vertex " + std::to_string(i) +
                    " is not finite or (times the scale) beyond +-16384");
      }
      fo.mesh.positions.push_back(to_vec3_q16(scaled));
      fo.mesh.normals.push_back(to_unit(m.normals[i]));
    }
    for (size_t i = 0; i < m.indices.size(); ++i) {
      if (m.indices[i] >= m.positions.size()) {
        return fail(where + "index " + std::to_string(i) + " = " + std::to_string(m.indices[i]) +
                    " is out of range");
      }
      fo.mesh.indices.push_back(static_cast<uint16_t>(m.indices[i]));
    }
    if (obj.material.vertex_colours) {
      if (m.colours.size() != m.positions.size()) {
        return fail(where +
                    "a vertex-coloured material needs one colour per vertex (the mesh has " +
                    std::to_string(m.colours.size()) + " for " +
                    std::to_string(m.positions.size()) + " vertices)");
      }
      for (const Rgb8Colour& c : m.colours) {
        fo.mesh.colours.insert(fo.mesh.colours.end(), c.begin(), c.end());
      }
    }
    fo.material = to_material(obj.material);
    fo.translucent = obj.material.translucent();
    if (const std::string why = translucency_conflict(scene.shading, scene.perspective_correct);
        fo.translucent && !why.empty()) {
      return fail(where + "material: " + why);
    }
    fo.surface =
        TranslucentSurface{BlendState{obj.material.blend, unit_to_8bit(obj.material.alpha_test)},
                           unit_to_8bit(obj.material.alpha)};
    fo.translation = to_vec3_q16(obj.translation);
    fo.scale = kOneQ16;  // in the positions
    fo.spin = obj.spin;
    objects_.push_back(std::move(fo));
  }
  desc_ = scene;
  view_ = mat4_look_at(to_vec3_q16(cam.eye), to_vec3_q16(cam.target), to_vec3_q16(cam.up));
  projection_ = mat4_perspective(
      angle_from_degrees(Q16_16::from_raw(to_q16(cam.fovy_degrees))), scene.width, scene.height,
      Q16_16::from_raw(to_q16(cam.near_plane)), Q16_16::from_raw(to_q16(cam.far_plane)));
  return true;
}

void FixedScene::plan_frame(uint32_t frame, FramePlan* plan) const {
  plan->lights.clear();
  for (const LightDesc& l : desc_.lights) {
    Light out;
    out.type = l.type;
    out.to_light = normalize(mat4_transform_dir(view_, to_vec3(to_unit(l.direction))));
    out.spot_direction = out.to_light;
    const Vec4 p = mat4_transform_point(view_, to_vec3_q16(l.position));
    out.position = Vec3{p.x, p.y, p.z};
    out.spot_cos_cutoff = to_q30(std::cos(l.spot_cutoff_degrees * 3.14159265358979323846 / 180));
    out.spot_falloff = static_cast<uint16_t>(l.spot_falloff);
    for (size_t c = 0; c < 3; ++c) {
      out.intensity[c] = to_q16(l.intensity[c]);
    }
    plan->lights.push_back(out);
  }
  plan->lighting.lights = plan->lights.data();
  plan->lighting.light_count = static_cast<uint32_t>(plan->lights.size());
  for (size_t c = 0; c < 3; ++c) {
    plan->lighting.ambient_intensity[c] = to_q16(desc_.ambient_intensity[c]);
  }
  plan->lighting.specular = desc_.specular;
  plan->lighting.viewer_at_infinity = desc_.viewer_at_infinity;
  plan->draws.clear();
  for (const FixedObject& o : objects_) {
    const double k = static_cast<double>(frame);
    const Mat4 spin = mat4_mul(rotation(o.spin.axis_second, o.spin.degrees_per_frame_second * k),
                               rotation(o.spin.axis_first, o.spin.degrees_per_frame_first * k));
    const Mat4 model = mat4_mul(mat4_translate(o.translation),
                                mat4_mul(mat4_scale(Vec3{o.scale, o.scale, o.scale}), spin));
    MeshDraw d;
    d.model_view = mat4_mul(view_, model);
    d.projection = projection_;
    // A vertex-coloured object is drawn unlit: its colours are its surface colour.
    const bool lit = o.mesh.colours.empty();
    d.lighting = lit ? &plan->lighting : nullptr;
    d.material = lit ? &o.material : nullptr;
    d.shade = desc_.shading;
    d.perspective_correct = desc_.perspective_correct;
    d.cull_back_faces = desc_.cull_back_faces;
    plan->draws.push_back(d);
  }
  // The opaque objects in scene order, then the translucent ones farthest origin first.
  plan->drawing_order.clear();
  std::vector<size_t> translucent;
  for (size_t o = 0; o < objects_.size(); ++o) {
    (objects_[o].translucent ? translucent : plan->drawing_order).push_back(o);
  }
  std::stable_sort(translucent.begin(), translucent.end(), [plan](size_t a, size_t b) {
    return plan->draws[a].model_view.m[2][3] < plan->draws[b].model_view.m[2][3];
  });
  plan->drawing_order.insert(plan->drawing_order.end(), translucent.begin(), translucent.end());
}

}  // namespace fxr::scene
