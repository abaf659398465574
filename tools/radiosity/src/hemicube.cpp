#include "fxr/radiosity/hemicube.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "fxr/mesh_pipeline.hpp"
#include "fxr/radiosity/form_factors.hpp"
#include "fxr/render_target.hpp"

namespace fxr::radiosity {
namespace {

constexpr int kFaces = 5;
/// The drawn coordinates: the scene's bounding-box diagonal scaled to this many units, so
/// that every position relative to a centroid lies well inside Q16.16 (|v| < 2^15) and the
/// near plane below keeps 655 steps of the Q16.16 grid.
constexpr double kDrawnExtent = 16.0;
constexpr double kNear = 0.01;  ///< drawn units: 1/1600 of the scene's extent
constexpr double kFar = 64.0;   ///< beyond any point of the scene seen from inside it
/// The colour of "no patch" (the clear colour); patch numbers are below it.
constexpr uint32_t kNoPatch = 0xFFFFFF;

Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3d scaled(const Vec3d& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }
Vec3d normalized(const Vec3d& v) { return scaled(v, 1 / std::sqrt(dot(v, v))); }

/// A face's view in the patch's frame (normal +z): looking along `forward`, `up` up; the
/// camera's right is forward x up (as for OpenGL's -z forward, +y up: +x).
struct FaceView {
  Vec3d forward;
  Vec3d up;
};
constexpr std::array<FaceView, kFaces> kFaceViews = {{
    {{0, 0, 1}, {0, 1, 0}},  // the top face
    {{1, 0, 0}, {0, 0, 1}},  // the side faces: their up is the patch's normal
    {{-1, 0, 0}, {0, 0, 1}},
    {{0, 1, 0}, {0, 0, 1}},
    {{0, -1, 0}, {0, 0, 1}},
}};

int face_rows(int face, int resolution) { return face == 0 ? resolution : resolution / 2; }

/// The patch's tangent frame: t1 x t2 = n.
void tangent_frame(const Vec3d& n, Vec3d* t1, Vec3d* t2) {
  const Vec3d axis = std::fabs(n[0]) < 0.6 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
  *t1 = normalized(cross(n, axis));
  *t2 = cross(n, *t1);
}

int32_t q16(double v) { return static_cast<int32_t>(std::lround(v * 65536.0)); }

/// gluPerspective for 90 degrees and a square frame, in Q16.16, built from its exact values
/// (f = cot 45 degrees = 1) rather than from fixed_sin/fixed_cos, so that the pixels' squares
/// are exactly those of hemicube_face_weights.
Mat4 hemicube_projection() {
  Mat4 m{};
  m.m[0][0] = 65536;
  m.m[1][1] = 65536;
  m.m[2][2] = q16((kFar + kNear) / (kNear - kFar));
  m.m[2][3] = q16(2 * kFar * kNear / (kNear - kFar));
  m.m[3][2] = -65536;
  return m;
}

/// The patches drawn into one hemicube: their corners in the drawn view frame of a face and
/// their colours (the index into `patches`, as red, green, blue).
struct DrawnPatches {
  std::vector<uint32_t> patches;  ///< patch numbers
  std::vector<bool> front;        ///< the patch's front faces the centroid
  std::vector<Vec3d> local;       ///< 3 corners each, in the patch frame, drawn units
};

/// Draws the face and adds each pixel's weight to `f` (one value per drawn patch).
void draw_face(int face, int resolution, const std::vector<double>& weights,
               const DrawnPatches& drawn, std::vector<double>* f, uint64_t* triangles) {
  const FaceView& view = kFaceViews[static_cast<size_t>(face)];
  const Vec3d right = cross(view.forward, view.up);
  const int32_t n = resolution;
  const int32_t rows = face_rows(face, resolution);
  std::vector<uint8_t> colour(static_cast<size_t>(n) * static_cast<size_t>(rows) * 3);
  std::vector<uint32_t> depth(static_cast<size_t>(n) * static_cast<size_t>(rows));
  RenderTarget<FormatRgb888, DepthD24> target;
  target.frame_width = n;
  target.frame_height = n;
  target.band_y0 = 0;
  target.band_rows = rows;  // a side face: the top half only
  target.plane[0] = colour.data();
  target.plane_stride[0] = static_cast<uint32_t>(n) * 3;
  target.depth = depth.data();
  clear_target(target, Rgb8{0xFF, 0xFF, 0xFF});

  MeshDraw draw;
  draw.model_view = mat4_identity();
  draw.projection = hemicube_projection();
  draw.shade = ShadeModel::kFlat;
  draw.cull_back_faces = false;  // a patch seen from behind still hides what is behind it
  RasterState state;
  state.shade = ShadeModel::kFlat;
  const Viewport vp = make_viewport<kProfile64>(n, n);
  // uint16 indices: at most 65535 vertices a draw, 21845 patches of 3 unshared corners (so
  // the view-frame rounding of a corner two patches share is the same for both).
  constexpr size_t kChunk = 21845;
  const size_t count = drawn.patches.size();
  for (size_t first = 0; first < count; first += kChunk) {
    const size_t m = std::min(kChunk, count - first);
    std::vector<Vec3> positions(3 * m);
    std::vector<Unit3> normals(3 * m, Unit3{0, 0, kOneQ30});
    std::vector<uint8_t> colours(9 * m);
    std::vector<uint16_t> indices(3 * m);
    for (size_t k = 0; k < 3 * m; ++k) {
      const Vec3d& p = drawn.local[3 * first + k];
      // View frame: x right, y up, looking down -z.
      positions[k] = Vec3{q16(dot(p, right)), q16(dot(p, view.up)), q16(-dot(p, view.forward))};
      const auto id = static_cast<uint32_t>(first + k / 3);
      colours[3 * k] = static_cast<uint8_t>(id >> 16);
      colours[3 * k + 1] = static_cast<uint8_t>(id >> 8);
      colours[3 * k + 2] = static_cast<uint8_t>(id);
      indices[k] = static_cast<uint16_t>(k);
    }
    const MeshView mesh{positions.data(), normals.data(),           static_cast<uint32_t>(3 * m),
                        indices.data(),   static_cast<uint32_t>(m), colours.data()};
    std::vector<ShadedVertex> shaded(3 * m);
    place_vertices<kProfile64>(mesh, draw, vp, shaded.data());
    RasterStats stats;
    draw_shaded_mesh<kProfile64>(target, state, mesh, draw, vp, shaded.data(), &stats);
    *triangles += stats.drawn;
  }
  for (size_t p = 0; p < depth.size(); ++p) {
    const uint32_t id = uint32_t{colour[3 * p]} << 16 | uint32_t{colour[3 * p + 1]} << 8 |
                        uint32_t{colour[3 * p + 2]};
    if (id != kNoPatch && id < drawn.front.size() && drawn.front[id]) {
      (*f)[id] += weights[p];
    }
  }
}

}  // namespace

std::vector<double> hemicube_face_weights(int face, int resolution) {
  const FaceView& view = kFaceViews[static_cast<size_t>(face)];
  const Vec3d right = cross(view.forward, view.up);
  const int rows = face_rows(face, resolution);
  const double step = 2.0 / resolution;
  auto at = [&](double x, double y) {
    return Vec3d{view.forward[0] + right[0] * x + view.up[0] * y,
                 view.forward[1] + right[1] * x + view.up[1] * y,
                 view.forward[2] + right[2] * x + view.up[2] * y};
  };
  std::vector<double> w(static_cast<size_t>(rows) * static_cast<size_t>(resolution));
  const Vec3d origin{0, 0, 0};
  const Vec3d normal{0, 0, 1};
  for (int r = 0; r < rows; ++r) {
    // Row 0 is the top of the frame (+up), as the core's viewport maps it.
    const double y0 = 1 - r * step;
    const double y1 = y0 - step;
    for (int c = 0; c < resolution; ++c) {
      const double x0 = -1 + c * step;
      const double x1 = x0 + step;
      const Vec3d a = at(x0, y0);
      const Vec3d b = at(x1, y0);
      const Vec3d d = at(x1, y1);
      const Vec3d e = at(x0, y1);
      w[static_cast<size_t>(r) * static_cast<size_t>(resolution) + static_cast<size_t>(c)] =
          point_to_triangle_form_factor(origin, normal, {a, b, d}) +
          point_to_triangle_form_factor(origin, normal, {a, d, e});
    }
  }
  return w;
}

HemicubeRenderer::HemicubeRenderer(const PatchMesh& mesh, const HemicubeOptions& options)
    : mesh_(mesh),
      resolution_(std::clamp(options.resolution + (options.resolution & 1), 8, 2048)),
      threads_(options.threads > 0
                   ? std::clamp(options.threads, 1, kFaces)
                   : static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 5u))) {
  Vec3d lo{1e300, 1e300, 1e300};
  Vec3d hi{-1e300, -1e300, -1e300};
  for (const Vec3d& p : mesh.positions) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  if (!mesh.positions.empty()) {
    const Vec3d size = sub(hi, lo);
    const double diagonal = std::sqrt(dot(size, size));
    scale_ = diagonal > 0 ? kDrawnExtent / diagonal : 1;
  }
  for (int face = 0; face < kFaces; ++face) {
    weights_[static_cast<size_t>(face)] = hemicube_face_weights(face, resolution_);
  }
}

