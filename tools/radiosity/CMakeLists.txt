# fxr_radiosity: light transport solved once on the host, in double precision, for baking
# into vertex colours: scene meshes cut into patches, form factors by ray casting on the
# reference's BVH or by the hemicube drawn with the fixed-point core (fxr_core), progressive
# refinement, vertex radiosities, PLY output (`fxr bake`).
add_library(fxr_radiosity STATIC
  src/patches.cpp
  src/sample_pattern.cpp
  src/form_factors.cpp
  src/hemicube.cpp
  src/progressive_solver.cpp
  src/vertex_radiosity.cpp
  src/ply_writer.cpp)
target_include_directories(fxr_radiosity PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(fxr_radiosity PUBLIC cxx_std_17)
target_link_libraries(fxr_radiosity PUBLIC fxr_reference fxr_scene fxr_core)
