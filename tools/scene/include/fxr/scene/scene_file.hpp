// Scene files: a JSON description of a Scene (scene.hpp) — frame size, camera, lights,
// lighting and raster options, and objects whose meshes are procedural or imported from
// OBJ / STL / PLY files. The format is documented in tools/scene/SCENE_FORMAT.md, with
// examples in tools/scene/examples/.
//
// Parsing is strict: an unknown or duplicate key, a wrong type or a value out of range is an
// error that names the file and the JSON path of the value, e.g.
//   scene.json: objects[1].material.diffuse: expected an array of 3 numbers
#ifndef FXR_SCENE_SCENE_FILE_HPP
#define FXR_SCENE_SCENE_FILE_HPP

#include <cstddef>
#include <string>

#include "fxr/scene/mesh_import.hpp"
#include "fxr/scene/scene.hpp"

namespace fxr::scene {

struct SceneFileOptions {
  /// Budgets for each object's mesh (imported or procedural; procedural meshes are checked
  /// before they are generated); the crease angle comes from the scene file (per object).
  uint32_t max_vertices = 65535;
  uint32_t max_triangles = 1000000;
  /// Budgets for all objects together: what one frame's vertex stage and scan conversion
  /// may cost. A scene beyond them is refused at the first object that crosses one.
  uint64_t max_scene_vertices = 1u << 20;
  uint64_t max_scene_triangles = 2000000;
};

/// Limits of a scene file, checked before it is parsed: its size, and how deep arrays and
/// objects nest (nlohmann's parser keeps a node per level: 20 MB of brackets took 2.2 GB; a
/// scene needs 4 levels). Lights: what the core's lighting cache holds (LightingCache, Blinn
/// half vectors of the first 8 lights); every light costs each vertex of every frame.
constexpr std::size_t kMaxSceneFileBytes = std::size_t{4} << 20;
constexpr int kMaxSceneJsonDepth = 32;
constexpr std::size_t kMaxSceneLights = 8;

/// Read and parse the scene file at `path`; mesh files are found relative to its folder.
/// The scene's name defaults to the file's stem. On failure returns false, leaves `scene`
/// untouched and sets `error` to one line starting with "<path>: ".
bool load_scene_file(const std::string& path, Scene* scene, std::string* error,
                     const SceneFileOptions& options = {});

/// Parse scene JSON `text`. `source_name` starts every message (and is the default scene
/// name's source: its stem); relative mesh paths are resolved against `base_dir`.
bool parse_scene_text(const std::string& text, const std::string& source_name,
                      const std::string& base_dir, Scene* scene, std::string* error,
                      const SceneFileOptions& options = {});

}  // namespace fxr::scene

#endif  // FXR_SCENE_SCENE_FILE_HPP
