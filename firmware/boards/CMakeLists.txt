# Bare-metal firmware for the QEMU boards (see firmware/boards/README.md). Built with plain
# arm-none-eabi commands from the host build (cmake/FxrFirmware.cmake); tests in tests/boards.
include(${PROJECT_SOURCE_DIR}/cmake/FxrFirmware.cmake)
if(NOT FXR_BUILD_FIRMWARE)
  return()
endif()

set(boards ${CMAKE_CURRENT_SOURCE_DIR})
set(common_sources ${boards}/common/startup_cortex_m.c ${boards}/common/runtime.c)
set(hal_sources
    ${PROJECT_SOURCE_DIR}/hal/src/status.cpp
    ${PROJECT_SOURCE_DIR}/hal/src/dc_pin_bus.cpp
    ${PROJECT_SOURCE_DIR}/hal/src/panel.cpp
    ${PROJECT_SOURCE_DIR}/hal/panels/src/panel_ssd0323.cpp)

# lm3s6965evb (Cortex-M3): the demo on the SSD0323 OLED, 16-row bands and the whole frame,
# the band pixels sent under the SSI0 interrupt; banded_polled sends them polled (the
# reference for the interrupt path's ticks, firmware/boards/README.md).
foreach(variant IN ITEMS banded:16:0 fullframe:64:0 banded_polled:16:1)
  string(REPLACE ":" ";" parts ${variant})
  list(GET parts 0 kind)
  list(GET parts 1 rows)
  list(GET parts 2 polled)
  fxr_add_firmware(fxr_fw_lm3s6965evb_${kind}
    CPU cortex-m3
    LINKER_SCRIPT ${boards}/lm3s6965evb/lm3s6965.ld
    SOURCES ${common_sources} ${hal_sources} ${boards}/lm3s6965evb/irq_vectors.c
            ${boards}/lm3s6965evb/main.cpp
    DEFINES FXR_BAND_ROWS=${rows} FXR_SSI_POLLED=${polled})
endforeach()

# The frame-report firmware on the MPS2 boards (M3, M4, M7, M33) and RISC-V virt (RV32IMAC):
# the demo frames' and the golden set's hashes over semihosting, in 16-row bands and the
# whole frame. The golden set (tests/golden) is compiled in: `fxr_golden firmware-source` (a
# host tool of the test build) writes it as constexpr tables.
if(NOT FXR_BUILD_TESTS OR NOT FXR_ARM_NONE_EABI_GXX)
  message(STATUS "firmware/boards: no frame-report firmware (needs FXR_BUILD_TESTS and "
                 "arm-none-eabi)")
  return()
