#include <cmath>
#include <map>
#include <utility>

#include "fxr/scene/mesh_data.hpp"

namespace fxr::scene {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3d normalized(const Vec3d& v) {
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return len > 0 ? Vec3d{v[0] / len, v[1] / len, v[2] / len} : Vec3d{0, 0, 0};
}

void add_quad(MeshData& m, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

}  // namespace

MeshData make_cube(double size) {
  MeshData m;
  const double h = size / 2;
  // Each face: its normal n and two axes u, v with u x v = n, so (-u-v, u-v, u+v, -u+v)
  // runs counter-clockwise seen from outside.
  const Vec3d faces[6][3] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const auto& f : faces) {
    const auto base = static_cast<uint32_t>(m.positions.size());
    for (const auto& c : corners) {
      Vec3d p{};
      for (int k = 0; k < 3; ++k) {
        p[k] = h * (f[0][k] + c[0] * f[1][k] + c[1] * f[2][k]);
      }
      m.positions.push_back(p);
      m.normals.push_back(f[0]);
    }
    add_quad(m, base, base + 1, base + 2, base + 3);
  }
  return m;
}

MeshData make_plane(double width, double depth, int nx, int nz) {
  MeshData m;
  for (int j = 0; j <= nz; ++j) {
    for (int i = 0; i <= nx; ++i) {
      m.positions.push_back({width * (static_cast<double>(i) / nx - 0.5), 0,
                             depth * (0.5 - static_cast<double>(j) / nz)});
      m.normals.push_back({0, 1, 0});
    }
  }
  const auto row = static_cast<uint32_t>(nx + 1);
  for (int j = 0; j < nz; ++j) {
    for (int i = 0; i < nx; ++i) {
      const uint32_t a = static_cast<uint32_t>(j) * row + static_cast<uint32_t>(i);
      // Rows run towards -z, so (a, a+1, a+1+row, a+row) is counter-clockwise from +y.
      add_quad(m, a, a + 1, a + 1 + row, a + row);
    }
  }
  return m;
}

MeshData make_uv_sphere(double radius, int slices, int stacks) {
  MeshData m;
  for (int j = 0; j <= stacks; ++j) {
    const double theta = kPi * j / stacks;  // from +y down to -y
    // The poles and the seam column (i = slices) repeat exact coordinates, so the surface is
    // closed by position (sin(pi) and sin(2 pi) are not exactly 0 in double).
    const double sin_theta = j == 0 || j == stacks ? 0.0 : std::sin(theta);
    const double cos_theta = j == 0 ? 1.0 : j == stacks ? -1.0 : std::cos(theta);
    for (int i = 0; i <= slices; ++i) {
      const double phi = 2 * kPi * (i % slices) / slices;
      const Vec3d n{sin_theta * std::cos(phi), cos_theta, -sin_theta * std::sin(phi)};
      m.positions.push_back({radius * n[0], radius * n[1], radius * n[2]});
      m.normals.push_back(n);
    }
  }
  const auto row = static_cast<uint32_t>(slices + 1);
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const uint32_t a = static_cast<uint32_t>(j) * row + static_cast<uint32_t>(i);
      const uint32_t b = a + row;
      // phi grows towards -z seen from above, theta downwards: (a, b, b+1, a+1) is CCW.
      if (j != 0) {
        m.indices.insert(m.indices.end(), {a, b, a + 1});
      }
      if (j != stacks - 1) {
        m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
      }
    }
  }
  return m;
}

MeshData make_icosphere(double radius, int subdivisions) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) {
    p = normalized(p);
  }
  std::vector<uint32_t> f = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                             4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                             6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      const auto key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
      const auto it = midpoints.find(key);
      if (it != midpoints.end()) {
        return it->second;
      }
      v.push_back(normalized({v[a][0] + v[b][0], v[a][1] + v[b][1], v[a][2] + v[b][2]}));
      const auto index = static_cast<uint32_t>(v.size() - 1);
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<uint32_t> next;
    for (size_t i = 0; i + 2 < f.size(); i += 3) {
      const uint32_t a = f[i];
      const uint32_t b = f[i + 1];
      const uint32_t c = f[i + 2];
      const uint32_t ab = midpoint(a, b);
      const uint32_t bc = midpoint(b, c);
      const uint32_t ca = midpoint(c, a);
      next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    f = std::move(next);
  }
  MeshData m;
  for (const auto& p : v) {
    m.positions.push_back({radius * p[0], radius * p[1], radius * p[2]});
    m.normals.push_back(p);
  }
  m.indices = std::move(f);
  return m;
}

MeshData make_torus(double major, double minor, int major_segments, int minor_segments) {
  MeshData m;
  for (int i = 0; i < major_segments; ++i) {
    const double u = 2 * kPi * i / major_segments;
    for (int j = 0; j < minor_segments; ++j) {
      const double w = 2 * kPi * j / minor_segments;
      const double ring = major + minor * std::cos(w);
      m.positions.push_back({ring * std::cos(u), ring * std::sin(u), minor * std::sin(w)});
      m.normals.push_back({std::cos(w) * std::cos(u), std::cos(w) * std::sin(u), std::sin(w)});
    }
  }
  const auto n = static_cast<uint32_t>(minor_segments);
  for (int i = 0; i < major_segments; ++i) {
    const auto i0 = static_cast<uint32_t>(i);
    const auto i1 = static_cast<uint32_t>((i + 1) % major_segments);
    for (int j = 0; j < minor_segments; ++j) {
      const auto j0 = static_cast<uint32_t>(j);
      const auto j1 = static_cast<uint32_t>((j + 1) % minor_segments);
      // +u then +v is counter-clockwise seen from outside the tube.
      add_quad(m, i0 * n + j0, i1 * n + j0, i1 * n + j1, i0 * n + j1);
    }
  }
  return m;
}

}  // namespace fxr::scene
