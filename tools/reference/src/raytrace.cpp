#include "fxr/reference/raytrace.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "fxr/reference/light_samples.hpp"
#include "fxr/reference/pipeline.hpp"
#include "fxr/reference/ray_optics.hpp"

namespace fxr::reference {
namespace {

using Clock = std::chrono::steady_clock;
using Colour = std::array<double, 3>;

constexpr double kPi = 3.14159265358979323846;
/// Shadow rays start this far along themselves (view units, or a fraction of the way to a
/// point light), past the rounding of the hit point on its own triangle; reflected and
/// refracted rays (unit directions) start the same 1e-4 view units along.
constexpr double kShadowOffset = 1e-4;
/// The area lights' sample points are seeded from this, the pixel, the hit and the light.
constexpr uint64_t kSampleSeed = 0x6678722d72617973ULL;  // "fxr-rays"
/// Transmissive surfaces one shadow ray passes before it counts as blocked.
constexpr int kMaxShadowCrossings = 64;
/// A direct-term weight below this (1 - kr - kt rounded, e.g. 0.3 + 0.7) is 0.
constexpr double kNoDirect = 1e-12;

double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3d scaled(const Vec3d& a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3d normalized(const Vec3d& a) {
  const double len = std::sqrt(dot(a, a));
  return len > 0 && std::isfinite(len) ? Vec3d{a[0] / len, a[1] / len, a[2] / len} : Vec3d{0, 0, 0};
}

Vec3d transform(const Mat4d& m, const Vec3d& v, double w) {
  Vec3d r{};
  for (size_t i = 0; i < 3; ++i) {
    r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] + m[i][3] * w;
  }
  return r;
}

/// Two unit vectors completing unit w to an orthonormal basis (Duff et al., "Building an
/// Orthonormal Basis, Revisited", JCGT 6(1), 2017: no division by a small number).
void basis_around(const Vec3d& w, Vec3d* u, Vec3d* v) {
  const double sign = std::copysign(1.0, w[2]);
  const double a = -1.0 / (sign + w[2]);
  const double b = w[0] * w[1] * a;
  *u = {1 + sign * w[0] * w[0] * a, sign * b, -sign * w[0]};
  *v = {b, sign + w[1] * w[1] * a, -w[1]};
}

struct TriangleSource {
  uint32_t object;
  uint32_t index[3];
};

/// A light in view space, for the shadow rays (light_at carries them the same way).
struct ViewLight {
  bool directional;
  Vec3d to_light;
  Vec3d position;
  double radius;  ///< > 0: an area light (point and spot only)
};

struct Counts {
  uint64_t shadow_rays = 0;
  uint64_t shadowed = 0;
  uint64_t hits = 0;
  uint64_t reflection_rays = 0;
  uint64_t refraction_rays = 0;
};

/// One thread's scratch and the pixel it traces (the area lights' seeds).
struct PixelState {
  uint64_t pixel = 0;
  uint64_t shaded = 0;  ///< hits lit so far in this pixel's ray tree, in tracing order
  std::vector<double> visible;
  std::vector<std::array<double, 2>> disc;
};

class Tracer {
 public:
  Tracer(const scene::Scene& s, const VertexStage& stage, const ray::Bvh& bvh,
         const std::vector<TriangleSource>& source, const std::vector<ViewLight>& lights,
         const RaytraceOptions& o, ray::FaceCull cull)
      : s_(s), stage_(stage), bvh_(bvh), source_(source), lights_(lights), o_(o), cull_(cull) {
    // With no bounces every surface is opaque to shadow rays too: the frame without the
    // secondary terms, bit for bit.
    for (const scene::ObjectDesc& object : s.objects) {
      transmissive_ = transmissive_ || (object.material.transmissivity > 0 && o.max_depth > 0);
    }
    for (size_t c = 0; c < 3; ++c) {
      clear_[c] = s.clear_colour[c];
    }
  }

