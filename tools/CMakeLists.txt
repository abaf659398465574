# The fxr command (build/<preset>/tools/fxr). Host-only C++17.
#   fxr_cli   the commands as a library (parser, renderer, raster, run), linked by the tests
#   fxr       main.cpp: CLI11 wiring
find_package(CLI11 CONFIG REQUIRED)

# Host libraries the commands stand on: scenes and meshes, the floating-point reference,
# comparison reports.
add_subdirectory(scene)
add_subdirectory(reference)
add_subdirectory(compare)

configure_file(fxr/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/fxr_tools/version.hpp
               @ONLY)

add_library(fxr_cli STATIC
  fxr/exact_decimal.cpp
  fxr/triangle_list.cpp
  fxr/frame_size.cpp
  fxr/frame_renderer.cpp
  fxr/raster_command.cpp
  fxr/run_command.cpp
  fxr/run_config.cpp
  fxr/run_display.cpp
  fxr/render_command.cpp
  fxr/scene_source.cpp
  fxr/convert_command.cpp
  fxr/compare_command.cpp
  fxr/output_files.cpp
  fxr/bench_command.cpp
  fxr/reference_frames.cpp
)
target_include_directories(fxr_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fxr)
target_link_libraries(fxr_cli PUBLIC fxr_core fxr_app fxr_host_sim fxr_scene fxr_simulated_display
                                     fxr_hal_panel_catalog fxr_compare)
# Real displays for `fxr run`, each when its backend was built (hal/linux, hal/usb).
if(TARGET fxr_hal_linux)
  target_sources(fxr_cli PRIVATE fxr/spi_run_display.cpp)
  target_compile_definitions(fxr_cli PRIVATE FXR_HAVE_SPI_PANELS=1)
  target_link_libraries(fxr_cli PUBLIC fxr_hal_linux)
endif()
if(TARGET fxr_gud_client)
  target_sources(fxr_cli PRIVATE fxr/gud_run_display.cpp)
  target_compile_definitions(fxr_cli PRIVATE FXR_HAVE_GUD=1)
  target_link_libraries(fxr_cli PUBLIC fxr_gud_client)
endif()

add_executable(fxr fxr/main.cpp)
target_include_directories(fxr PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(fxr PRIVATE fxr_cli CLI11::CLI11)
