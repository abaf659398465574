# Host simulator: file sinks and readers (PPM/PGM/PNG). Host-only C++17; every write is
# atomic (temporary file in the same directory, fsync, rename).
find_package(PNG REQUIRED)

add_library(fxr_host_sim STATIC
  src/result.cpp
  src/image.cpp
  src/atomic_file.cpp
  src/pnm_codec.cpp
  src/png_codec.cpp
  src/image_file.cpp
  src/y4m.cpp
)
add_library(fxr::host_sim ALIAS fxr_host_sim)
target_include_directories(fxr_host_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(fxr_host_sim PUBLIC cxx_std_17)
target_link_libraries(fxr_host_sim PUBLIC fxr_core PRIVATE PNG::PNG)
