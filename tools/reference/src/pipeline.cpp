#include "fxr/reference/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "fxr/scene/colour_models.hpp"

namespace fxr::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;

using scene::LightDesc;
using scene::MaterialDesc;
using scene::ObjectDesc;
using scene::Scene;

Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3d add(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3d scaled(const Vec3d& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3d normalized(const Vec3d& a) {
  const double len = std::sqrt(dot(a, a));
  return len > 0 && std::isfinite(len) ? scaled(a, 1.0 / len) : Vec3d{0, 0, 0};
}

Mat4d identity() {
  Mat4d m{};
  for (int i = 0; i < 4; ++i) {
    m[static_cast<size_t>(i)][static_cast<size_t>(i)] = 1;
  }
  return m;
}

Vec4d transform(const Mat4d& m, const Vec4d& v) {
  Vec4d r{};
  for (size_t i = 0; i < 4; ++i) {
    r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] + m[i][3] * v[3];
  }
  return r;
}

Vec3d transform_point(const Mat4d& m, const Vec3d& p) {
  const Vec4d r = transform(m, Vec4d{p[0], p[1], p[2], 1});
  return {r[0], r[1], r[2]};
}

Vec3d transform_dir(const Mat4d& m, const Vec3d& d) {
  const Vec4d r = transform(m, Vec4d{d[0], d[1], d[2], 0});
  return {r[0], r[1], r[2]};
}

/// cofactor(upper 3x3) * sign(det): the inverse transpose up to a positive scale.
std::array<Vec3d, 3> normal_matrix(const Mat4d& m) {
  std::array<Vec3d, 3> cof{};
  for (size_t r = 0; r < 3; ++r) {
    for (size_t c = 0; c < 3; ++c) {
      const size_t r1 = (r + 1) % 3;
      const size_t r2 = (r + 2) % 3;
      const size_t c1 = (c + 1) % 3;
      const size_t c2 = (c + 2) % 3;
      cof[r][c] = m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1];
    }
  }
  const double det = m[0][0] * cof[0][0] + m[0][1] * cof[0][1] + m[0][2] * cof[0][2];
  const double sign = det < 0 ? -1.0 : 1.0;
  for (auto& row : cof) {
    row = scaled(row, sign);
  }
  return cof;
}

struct ViewLight {
  LightType type;
  Vec3d to_light;  ///< directional
  Vec3d position;  ///< point, spot
  Vec3d spot_dir;  ///< spot: where the cone points
  double cos_cutoff;
  int falloff;
  Vec3d intensity;
};

std::vector<ViewLight> view_lights(const Scene& s, const Mat4d& view) {
  std::vector<ViewLight> out;
  for (const LightDesc& l : s.lights) {
    ViewLight v{};
    v.type = l.type;
    v.to_light = normalized(transform_dir(view, normalized(l.direction)));
    v.spot_dir = v.to_light;
    v.position = transform_point(view, l.position);
    v.cos_cutoff = std::cos(l.spot_cutoff_degrees * kPi / 180.0);
    v.falloff = l.spot_falloff;
    v.intensity = {l.intensity[0], l.intensity[1], l.intensity[2]};
    out.push_back(v);
  }
  return out;
}

/// The lighting model at view-space point p with unit normal n; 0..255 per channel.
std::array<double, 3> light(const Scene& s, const std::vector<ViewLight>& lights,
                            const MaterialDesc& mat, const Vec3d& p, const Vec3d& n,
                            const std::vector<double>* visible = nullptr) {
  std::array<double, 3> sum{};
  for (size_t c = 0; c < 3; ++c) {
    sum[c] = mat.ambient[c] * s.ambient_intensity[c];
  }
  const Vec3d v = s.viewer_at_infinity ? Vec3d{0, 0, 1} : normalized(scaled(p, -1));
  for (size_t li = 0; li < lights.size(); ++li) {
    const ViewLight& l = lights[li];
    const double seen = visible != nullptr && li < visible->size() ? (*visible)[li] : 1.0;
    if (seen == 0) {
      continue;
    }
    const Vec3d to_light =
        l.type == LightType::kDirectional ? l.to_light : normalized(sub(l.position, p));
    double spot = 1;
    if (l.type == LightType::kSpot) {
      const double cos_angle = -dot(to_light, l.spot_dir);
      spot = cos_angle < l.cos_cutoff ? 0 : std::pow(std::max(0.0, cos_angle), l.falloff);
    }
    const double ndotl = dot(n, to_light);
    if (ndotl <= 0 || spot == 0) {
      continue;
    }
    double spec_base = 0;
    if (s.specular == SpecularModel::kBlinn) {
      spec_base = dot(n, normalized(add(to_light, v)));
    } else {
      const Vec3d r = sub(scaled(n, 2 * ndotl), to_light);
      spec_base = dot(r, v);
    }
    const double spec = spec_base > 0 ? std::pow(spec_base, mat.shininess) : 0;
    const double weight = seen * spot;  // exactly spot for a light seen whole (1 * spot)
    for (size_t c = 0; c < 3; ++c) {
      sum[c] += weight * l.intensity[c] * (mat.diffuse[c] * ndotl + mat.specular[c] * spec);
    }
  }
  std::array<double, 3> out{};
  for (size_t c = 0; c < 3; ++c) {
    out[c] = std::min(1.0, std::max(0.0, sum[c])) * 255.0;
  }
  return out;
}

