// Scene files: a good file parses into the Scene it describes; bad keys, types and ranges
// give one-line errors naming the file and the JSON path.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fxr/scene/fixed_scene.hpp"
#include "fxr/scene/scene_file.hpp"
#include "scene_test_support.hpp"

namespace fxr::scene {
namespace {

using test::ScratchDir;

Scene parse_ok(const std::string& text, const std::string& base_dir = "") {
  Scene s;
  std::string error;
  EXPECT_TRUE(parse_scene_text(text, "scene.json", base_dir, &s, &error)) << error;
  return s;
}

std::string parse_error(const std::string& text) {
  Scene s;
  s.name = "untouched";
  std::string error;
  EXPECT_FALSE(parse_scene_text(text, "scene.json", "", &s, &error)) << text;
  EXPECT_EQ(s.name, "untouched") << "the scene is untouched on failure";
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  return error;
}

TEST(SceneFile, GoodFileSetsEveryField) {
  const Scene s = parse_ok(R"({
    "version": 1,
    "name": "everything",
    "width": 200, "height": 100,
    "camera": {"eye": [1, 2, 3], "target": [0, 0.5, 0], "up": [0, 0, 1], "fovy": 45,
               "near": 0.25, "far": 50},
    "lights": [
      {"type": "directional", "direction": [0, 1, 0], "intensity": [0.5, 0.6, 0.7]},
      {"type": "point", "position": [1, 1, 1]},
      {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cutoff": 20,
       "falloff": 3, "intensity": [2, 2, 2]}
    ],
    "ambient_intensity": [0.1, 0.2, 0.3],
    "specular_model": "phong",
    "viewer_at_infinity": false,
    "shading": "flat",
    "cull_back_faces": false,
    "clear_colour": [10, 20, 255],
    "objects": [
      {"mesh": {"type": "cube", "size": 2},
       "material": {"ambient": [0.1, 0.1, 0.1], "diffuse": [0.9, 0.1, 0.1],
                    "specular": [1, 1, 1], "shininess": 64},
       "translation": [0, 1, -2], "scale": 0.5,
       "spin": [{"axis": "z", "degrees_per_frame": -2}, {"axis": "y", "degrees_per_frame": 1}]},
      {"mesh": {"type": "plane", "width": 3, "depth": 2, "segments": [3, 2]}},
      {"mesh": {"type": "sphere", "radius": 0.5, "segments": [8, 4]}},
      {"mesh": {"type": "icosphere", "radius": 2, "subdivisions": 1}},
      {"mesh": {"type": "torus", "major": 1, "minor": 0.25, "segments": [12, 6]}}
    ]
  })");
  EXPECT_EQ(s.name, "everything");
  EXPECT_EQ(s.width, 200);
  EXPECT_EQ(s.height, 100);
  EXPECT_EQ(s.camera.eye, (Vec3d{1, 2, 3}));
  EXPECT_EQ(s.camera.target, (Vec3d{0, 0.5, 0}));
  EXPECT_EQ(s.camera.up, (Vec3d{0, 0, 1}));
  EXPECT_EQ(s.camera.fovy_degrees, 45);
  EXPECT_EQ(s.camera.near_plane, 0.25);
  EXPECT_EQ(s.camera.far_plane, 50);
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].type, LightType::kDirectional);
  EXPECT_EQ(s.lights[0].direction, (Vec3d{0, 1, 0}));
  EXPECT_EQ(s.lights[0].intensity, (Rgbd{0.5, 0.6, 0.7}));
  EXPECT_EQ(s.lights[1].type, LightType::kPoint);
  EXPECT_EQ(s.lights[1].position, (Vec3d{1, 1, 1}));
  EXPECT_EQ(s.lights[1].intensity, (Rgbd{1, 1, 1}));
  EXPECT_EQ(s.lights[2].type, LightType::kSpot);
  EXPECT_EQ(s.lights[2].direction, (Vec3d{0, -1, 0}));
  EXPECT_EQ(s.lights[2].spot_cutoff_degrees, 20);
  EXPECT_EQ(s.lights[2].spot_falloff, 3);
  EXPECT_EQ(s.ambient_intensity, (Rgbd{0.1, 0.2, 0.3}));
  EXPECT_EQ(s.specular, SpecularModel::kPhong);
  EXPECT_FALSE(s.viewer_at_infinity);
  EXPECT_EQ(s.shading, ShadeModel::kFlat);
  EXPECT_FALSE(s.cull_back_faces);
  EXPECT_EQ(s.clear_colour, (std::array<uint8_t, 3>{10, 20, 255}));
  ASSERT_EQ(s.objects.size(), 5u);
  const ObjectDesc& cube = s.objects[0];
  EXPECT_EQ(cube.mesh.positions, make_cube(2).positions);
  EXPECT_EQ(cube.material.diffuse, (Rgbd{0.9, 0.1, 0.1}));
  EXPECT_EQ(cube.material.shininess, 64);
  EXPECT_EQ(cube.translation, (Vec3d{0, 1, -2}));
  EXPECT_EQ(cube.scale, 0.5);
  EXPECT_EQ(cube.spin.axis_first, 'z');
  EXPECT_EQ(cube.spin.degrees_per_frame_first, -2);
  EXPECT_EQ(cube.spin.axis_second, 'y');
  EXPECT_EQ(cube.spin.degrees_per_frame_second, 1);
  EXPECT_EQ(s.objects[1].mesh.positions, make_plane(3, 2, 3, 2).positions);
  EXPECT_EQ(s.objects[2].mesh.positions, make_uv_sphere(0.5, 8, 4).positions);
  EXPECT_EQ(s.objects[3].mesh.positions, make_icosphere(2, 1).positions);
  EXPECT_EQ(s.objects[4].mesh.positions, make_torus(1, 0.25, 12, 6).positions);
  FixedScene fixed;
  std::string error;
  EXPECT_TRUE(fixed.load(s, &error)) << error;
}

