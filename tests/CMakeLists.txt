# Test suites by layer. Each folder adds its own executables and registers them with CTest
# through gtest_discover_tests (or add_test for script-driven checks).
include(${PROJECT_SOURCE_DIR}/cmake/FxrGoogleTest.cmake)
include(GoogleTest)
# Cross builds run every suite under qemu-user except the few that
# cmake/FxrCrossSkips.cmake lists, with the reasons it prints at configure time.
set(FXR_CROSS_SKIPPED_SUITES)
if(CMAKE_CROSSCOMPILING)
  include(${PROJECT_SOURCE_DIR}/cmake/FxrCrossSkips.cmake)
endif()

add_subdirectory(core)
add_subdirectory(tools)
add_subdirectory(freestanding)
add_subdirectory(examples)

foreach(suite hal reference scene golden banded linux usb boards fuzz cross_hashes)
  if(NOT suite IN_LIST FXR_CROSS_SKIPPED_SUITES)
    add_subdirectory(${suite})
  endif()
endforeach()
if(FXR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
