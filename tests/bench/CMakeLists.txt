# Benchmarks over the fixed triangle corpus (corpus.hpp); see README.md. Not registered with
# CTest: speed is measured by running them, not by timed tests (DESIGN.md, quality bars).
find_package(benchmark REQUIRED)

add_library(fxr_bench_common STATIC corpus.cpp)
target_link_libraries(fxr_bench_common PUBLIC fxr_core)
target_include_directories(fxr_bench_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Google Benchmark: full frame, banded (16 and 60 rows), flat, setup only, clear.
add_executable(fxr_bench_raster bench_raster.cpp)
target_link_libraries(fxr_bench_raster PRIVATE fxr_bench_common benchmark::benchmark)

# The corpus rendered N times, for instruction counts under callgrind (callgrind_report.sh).
add_executable(fxr_bench_corpus bench_corpus.cpp)
target_link_libraries(fxr_bench_corpus PRIVATE fxr_bench_common)