TEST(SceneFile, DefaultsAreTheSceneDefaults) {
  const Scene s = parse_ok("{}");
  const Scene d;
  EXPECT_EQ(s.name, "scene") << "the file's stem";
  EXPECT_EQ(s.width, d.width);
  EXPECT_EQ(s.height, d.height);
  EXPECT_EQ(s.camera.eye, d.camera.eye);
  EXPECT_EQ(s.camera.fovy_degrees, d.camera.fovy_degrees);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_TRUE(s.objects.empty());
  EXPECT_EQ(s.specular, d.specular);
  EXPECT_EQ(s.shading, d.shading);
  EXPECT_EQ(s.cull_back_faces, d.cull_back_faces);
  const Scene torus = parse_ok(R"({"objects": [{"mesh": {"type": "torus"}}]})");
  EXPECT_EQ(torus.objects[0].mesh.positions, make_torus(1, 0.4, 48, 24).positions);
  EXPECT_EQ(parse_ok(R"({"width": 320.0})").width, 320) << "an integral number is an integer";
}

TEST(SceneFileErrors, MessagesNameTheFileAndThePath) {
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "cube"}},
                                        {"mesh": {"type": "cube"},
                                         "material": {"diffuse": "red"}}]})"),
            "scene.json: objects[1].material.diffuse: expected an array of 3 numbers");
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "cube"},
                                         "material": {"diffuse": [1, 2]}}]})"),
            "scene.json: objects[0].material.diffuse: expected an array of 3 numbers");
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "cube"},
                                         "material": {"diffuse": [1, 20, 0]}}]})"),
            "scene.json: objects[0].material.diffuse[1]: expected a number in [0, 16], got 20");
}

TEST(SceneFileErrors, UnknownKeys) {
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "cube"}, "materal": {}}]})"),
            "scene.json: objects[0].materal: unknown key (did you mean \"material\"?)");
  EXPECT_EQ(parse_error(R"({"clear_color": [0, 0, 0]})"),
            "scene.json: clear_color: unknown key (did you mean \"clear_colour\"?)");
  const std::string listed = parse_error(R"({"camera": {"zoom": 2}})");
  EXPECT_EQ(listed.rfind("scene.json: camera.zoom: unknown key; expected one of: eye, target", 0),
            0u)
      << listed;
  EXPECT_EQ(parse_error(R"({"lights": [{"type": "directional", "position": [0, 1, 0]}]})")
                .rfind("scene.json: lights[0].position: unknown key", 0),
            0u)
      << "a directional light has no position";
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "cube", "radius": 1}}]})")
                .rfind("scene.json: objects[0].mesh.radius: unknown key", 0),
            0u);
}

