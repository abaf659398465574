// Scenes by name on the command line: a built-in scene or a JSON scene file.
#ifndef FXR_TOOLS_SCENE_SOURCE_HPP
#define FXR_TOOLS_SCENE_SOURCE_HPP

#include <string>

#include "fxr/host_sim/result.hpp"
#include "fxr/scene/scene.hpp"

namespace fxr::tools {

/// `name` is a built-in scene (scene::builtin_scene_names()) or a path ending in .json.
host_sim::Result load_scene_by_name(const std::string& name, scene::Scene* scene);

bool ends_with(const std::string& s, const std::string& suffix);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_SCENE_SOURCE_HPP