  /// The colour (0..255 per channel, unrounded) seen along r, a ray `depth` bounces after
  /// the primary one carrying `weight` of the pixel; `inside`: it travels inside a
  /// transmissive object (back faces count). `first` (the primary ray): its hit.
  Colour trace(const ray::Ray& r, int depth, double weight, bool inside, PixelState& ps, Counts& c,
               ray::ClosestHit* first) const {
    const ray::ClosestHit hit = ray::closest_hit(bvh_, r, inside ? ray::FaceCull::kNone : cull_);
    if (first != nullptr) {
      *first = hit;
    }
    if (hit.triangle == ray::kNoHit) {
      return clear_;
    }
    const TriangleSource& src = source_[hit.triangle];
    const std::vector<StageVertex>& sv = stage_.objects[src.object].vertices;
    Vec3d n{0, 0, 0};
    for (size_t k = 0; k < 3; ++k) {
      for (size_t a = 0; a < 3; ++a) {
        n[a] += hit.hit.weight[k] * sv[src.index[k]].normal[a];
      }
    }
    n = normalized(n);
    const double t = hit.hit.t;
    // For a primary ray (origin 0, d_z = -1) this is exactly (d_x t, d_y t, -t).
    const Vec3d p{r.origin[0] + r.direction[0] * t, r.origin[1] + r.direction[1] * t,
                  r.origin[2] + r.direction[2] * t};
    const scene::MaterialDesc& m = s_.objects[src.object].material;
    if (depth >= o_.max_depth || (m.reflectivity <= 0 && m.transmissivity <= 0)) {
      return direct(hit, p, n, ps, c);
    }

    // Entering or leaving by the geometric normal's side (counter-clockwise front: outside).
    const ray::Triangle3& tri = bvh_.triangles[hit.triangle];
    const Vec3d ng = normalized(cross(sub(tri.v[1], tri.v[0]), sub(tri.v[2], tri.v[0])));
    const Vec3d d = normalized(r.direction);
    const bool entering = dot(d, ng) < 0;
    const Vec3d ns = entering ? n : scaled(n, -1);  // the normals on the ray's side
    const Vec3d gs = entering ? ng : scaled(ng, -1);
    double kr = m.reflectivity;
    double kt = m.transmissivity;
    Vec3d refracted{};
    if (kt > 0) {
      const double eta = entering ? 1.0 / m.ior : m.ior;
      bool through = optics::refract(d, ns, eta, &refracted);
      if (through && dot(refracted, gs) >= 0) {
        through = optics::refract(d, gs, eta, &refracted);  // the shading normal bent it back
      }
      if (!through) {  // total internal reflection: the reflected ray takes it all
        kr += kt;
        kt = 0;
      }
    }
    Vec3d reflected = optics::reflect(d, ns);
    if (dot(reflected, gs) <= 0) {
      reflected = optics::reflect(d, gs);
    }

    Colour sum{0, 0, 0};
    double direct_weight = 1;
    bool cast = false;
    auto follow = [&](const Vec3d& direction, double k, bool in, uint64_t* counter) {
      if (k <= 0 || weight * k < o_.min_contribution) {
        return;  // not cast: its weight stays with the direct term
      }
      ray::Ray next;
      next.origin = p;
      next.direction = direction;
      next.t_min = kShadowOffset;
      ++*counter;
      const Colour seen = trace(next, depth + 1, weight * k, in, ps, c, nullptr);
      for (size_t ch = 0; ch < 3; ++ch) {
        sum[ch] += k * seen[ch];
      }
      direct_weight -= k;
      cast = true;
    };
    follow(reflected, kr, inside, &c.reflection_rays);
    follow(refracted, kt, entering, &c.refraction_rays);
    if (!cast) {
      return direct(hit, p, n, ps, c);
    }
    if (direct_weight > kNoDirect) {
      const Colour lit = direct(hit, p, n, ps, c);
      for (size_t ch = 0; ch < 3; ++ch) {
        sum[ch] += direct_weight * lit[ch];
      }
    }
    return sum;
  }

