# Tests of the host scene library (tools/scene): procedural meshes (winding, watertightness),
# vertex normals with a crease angle, mesh import (OBJ, STL, PLY), scene files (JSON), the
# example scenes, and mesh headers (text, and headers generated at build time that must
# compile hosted and freestanding). Registered under the prefix "scene.".
if(NOT TARGET fxr_scene)
  message(STATUS "tests/scene: skipped, tools/scene is not part of this build "
                 "(tools/CMakeLists.txt needs add_subdirectory(scene))")
  return()
endif()

add_executable(fxr_scene_tests
  scene_test_support.cpp
  procedural_meshes_test.cpp
  vertex_normals_test.cpp
  mesh_import_test.cpp
  scene_file_test.cpp
  colour_models_test.cpp
  placement_test.cpp
  examples_test.cpp
  mesh_header_test.cpp
  texture_header_test.cpp)
target_link_libraries(fxr_scene_tests PRIVATE fxr_scene GTest::gtest_main)
target_compile_definitions(fxr_scene_tests PRIVATE
  FXR_SCENE_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../tools/scene/examples")
gtest_discover_tests(fxr_scene_tests TEST_PREFIX "scene." DISCOVERY_TIMEOUT 60)

# Mesh headers generated at build time by write_mesh_header, then compiled.
set(fxr_mesh_header_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(fxr_mesh_headers ${fxr_mesh_header_dir}/torus_2304_mesh.hpp
                     ${fxr_mesh_header_dir}/ico_flat_mesh.hpp
                     ${fxr_mesh_header_dir}/ico_coloured_mesh.hpp)
foreach(format rgb565 argb1555 argb4444 rgb888 rgba8888 gray8 index8 index4)
  list(APPEND fxr_mesh_headers ${fxr_mesh_header_dir}/texture_${format}.hpp)
endforeach()
add_executable(fxr_gen_test_mesh_headers gen_test_mesh_headers.cpp)
target_link_libraries(fxr_gen_test_mesh_headers PRIVATE fxr_scene)
add_custom_command(
  OUTPUT ${fxr_mesh_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fxr_mesh_header_dir}
  COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:fxr_gen_test_mesh_headers>
          ${fxr_mesh_header_dir}
  DEPENDS fxr_gen_test_mesh_headers
  COMMENT "Generating mesh headers for the header compile test"
  VERBATIM)
add_custom_target(fxr_test_mesh_headers DEPENDS ${fxr_mesh_headers})

add_executable(fxr_scene_header_tests mesh_header_compile_test.cpp ${fxr_mesh_headers})
target_include_directories(fxr_scene_header_tests PRIVATE ${fxr_mesh_header_dir}
                                                          ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_scene_header_tests PRIVATE fxr_scene GTest::gtest_main)
gtest_discover_tests(fxr_scene_header_tests TEST_PREFIX "scene." DISCOVERY_TIMEOUT 60)

# The same headers with the core's bare-metal flags (no libc, no C++ library, no floats).
include(CheckCXXCompilerFlag)
add_library(fxr_mesh_header_freestanding OBJECT mesh_header_freestanding.cpp ${fxr_mesh_headers})
target_include_directories(fxr_mesh_header_freestanding PRIVATE ${fxr_mesh_header_dir})
target_link_libraries(fxr_mesh_header_freestanding PRIVATE fxr_core)
target_compile_options(fxr_mesh_header_freestanding PRIVATE
  -ffreestanding -fno-exceptions -fno-rtti -nostdinc++)
check_cxx_compiler_flag(-mgeneral-regs-only FXR_HAVE_GENERAL_REGS_ONLY)
if(FXR_HAVE_GENERAL_REGS_ONLY)
  target_compile_options(fxr_mesh_header_freestanding PRIVATE -mgeneral-regs-only)
endif()
add_dependencies(fxr_scene_header_tests fxr_mesh_header_freestanding)
