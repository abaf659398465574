# The golden-frame set (README.md): committed PNG frames and their hashes (manifest.txt) for
# scenes that isolate each term of the 3D pipeline, the tool that maintains them, and the
# tests around them: golden frames (hash, PNG, bands, the reference's contract),
# clipping watertightness, single-vertex lighting against double precision, bad scenes.
# Registered under the prefix "golden.".
if(NOT TARGET fxr_scene OR NOT TARGET fxr_compare)
  message(STATUS "tests/golden: skipped, tools/scene or tools/compare is not part of this build")
  return()
endif()

add_library(fxr_golden_set STATIC golden_set.cpp firmware_source.cpp)
target_include_directories(fxr_golden_set PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_golden_set PUBLIC fxr_scene fxr_app fxr_core)
target_compile_definitions(fxr_golden_set PRIVATE FXR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The maintenance tool: `fxr_golden update` regenerates frames/*.png and the manifest.
add_executable(fxr_golden golden_tool.cpp)
target_link_libraries(fxr_golden PRIVATE fxr_golden_set fxr_host_sim)

# The golden set as firmware data, compiled for the host too: the freestanding band loop
# (fxr/app/compiled_scene.hpp) must give the manifest's hashes from the generated tables.
set(fxr_golden_generated ${CMAKE_CURRENT_BINARY_DIR}/generated/golden_frames.cpp)
add_custom_command(
  OUTPUT ${fxr_golden_generated}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:fxr_golden> firmware-source
          ${fxr_golden_generated}
  DEPENDS fxr_golden ${CMAKE_CURRENT_SOURCE_DIR}/manifest.txt
          # the baked Cornell box entry's scene and mesh live with the examples
          ${PROJECT_SOURCE_DIR}/tools/scene/examples/cornell-box-baked.json
          ${PROJECT_SOURCE_DIR}/tools/scene/examples/meshes/cornell-box-baked.ply
  COMMENT "Generating the golden set's firmware tables (host copy)"
  VERBATIM)

add_executable(fxr_golden_tests
  golden_frames_test.cpp
  compiled_frames_test.cpp
  clip_watertight_test.cpp
  vertex_lighting_test.cpp
  bad_scene_test.cpp
  two_core_frames_test.cpp  # the band driver on two threads (fxr/dual_band_driver.hpp)
  ${PROJECT_SOURCE_DIR}/tests/tools/test_support.cpp  # TempDir, run_fxr
  ${fxr_golden_generated})
target_include_directories(fxr_golden_tests PRIVATE ${PROJECT_SOURCE_DIR}/firmware/boards/frame_report
                                                    ${PROJECT_SOURCE_DIR}/tests/tools)
target_link_libraries(fxr_golden_tests PRIVATE fxr_golden_set fxr_compare fxr_reference
                                               fxr_host_sim GTest::gtest_main)
find_package(Threads REQUIRED)
target_link_libraries(fxr_golden_tests PRIVATE Threads::Threads)
string(REPLACE ";" "|" fxr_golden_emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
target_compile_definitions(fxr_golden_tests PRIVATE
  FXR_GOLDEN_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/failures"
  FXR_TOOL_PATH="$<TARGET_FILE:fxr>"
  FXR_TOOL_EMULATOR="${fxr_golden_emulator}")
add_dependencies(fxr_golden_tests fxr)
gtest_discover_tests(fxr_golden_tests TEST_PREFIX "golden." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS golden)