TEST(SceneFileErrors, WrongTypes) {
  EXPECT_EQ(parse_error(R"({"width": "320"})"),
            "scene.json: width: expected an integer in 1..2048");
  EXPECT_EQ(parse_error(R"({"width": 320.5})"),
            "scene.json: width: expected an integer in 1..2048, got 320.5");
  EXPECT_EQ(parse_error(R"({"cull_back_faces": 1})"),
            "scene.json: cull_back_faces: expected true or false");
  EXPECT_EQ(parse_error(R"({"camera": [0, 0, 3]})"), "scene.json: camera: expected an object");
  EXPECT_EQ(parse_error(R"({"lights": {"type": "point"}})"),
            "scene.json: lights: expected an array");
  EXPECT_EQ(parse_error(R"({"specular_model": "cook-torrance"})"),
            "scene.json: specular_model: expected one of \"phong\", \"blinn\", got "
            "\"cook-torrance\"");
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": 3}]})"),
            "scene.json: objects[0].mesh: expected a mesh file name or an object with a "
            "\"type\"");
  EXPECT_EQ(parse_error("[1, 2]"), "scene.json: expected a JSON object at the top level");
}

TEST(SceneFileErrors, Ranges) {
  EXPECT_EQ(parse_error(R"({"camera": {"fovy": 180}})"),
            "scene.json: camera.fovy: expected a number in (0, 180), got 180");
  EXPECT_EQ(parse_error(R"({"camera": {"near": 2, "far": 1}})"),
            "scene.json: camera.far: far (1) must be greater than near (2)");
  EXPECT_EQ(parse_error(R"({"camera": {"eye": [0, 0, 0]}})"),
            "scene.json: camera: eye and target must differ");
  EXPECT_EQ(parse_error(R"({"camera": {"up": [0, 0, 1]}})"),
            "scene.json: camera.up: up must not be parallel to the view direction (target - eye)");
  EXPECT_EQ(parse_error(R"({"width": 0})"),
            "scene.json: width: expected an integer in 1..2048, got 0");
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "cube", "size": -1}}]})"),
            "scene.json: objects[0].mesh.size: expected a number in (0, 16384], got -1");
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "cube"}, "scale": 0}]})"),
            "scene.json: objects[0].scale: expected a number in (0, 256), got 0");
  EXPECT_EQ(parse_error(R"({"lights": [{"type": "spot", "direction": [0, 0, 0]}]})"),
            "scene.json: lights[0].direction: expected a non-zero direction");
  EXPECT_EQ(parse_error(R"({"clear_colour": [0, 256, 0]})"),
            "scene.json: clear_colour[1]: expected an integer in 0..255, got 256");
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "torus", "segments": [1000, 1000]}}]})"),
            "scene.json: objects[0].mesh.segments: the mesh would have 1000000 vertices, more than "
            "the 65535 16-bit indices can address");
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "icosphere", "subdivisions": 7}}]})"),
            "scene.json: objects[0].mesh.subdivisions: expected an integer in 0..6, got 7");
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "sphere", "segments": [2, 2]}}]})"),
            "scene.json: objects[0].mesh.segments[0]: expected an integer in 3..65535, got 2");
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "plane", "segments": [1]}}]})"),
            "scene.json: objects[0].mesh.segments: expected an array of 2 integers");
  EXPECT_EQ(parse_error(R"({"version": 2})"),
            "scene.json: version: expected an integer in 1..1, got 2");
}

TEST(SceneFile, RayTracedMaterialsAndAreaLights) {
  const Scene s = parse_ok(R"({"lights": [{"type": "point", "radius": 0.25},
                                          {"type": "spot", "radius": 2},
                                          {"type": "point"}],
                               "objects": [{"mesh": {"type": "cube"},
                                            "material": {"reflectivity": 0.25,
                                                         "transmissivity": 0.75, "ior": 1.33}},
                                           {"mesh": {"type": "cube"}}]})");
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].radius, 0.25);
  EXPECT_EQ(s.lights[1].radius, 2);
  EXPECT_EQ(s.lights[2].radius, 0) << "a point light by default";
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].material.reflectivity, 0.25);
  EXPECT_EQ(s.objects[0].material.transmissivity, 0.75);
  EXPECT_EQ(s.objects[0].material.ior, 1.33);
  EXPECT_EQ(s.objects[1].material.reflectivity, 0);
  EXPECT_EQ(s.objects[1].material.transmissivity, 0);
  EXPECT_EQ(s.objects[1].material.ior, 1.5) << "glass by default";
}

