# fxr — fixed-point 3D rasterizer for small displays.
# Layout (see README.md): firmware/ (freestanding core, boards, demo app), hal/, host_sim/,
# tools/ (the fxr command), tests/, cmake/ (toolchains and helpers).
#
# The floor is what a consumer of the core needs (FXR_CORE_ONLY, or find_package of an
# installed fxr): CMake 3.16, as on Ubuntu 20.04 and Raspberry Pi OS bullseye (3.18). The
# full build (tests, tools, presets) needs 3.25; tests/package/check_cmake_floor.cmake
# checks that every command the core-only configure runs exists in 3.16.
cmake_minimum_required(VERSION 3.16...3.25)
project(fxr VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# PROJECT_IS_TOP_LEVEL is CMake 3.21+; the same test for older ones.
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" FXR_IS_TOP_LEVEL)

# FXR_CORE_ONLY: the freestanding core and the HAL's interfaces and panel drivers (fxr::core,
# fxr::hal, fxr::panels), nothing that needs a package beyond a C++17 compiler: no tests,
# tools, host simulator, firmware ELFs or Linux backends, and no find_package/pkg-config.
option(FXR_CORE_ONLY "Build only the freestanding core and the HAL (no host library needed)"
       OFF)
# Bare-metal builds (the arm-none-eabi toolchain file sets FXR_BARE_METAL) build the core only.
option(FXR_BARE_METAL "Build only the freestanding core (set by the Cortex-M toolchain)" OFF)
# A project that adds fxr (add_subdirectory, FetchContent) gets the libraries only unless it
# asks for more.
option(FXR_BUILD_TESTS "Build the GoogleTest suites (default: ON when top-level)"
       ${FXR_IS_TOP_LEVEL})
option(FXR_BUILD_BENCHMARKS "Build the Google Benchmark targets (default: ON when top-level)"
       ${FXR_IS_TOP_LEVEL})
option(FXR_BUILD_TOOLS "Build the fxr command and the host simulator (default: ON when top-level)"
       ${FXR_IS_TOP_LEVEL})
# The bare-metal ELFs of firmware/boards and firmware/examples and their QEMU board tests
# (tests/boards). Their bytes do not depend on the host build's type or sanitizers, so the
# sanitized and cross builds leave them out (the debug, armhf and aarch64 presets).
option(FXR_BUILD_FIRMWARE "Build the QEMU boards' firmware and run the board tests"
       ${FXR_IS_TOP_LEVEL})
option(FXR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets (tests/fuzz, clang only): every target gets coverage instrumentation.
option(FXR_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
# install() rules and the exported package (cmake/FxrInstall.cmake).
option(FXR_INSTALL "Generate the install rules and the fxr CMake package" ${FXR_IS_TOP_LEVEL})

if(FXR_CORE_ONLY OR FXR_BARE_METAL)
  set(fxr_host_parts OFF)
else()
  set(fxr_host_parts ON)
  enable_language(C)  # the tests' C sources (freestanding memory functions)
  if(CMAKE_VERSION VERSION_LESS 3.25 AND (FXR_BUILD_TESTS OR FXR_BUILD_BENCHMARKS OR
                                          FXR_BUILD_TOOLS OR FXR_BUILD_FIRMWARE))
    message(FATAL_ERROR "fxr: tests, benchmarks, tools and firmware need CMake 3.25 (this is "
                        "${CMAKE_VERSION}); -DFXR_CORE_ONLY=ON builds the core with 3.16")
  endif()
endif()

include(cmake/FxrWarnings.cmake)

if(FXR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Executables link without PIE here: the sanitizers' data for every check site holds
  # millions of pointers that a PIE relocates at each start (half of a 0.6 s start of the
  # fxr command, which the CLI tests start hundreds of times).
  add_link_options($<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-no-pie>)
endif()
if(FXR_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(firmware)
add_subdirectory(hal)

if(fxr_host_parts)
  if(FXR_BUILD_TOOLS OR FXR_BUILD_TESTS)
    add_subdirectory(host_sim)
    add_subdirectory(host_sim/panels)
    add_subdirectory(tools)
  endif()
  if(FXR_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
endif()

if(FXR_INSTALL)
  include(cmake/FxrInstall.cmake)
endif()
