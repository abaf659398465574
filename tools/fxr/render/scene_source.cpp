#include "render/scene_source.hpp"

#include <optional>

#include "fxr/scene/scene_file.hpp"

namespace fxr::tools {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

host_sim::Result load_scene_by_name(const std::string& name, scene::Scene* scene) {
  if (std::optional<scene::Scene> builtin = scene::builtin_scene(name)) {
    *scene = std::move(*builtin);
    return host_sim::Result();
  }
  if (!ends_with(name, ".json")) {
    std::string names;
    for (const std::string& n : scene::builtin_scene_names()) {
      names += (names.empty() ? "" : ", ") + n;
    }
    return host_sim::Result::error(host_sim::echo_path(name) + ": not a built-in scene (" + names +
                                   ") nor a scene file (.json)");
  }
  std::string error;
  if (!scene::load_scene_file(name, scene, &error)) {
    return host_sim::Result::error(error);
  }
  return host_sim::Result();
}

}  // namespace fxr::tools