TEST(SceneFileErrors, RayTracedMaterialsAndAreaLights) {
  auto material = [](const std::string& members) {
    return parse_error(R"({"objects": [{"mesh": {"type": "cube"}, "material": {)" + members +
                       "}}]}");
  };
  EXPECT_EQ(material(R"("reflectivity": -0.5)"),
            "scene.json: objects[0].material.reflectivity: expected a number in [0, 1], got -0.5");
  EXPECT_EQ(material(R"("reflectivity": 1.5)"),
            "scene.json: objects[0].material.reflectivity: expected a number in [0, 1], got 1.5");
  EXPECT_EQ(material(R"("transmissivity": 2)"),
            "scene.json: objects[0].material.transmissivity: expected a number in [0, 1], got 2");
  EXPECT_EQ(material(R"("transmissivity": "clear")"),
            "scene.json: objects[0].material.transmissivity: expected a number");
  EXPECT_EQ(material(R"("reflectivity": 0.5, "transmissivity": 0.75)"),
            "scene.json: objects[0].material.transmissivity: reflectivity (0.5) + transmissivity "
            "(0.75) must be at most 1");
  EXPECT_EQ(material(R"("ior": 0)"),
            "scene.json: objects[0].material.ior: expected a number in (0, 16384], got 0");
  EXPECT_EQ(material(R"("ior": -1.5)"),
            "scene.json: objects[0].material.ior: expected a number in (0, 16384], got -1.5");
  // JSON has no NaN: the text is refused by the parser before any key is read.
  EXPECT_NE(material(R"("ior": NaN)").find("syntax error"), std::string::npos);
  EXPECT_EQ(parse_error(R"({"lights": [{"type": "point", "radius": -1}]})"),
            "scene.json: lights[0].radius: expected a number in [0, 16384], got -1");
  EXPECT_EQ(parse_error(R"({"lights": [{"type": "directional", "radius": 1}]})")
                .rfind("scene.json: lights[0].radius: unknown key", 0),
            0u)
      << "a directional light has no area";
}

TEST(SceneFile, TranslucentMaterials) {
  const Scene s = parse_ok(R"({"objects": [
      {"mesh": {"type": "cube"}, "material": {"alpha": 0.4}},
      {"mesh": {"type": "cube"}, "material": {"alpha": 0.7, "blend": "add", "alpha_test": 0.5}},
      {"mesh": {"type": "cube"}, "material": {"blend": "multiply"}},
      {"mesh": {"type": "cube"}, "material": {"alpha": 1, "blend": "alpha"}},
      {"mesh": {"type": "cube"}}]})");
  ASSERT_EQ(s.objects.size(), 5u);
  EXPECT_EQ(s.objects[0].material.alpha, 0.4);
  EXPECT_EQ(s.objects[0].material.blend, BlendMode::kAlpha);
  EXPECT_TRUE(s.objects[0].material.translucent());
  EXPECT_EQ(s.objects[1].material.blend, BlendMode::kAdd);
  EXPECT_EQ(s.objects[1].material.alpha_test, 0.5);
  EXPECT_TRUE(s.objects[2].material.translucent()) << "multiply reads the target at alpha 1";
  EXPECT_FALSE(s.objects[3].material.translucent()) << "alpha 1 with the alpha blend is opaque";
  EXPECT_FALSE(s.objects[4].material.translucent());
  EXPECT_EQ(s.objects[4].material.alpha, 1);
  // Quantized to 8 bits for the core: round(255 x).
  FixedScene fixed;
  std::string error;
  ASSERT_TRUE(fixed.load(s, &error)) << error;
  EXPECT_EQ(fixed.objects()[0].surface.alpha, 102);
  EXPECT_EQ(fixed.objects()[1].surface.alpha, 179) << "178.5 rounds up";
  EXPECT_EQ(fixed.objects()[1].surface.blend.alpha_test, 128) << "127.5 rounds up";
  EXPECT_EQ(fixed.objects()[1].surface.blend.mode, BlendMode::kAdd);
  EXPECT_TRUE(fixed.objects()[2].translucent);
  EXPECT_FALSE(fixed.objects()[3].translucent);
  // A shading the tools set after the file (--shading, --perspective) is checked on load.
  Scene phong = s;
  phong.shading = ShadeModel::kPhong;
  EXPECT_FALSE(fixed.load(phong, &error));
  EXPECT_EQ(error.rfind("object 0: material: a translucent material", 0), 0u) << error;
  // Drawn opaque ones first, then the translucent ones farthest origin first.
  const Scene placed = parse_ok(R"({"objects": [
      {"mesh": {"type": "cube"}, "translation": [0, 0, 1], "material": {"alpha": 0.5}},
      {"mesh": {"type": "cube"}, "translation": [0, 0, -2], "material": {"alpha": 0.5}},
      {"mesh": {"type": "cube"}, "translation": [0, 0, 0.5]},
      {"mesh": {"type": "cube"}, "translation": [0, 0, -2], "material": {"blend": "add"}}]})");
  ASSERT_TRUE(fixed.load(placed, &error)) << error;
  FramePlan plan;
  fixed.plan_frame(0, &plan);
  EXPECT_EQ(plan.drawing_order, (std::vector<size_t>{2, 1, 3, 0}));
}

