// A scene as the host describes it (double precision): camera, lights, objects with their
// materials and animation, and the raster options. Built-in scenes come from
// builtin_scene(); the fixed-point renderer quantizes a scene with FixedScene.
#ifndef FXR_SCENE_SCENE_HPP
#define FXR_SCENE_SCENE_HPP

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fxr/core.hpp"
#include "fxr/scene/mesh_data.hpp"

namespace fxr::scene {

using Rgbd = std::array<double, 3>;

struct CameraDesc {
  Vec3d eye{0, 0, 3};
  Vec3d target{0, 0, 0};
  Vec3d up{0, 1, 0};
  double fovy_degrees = 60;
  double near_plane = 0.1;
  double far_plane = 10;
};

struct LightDesc {
  LightType type = LightType::kDirectional;
  Vec3d direction{0, 0, 1};  ///< directional: towards the light; spot: where the cone points
  Vec3d position{0, 0, 0};   ///< point and spot, world space
  double spot_cutoff_degrees = 30;
  int spot_falloff = 0;
  Rgbd intensity{1, 1, 1};
  /// Point and spot: > 0 makes the light an area light of this radius (world units) for the
  /// ray tracer's soft shadows (fxr/reference/raytrace.hpp); 0 is a point. The lighting
  /// formula and the rasterizers use only `position`.
  double radius = 0;
};

struct MaterialDesc {
  Rgbd ambient{0, 0, 0};
  Rgbd diffuse{0.8, 0.8, 0.8};
  Rgbd specular{0, 0, 0};
  int shininess = 1;
  /// Light the surface gives off by itself, per unit area and channel (radiant exitance). Only
  /// the radiosity bake (`fxr bake`, tools/radiosity) uses it; the renderers ignore it.
  Rgbd emission{0, 0, 0};
  /// The object is drawn unlit with its mesh's vertex colours (MeshData::colours, e.g. a baked
  /// radiosity): the lighting model and the coefficients above do not apply to it.
  bool vertex_colours = false;
  /// Ray tracer only (fxr/reference/raytrace.hpp; the rasterizers ignore them): the weights
  /// of the mirror reflection and of the refraction in the surface's colour, each in [0, 1]
  /// with reflectivity + transmissivity <= 1 (the lit colour keeps the rest), and the index
  /// of refraction of the object's inside (> 0; air outside is 1).
  double reflectivity = 0;
  double transmissivity = 0;
  double ior = 1.5;
  /// Translucency for the rasterizers (contract rule 15): the surface's alpha in [0, 1] (1
  /// opaque) and how it meets what is behind it. A material is translucent when its alpha is
  /// below 1 or its blend is additive or multiply; translucent objects are drawn after the
  /// opaque ones, back to front, and write no depth. `alpha_test` in [0, 1]: fragments whose
  /// alpha is below it are discarded (with one alpha per material: the whole object).
  double alpha = 1;
  BlendMode blend = BlendMode::kAlpha;
  double alpha_test = 0;
  bool translucent() const { return alpha < 1 || blend != BlendMode::kAlpha; }
};

/// Rotation per frame k: first `degrees_per_frame_first * k` about `axis_first`, then
/// `degrees_per_frame_second * k` about `axis_second` (axes 'x', 'y' or 'z').
struct SpinDesc {
  char axis_first = 'y';
  double degrees_per_frame_first = 0;
  char axis_second = 'x';
  double degrees_per_frame_second = 0;
};

struct ObjectDesc {
  MeshData mesh;
  MaterialDesc material;
  Vec3d translation{0, 0, 0};
  double scale = 1;
  SpinDesc spin;
};

struct Scene {
  std::string name;
  int width = 320;
  int height = 240;
  CameraDesc camera;
  std::vector<LightDesc> lights;
  Rgbd ambient_intensity{1, 1, 1};
  SpecularModel specular = SpecularModel::kBlinn;
  bool viewer_at_infinity = true;
  ShadeModel shading = ShadeModel::kGouraud;  ///< flat, Gouraud or Phong
  bool perspective_correct = false;           ///< interpolate colour / normals over 1 / w
  bool cull_back_faces = true;
  std::array<uint8_t, 3> clear_colour{0, 0, 0};
  std::vector<ObjectDesc> objects;
};

/// Empty when translucent materials can be drawn with this shading, else why not: the blended
/// path interpolates the Gouraud or flat colour in screen space, so Phong shading and
/// perspective correction are refused (scene files, and FixedScene::load after the tools'
/// --shading and --perspective).
inline std::string translucency_conflict(ShadeModel shading, bool perspective_correct) {
  if (shading != ShadeModel::kPhong && !perspective_correct) {
    return "";
  }
  return std::string(
             "a translucent material (alpha below 1, or blend \"add\" or \"multiply\") "
             "is drawn with flat or Gouraud shading without perspective correction; "
             "this scene asks for ") +
         (shading == ShadeModel::kPhong ? "Phong shading" : "perspective correction");
}

/// The index of the scene's first translucent object (MaterialDesc::translucent), if any: for
/// the paths that draw opaque objects only and say so.
inline std::optional<size_t> first_translucent_object(const Scene& s) {
  for (size_t i = 0; i < s.objects.size(); ++i) {
    if (s.objects[i].material.translucent()) {
      return i;
    }
  }
  return std::nullopt;
}

/// The names builtin_scene() knows, for help texts.
std::vector<std::string> builtin_scene_names();

/// A built-in scene by name (e.g. "torus-2304"), or nothing.
std::optional<Scene> builtin_scene(const std::string& name);

}  // namespace fxr::scene

#endif  // FXR_SCENE_SCENE_HPP
