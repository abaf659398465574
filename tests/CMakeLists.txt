# Test suites by layer. Each folder adds its own executables and registers them with CTest
# through gtest_discover_tests (or add_test for script-driven checks).
include(${PROJECT_SOURCE_DIR}/cmake/FxrGoogleTest.cmake)
include(GoogleTest)
# Cross builds run every suite under qemu-user except the few that
# cmake/FxrCrossSkips.cmake lists, with the reasons it prints at configure time; a build
# without firmware (FXR_BUILD_FIRMWARE=OFF) leaves out the board tests, which run it.
set(FXR_SKIPPED_SUITES)
if(CMAKE_CROSSCOMPILING)
  include(${PROJECT_SOURCE_DIR}/cmake/FxrCrossSkips.cmake)
  set(FXR_SKIPPED_SUITES ${FXR_CROSS_SKIPPED_SUITES})
endif()
if(NOT FXR_BUILD_FIRMWARE AND NOT boards IN_LIST FXR_SKIPPED_SUITES)
  message(STATUS "fxr: FXR_BUILD_FIRMWARE=OFF: tests/boards skipped (no firmware to run)")
  list(APPEND FXR_SKIPPED_SUITES boards)
endif()

add_subdirectory(core)
add_subdirectory(tools)
add_subdirectory(freestanding)
add_subdirectory(examples)

foreach(suite hal reference radiosity scene golden banded linux usb boards fuzz cross_hashes package)
  if(NOT suite IN_LIST FXR_SKIPPED_SUITES)
    add_subdirectory(${suite})
  endif()
endforeach()
if(FXR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
