# The Linux SPI backends (hal/linux: spidev, libgpiod 1.6/2.x, LinuxClock) running their real
# system calls against kernel emulations: umockdev provides /dev/spidev0.0, /dev/gpiochip0
# (and the line-handle nodes it hands out) with ioctl handlers written in the test
# (spidev_rig.hpp), which feed the host simulator's panel emulators; `fxr run` on those
# (run_spi_test.cpp) and on an emulated GUD display (gud_device_emulation.hpp, gud_usb_test.cpp);
# and the sender thread both stream their bands on (threaded_band_sink_test.cpp).
# The fault tests use the same emulations and their fault hooks. The test re-executes itself with
# LD_PRELOAD=libumockdev-preload.so.0 (GCC's libasan first under FXR_SANITIZE) and a scratch
# TMPDIR.
#
#   linux.*   fxr_linux_tests (skipped, with a message, when umockdev or libgpiod is missing);
#             with fxr_gud_client also the GUD client against an emulated USB GUD display
#   kernel_display.*  fxr_kernel_display_tests: `fxr run --display fbdev:/dev/fb0` and
#             `drm:/dev/dri/card0` against umockdev emulations of the nodes (regular files the
#             client maps) and their FBIO / DRM_IOCTL_MODE handlers (kernel_display_emulation.hpp)
if(NOT TARGET fxr_hal_linux_display)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(FXR_UMOCKDEV IMPORTED_TARGET umockdev-1.0 gobject-2.0)
if(NOT FXR_UMOCKDEV_FOUND)
  message(STATUS "fxr: umockdev not found (apt-get install umockdev libumockdev-dev): "
                 "no linux.* tests")
  return()
endif()
# GCC links the shared ASan runtime, which must come first in the preload list; clang links
# its runtime into the executable, and a preloaded libasan would be a second, incompatible one.
if(FXR_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE fxr_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()

# Its own executable: one umockdev testbed per process, and it needs no libgpiod.
if(TARGET fxr_hal_linux_drm)
  add_executable(fxr_kernel_display_tests kernel_display_test.cpp umockdev_main.cpp)
  target_link_libraries(fxr_kernel_display_tests PRIVATE fxr_cli fxr_hal_linux_drm fxr_drm_uapi
                                                         PkgConfig::FXR_UMOCKDEV GTest::gtest)
  add_dependencies(fxr_kernel_display_tests fxr)
  target_compile_definitions(fxr_kernel_display_tests PRIVATE FXR_CLI_PATH="$<TARGET_FILE:fxr>")
  if(fxr_libasan)
    target_compile_definitions(fxr_kernel_display_tests PRIVATE FXR_LIBASAN="${fxr_libasan}")
  endif()
  gtest_discover_tests(fxr_kernel_display_tests TEST_PREFIX "kernel_display." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS linux TIMEOUT 30)
endif()

if(NOT TARGET fxr_hal_linux)
  return()
endif()

add_executable(fxr_linux_tests
  spidev_gpio_test.cpp
  run_spi_test.cpp
  run_config_test.cpp
  threaded_band_sink_test.cpp
  umockdev_main.cpp
  ${PROJECT_SOURCE_DIR}/tests/hal/hal_test_support.cpp
)
target_include_directories(fxr_linux_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/hal)
target_link_libraries(fxr_linux_tests PRIVATE fxr_hal_linux fxr_simulated_display
                                              fxr_panel_emulators fxr_hal_panel_catalog fxr_panels
                                              fxr_hal fxr_core fxr_cli PkgConfig::FXR_UMOCKDEV GTest::gtest)
# run_spi_test.cpp also runs the fxr binary itself against the emulation.
add_dependencies(fxr_linux_tests fxr)
target_compile_definitions(fxr_linux_tests PRIVATE FXR_CLI_PATH="$<TARGET_FILE:fxr>")
if(TARGET fxr_gud_client)
  target_sources(fxr_linux_tests PRIVATE gud_usb_test.cpp)
  target_link_libraries(fxr_linux_tests PRIVATE fxr_gud_client)
endif()
if(fxr_libasan)
  target_compile_definitions(fxr_linux_tests PRIVATE FXR_LIBASAN="${fxr_libasan}")
endif()
gtest_discover_tests(fxr_linux_tests TEST_PREFIX "linux." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS linux TIMEOUT 30)

# Fault injection (spi_fault_injection_test.cpp, usb_fault_injection_test.cpp): each its own
# executable, since a process holds one umockdev testbed.
#   linux_faults.*  EIO, short transfers and GPIO failures at every step of a frame; USB
#                   unplug, stalls and timeouts; each followed by a complete next frame
function(fxr_fault_test name)
  add_executable(${name} ${ARGN} umockdev_main.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/hal)
  target_link_libraries(${name} PRIVATE PkgConfig::FXR_UMOCKDEV GTest::gtest)
  if(fxr_libasan)
    target_compile_definitions(${name} PRIVATE FXR_LIBASAN="${fxr_libasan}")
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "linux_faults." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS linux TIMEOUT 60)
endfunction()
if(TARGET fxr_gud_client)
  fxr_fault_test(fxr_usb_fault_tests usb_fault_injection_test.cpp)
  target_link_libraries(fxr_usb_fault_tests PRIVATE fxr_gud_client)
endif()
fxr_fault_test(fxr_spi_fault_tests spi_fault_injection_test.cpp
               ${PROJECT_SOURCE_DIR}/tests/hal/hal_test_support.cpp)
target_link_libraries(fxr_spi_fault_tests PRIVATE fxr_hal_linux fxr_simulated_display
                                                  fxr_panel_emulators fxr_hal_panel_catalog fxr_panels fxr_hal
                                                  fxr_core)