TEST(SceneFileErrors, TranslucentMaterials) {
  auto material = [](const std::string& members) {
    return parse_error(R"({"objects": [{"mesh": {"type": "cube"}, "material": {)" + members +
                       "}}]}");
  };
  EXPECT_EQ(material(R"("alpha": 1.5)"),
            "scene.json: objects[0].material.alpha: expected a number in [0, 1], got 1.5");
  EXPECT_EQ(material(R"("alpha": -0.25)"),
            "scene.json: objects[0].material.alpha: expected a number in [0, 1], got -0.25");
  EXPECT_EQ(material(R"("alpha": "half")"),
            "scene.json: objects[0].material.alpha: expected a number");
  EXPECT_EQ(material(R"("alpha_test": 2)"),
            "scene.json: objects[0].material.alpha_test: expected a number in [0, 1], got 2");
  EXPECT_EQ(material(R"("blend": "screen")").rfind("scene.json: objects[0].material.blend: ", 0),
            0u);
  EXPECT_NE(material(R"("blend": "screen")").find(R"("alpha", "add", "multiply")"),
            std::string::npos);
  for (const char* options : {R"("shading": "phong")", R"("perspective_correct": true)"}) {
    const std::string e = parse_error(std::string("{") + options +
                                      R"(, "objects": [{"mesh": {"type": "cube"},
                                             "material": {"alpha": 0.5}}]})");
    EXPECT_EQ(e.rfind("scene.json: objects[0].material: a translucent material", 0), 0u) << e;
  }
}

TEST(SceneFile, ShadingModelsAndPerspective) {
  const std::pair<const char*, ShadeModel> cases[] = {{"flat", ShadeModel::kFlat},
                                                      {"gouraud", ShadeModel::kGouraud},
                                                      {"phong", ShadeModel::kPhong}};
  for (const auto& [name, model] : cases) {
    Scene scene;
    std::string error;
    const std::string text =
        std::string(R"({"shading": ")") + name + R"(", "perspective_correct": true})";
    ASSERT_TRUE(parse_scene_text(text, "scene.json", ".", &scene, &error)) << error;
    EXPECT_EQ(scene.shading, model) << name;
    EXPECT_TRUE(scene.perspective_correct);
  }
  EXPECT_EQ(parse_error(R"({"shading": "toon"})"),
            "scene.json: shading: expected one of \"flat\", \"gouraud\", \"phong\", got "
            "\"toon\"");
}

TEST(SceneFileErrors, MissingKeysSpinAndCrease) {
  EXPECT_EQ(parse_error(R"({"objects": [{"material": {}}]})"),
            "scene.json: objects[0]: missing key \"mesh\"");
  EXPECT_EQ(parse_error(R"({"lights": [{"direction": [0, 1, 0]}]})"),
            "scene.json: lights[0]: missing key \"type\"");
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "cube"}, "spin": [
                              {"axis": "x", "degrees_per_frame": 1},
                              {"axis": "y", "degrees_per_frame": 1},
                              {"axis": "z", "degrees_per_frame": 1}]}]})"),
            "scene.json: objects[0].spin: at most 2 rotations (the first about one axis, then "
            "one about another)");
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "cube"}, "spin": [{"axis": "w"}]}]})"),
            "scene.json: objects[0].spin[0].axis: expected one of \"x\", \"y\", \"z\", got \"w\"");
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "cube"}, "crease_angle": 30}]})"),
            "scene.json: objects[0].crease_angle: applies to meshes read from files only "
            "(procedural meshes have exact normals)");
}