/// A clip-space vertex with the attributes carried across a cut.
struct ClipVertex {
  Vec4d p;
  std::array<double, 3> colour;
  Vec3d normal;  ///< view space (Phong), interpolated across cuts like the rest
  Vec3d view;    ///< view-space position (Phong)
};

struct Guard {
  double gx;
  double gy;
};

/// g = (2 E - side) / side for the profile's clip edge E.
Guard guard_for(const Scene& s, int subpixel_bits) {
  const double twice_edge = 2.0 * clip_edge_pixels(subpixel_bits);
  return Guard{(twice_edge - s.width) / s.width, (twice_edge - s.height) / s.height};
}

double plane_distance(const Vec4d& p, const Guard& g, int plane) {
  switch (plane) {
    case 0:
      return p[2] + p[3];
    case 1:
      return p[3] - p[2];
    case 2:
      return p[0] + g.gx * p[3];
    case 3:
      return g.gx * p[3] - p[0];
    case 4:
      return p[1] + g.gy * p[3];
    default:
      return g.gy * p[3] - p[1];
  }
}

uint16_t outcode(const Vec4d& p, const Guard& g) {
  uint16_t code = 0;
  for (int plane = 0; plane < 6; ++plane) {
    if (plane_distance(p, g, plane) < 0) {
      code = static_cast<uint16_t>(code | (1u << plane));
    }
  }
  const double x = p[0];
  const double y = p[1];
  const double w = p[3];
  const uint32_t sides = (x < -w ? uint32_t{kOutLeft} : 0u) | (x > w ? uint32_t{kOutRight} : 0u) |
                         (y < -w ? uint32_t{kOutBottom} : 0u) | (y > w ? uint32_t{kOutTop} : 0u);
  code = static_cast<uint16_t>(code | sides);
  return code;
}

ClipVertex cut(const ClipVertex& in, const ClipVertex& out, double d_in, double d_out) {
  const double t = d_in / (d_in - d_out);
  ClipVertex r{};
  for (size_t i = 0; i < 4; ++i) {
    r.p[i] = in.p[i] + (out.p[i] - in.p[i]) * t;
  }
  for (size_t i = 0; i < 3; ++i) {
    r.colour[i] = in.colour[i] + (out.colour[i] - in.colour[i]) * t;
    r.normal[i] = in.normal[i] + (out.normal[i] - in.normal[i]) * t;
    r.view[i] = in.view[i] + (out.view[i] - in.view[i]) * t;
  }
  return r;
}

std::vector<ClipVertex> clip_polygon(std::vector<ClipVertex> poly, uint16_t planes,
                                     const Guard& g) {
  for (int plane = 0; plane < 6 && !poly.empty(); ++plane) {
    if ((planes & (1u << plane)) == 0) {
      continue;
    }
    std::vector<ClipVertex> next;
    for (size_t i = 0; i < poly.size(); ++i) {
      const ClipVertex& a = poly[i];
      const ClipVertex& b = poly[(i + 1) % poly.size()];
      const double da = plane_distance(a.p, g, plane);
      const double db = plane_distance(b.p, g, plane);
      if (da >= 0) {
        next.push_back(a);
      }
      if ((da >= 0) != (db >= 0)) {
        next.push_back(da >= 0 ? cut(a, b, da, db) : cut(b, a, db, da));
      }
    }
    poly = std::move(next);
  }
  if (poly.size() < 3) {
    poly.clear();
  }
  return poly;
}

struct Viewport {
  double width;
  double height;
};

