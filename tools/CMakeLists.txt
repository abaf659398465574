# The fxr command (build/<preset>/tools/fxr). Host-only C++17.
#   fxr_cli   the commands as a library (parser, renderer, raster, run), linked by the tests
#   fxr       main.cpp: CLI11 wiring
find_package(CLI11 CONFIG REQUIRED)

# Host libraries the commands stand on: scenes and meshes, the floating-point reference,
# comparison reports.
add_subdirectory(scene)
foreach(lib reference compare)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()

configure_file(fxr/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/fxr_tools/version.hpp
               @ONLY)

add_library(fxr_cli STATIC
  fxr/exact_decimal.cpp
  fxr/triangle_list.cpp
  fxr/frame_size.cpp
  fxr/frame_renderer.cpp
  fxr/raster_command.cpp
  fxr/run_command.cpp
  fxr/render_command.cpp
  fxr/scene_source.cpp
  fxr/convert_command.cpp
  fxr/compare_command.cpp
  fxr/reference_frames.cpp
)
target_include_directories(fxr_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fxr)
target_link_libraries(fxr_cli PUBLIC fxr_core fxr_app fxr_host_sim fxr_scene fxr_simulated_display fxr_compare)

add_executable(fxr fxr/main.cpp)
target_include_directories(fxr PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(fxr PRIVATE fxr_cli CLI11::CLI11)