TEST(SceneFileErrors, SyntaxErrorsAndDuplicateKeys) {
  const std::string syntax = parse_error("{\n  \"width\": 320,\n  \"height\": ,\n}");
  EXPECT_EQ(syntax.rfind("scene.json: parse error at line 3, column 13", 0), 0u) << syntax;
  EXPECT_EQ(parse_error(""), parse_error("")) << "stable";
  EXPECT_EQ(parse_error("").rfind("scene.json: ", 0), 0u);
  EXPECT_EQ(parse_error(R"({"objects": [{"mesh": {"type": "cube"}},
                                        {"mesh": {"type": "cube"}, "scale": 1, "scale": 2}]})"),
            "scene.json: objects[1].scale: duplicate key");
  EXPECT_EQ(parse_error(R"({"width": 10, "camera": {"fovy": 10}, "width": 20})"),
            "scene.json: width: duplicate key");
  EXPECT_EQ(parse_error(R"({"width": 1e400})"), "scene.json: number overflow parsing '1e400'");
  EXPECT_EQ(parse_error("{\"a\\nb\": 1}"),
            "scene.json: \"a\\nb\": unknown key; expected one of: version, name, width, height, "
            "camera, lights, ambient_intensity, specular_model, viewer_at_infinity, shading, "
            "cull_back_faces, perspective_correct, clear_colour, objects");
}

TEST(SceneFile, MeshFilesAreFoundRelativeToTheSceneFile) {
  const ScratchDir dir;
  dir.write("models/tri.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n"
            "f 2 3 4\n");
  const std::string scene_path =
      dir.write("a.json",
                R"({"objects": [{"mesh": "models/tri.obj", "crease_angle": 180},
                      {"mesh": "models/tri.obj"}]})");
  Scene s;
  std::string error;
  ASSERT_TRUE(load_scene_file(scene_path, &s, &error)) << error;
  EXPECT_EQ(s.name, "a");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].mesh.positions.size(), 4u) << "smooth";
  EXPECT_EQ(s.objects[1].mesh.positions.size(), 12u) << "default crease 60: every edge sharp";
  FixedScene fixed;
  EXPECT_TRUE(fixed.load(s, &error)) << error;
}

TEST(SceneFile, VertexColouredObjectsAreDrawnUnlit) {
  const ScratchDir dir;
  dir.write("tri.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n");
  const std::string scene_path = dir.write("a.json", R"({"lights": [{"type": "directional"}],
                    "objects": [{"mesh": "tri.ply", "material": {"vertex_colours": true}},
                                {"mesh": "tri.ply"}]})");
  Scene s;
  std::string error;
  ASSERT_TRUE(load_scene_file(scene_path, &s, &error)) << error;
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_TRUE(s.objects[0].material.vertex_colours);
  ASSERT_EQ(s.objects[0].mesh.colours.size(), 3u);
  EXPECT_EQ(s.objects[0].mesh.colours[1], (Rgb8Colour{0, 255, 0}));
  EXPECT_TRUE(s.objects[1].mesh.colours.empty()) << "not asked for: dropped";
  FixedScene fixed;
  ASSERT_TRUE(fixed.load(s, &error)) << error;
  const MeshView coloured = fixed.objects()[0].mesh.view();
  ASSERT_NE(coloured.colors, nullptr);
  EXPECT_EQ(coloured.colors[3], 0);
  EXPECT_EQ(coloured.colors[4], 255);
  EXPECT_EQ(fixed.objects()[1].mesh.view().colors, nullptr);
  FramePlan plan;
  fixed.plan_frame(0, &plan);
  EXPECT_EQ(plan.draws[0].lighting, nullptr) << "the vertex-coloured object is unlit";
  EXPECT_NE(plan.draws[1].lighting, nullptr) << "the other object is lit";

  const std::string lit_path = dir.write("b.json", R"({"objects": [{"mesh": "tri.ply",
                                 "material": {"vertex_colours": true, "diffuse": [1, 1, 1]}}]})");
  EXPECT_FALSE(load_scene_file(lit_path, &s, &error));
  EXPECT_EQ(error, lit_path +
                       ": objects[0].material.diffuse: does not apply to a vertex-coloured "
                       "material (it is drawn unlit, in the mesh's vertex colours)");
  const std::string cube_path = dir.write(
      "c.json",
      R"({"objects": [{"mesh": {"type": "cube"}, "material": {"vertex_colours": true}}]})");
  EXPECT_FALSE(load_scene_file(cube_path, &s, &error));
  EXPECT_EQ(error, cube_path +
                       ": objects[0].material.vertex_colours: needs a mesh file with vertex "
                       "colours (procedural meshes have none)");
  dir.write("plain.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string plain_path = dir.write(
      "d.json", R"({"objects": [{"mesh": "plain.obj", "material": {"vertex_colours": true}}]})");
  EXPECT_FALSE(load_scene_file(plain_path, &s, &error));
  EXPECT_EQ(error, plain_path + ": objects[0].mesh: " + (dir.path() / "plain.obj").string() +
                       ": no vertex colours (a vertex-coloured object needs a colour per vertex)");
  const std::string type_path = dir.write(
      "e.json", R"({"objects": [{"mesh": "tri.ply", "material": {"vertex_colours": 1}}]})");
  EXPECT_FALSE(load_scene_file(type_path, &s, &error));
  EXPECT_NE(error.find("objects[0].material.vertex_colours: expected"), std::string::npos) << error;
}