ScreenVertex project(const Vec4d& p, const std::array<double, 3>& colour, const Viewport& vp) {
  ScreenVertex s;
  s.x = (p[0] / p[3] + 1) * vp.width / 2;
  s.y = (1 - p[1] / p[3]) * vp.height / 2;
  s.z = (p[2] / p[3] + 1) / 2;
  s.r = colour[0];
  s.g = colour[1];
  s.b = colour[2];
  return s;
}

}  // namespace

Mat4d multiply(const Mat4d& a, const Mat4d& b) {
  Mat4d r{};
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = 0; j < 4; ++j) {
      double acc = 0;
      for (size_t k = 0; k < 4; ++k) {
        acc += a[i][k] * b[k][j];
      }
      r[i][j] = acc;
    }
  }
  return r;
}

Mat4d look_at(const Vec3d& eye, const Vec3d& target, const Vec3d& up) {
  const Vec3d f = normalized(sub(target, eye));
  const Vec3d s = normalized(cross(f, up));
  const Vec3d u = cross(s, f);
  Mat4d m = identity();
  const Vec3d rows[3] = {s, u, scaled(f, -1)};
  for (size_t i = 0; i < 3; ++i) {
    for (size_t j = 0; j < 3; ++j) {
      m[i][j] = rows[i][j];
    }
    m[i][3] = -dot(rows[i], eye);
  }
  return m;
}

Mat4d perspective(double fovy_degrees, double aspect, double near_plane, double far_plane) {
  const double f = 1.0 / std::tan(fovy_degrees * kPi / 360.0);
  Mat4d m{};
  m[0][0] = f / aspect;
  m[1][1] = f;
  m[2][2] = (far_plane + near_plane) / (near_plane - far_plane);
  m[2][3] = 2 * far_plane * near_plane / (near_plane - far_plane);
  m[3][2] = -1;
  return m;
}

Mat4d rotation(char axis, double degrees) {
  double d = std::fmod(degrees, 360.0);
  if (d < 0) {
    d += 360.0;
  }
  const double a = d * kPi / 180.0;
  const double c = std::cos(a);
  const double s = std::sin(a);
  Mat4d m = identity();
  switch (axis) {
    case 'x':
      m[1][1] = c;
      m[1][2] = -s;
      m[2][1] = s;
      m[2][2] = c;
      break;
    case 'z':
      m[0][0] = c;
      m[0][1] = -s;
      m[1][0] = s;
      m[1][1] = c;
      break;
    default:  // 'y'
      m[0][0] = c;
      m[0][2] = s;
      m[2][0] = -s;
      m[2][2] = c;
      break;
  }
  return m;
}

std::array<double, 3> light_at(const Scene& s, const Mat4d& view, const MaterialDesc& material,
                               const Vec3d& p, const Vec3d& n, const std::vector<double>* visible) {
  return light(s, view_lights(s, view), material, p, n, visible);
}

VertexStage run_vertex_stage(const Scene& s, uint32_t frame, int subpixel_bits) {
  VertexStage stage;
  stage.view = look_at(s.camera.eye, s.camera.target, s.camera.up);
  stage.projection = perspective(s.camera.fovy_degrees,
                                 static_cast<double>(s.width) / static_cast<double>(s.height),
                                 s.camera.near_plane, s.camera.far_plane);
  const std::vector<ViewLight> lights = view_lights(s, stage.view);
  const Guard guard = guard_for(s, subpixel_bits);
  const Viewport vp{static_cast<double>(s.width), static_cast<double>(s.height)};
  const double k = static_cast<double>(frame);
  for (const ObjectDesc& o : s.objects) {
    ObjectStage os;
    const Mat4d spin = multiply(rotation(o.spin.axis_second, o.spin.degrees_per_frame_second * k),
                                rotation(o.spin.axis_first, o.spin.degrees_per_frame_first * k));
    Mat4d ts = identity();
    for (size_t i = 0; i < 3; ++i) {
      ts[i][i] = o.scale;
      ts[i][3] = o.translation[i];
    }
    os.model_view = multiply(stage.view, multiply(ts, spin));
    const std::array<Vec3d, 3> nm = normal_matrix(os.model_view);
    const bool lit = s.shading == ShadeModel::kGouraud;
    // A vertex-coloured object is unlit: its vertex colour is its surface colour, whatever
    // the shading model.
    const bool coloured =
        o.material.vertex_colours && o.mesh.colours.size() == o.mesh.positions.size();
    for (size_t i = 0; i < o.mesh.positions.size(); ++i) {
      StageVertex v;
      v.view = transform_point(os.model_view, o.mesh.positions[i]);
      v.clip = transform(stage.projection, Vec4d{v.view[0], v.view[1], v.view[2], 1});
      const Vec3d n0 = i < o.mesh.normals.size() ? normalized(o.mesh.normals[i]) : Vec3d{0, 0, 0};
      v.normal = normalized(Vec3d{dot(nm[0], n0), dot(nm[1], n0), dot(nm[2], n0)});
      if (coloured) {
        for (size_t c = 0; c < 3; ++c) {
          v.colour[c] = o.mesh.colours[i][c];
        }
      } else if (lit) {
        v.colour = light(s, lights, o.material, v.view, v.normal);
      }
      v.outcode = outcode(v.clip, guard);
      v.projected = v.clip[3] > 0;
      if (v.projected) {
        const ScreenVertex sv = project(v.clip, v.colour, vp);
        v.screen_x = sv.x;
        v.screen_y = sv.y;
        v.window_z = sv.z;
      }
      os.vertices.push_back(v);
    }
    stage.objects.push_back(std::move(os));
  }
  return stage;
}

