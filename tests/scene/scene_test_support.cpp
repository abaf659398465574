#include "scene_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <utility>

#include <unistd.h>

namespace fxr::scene::test {

ScratchDir::ScratchDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = "fxr_scene_test_" + std::to_string(getpid());
  if (info != nullptr) {
    name += std::string("_") + info->test_suite_name() + "_" + info->name();
  }
  for (char& c : name) {
    if (c == '/') {
      c = '_';
    }
  }
  path_ = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string ScratchDir::write(const std::string& name, const std::string& bytes) const {
  const std::filesystem::path file = path_ / name;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << bytes;
  return file.string();
}

double dot3(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double length3(const Vec3d& a) { return std::sqrt(dot3(a, a)); }

namespace {
Vec3d cross3(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3d sub3(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
}  // namespace

double signed_volume(const MeshData& mesh) {
  double v = 0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3d& a = mesh.positions[mesh.indices[3 * t]];
    const Vec3d& b = mesh.positions[mesh.indices[3 * t + 1]];
    const Vec3d& c = mesh.positions[mesh.indices[3 * t + 2]];
    v += dot3(a, cross3(b, c));
  }
  return v / 6;
}

std::vector<uint32_t> position_ids(const MeshData& mesh) {
  std::map<Vec3d, uint32_t> seen;
  std::vector<uint32_t> ids;
  for (const Vec3d& p : mesh.positions) {
    ids.push_back(seen.emplace(p, static_cast<uint32_t>(seen.size())).first->second);
  }
  return ids;
}

EdgeCensus edge_census(const MeshData& mesh) {
  const std::vector<uint32_t> id = position_ids(mesh);
  std::map<std::pair<uint32_t, uint32_t>, int> count;
  EdgeCensus census;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t p[3] = {id[mesh.indices[3 * t]], id[mesh.indices[3 * t + 1]],
                           id[mesh.indices[3 * t + 2]]};
    if (p[0] == p[1] || p[1] == p[2] || p[2] == p[0]) {
      ++census.degenerate;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      ++count[{p[k], p[(k + 1) % 3]}];
    }
  }
  census.directed_edges = count.size();
  for (const auto& [edge, n] : count) {
    if (n > 1) {
      ++census.repeated;
    }
    if (count.find({edge.second, edge.first}) == count.end()) {
      ++census.unmatched;
    }
  }
  return census;
}

Vec3d unit_face_normal(const MeshData& mesh, size_t t) {
  const Vec3d& a = mesh.positions[mesh.indices[3 * t]];
  const Vec3d& b = mesh.positions[mesh.indices[3 * t + 1]];
  const Vec3d& c = mesh.positions[mesh.indices[3 * t + 2]];
  const Vec3d n = cross3(sub3(b, a), sub3(c, a));
  const double len = length3(n);
  return len > 0 ? Vec3d{n[0] / len, n[1] / len, n[2] / len} : Vec3d{0, 0, 0};
}

std::string binary_stl(const std::vector<std::array<Vec3d, 3>>& triangles) {
  std::string out = "fxr binary stl";  // 80-byte header; must not start with "solid"
  out.resize(80, '\0');
  auto put_u32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) {
      out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
    }
  };
  auto put_float = [&](double d) {
    const auto f = static_cast<float>(d);
    uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    put_u32(bits);
  };
  put_u32(static_cast<uint32_t>(triangles.size()));
  for (const auto& tri : triangles) {
    for (int i = 0; i < 3; ++i) {
      put_float(0);  // facet normal: ignored by the importer
    }
    for (const Vec3d& p : tri) {
      for (double c : p) {
        put_float(c);
      }
    }
    out.push_back('\0');  // attribute byte count
    out.push_back('\0');
  }
  return out;
}

}  // namespace fxr::scene::test