TEST(SceneFileErrors, MeshFileErrorsCarryThePathOfTheKey) {
  const ScratchDir dir;
  const std::string scene_path = dir.write("s.json", R"({"objects": [{"mesh": "missing.obj"}]})");
  Scene s;
  std::string error;
  EXPECT_FALSE(load_scene_file(scene_path, &s, &error));
  EXPECT_EQ(error, scene_path + ": objects[0].mesh: " + (dir.path() / "missing.obj").string() +
                       ": no such file");
  dir.write("big.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string budget_path = dir.write("b.json", R"({"objects": [{"mesh": "big.obj"}]})");
  SceneFileOptions tight;
  tight.max_vertices = 10;
  EXPECT_FALSE(load_scene_file(budget_path, &s, &error, tight));
  EXPECT_NE(error.find("exceed the vertex budget of 10"), std::string::npos) << error;
  EXPECT_FALSE(load_scene_file((dir.path() / "none.json").string(), &s, &error));
  EXPECT_EQ(error, (dir.path() / "none.json").string() + ": no such file");
}

TEST(SceneFile, LightsAreLimitedToWhatTheCoreCaches) {
  std::string lights;
  for (size_t i = 0; i < kMaxSceneLights; ++i) {
    lights +=
        std::string(i == 0 ? "" : ", ") + R"({"type": "directional", "direction": [0, 1, 0]})";
  }
  EXPECT_EQ(parse_ok(R"({"lights": [)" + lights + "]}").lights.size(), 8u);
  // 10,000 lights took 9.7 s a frame.
  EXPECT_EQ(parse_error(R"({"lights": [)" + lights + R"(, {"type": "point"}]})"),
            "scene.json: lights: 9 lights, more than the limit of 8");
}

TEST(SceneFile, NestingAndSizeAreBoundedBeforeParsing) {
  // 20 MB of brackets took 2.2 GB in the parser: depth and size are checked on the text.
  EXPECT_EQ(parse_error("\n  " + std::string(33, '[')),
            "scene.json: line 2, column 35: arrays and objects nested deeper than 32 levels, the "
            "limit of a scene file");
  const std::string deep32 = std::string(32, '[') + std::string(32, ']');
  EXPECT_EQ(parse_error(deep32).find("nested deeper"), std::string::npos) << parse_error(deep32);
  // Brackets in strings (and escaped quotes) do not nest.
  const std::string brackets(40, '[');
  EXPECT_EQ(parse_ok(R"({"name": "\")" + brackets + R"("})").name, "\"" + brackets);
  const std::string big = "{}" + std::string(kMaxSceneFileBytes - 1, ' ');
  EXPECT_EQ(parse_error(big), "scene.json: more than 4194304 bytes, the limit of a scene file");
  parse_ok("{}" + std::string(kMaxSceneFileBytes - 2, ' '));
  const ScratchDir dir;
  const std::string path = dir.write("big.json", big);
  Scene scene;
  std::string error;
  EXPECT_FALSE(load_scene_file(path, &scene, &error));
  EXPECT_EQ(error, path + ": more than 4194304 bytes, the limit of a scene file");
}

}  // namespace
}  // namespace fxr::scene
