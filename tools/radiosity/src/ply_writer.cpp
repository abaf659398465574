#include "fxr/radiosity/ply_writer.hpp"

#include <cstring>
#include <iomanip>
#include <locale>
#include <sstream>

namespace fxr::radiosity {
namespace {

void append(std::vector<uint8_t>* out, const std::string& text) {
  out->insert(out->end(), text.begin(), text.end());
}

void append_u32_le(std::vector<uint8_t>* out, uint32_t v) {
  for (int shift = 0; shift < 32; shift += 8) {
    out->push_back(static_cast<uint8_t>(v >> shift));
  }
}

void append_f32_le(std::vector<uint8_t>* out, double v) {
  const auto f = static_cast<float>(v);
  uint32_t bits = 0;
  static_assert(sizeof(bits) == sizeof(f), "IEEE binary32");
  std::memcpy(&bits, &f, sizeof(bits));
  append_u32_le(out, bits);
}

/// The float's value with 9 significant digits (%.9g), whatever the global locale.
std::string ascii_float(double v) {
  std::ostringstream text;
  text.imbue(std::locale::classic());
  text << std::setprecision(9) << static_cast<double>(static_cast<float>(v));
  return text.str();
}

}  // namespace

std::vector<uint8_t> ply_bytes(const PatchMesh& mesh, const std::vector<Rgb8>& colours,
                               PlyEncoding encoding, const std::string& comment) {
  std::vector<uint8_t> out;
  const bool ascii = encoding == PlyEncoding::kAscii;
  append(&out, std::string("ply\nformat ") + (ascii ? "ascii" : "binary_little_endian") + " 1.0\n");
  if (!comment.empty()) {
    append(&out, "comment " + comment + "\n");
  }
  append(&out, "element vertex " + std::to_string(mesh.positions.size()) +
                   "\nproperty float x\nproperty float y\nproperty float z\n"
                   "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                   "element face " +
                   std::to_string(mesh.patches.size()) +
                   "\nproperty list uchar uint vertex_indices\nend_header\n");
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3d& p = mesh.positions[v];
    const Rgb8& c = colours[v];
    if (ascii) {
      append(&out, ascii_float(p[0]) + " " + ascii_float(p[1]) + " " + ascii_float(p[2]) + " " +
                       std::to_string(c[0]) + " " + std::to_string(c[1]) + " " +
                       std::to_string(c[2]) + "\n");
    } else {
      for (double coordinate : p) {
        append_f32_le(&out, coordinate);
      }
      out.insert(out.end(), c.begin(), c.end());
    }
  }
  for (const Patch& patch : mesh.patches) {
    if (ascii) {
      append(&out, "3 " + std::to_string(patch.vertices[0]) + " " +
                       std::to_string(patch.vertices[1]) + " " + std::to_string(patch.vertices[2]) +
                       "\n");
    } else {
      out.push_back(3);
      for (uint32_t v : patch.vertices) {
        append_u32_le(&out, v);
      }
    }
  }
  return out;
}

}  // namespace fxr::radiosity
