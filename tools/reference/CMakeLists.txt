# fxr_reference: the floating-point (double) reference of the whole pipeline, written
# independently of the fixed-point core (it shares the scene description and the enums of
# raster_types.hpp, not the arithmetic): vertex stage, clipping, culling, the contract's
# exact coverage and attribute rule, the lighting model and the output formats.
# Also the ray-casting visibility reference (ray_triangle, bvh, screen_raycast), which shares
# no code with the scan conversion. Host-only C++17; needs fxr_scene (tools/scene) for the
# Scene description and threads for the ray caster.
find_package(Threads REQUIRED)
add_library(fxr_reference STATIC
  src/raster.cpp
  src/pipeline.cpp
  src/formats.cpp
  src/colour_models.cpp
  src/ray_triangle.cpp
  src/bvh.cpp
  src/screen_raycast.cpp
  src/raytrace.cpp
  src/ray_optics.cpp
  src/light_samples.cpp
  src/texture.cpp
  src/blend.cpp)
add_library(fxr::reference ALIAS fxr_reference)
target_include_directories(fxr_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(fxr_reference PUBLIC cxx_std_17)
target_link_libraries(fxr_reference PUBLIC fxr_scene Threads::Threads)
