# Tests of the host side: the exact decimal parser and triangle list, the file sinks, the
# frame renderer, the demo scene, and the fxr binary end to end.
add_executable(fxr_tools_tests
  test_support.cpp
  exact_decimal_test.cpp
  triangle_list_test.cpp
  file_sinks_test.cpp
  frame_renderer_test.cpp
  demo_scene_test.cpp
  cli_test.cpp
  cli_error_paths_test.cpp
  cli_hardening_test.cpp
  cli_frame_sets_test.cpp
  reference_flag_test.cpp
  run_pipeline_test.cpp
  run_panels_test.cpp
  profile_option_test.cpp
  input_limits_test.cpp
  video_test.cpp
  builtin_scenes_test.cpp
  conflicting_options_test.cpp
  compare_defaults_test.cpp
  typo_hints_test.cpp
  config_file_test.cpp
  quick_look_test.cpp
  raycast_compare_test.cpp
  raytrace_render_test.cpp
  textured_raster_test.cpp
  textured_manifest.cpp
  blended_raster_test.cpp
  translucent_scene_test.cpp
)
# fxr_golden_set: the golden manifests the profile tests render against; nlohmann_json reads
# the JSON reports back.
find_package(nlohmann_json CONFIG REQUIRED)  # Debian: nlohmann-json3-dev
target_link_libraries(fxr_tools_tests PRIVATE fxr_cli fxr_host_sim fxr_app fxr_golden_set
                                              nlohmann_json::nlohmann_json GTest::gtest_main)

# The CLI tests run the real binary. Under a cross build it runs through the same emulator as
# the tests themselves; the list is passed '|'-separated (a ';' would split the definition).
string(REPLACE ";" "|" fxr_test_emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
target_compile_definitions(fxr_tools_tests PRIVATE
  FXR_TOOL_PATH="$<TARGET_FILE:fxr>"
  FXR_TEXTURED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/textured"
  FXR_BLENDED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/blended"
  FXR_TRANSLUCENT_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/translucent"
  FXR_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/tools/scene/examples"
  FXR_TOOL_EMULATOR="${fxr_test_emulator}"
  FXR_EXPECTED_VERSION="${PROJECT_VERSION}")
add_dependencies(fxr_tools_tests fxr)
gtest_discover_tests(fxr_tools_tests TEST_PREFIX "tools." DISCOVERY_TIMEOUT 60)

# The live window (`fxr run --display window`, SDL2) on a real X server: one CTest runs the
# executable under xvfb-run (packages xvfb, xauth, x11-apps), a 24-bit screen, SDL's x11
# driver forced so a missing server fails instead of falling back to an invisible window.
if(TARGET PkgConfig::FXR_SDL2 AND NOT CMAKE_CROSSCOMPILING)
  add_executable(fxr_window_tests test_support.cpp window_display_test.cpp)
  target_link_libraries(fxr_window_tests PRIVATE fxr_cli PkgConfig::FXR_SDL2 GTest::gtest_main)
  target_compile_definitions(fxr_window_tests PRIVATE
    FXR_TOOL_PATH="$<TARGET_FILE:fxr>" FXR_TOOL_EMULATOR="" FXR_EXPECTED_VERSION="${PROJECT_VERSION}")
  add_dependencies(fxr_window_tests fxr)
  find_program(FXR_XVFB_RUN xvfb-run)
  if(NOT FXR_XVFB_RUN)
    set(FXR_XVFB_RUN xvfb-run)  # the test then fails saying what is missing
  endif()
  add_test(NAME tools.window.xvfb
           COMMAND ${FXR_XVFB_RUN} -a -s "-screen 0 1024x768x24" $<TARGET_FILE:fxr_window_tests>)
  set(fxr_window_env "SDL_VIDEODRIVER=x11")
  if(FXR_SANITIZE)
    # SDL loads X11 and D-Bus at run time and they keep allocations LeakSanitizer reports
    # (libdbus, and modules unloaded before the report, so no suppression can name them):
    # leak checks off for this test only; ASan and UBSan errors still stop it.
    list(APPEND fxr_window_env "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:print_stacktrace=1")
  endif()
  set_tests_properties(tools.window.xvfb PROPERTIES ENVIRONMENT "${fxr_window_env}"
                       LABELS "tools;window" TIMEOUT 120)
endif()

# The demo scene must stay freestanding: compile it with the core's bare-metal flags and,
# where the compiler can, with no floating-point registers at all (any float is an error).
include(CheckCXXCompilerFlag)
add_library(fxr_demo_scene_freestanding OBJECT demo_scene_freestanding.cpp)
target_link_libraries(fxr_demo_scene_freestanding PRIVATE fxr_app)
target_compile_options(fxr_demo_scene_freestanding PRIVATE
  -ffreestanding -fno-exceptions -fno-rtti -nostdinc++)
check_cxx_compiler_flag(-mgeneral-regs-only FXR_HAVE_GENERAL_REGS_ONLY)
if(FXR_HAVE_GENERAL_REGS_ONLY)
  target_compile_options(fxr_demo_scene_freestanding PRIVATE -mgeneral-regs-only)
endif()

# A project that adds fxr with add_subdirectory must not inherit -Werror (cmake/FxrWarnings.cmake:
# FXR_WARNINGS_AS_ERRORS is ON only when fxr is the top-level project). Configures
# tests/tools/consumer, which fails its configure if it finds -Werror.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME tools.consumer_inherits_no_werror
           COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -B ${CMAKE_CURRENT_BINARY_DIR}/consumer -DFXR_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
endif()

# fxr_textured_source: writes the textured golden frames (data/textured) as the frame-report
# firmware's tables (firmware/boards/frame_report/textured_frames.hpp), run at build time by
# firmware/boards/CMakeLists.txt.
add_executable(fxr_textured_source textured_source.cpp textured_manifest.cpp)
target_link_libraries(fxr_textured_source PRIVATE fxr_cli)
target_compile_definitions(fxr_textured_source PRIVATE
  FXR_TEXTURED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/textured")
