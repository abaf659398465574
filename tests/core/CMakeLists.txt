# The core's GoogleTest suites, one executable per area of the core. Every test is registered
# with CTest under the prefix "core." (ctest -R '^core\.' runs them all); the target
# fxr_core_tests builds them all.
set(FXR_CORE_TESTS
    fixed_math
    wide_divide
    pixel_formats
    format_mono1
    ycgco
    fill_rule
    profile32_coverage
    watertight
    interpolation
    depth
    bands
    band_bins
    vertex_stage
    vertex_colours
    texture
    blend
    translucent_mesh)

add_custom_target(fxr_core_tests)

foreach(suite IN LISTS FXR_CORE_TESTS)
  set(target fxr_core_${suite}_test)
  add_executable(${target} ${suite}_test.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # fxr_reference: the exact coverage, attributes and depth test the suites check against.
  target_link_libraries(${target} PRIVATE fxr_core fxr_reference GTest::gtest_main)
  gtest_discover_tests(${target} TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
  add_dependencies(fxr_core_tests ${target})
endforeach()