 private:
  /// The lighting model at p with the lights' visible fractions (the shadow rays).
  Colour direct(const ray::ClosestHit& hit, const Vec3d& p, const Vec3d& n, PixelState& ps,
                Counts& c) const {
    const TriangleSource& src = source_[hit.triangle];
    const std::vector<StageVertex>& sv = stage_.objects[src.object].vertices;
    // Shadow rays leave from p lifted onto the vertices' tangent planes where it lies below
    // them (Hanika, "Hacking the Shadow Terminator", Ray Tracing Gems II, 2021): a faceted
    // smooth mesh does not shadow itself where its normals say it is lit.
    Vec3d lifted = p;
    for (size_t k = 0; k < 3; ++k) {
      const StageVertex& v = sv[src.index[k]];
      const Vec3d rel = sub(p, v.view);
      const double below = std::min(0.0, dot(rel, v.normal));
      for (size_t a = 0; a < 3; ++a) {
        lifted[a] -= hit.hit.weight[k] * below * v.normal[a];
      }
    }
    ps.visible.assign(lights_.size(), 1.0);
    const uint64_t hit_seed = mix_seed(mix_seed(kSampleSeed + ps.pixel) + ps.shaded);
    ++ps.shaded;
    for (size_t li = 0; li < lights_.size() && o_.shadows; ++li) {
      const ViewLight& l = lights_[li];
      ray::Ray sr;
      sr.origin = lifted;
      sr.t_min = kShadowOffset;
      if (l.directional) {
        sr.direction = l.to_light;
      } else {
        sr.direction = sub(l.position, lifted);
        sr.t_max = 1.0 - kShadowOffset;
      }
      if (dot(n, sr.direction) <= 0) {
        continue;  // the light adds nothing here anyway
      }
      if (l.directional || l.radius <= 0) {
        ++c.shadow_rays;
        ps.visible[li] = transmittance(sr, c);
        continue;
      }
      // An area light: the disc of its radius about its position, facing lifted.
      Vec3d u{};
      Vec3d v{};
      basis_around(normalized(sr.direction), &u, &v);
      disc_samples(mix_seed(hit_seed + li), o_.shadow_samples, &ps.disc);
      double reached = 0;
      for (const std::array<double, 2>& q : ps.disc) {
        for (size_t a = 0; a < 3; ++a) {
          sr.direction[a] = l.position[a] + l.radius * (q[0] * u[a] + q[1] * v[a]) - lifted[a];
        }
        if (dot(n, sr.direction) <= 0) {
          continue;  // below the surface's horizon: blocked by the surface itself
        }
        ++c.shadow_rays;
        reached += transmittance(sr, c);
      }
      ps.visible[li] = reached / static_cast<double>(ps.disc.size());
    }
    return light_at(s_, stage_.view, s_.objects[src.object].material, p, n, &ps.visible);
  }

  /// The fraction of light a shadow ray carries: 0 at an opaque triangle, times kt at each
  /// transmissive one it crosses (straight on), 1 when it meets nothing.
  double transmittance(ray::Ray sr, Counts& c) const {
    if (!transmissive_) {
      if (ray::any_hit(bvh_, sr)) {
        ++c.shadowed;
        return 0;
      }
      return 1;
    }
    double through = 1;
    for (int crossing = 0; crossing < kMaxShadowCrossings; ++crossing) {
      const ray::ClosestHit h = ray::closest_hit(bvh_, sr);
      if (h.triangle == ray::kNoHit) {
        return through;
      }
      const double kt = s_.objects[source_[h.triangle].object].material.transmissivity;
      if (kt <= 0) {
        ++c.shadowed;
        return 0;
      }
      through *= kt;
      sr.t_min = h.hit.t + kShadowOffset;
    }
    ++c.shadowed;
    return 0;
  }

