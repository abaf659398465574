# Test suites by layer. Each folder adds its own executables and registers them with CTest
# through gtest_discover_tests (or add_test for script-driven checks).
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(core)
add_subdirectory(tools)
add_subdirectory(freestanding)

foreach(suite hal panels reference scene golden linux usb boards fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
if(FXR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