std::vector<double> HemicubeRenderer::row(uint32_t i, const std::vector<bool>& /*skip*/) {
  const size_t count = mesh_.patches.size();
  std::vector<double> f(count, 0.0);
  if (i >= count) {
    return f;
  }
  const Patch& pi = mesh_.patches[i];
  Vec3d t1;
  Vec3d t2;
  tangent_frame(pi.normal, &t1, &t2);
  // In front of i's plane: a corner more than a millionth of the extent above it (a patch
  // in the plane, the neighbours of the same wall, is edge-on: it covers no pixel centre).
  const double in_front = 1e-6 * kDrawnExtent;
  DrawnPatches drawn;
  for (uint32_t j = 0; j < count; ++j) {
    if (j == i) {
      continue;
    }
    const Patch& pj = mesh_.patches[j];
    std::array<Vec3d, 3> local{};
    bool front_of_i = false;
    for (int k = 0; k < 3; ++k) {
      const Vec3d q =
          scaled(sub(mesh_.positions[pj.vertices[static_cast<size_t>(k)]], pi.centre), scale_);
      local[static_cast<size_t>(k)] = {dot(q, t1), dot(q, t2), dot(q, pi.normal)};
      front_of_i = front_of_i || local[static_cast<size_t>(k)][2] > in_front;
    }
    if (!front_of_i) {
      continue;
    }
    drawn.patches.push_back(j);
    // The front of a planar patch faces the centroid when the centroid lies above its plane.
    drawn.front.push_back(dot(pj.normal, sub(pi.centre, pj.centre)) > 0);
    drawn.local.insert(drawn.local.end(), local.begin(), local.end());
  }
  // Faces on the threads, each adding into its own values; summed in face order, so the
  // numbers do not depend on the thread count.
  std::array<std::vector<double>, kFaces> partial;
  std::array<uint64_t, kFaces> triangles{};
  auto run = [&](int t) {
    for (int face = t; face < kFaces; face += threads_) {
      auto k = static_cast<size_t>(face);
      partial[k].assign(drawn.patches.size(), 0.0);
      draw_face(face, resolution_, weights_[k], drawn, &partial[k], &triangles[k]);
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads_; ++t) {
    workers.emplace_back(run, t);
  }
  run(0);
  for (std::thread& w : workers) {
    w.join();
  }
  for (int face = 0; face < kFaces; ++face) {
    const auto k = static_cast<size_t>(face);
    for (size_t d = 0; d < drawn.patches.size(); ++d) {
      f[drawn.patches[d]] += partial[k][d];
    }
    triangles_ += triangles[k];
  }
  ++hemicubes_;
  return f;
}

std::string HemicubeRenderer::work() const {
  return std::to_string(hemicubes_) + " hemicubes of " + std::to_string(resolution_) + " px (" +
         std::to_string(triangles_) + " triangles drawn)";
}

}  // namespace fxr::radiosity
