# The demo firmware's scene and frame loop, shared by every board and by the host.
add_library(fxr_app INTERFACE)
add_library(fxr::app ALIAS fxr_app)
target_include_directories(fxr_app INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fxr_app INTERFACE fxr_core)
