# Bare-metal toolchain: Arm Cortex-M with arm-none-eabi-gcc (Debian gcc-arm-none-eabi,
# libnewlib-arm-none-eabi, libstdc++-arm-none-eabi-newlib).
#
#   cmake --preset cortex-m4        (or cortex-m0plus)
#   cmake -B build/m7 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-cortex-m.cmake -DFXR_CORTEX_M_CPU=cortex-m7
#
# Builds the freestanding core only (FXR_BARE_METAL is forced ON). Code is Thumb with the
# soft-float ABI on every CPU: the core uses no floating point, and soft float keeps any FPU
# instruction out of the build.

set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)

# No OS to link a test program against: compiler checks build a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(FXR_CORTEX_M_CPU cortex-m4 CACHE STRING "Cortex-M core to build for (-mcpu=...)")
set_property(CACHE FXR_CORTEX_M_CPU PROPERTY STRINGS
             cortex-m0 cortex-m0plus cortex-m3 cortex-m4 cortex-m7 cortex-m33)
# Compiler checks run in their own projects; hand them the CPU too.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES FXR_CORTEX_M_CPU)

set(_fxr_known_cpus cortex-m0 cortex-m0plus cortex-m3 cortex-m4 cortex-m7 cortex-m33)
if(NOT FXR_CORTEX_M_CPU IN_LIST _fxr_known_cpus)
  message(FATAL_ERROR "FXR_CORTEX_M_CPU='${FXR_CORTEX_M_CPU}' is not one of: ${_fxr_known_cpus}")
endif()

# Target flags (also passed to the link step, so the right multilib is picked).
set(FXR_CORTEX_M_FLAGS "-mcpu=${FXR_CORTEX_M_CPU} -mthumb -mfloat-abi=soft")
set(_fxr_common "${FXR_CORTEX_M_FLAGS} -ffreestanding -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${_fxr_common}")
set(CMAKE_CXX_FLAGS_INIT "${_fxr_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${FXR_CORTEX_M_FLAGS}")
# Drop unused sections; newlib's syscall stubs so a plain executable links (board targets that
# link with -nostdlib and their own linker script are unaffected).
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,--gc-sections --specs=nosys.specs")

# Libraries and headers only from the toolchain's own tree; programs from the build machine.
set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

set(FXR_BARE_METAL ON CACHE BOOL "" FORCE)
