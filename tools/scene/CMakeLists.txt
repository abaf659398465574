# Scenes on the host: procedural meshes, built-in scenes, quantization for the core, and a
# renderer that runs the core's pipeline over a scene band by band.
add_library(fxr_scene STATIC
  src/procedural_meshes.cpp
  src/builtin_scenes.cpp
  src/fixed_scene.cpp)
target_include_directories(fxr_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fxr_scene PUBLIC fxr_core)