  const scene::Scene& s_;
  const VertexStage& stage_;
  const ray::Bvh& bvh_;
  const std::vector<TriangleSource>& source_;
  const std::vector<ViewLight>& lights_;
  const RaytraceOptions& o_;
  ray::FaceCull cull_;
  bool transmissive_ = false;
  Colour clear_{};
};

}  // namespace

RaytraceFrame raytrace_scene(const scene::Scene& s, uint32_t frame,
                             const RaytraceOptions& options) {
  RaytraceOptions o = options;
  o.max_depth = std::clamp(o.max_depth, 0, kMaxRaytraceDepth);
  o.shadow_samples = std::clamp(o.shadow_samples, 1, kMaxShadowSamples);
  RaytraceFrame out;
  const int32_t w = std::clamp(s.width, 0, kMaxFrameSide);
  const int32_t h = std::clamp(s.height, 0, kMaxFrameSide);
  const size_t pixels = static_cast<size_t>(w) * static_cast<size_t>(h);
  out.raster.image = RgbImage::make(w, h, s.clear_colour);
  out.raster.depth.assign(pixels, 0xFFFF);
  out.raster.depth_ambiguous.assign(pixels, 0);
  out.raster.covered.assign(pixels, 0);

  const Clock::time_point build_start = Clock::now();
  const VertexStage stage = run_vertex_stage(s, frame);
  std::vector<ray::Triangle3> tris;
  std::vector<TriangleSource> source;
  for (size_t oi = 0; oi < s.objects.size(); ++oi) {
    const std::vector<uint32_t>& idx = s.objects[oi].mesh.indices;
    const std::vector<StageVertex>& v = stage.objects[oi].vertices;
    for (size_t t = 0; t + 2 < idx.size(); t += 3) {
      if (idx[t] >= v.size() || idx[t + 1] >= v.size() || idx[t + 2] >= v.size()) {
        continue;
      }
      ray::Triangle3 tri;
      for (size_t k = 0; k < 3; ++k) {
        tri.v[k] = v[idx[t + k]].view;
      }
      tris.push_back(tri);
      source.push_back(TriangleSource{static_cast<uint32_t>(oi), {idx[t], idx[t + 1], idx[t + 2]}});
    }
  }
  out.triangles = tris.size();
  const ray::Bvh bvh = ray::build_bvh(std::move(tris));
  out.build_ms = std::chrono::duration<double, std::milli>(Clock::now() - build_start).count();
  out.bvh = bvh.stats;

  std::vector<ViewLight> lights;
  for (const scene::LightDesc& l : s.lights) {
    lights.push_back(ViewLight{l.type == LightType::kDirectional,
                               normalized(transform(stage.view, normalized(l.direction), 0)),
                               transform(stage.view, l.position, 1),
                               l.type == LightType::kDirectional ? 0.0 : l.radius});
  }
  const double f = 1.0 / std::tan(s.camera.fovy_degrees * kPi / 360.0);
  const double aspect = static_cast<double>(w) / std::max(h, 1);
  // Primary rays: det < 0 is a face turned away from the camera (counter-clockwise fronts).
  const ray::FaceCull cull = s.cull_back_faces ? ray::FaceCull::kNegative : ray::FaceCull::kNone;
  const Tracer tracer(s, stage, bvh, source, lights, o, cull);

  int threads = o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, 16);
  threads = std::min(threads, std::max(h, 1));
  out.threads = threads;
  std::vector<Counts> counts(static_cast<size_t>(threads));
  auto trace_rows = [&](int first_row) {
    Counts& c = counts[static_cast<size_t>(first_row)];
    PixelState ps;
    for (int32_t y = first_row; y < h; y += threads) {
      for (int32_t x = 0; x < w; ++x) {
        ray::Ray r;
        const double xn = 2.0 * (x + 0.5) / w - 1.0;
        const double yn = 1.0 - 2.0 * (y + 0.5) / h;
        r.origin = {0, 0, 0};
        r.direction = {xn * aspect / f, yn / f, -1.0};
        r.t_min = s.camera.near_plane;
        r.t_max = s.camera.far_plane;
        const size_t at = static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
        ps.pixel = at;
        ps.shaded = 0;
        ray::ClosestHit hit;
        const Colour colour = tracer.trace(r, 0, 1.0, false, ps, c, &hit);
        if (hit.triangle == ray::kNoHit) {
          continue;
        }
        ++c.hits;
        for (size_t ch = 0; ch < 3; ++ch) {
          const double v = std::floor(colour[ch] + 0.5);
          out.raster.image.rgb[3 * at + ch] = static_cast<uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v);
        }
        // Window depth of view depth t: z_ndc = (P22 (-t) + P23) / t.
        const double t = hit.hit.t;
        const double z_ndc = (-stage.projection[2][2] * t + stage.projection[2][3]) / t;
        const double d16 = std::floor((z_ndc + 1) / 2 * 65535.0 + 0.5);
        out.raster.depth[at] = static_cast<uint16_t>(d16 < 0 ? 0 : d16 > 65535 ? 65535 : d16);
        out.raster.covered[at] = 1;
      }
    }
  };
  const Clock::time_point trace_start = Clock::now();
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    pool.emplace_back(trace_rows, t);
  }
  trace_rows(0);
  for (std::thread& t : pool) {
    t.join();
  }
  out.trace_ms = std::chrono::duration<double, std::milli>(Clock::now() - trace_start).count();
  out.primary_rays = pixels;
  for (const Counts& c : counts) {
    out.shadow_rays += c.shadow_rays;
    out.shadowed += c.shadowed;
    out.reflection_rays += c.reflection_rays;
    out.refraction_rays += c.refraction_rays;
    out.raster.counts.fragments += c.hits;
    out.raster.counts.written += c.hits;
  }
  out.raster.counts.drawn = out.triangles;
  return out;
}

}  // namespace fxr::reference
