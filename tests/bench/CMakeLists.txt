# Benchmarks over the fixed triangle corpus (corpus.hpp); see README.md. Not registered with
# CTest: speed is measured by running them (instruction counts), not by timed tests.
find_package(benchmark REQUIRED)

add_library(fxr_bench_common STATIC corpus.cpp)
target_link_libraries(fxr_bench_common PUBLIC fxr_core)
target_include_directories(fxr_bench_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Google Benchmark: full frame, banded (16 and 60 rows), flat, setup only, clear.
add_executable(fxr_bench_raster bench_raster.cpp)
target_link_libraries(fxr_bench_raster PRIVATE fxr_bench_common benchmark::benchmark)

# Google Benchmark of the hot paths one at a time: span fill per format, setup, vertex stage,
# clipping.
add_executable(fxr_bench_hot_paths bench_hot_paths.cpp)
target_link_libraries(fxr_bench_hot_paths PRIVATE fxr_core benchmark::benchmark)

# The corpus rendered N times, for instruction counts under callgrind (callgrind_report.sh).
add_executable(fxr_bench_corpus bench_corpus.cpp)
target_link_libraries(fxr_bench_corpus PRIVATE fxr_bench_common)

# Optional peer: torus-2304 through Mesa's OSMesa (libosmesa6-dev), run side by side with
# `fxr bench` by fxr_bench_report.sh. Skipped with a message when the package is missing.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(FXR_OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(FXR_OSMESA_FOUND)
  add_executable(fxr_osmesa_torus osmesa_torus.cpp)
  target_link_libraries(fxr_osmesa_torus PRIVATE PkgConfig::FXR_OSMESA)
else()
  message(STATUS "fxr_osmesa_torus skipped: OSMesa not found (apt-get install libosmesa6-dev)")
endif()

# `fxr bench` runs and prints sane counts (no timing: a functional check only).
add_test(NAME bench.fxr_bench_counts
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_fxr_bench.sh $<TARGET_FILE:fxr>)