namespace {

/// The opaque objects in scene order, then the translucent ones by the view-space z of their
/// origin, smallest (farthest) first, equal ones in scene order (contract rule 15).
std::vector<size_t> drawing_order(const Scene& s, const VertexStage& stage) {
  std::vector<size_t> order;
  std::vector<size_t> translucent;
  for (size_t o = 0; o < s.objects.size(); ++o) {
    (s.objects[o].material.translucent() ? translucent : order).push_back(o);
  }
  std::stable_sort(translucent.begin(), translucent.end(), [&stage](size_t a, size_t b) {
    return stage.objects[a].model_view[2][3] < stage.objects[b].model_view[2][3];
  });
  order.insert(order.end(), translucent.begin(), translucent.end());
  return order;
}

}  // namespace

SceneFrame render_scene(const Scene& s, uint32_t frame, int subpixel_bits) {
  SceneFrame out;
  out.stage = run_vertex_stage(s, frame, subpixel_bits);
  const std::vector<ViewLight> lights = view_lights(s, out.stage.view);
  const Guard guard = guard_for(s, subpixel_bits);
  const Viewport vp{static_cast<double>(s.width), static_cast<double>(s.height)};
  const bool flat = s.shading == ShadeModel::kFlat;
  // Per triangle of out.triangles: the object and its three clip vertices, for the
  // per-pixel modes.
  struct TriangleVaryings {
    size_t object;
    std::array<ClipVertex, 3> v;
  };
  std::vector<TriangleVaryings> varyings;
  // Translucent objects' triangles, drawn after the opaque frame, each with its blend.
  std::vector<TriangleAlpha> translucent_alpha;
  std::vector<BlendState> translucent_blend;
  for (const size_t oi : drawing_order(s, out.stage)) {
    const ObjectDesc& o = s.objects[oi];
    const std::vector<StageVertex>& sv = out.stage.objects[oi].vertices;
    const bool translucent = o.material.translucent();
    // The triangles to draw, in mesh order; a translucent object's back to front: the sum
    // of the view-space z of its vertices, smallest (farthest) first, equal sums in mesh
    // order (contract rule 15).
    std::vector<std::pair<double, size_t>> order;
    for (size_t t = 0; t + 2 < o.mesh.indices.size(); t += 3) {
      const uint32_t idx[3] = {o.mesh.indices[t], o.mesh.indices[t + 1], o.mesh.indices[t + 2]};
      if (idx[0] >= sv.size() || idx[1] >= sv.size() || idx[2] >= sv.size()) {
        continue;
      }
      if ((sv[idx[0]].outcode & sv[idx[1]].outcode & sv[idx[2]].outcode) != 0) {
        continue;
      }
      order.emplace_back(sv[idx[0]].view[2] + sv[idx[1]].view[2] + sv[idx[2]].view[2], t);
    }
    if (translucent) {
      std::stable_sort(order.begin(), order.end(),
                       [](const auto& x, const auto& y) { return x.first < y.first; });
    }
    std::vector<SnappedTriangle>& drawn = translucent ? out.translucent : out.triangles;
    for (const auto& [key, t] : order) {
      const StageVertex& a = sv[o.mesh.indices[t]];
      const StageVertex& b = sv[o.mesh.indices[t + 1]];
      const StageVertex& c = sv[o.mesh.indices[t + 2]];
      std::array<double, 3> face{255, 255, 255};
      if (flat && o.material.vertex_colours) {
        face = a.colour;  // unlit flat: the first vertex's colour
      } else if (flat) {
        const Vec3d n = normalized(cross(sub(b.view, a.view), sub(c.view, a.view)));
        const Vec3d centroid = scaled(add(add(a.view, b.view), c.view), 1.0 / 3.0);
        face = light(s, lights, o.material, centroid, n);
      }
      std::vector<ClipVertex> poly = {ClipVertex{a.clip, flat ? face : a.colour, a.normal, a.view},
                                      ClipVertex{b.clip, flat ? face : b.colour, b.normal, b.view},
                                      ClipVertex{c.clip, flat ? face : c.colour, c.normal, c.view}};
      const uint16_t planes = (a.outcode | b.outcode | c.outcode) & kMustClip;
      if (planes != 0) {
        poly = clip_polygon(std::move(poly), planes, guard);
      }
      bool ok = !poly.empty();
      for (const ClipVertex& v : poly) {
        ok = ok && v.p[3] > 0;
      }
      if (!ok) {
        continue;
      }
      const SnappedVertex first =
          snap_vertex(project(poly[0].p, poly[0].colour, vp), subpixel_bits);
      for (size_t k = 1; k + 1 < poly.size(); ++k) {
        drawn.push_back(SnappedTriangle{
            first, snap_vertex(project(poly[k].p, poly[k].colour, vp), subpixel_bits),
            snap_vertex(project(poly[k + 1].p, poly[k + 1].colour, vp), subpixel_bits)});
        if (translucent) {
          const double alpha = 255 * o.material.alpha;
          translucent_alpha.push_back(TriangleAlpha{alpha, alpha, alpha});
          translucent_blend.push_back(
              BlendState{o.material.blend, scene::unit_to_8bit(o.material.alpha_test)});
        } else {
          varyings.push_back(TriangleVaryings{oi, {poly[0], poly[k], poly[k + 1]}});
        }
      }
    }
  }
  RasterOptions options;
  options.subpixel_bits = subpixel_bits;
  options.cull = s.cull_back_faces ? CullMode::kCw : CullMode::kNone;
  options.shade = s.shading;
  options.clear_colour = s.clear_colour;
  // Phong lights every pixel with the interpolated normal (normalized) and view position;
  // the perspective-correct mode interpolates a / w and 1 / w (a Gouraud colour, or Phong's
  // normal and position) and divides. Depth stays affine in screen space (contract rule 4).
  const bool phong = s.shading == ShadeModel::kPhong;
  const bool perspective = s.perspective_correct && !flat;
  FragmentShader shader;
  if (phong || perspective) {
    shader = [&](size_t ti, Fragment* f) {
      const TriangleVaryings& tv = varyings[ti];
      double wk[3];
      double sum = 0;
      for (size_t k = 0; k < 3; ++k) {
        wk[k] = perspective ? f->weight[k] / tv.v[k].p[3] : f->weight[k];
        sum += wk[k];
      }
      for (double& x : wk) {
        x = sum > 0 ? x / sum : 0;
      }
      std::array<double, 3> colour{};
      if (phong && !s.objects[tv.object].material.vertex_colours) {
        Vec3d n{0, 0, 0};
        Vec3d p{0, 0, 0};
        for (size_t k = 0; k < 3; ++k) {
          n = add(n, scaled(tv.v[k].normal, wk[k]));
          p = add(p, scaled(tv.v[k].view, wk[k]));
        }
        colour = light(s, lights, s.objects[tv.object].material, p, normalized(n));
      } else {
        for (size_t c = 0; c < 3; ++c) {
          colour[c] =
              wk[0] * tv.v[0].colour[c] + wk[1] * tv.v[1].colour[c] + wk[2] * tv.v[2].colour[c];
        }
      }
      for (size_t c = 0; c < 3; ++c) {
        f->colour[c] = colour[c];
        const double r = std::floor(colour[c] + 0.5);
        f->rgb[c] = static_cast<uint8_t>(r < 0 ? 0 : r > 255 ? 255 : r);
      }
    };
  }
  out.raster = render_snapped(out.triangles, s.width, s.height, options, shader);
  if (!out.translucent.empty()) {
    draw_snapped_blended(out.translucent, translucent_alpha, options, translucent_blend,
                         &out.raster);
  }
  return out;
}

}  // namespace fxr::reference