endif()
set(golden_source ${CMAKE_CURRENT_BINARY_DIR}/golden/golden_frames.cpp)
file(GLOB golden_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/golden/scenes/*.json)
add_custom_command(
  OUTPUT ${golden_source}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/golden
  COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:fxr_golden> firmware-source
          ${golden_source}
  DEPENDS fxr_golden ${PROJECT_SOURCE_DIR}/tests/golden/manifest.txt ${golden_scenes}
          ${PROJECT_SOURCE_DIR}/tools/scene/examples/cornell-box-baked.json
          ${PROJECT_SOURCE_DIR}/tools/scene/examples/meshes/cornell-box-baked.ply
  COMMENT "Generating the golden set's tables for the frame-report firmware"
  VERBATIM)
add_custom_target(fxr_fw_golden_source DEPENDS ${golden_source})
# The textured golden frames (tests/tools/data/textured) as tables: `fxr_textured_source`.
set(textured_source ${CMAKE_CURRENT_BINARY_DIR}/golden/textured_frames.cpp)
set(textured_data ${PROJECT_SOURCE_DIR}/tests/tools/data/textured)
add_custom_command(
  OUTPUT ${textured_source}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/golden
  COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:fxr_textured_source> ${textured_source}
  DEPENDS fxr_textured_source ${textured_data}/manifest.txt ${textured_data}/floor.tris
          ${textured_data}/checker.png ${textured_data}/checker64.png
  COMMENT "Generating the textured frames' tables for the frame-report firmware"
  VERBATIM)
add_custom_target(fxr_fw_textured_source DEPENDS ${textured_source})
# The frame-report firmware (frame_report/) on each board: name, CPU, the clock its ticks
# count (SysTick's processor clock; on RISC-V minstret, one tick an instruction, 10^9 a
# second under -icount shift=0), linker script, start-up.
set(cortex_m_start ${common_sources})
set(riscv_start ${boards}/riscv_virt/start.S ${boards}/common/runtime.c)
foreach(board IN ITEMS mps2_an385:cortex-m3:25000000:mps2/mps2:cortex_m
                       mps2_an386:cortex-m4:25000000:mps2/mps2:cortex_m
                       mps2_an500:cortex-m7:25000000:mps2/mps2:cortex_m
                       mps2_an505:cortex-m33:20000000:mps2/mps2_an505:cortex_m
                       riscv_virt:rv32imac:1000000000:riscv_virt/riscv_virt:riscv)
  string(REPLACE ":" ";" parts ${board})
  list(GET parts 0 board_name)
  list(GET parts 1 cpu)
  list(GET parts 2 core_hz)
  list(GET parts 3 ld)
  list(GET parts 4 start)
  string(REPLACE "_" "-" printed_name ${board_name})
  # The 64-bit profile everywhere; the 32-bit one (S = 4) on the M4, the M33 and RV32.
  set(variants banded:16:8 fullframe:240:8)
  if(board_name MATCHES "an386|an505|riscv")
    list(APPEND variants p32_banded:16:4 p32_fullframe:240:4)
  endif()
  foreach(variant IN LISTS variants)
    string(REPLACE ":" ";" parts ${variant})
    list(GET parts 0 kind)
    list(GET parts 1 rows)
    list(GET parts 2 subpixel_bits)
    set(fw fxr_fw_${board_name}_${kind})
    # The textured frames' hashes are the 64-bit profile's: only its builds draw them.
    set(textured 0)
    set(textured_sources)
    if(subpixel_bits EQUAL 8)
      set(textured 1)
      set(textured_sources ${boards}/frame_report/textured_render.cpp ${textured_source})
    endif()
    fxr_add_firmware(${fw}
      CPU ${cpu}
      LINKER_SCRIPT ${boards}/${ld}.ld
      SOURCES ${${start}_start} ${boards}/frame_report/main.cpp
              ${boards}/frame_report/golden_render.cpp ${boards}/frame_report/compact_render.cpp
              ${golden_source} ${textured_sources}
      DEFINES FXR_BAND_ROWS=${rows} "FXR_BOARD_NAME=\"${printed_name}\"" FXR_CORE_HZ=${core_hz}u
              FXR_SUBPIXEL_BITS=${subpixel_bits} FXR_TEXTURED=${textured}
      INCLUDES ${boards}/frame_report
      OPT -O2)
    if(TARGET ${fw})  # fxr_add_firmware skips cross builds and missing toolchains
      add_dependencies(${fw} fxr_fw_golden_source fxr_fw_textured_source)
    endif()
  endforeach()
endforeach()

# micro:bit (nRF51822: Cortex-M0, 16 KiB RAM, 256 KiB flash): the frame-report firmware's
# compact build (FXR_COMPACT_ONLY: the demo frames and the golden set through the compact
# renderer, bands of 4 rows; .data + .bss + stack in 16 KiB, the golden tables in flash).
# SysTick counts the 16 MHz processor clock. "compact" is the Cortex-M0 build at -O2 (the
# instruction counts); "m0plus_os" the same program for Cortex-M0+ at -Os and without the
# core's fast paths (FXR_FAST_PATHS=0: the least flash; the flash check of
# tests/boards/check_firmware.py; ARMv6-M both, so it runs on the same board).
# The p32_ builds are the same in the 32-bit profile (S = 4).
foreach(variant IN ITEMS compact:cortex-m0:-O2:8:1 m0plus_os:cortex-m0plus:-Os:8:0
                         p32_compact:cortex-m0:-O2:4:1 p32_m0plus_os:cortex-m0plus:-Os:4:0)
  string(REPLACE ":" ";" parts ${variant})
  list(GET parts 0 kind)
  list(GET parts 1 cpu)
  list(GET parts 2 opt)
  list(GET parts 3 subpixel_bits)
  list(GET parts 4 fast_paths)
  set(fw fxr_fw_microbit_${kind})
  fxr_add_firmware(${fw}
    CPU ${cpu}
    LINKER_SCRIPT ${boards}/microbit/microbit.ld
    SOURCES ${cortex_m_start} ${boards}/frame_report/main.cpp
            ${boards}/frame_report/compact_render.cpp ${golden_source}
    DEFINES FXR_BAND_ROWS=4 FXR_COMPACT_ONLY=1 "FXR_BOARD_NAME=\"microbit\"" FXR_CORE_HZ=16000000u
            FXR_COMPACT_VERTICES=1152 FXR_COMPACT_TRIANGLES=2304 FXR_COMPACT_CACHE=96
            FXR_SUBPIXEL_BITS=${subpixel_bits} FXR_FAST_PATHS=${fast_paths}
    INCLUDES ${boards}/frame_report
    OPT ${opt})
  if(TARGET ${fw})
    add_dependencies(${fw} fxr_fw_golden_source)
  endif()
endforeach()

# mps2-an521 (two Cortex-M33, SSE-200): the frame report on two cores (mps2_an521/main.cpp),
# core 1 drawing every other band; 16-row bands and the whole frame (one band: core 1 then
# only shares the vertex stage).
foreach(variant IN ITEMS banded:16 fullframe:240)
  string(REPLACE ":" ";" parts ${variant})
  list(GET parts 0 kind)
  list(GET parts 1 rows)
  set(fw fxr_fw_mps2_an521_${kind})
  fxr_add_firmware(${fw}
    CPU cortex-m33+nodsp  # QEMU's AN521 CPUs have neither the DSP extension nor an FPU
    LINKER_SCRIPT ${boards}/mps2_an521/mps2_an521.ld
    SOURCES ${cortex_m_start} ${boards}/mps2_an521/core1_start.c ${boards}/mps2_an521/main.cpp
            ${golden_source}
    DEFINES FXR_BAND_ROWS=${rows} "FXR_BOARD_NAME=\"mps2-an521\"" FXR_CORE_HZ=20000000u
    INCLUDES ${boards}/frame_report
    OPT -O2)
  if(TARGET ${fw})
    add_dependencies(${fw} fxr_fw_golden_source)
  endif()
endforeach()
