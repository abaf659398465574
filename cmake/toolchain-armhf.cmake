# Cross toolchain: Raspberry Pi OS 32-bit / Debian armhf (arm-linux-gnueabihf).
#
#   cmake --preset armhf            (or: -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-armhf.cmake)
#
# Uses Debian's armhf compiler defaults (ARMv7-A, VFPv3-D16, Thumb-2, hard float); no -march
# is forced, so the binaries run on every Raspberry Pi from the Pi 2 on (not on ARMv6 boards:
# Pi 1 and Pi Zero). Libraries for the target come from Debian multiarch packages
# (dpkg --add-architecture armhf; apt-get install libgtest-dev:armhf ...), which live in
# /usr/lib/arm-linux-gnueabihf; the cross libc is in /usr/arm-linux-gnueabihf.
# Tests run through qemu-user (package qemu-user), see CMAKE_CROSSCOMPILING_EMULATOR.

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(FXR_CROSS_TRIPLE arm-linux-gnueabihf)
set(CMAKE_C_COMPILER ${FXR_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${FXR_CROSS_TRIPLE}-g++)
set(CMAKE_LIBRARY_ARCHITECTURE ${FXR_CROSS_TRIPLE})
# GCC notes on every std::vector of a struct with 64-bit members that their argument passing
# changed in GCC 7.1 (-Wpsabi). Everything here is built by one compiler, so the ABI change
# cannot bite; the notes only drown real diagnostics.
set(CMAKE_CXX_FLAGS_INIT "-Wno-psabi")

# ctest (and add_test with a target name) runs target executables through qemu.
# The dynamic loader and libc must be one build. The target libraries (libgtest-dev:armhf
# and the rest) come with Debian's multiarch libc (libc6:armhf, in /lib), which gets point
# releases that the cross package (libc6-armhf-cross, in /usr/${FXR_CROSS_TRIPLE}) lags behind:
# with -L /usr/${FXR_CROSS_TRIPLE} qemu took that package's loader and then the multiarch libc
# (2.36-8 with 2.36-9+deb12u15), and every std::thread crashed or hung. So the multiarch loader
# when it is installed, the cross one otherwise.
if(EXISTS /lib/ld-linux-armhf.so.3)
  set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-arm;-L;/")
else()
  set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-arm;-L;/usr/${FXR_CROSS_TRIPLE}")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/FxrCrossDebian.cmake)
