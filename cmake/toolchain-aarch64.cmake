# Cross toolchain: Raspberry Pi OS 64-bit / Debian arm64 (aarch64-linux-gnu).
#
#   cmake --preset aarch64          (or: -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-aarch64.cmake)
#
# Uses Debian's arm64 compiler defaults (ARMv8-A). Libraries for the target come from Debian
# multiarch packages (dpkg --add-architecture arm64; apt-get install libgtest-dev:arm64 ...),
# which live in /usr/lib/aarch64-linux-gnu; the cross libc is in /usr/aarch64-linux-gnu.
# Tests run through qemu-user (package qemu-user), see CMAKE_CROSSCOMPILING_EMULATOR.

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(FXR_CROSS_TRIPLE aarch64-linux-gnu)
set(CMAKE_C_COMPILER ${FXR_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${FXR_CROSS_TRIPLE}-g++)
set(CMAKE_LIBRARY_ARCHITECTURE ${FXR_CROSS_TRIPLE})

# ctest (and add_test with a target name) runs target executables through qemu.
# The dynamic loader and libc must be one build. The target libraries (libgtest-dev:arm64
# and the rest) come with Debian's multiarch libc (libc6:arm64, in /lib), which gets point
# releases that the cross package (libc6-arm64-cross, in /usr/${FXR_CROSS_TRIPLE}) lags behind:
# with -L /usr/${FXR_CROSS_TRIPLE} qemu took that package's loader and then the multiarch libc
# (2.36-8 with 2.36-9+deb12u15), and every std::thread crashed or hung. So the multiarch loader
# when it is installed, the cross one otherwise.
if(EXISTS /lib/ld-linux-aarch64.so.1)
  set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-aarch64;-L;/")
else()
  set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-aarch64;-L;/usr/${FXR_CROSS_TRIPLE}")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/FxrCrossDebian.cmake)
