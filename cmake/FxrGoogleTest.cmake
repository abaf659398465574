# GoogleTest for the test suites: GTest::gtest, GTest::gtest_main, GTest::gmock,
# GTest::gmock_main.
#
# Host builds use the installed package (Debian libgtest-dev / libgmock-dev). Cross builds
# compile GoogleTest from source with the target compiler, from Debian's `googletest`
# package (/usr/src/googletest, architecture independent), so no libgtest-dev:<arch> is
# needed and the test framework is built with exactly the flags of the code under test.
# FXR_GOOGLETEST_SOURCE_DIR picks another source tree; FXR_GOOGLETEST_FROM_SOURCE=ON forces
# the source build on the host too.
set(FXR_GOOGLETEST_SOURCE_DIR /usr/src/googletest
    CACHE PATH "GoogleTest source tree, built for the target in cross builds")
if(CMAKE_CROSSCOMPILING)
  set(fxr_gtest_default ON)
else()
  set(fxr_gtest_default OFF)
endif()
option(FXR_GOOGLETEST_FROM_SOURCE "Build GoogleTest from FXR_GOOGLETEST_SOURCE_DIR"
       ${fxr_gtest_default})

if(NOT FXR_GOOGLETEST_FROM_SOURCE)
  find_package(GTest REQUIRED)
  return()
endif()

if(NOT EXISTS ${FXR_GOOGLETEST_SOURCE_DIR}/CMakeLists.txt)
  message(FATAL_ERROR
    "fxr: GoogleTest source not found in FXR_GOOGLETEST_SOURCE_DIR="
    "'${FXR_GOOGLETEST_SOURCE_DIR}'. Install it (apt-get install googletest) or pass "
    "-DFXR_GOOGLETEST_SOURCE_DIR=<googletest checkout>.")
endif()
message(STATUS "fxr: GoogleTest built from source for ${CMAKE_SYSTEM_PROCESSOR}: "
               "${FXR_GOOGLETEST_SOURCE_DIR}")

set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
set(BUILD_GMOCK ON CACHE BOOL "" FORCE)
set(gtest_force_shared_crt OFF CACHE BOOL "" FORCE)
# Only the libraries the tests link are built (EXCLUDE_FROM_ALL).
add_subdirectory(${FXR_GOOGLETEST_SOURCE_DIR} ${CMAKE_BINARY_DIR}/_deps/googletest
                 EXCLUDE_FROM_ALL SYSTEM)
foreach(lib gtest gtest_main gmock gmock_main)
  # Third-party code: the project's -Werror set is not applied to it.
  target_compile_options(${lib} PRIVATE -w)
  if(NOT TARGET GTest::${lib})
    add_library(GTest::${lib} ALIAS ${lib})
  endif()
endforeach()
