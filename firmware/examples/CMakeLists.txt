# Example programs: the first thing to read after the README. Each builds for the host and,
# as an ELF for QEMU's mps2-an386 board (Cortex-M4), with the bare-metal toolchain.
add_executable(fxr_hello_triangle hello_triangle/hello_triangle.cpp
                                  hello_triangle/example_output_host.cpp)
target_link_libraries(fxr_hello_triangle PRIVATE fxr_app)

include(${PROJECT_SOURCE_DIR}/cmake/FxrFirmware.cmake)
set(boards ${PROJECT_SOURCE_DIR}/firmware/boards)
fxr_add_firmware(fxr_fw_hello_triangle_mps2_an386
  CPU cortex-m4
  LINKER_SCRIPT ${boards}/mps2/mps2.ld
  SOURCES ${boards}/common/startup_cortex_m.c ${boards}/common/runtime.c
          ${CMAKE_CURRENT_SOURCE_DIR}/hello_triangle/hello_triangle.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/hello_triangle/example_output_semihosting.cpp
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/hello_triangle)
