# Search settings shared by toolchain-armhf.cmake and toolchain-aarch64.cmake (Debian cross
# compilers plus multiarch target libraries). Expects FXR_CROSS_TRIPLE to be set.
#
# Target files live in two places on Debian: the cross libc/libstdc++ in /usr/<triple>, and
# multiarch -dev packages (libgtest-dev:armhf, libpng-dev:armhf, ...) in /usr/lib/<triple>
# with their headers in /usr/include. Architecture-independent packages (CLI11) keep their
# CMake config in /usr/share. So the cross root is searched first and the normal prefixes
# after it; CMAKE_LIBRARY_ARCHITECTURE makes those pick /usr/lib/<triple>, never the build
# machine's own /usr/lib/<host-triple>.
set(CMAKE_FIND_ROOT_PATH /usr/${FXR_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)   # build tools run on the build machine
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

# pkg-config: prefer the triplet wrapper; otherwise point plain pkg-config at the target's
# .pc files only.
find_program(FXR_CROSS_PKG_CONFIG NAMES ${FXR_CROSS_TRIPLE}-pkg-config NO_CMAKE_FIND_ROOT_PATH)
if(FXR_CROSS_PKG_CONFIG)
  set(PKG_CONFIG_EXECUTABLE ${FXR_CROSS_PKG_CONFIG} CACHE FILEPATH "pkg-config for the target")
else()
  set(ENV{PKG_CONFIG_LIBDIR} "/usr/lib/${FXR_CROSS_TRIPLE}/pkgconfig:/usr/share/pkgconfig")
  set(ENV{PKG_CONFIG_PATH} "")
endif()
