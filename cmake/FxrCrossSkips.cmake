# Test suites left out of cross builds (armhf, aarch64 under qemu-user), each with the reason,
# printed at configure time. Included by tests/CMakeLists.txt when CMAKE_CROSSCOMPILING; sets
# FXR_CROSS_SKIPPED_SUITES (folder names under tests/). Everything that renders or checks
# frames (core, tools, scene, reference, hal, usb, ...) still builds for the target and runs
# through CMAKE_CROSSCOMPILING_EMULATOR.
set(FXR_CROSS_SKIPPED_SUITES)

# fxr_skip_on_cross(<suite> <reason text>...)
function(fxr_skip_on_cross suite)
  string(JOIN "" reason ${ARGN})
  message(STATUS "fxr: cross build (${CMAKE_SYSTEM_PROCESSOR}): tests/${suite} skipped: ${reason}")
  set(FXR_CROSS_SKIPPED_SUITES ${FXR_CROSS_SKIPPED_SUITES} ${suite} PARENT_SCOPE)
endfunction()

fxr_skip_on_cross(boards
  "QEMU system-mode Cortex-M board tests: the firmware is built by arm-none-eabi whatever the "
  "target, so they run in the host build only")
fxr_skip_on_cross(linux
  "spidev/libgpiod/GUD against umockdev emulations, which need umockdev and GLib built for the "
  "target (LD_PRELOAD interposer inside qemu-user), which the cross package list does not have")
if(FXR_BUILD_BENCHMARKS)
  message(STATUS "fxr: cross build: benchmarks are built but not run; speed is measured natively")
else()
  message(STATUS "fxr: cross build (${CMAKE_SYSTEM_PROCESSOR}): tests/bench skipped: "
                 "Google Benchmark is not built for the target (FXR_BUILD_BENCHMARKS=OFF)")
endif()
