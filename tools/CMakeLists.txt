# The fxr command (build/<preset>/tools/fxr). Host-only C++17.
#   fxr_cli_inputs  the option and input readers (config file, triangle list)
#   fxr_cli   the commands as a library (parser, renderer, raster, run), linked by the tests
#   fxr       main.cpp: CLI11 wiring
find_package(CLI11 CONFIG REQUIRED)

# Host libraries the commands stand on: scenes and meshes, the floating-point reference,
# comparison reports, the radiosity bake.
add_subdirectory(scene)
add_subdirectory(reference)
add_subdirectory(compare)
add_subdirectory(radiosity)

configure_file(fxr/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/fxr_tools/version.hpp
               @ONLY)

# The option and input readers alone (no renderer, no commands): what the fuzz targets of
# the triangle list and the config file link, so that the fuzz build does not compile the
# frame renderer's templates under the sanitizers for them.
add_library(fxr_cli_inputs STATIC
  fxr/options/cli_text.cpp
  fxr/options/config_file.cpp
  fxr/options/frame_size.cpp
  fxr/options/numeric_checks.cpp
  fxr/options/profile_option.cpp
  fxr/options/run_config.cpp
  fxr/render/exact_decimal.cpp
  fxr/render/triangle_list.cpp
)
target_include_directories(fxr_cli_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fxr)
target_link_libraries(fxr_cli_inputs PUBLIC fxr_core fxr_host_sim CLI11::CLI11)

# render_frame's triangle lists, one translation unit per subpixel precision S = 4..8
# (render/banded_frame.hpp): together they are the longest compile of the tree, and apart
# they build in parallel.
set(fxr_triangle_list_frames)
foreach(FXR_SUBPIXEL_BITS RANGE 4 8)
  set(frame_unit ${CMAKE_CURRENT_BINARY_DIR}/generated/triangle_list_frame_s${FXR_SUBPIXEL_BITS}.cpp)
  configure_file(fxr/render/triangle_list_frame.cpp.in ${frame_unit} @ONLY)
  list(APPEND fxr_triangle_list_frames ${frame_unit})
endforeach()

add_library(fxr_cli STATIC
  ${fxr_triangle_list_frames}
  fxr/render/texture_file.cpp
  fxr/render/textured_draw.cpp
  fxr/render/frame_renderer.cpp
  fxr/render/scene_source.cpp
  fxr/render/reference_frames.cpp
  fxr/render/frame_source.cpp
  fxr/displays/panel_names.cpp
  fxr/displays/file_display.cpp
  fxr/displays/simulated_panel.cpp
  fxr/commands/raster_command.cpp
  fxr/commands/run_command.cpp
  fxr/commands/run_recording.cpp
  fxr/commands/render_command.cpp
  fxr/commands/convert_command.cpp
  fxr/commands/compare_command.cpp
  fxr/commands/output_files.cpp
  fxr/commands/frame_set.cpp
  fxr/commands/interrupt.cpp
  fxr/commands/bench_command.cpp
  fxr/commands/bake_command.cpp
)
target_include_directories(fxr_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fxr)
target_link_libraries(fxr_cli PUBLIC fxr_cli_inputs fxr_core fxr_app fxr_host_sim fxr_scene fxr_simulated_display
                                     fxr_hal_panel_catalog fxr_compare fxr_radiosity CLI11::CLI11)
# Real displays for `fxr run`, each when its backend was built (hal/linux, hal/usb); without
# it, a stand-in whose error says what to install. drm_display.cpp needs kernel_display.cpp,
# built whenever fxr_hal_linux_drm is (it links fxr_hal_linux_display). The SPI and GUD
# displays share device_display.cpp, whose band streaming runs on fxr_hal_linux_display's
# ThreadedBandSink.
if(TARGET fxr_hal_linux_display)
  target_sources(fxr_cli PRIVATE fxr/displays/device_display.cpp)
endif()
if(TARGET fxr_hal_linux)
  target_sources(fxr_cli PRIVATE fxr/displays/spidev_panel.cpp)
  target_link_libraries(fxr_cli PUBLIC fxr_hal_linux)
else()
  target_sources(fxr_cli PRIVATE fxr/displays/spidev_panel_unavailable.cpp)
endif()
if(TARGET fxr_hal_linux_display)
  target_sources(fxr_cli PRIVATE fxr/displays/kernel_display.cpp fxr/displays/fbdev_display.cpp)
  target_link_libraries(fxr_cli PUBLIC fxr_hal_linux_display)
else()
  target_sources(fxr_cli PRIVATE fxr/displays/fbdev_display_unavailable.cpp)
endif()
if(TARGET fxr_hal_linux_drm)
  target_sources(fxr_cli PRIVATE fxr/displays/drm_display.cpp)
  target_link_libraries(fxr_cli PUBLIC fxr_hal_linux_drm)
else()
  target_sources(fxr_cli PRIVATE fxr/displays/drm_display_unavailable.cpp)
endif()
if(TARGET fxr_gud_client AND TARGET fxr_hal_linux_display)
  target_sources(fxr_cli PRIVATE fxr/displays/gud_display.cpp)
  target_link_libraries(fxr_cli PUBLIC fxr_gud_client)
else()
  target_sources(fxr_cli PRIVATE fxr/displays/gud_display_unavailable.cpp)
endif()

# The live window (`fxr run --display window`) needs SDL2; without it, the stand-in.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(FXR_SDL2 IMPORTED_TARGET GLOBAL sdl2)
endif()
if(FXR_SDL2_FOUND)  # tests/tools tests the window where PkgConfig::FXR_SDL2 exists
  target_sources(fxr_cli PRIVATE fxr/displays/window_display.cpp)
  target_link_libraries(fxr_cli PRIVATE PkgConfig::FXR_SDL2)
else()
  message(STATUS "fxr: SDL2 not found (apt-get install libsdl2-dev): no --display window")
  target_sources(fxr_cli PRIVATE fxr/displays/window_display_unavailable.cpp)
endif()

add_executable(fxr fxr/main.cpp)
target_include_directories(fxr PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(fxr PRIVATE fxr_cli CLI11::CLI11)
