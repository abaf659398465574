#include "fxr/scene/vertex_colours.hpp"

#include <cstddef>
#include <map>
#include <utility>

namespace fxr::scene {

bool attach_vertex_colours(const std::vector<Rgb8Colour>& input_colours,
                           const std::vector<uint32_t>& input_indices, MeshData* mesh) {
  if (mesh->indices.size() != input_indices.size() ||
      mesh->positions.size() != mesh->normals.size()) {
    return false;
  }
  for (const uint32_t v : input_indices) {
    if (v >= input_colours.size()) {
      return false;
    }
  }
  MeshData out;
  out.indices.reserve(mesh->indices.size());
  std::map<std::pair<uint32_t, Rgb8Colour>, uint32_t> split;  // (vertex, colour) -> new index
  for (size_t corner = 0; corner < mesh->indices.size(); ++corner) {
    const uint32_t vertex = mesh->indices[corner];
    if (vertex >= mesh->positions.size()) {
      return false;
    }
    const Rgb8Colour colour = input_colours[input_indices[corner]];
    const auto found =
        split.emplace(std::make_pair(vertex, colour), static_cast<uint32_t>(out.positions.size()));
    if (found.second) {  // first use of this (vertex, colour)
      out.positions.push_back(mesh->positions[vertex]);
      out.normals.push_back(mesh->normals[vertex]);
      out.colours.push_back(colour);
    }
    out.indices.push_back(found.first->second);
  }
  *mesh = std::move(out);
  return true;
}

}  // namespace fxr::scene
