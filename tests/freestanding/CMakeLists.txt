# Freestanding proof of the core: no heap, no libc calls, no floating point, linked with
# -nostdlib (docs/architecture.md, the core layer).
#
# fxr_freestanding_probe: core_probe.cpp built for the host with the normal warnings, so the
# probe keeps compiling with -Werror in every build.
add_library(fxr_freestanding_probe STATIC core_probe.cpp)
target_link_libraries(fxr_freestanding_probe PRIVATE fxr_core)
target_include_directories(fxr_freestanding_probe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(fxr_freestanding_probe PRIVATE -ffreestanding -fno-exceptions -fno-rtti
                                                      -fno-threadsafe-statics)

# freestanding.cortex_m: compile and link the probe with arm-none-eabi-g++ -nostdlib for
# Cortex-M0+ and M4 and check its symbols against allowed_symbols.txt (see the script).
# Fails (never skips) when the arm-none-eabi toolchain is missing.
add_test(NAME freestanding.cortex_m
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_freestanding.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}
                 $<TARGET_PROPERTY:fxr_core,INTERFACE_INCLUDE_DIRECTORIES>
                 ${CMAKE_CURRENT_BINARY_DIR}/cortex_m)
set_tests_properties(freestanding.cortex_m PROPERTIES LABELS freestanding)
