#include <cmath>

#include "fxr/scene/scene.hpp"

namespace fxr::scene {
namespace {

/// The benchmark scene: torus R = 1, r = 0.4, 48 x 24 segments,
/// axis along +z; 320 x 240, fovy 60, near 0.1, far 10, camera at (0, 0, 3.2) looking at
/// the origin; one white directional light towards (1, 1, 1); Blinn with the viewer at
/// infinity; Gouraud, back-face culling; frame k spins 3.6 k degrees about y, then 1.8 k
/// about x.
Scene torus_2304() {
  Scene s;
  s.name = "torus-2304";
  s.width = 320;
  s.height = 240;
  s.camera.eye = {0, 0, 3.2};
  s.camera.fovy_degrees = 60;
  s.camera.near_plane = 0.1;
  s.camera.far_plane = 10;
  LightDesc light;
  light.type = LightType::kDirectional;
  light.direction = {1, 1, 1};
  s.lights.push_back(light);
  ObjectDesc torus;
  torus.mesh = make_torus(1.0, 0.4, 48, 24);
  torus.material.diffuse = {0.8, 0.5, 0.2};
  torus.material.ambient = {0.08, 0.05, 0.02};
  torus.material.specular = {0.5, 0.5, 0.5};
  torus.material.shininess = 16;
  torus.spin = SpinDesc{'y', 3.6, 'x', 1.8};
  s.objects.push_back(std::move(torus));
  return s;
}

/// A small showcase: a lit icosphere and a spinning cube over a plane, with a spot light.
Scene shapes() {
  Scene s;
  s.name = "shapes";
  s.width = 240;
  s.height = 240;
  s.camera.eye = {0, 1.6, 4};
  s.camera.target = {0, 0.2, 0};
  LightDesc sun;
  sun.direction = {-0.5, 1, 0.8};
  sun.intensity = {0.8, 0.8, 0.75};
  s.lights.push_back(sun);
  LightDesc spot;
  spot.type = LightType::kSpot;
  spot.position = {0, 3, 1};
  spot.direction = {0, -1, -0.3};
  spot.spot_cutoff_degrees = 35;
  spot.spot_falloff = 4;
  spot.intensity = {0.5, 0.4, 0.3};
  s.lights.push_back(spot);
  s.ambient_intensity = {0.25, 0.25, 0.3};
  ObjectDesc floor;
  floor.mesh = make_plane(6, 6, 6, 6);
  floor.translation = {0, -0.8, 0};
  floor.material.diffuse = {0.4, 0.5, 0.4};
  floor.material.ambient = {0.4, 0.5, 0.4};
  s.objects.push_back(std::move(floor));
  ObjectDesc ball;
  ball.mesh = make_icosphere(0.7, 2);
  ball.translation = {-0.9, 0, 0};
  ball.material.diffuse = {0.2, 0.4, 0.9};
  ball.material.ambient = {0.2, 0.4, 0.9};
  ball.material.specular = {0.6, 0.6, 0.6};
  ball.material.shininess = 32;
  s.objects.push_back(std::move(ball));
  ObjectDesc cube;
  cube.mesh = make_cube(1.0);
  cube.translation = {0.9, 0, 0};
  cube.material.diffuse = {0.9, 0.3, 0.2};
  cube.material.ambient = {0.9, 0.3, 0.2};
  cube.material.specular = {0.3, 0.3, 0.3};
  cube.material.shininess = 8;
  cube.spin = SpinDesc{'y', 4.5, 'x', 2.0};
  s.objects.push_back(std::move(cube));
  return s;
}

/// The main job's default: an animated lit mesh for a 240 x 240 panel. A torus tumbling
/// under a white key light and a warm point light, Blinn highlights, Gouraud shading.
Scene demo() {
  Scene s;
  s.name = "demo";
  s.width = 240;
  s.height = 240;
  s.camera.eye = {0, 0, 3.4};
  s.camera.fovy_degrees = 50;
  LightDesc key;
  key.direction = {-0.4, 0.8, 1};
  key.intensity = {0.85, 0.85, 0.85};
  s.lights.push_back(key);
  LightDesc warm;
  warm.type = LightType::kPoint;
  warm.position = {2.5, -1.5, 2};
  warm.intensity = {0.6, 0.35, 0.15};
  s.lights.push_back(warm);
  s.ambient_intensity = {0.3, 0.3, 0.35};
  s.clear_colour = {12, 16, 32};
  ObjectDesc torus;
  torus.mesh = make_torus(0.9, 0.38, 40, 20);
  torus.material.diffuse = {0.2, 0.6, 0.75};
  torus.material.ambient = {0.2, 0.6, 0.75};
  torus.material.specular = {0.6, 0.6, 0.6};
  torus.material.shininess = 24;
  torus.spin = SpinDesc{'y', 9, 'x', 4.5};
  s.objects.push_back(std::move(torus));
  return s;
}

}  // namespace

std::vector<std::string> builtin_scene_names() { return {"demo", "torus-2304", "shapes"}; }

std::optional<Scene> builtin_scene(const std::string& name) {
  if (name == "torus-2304") {
    return torus_2304();
  }
  if (name == "shapes") {
    return shapes();
  }
  if (name == "demo") {
    return demo();
  }
  return std::nullopt;
}

}  // namespace fxr::scene
