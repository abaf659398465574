# Scenes on the host: procedural meshes, built-in scenes, quantization for the core, and a
# renderer that runs the core's pipeline over a scene band by band; scene files (JSON), mesh
# import (OBJ, STL, PLY through assimp), vertex normals with a crease angle, and mesh headers
# for firmware.
find_package(assimp CONFIG REQUIRED)        # Debian: libassimp-dev
find_package(nlohmann_json CONFIG REQUIRED) # Debian: nlohmann-json3-dev

add_library(fxr_scene STATIC
  src/procedural_meshes.cpp
  src/builtin_scenes.cpp
  src/fixed_scene.cpp
  src/vertex_normals.cpp
  src/vertex_colours.cpp
  src/mesh_import.cpp
  src/ply_scan.cpp
  src/gltf_scan.cpp
  src/colour_models.cpp
  src/mesh_placement.cpp
  src/quick_look.cpp
  src/scene_file.cpp
  src/mesh_header.cpp
  src/palette_quantizer.cpp
  src/texture_header.cpp)
target_include_directories(fxr_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fxr_scene PUBLIC fxr_core
                                PRIVATE assimp::assimp nlohmann_json::nlohmann_json)
