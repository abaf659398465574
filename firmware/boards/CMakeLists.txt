# Bare-metal firmware for the QEMU boards (see firmware/boards/README.md). Built with plain
# arm-none-eabi commands from the host build (cmake/FxrFirmware.cmake); tests in tests/boards.
include(${PROJECT_SOURCE_DIR}/cmake/FxrFirmware.cmake)

set(boards ${CMAKE_CURRENT_SOURCE_DIR})
set(common_sources ${boards}/common/startup_cortex_m.c ${boards}/common/runtime.c)
set(hal_sources
    ${PROJECT_SOURCE_DIR}/hal/src/status.cpp
    ${PROJECT_SOURCE_DIR}/hal/src/dc_pin_bus.cpp
    ${PROJECT_SOURCE_DIR}/hal/src/panel.cpp
    ${PROJECT_SOURCE_DIR}/hal/panels/src/panel_ssd0323.cpp)

# lm3s6965evb (Cortex-M3): the demo on the SSD0323 OLED, 16-row bands and the whole frame.
foreach(variant IN ITEMS banded:16 fullframe:64)
  string(REPLACE ":" ";" parts ${variant})
  list(GET parts 0 kind)
  list(GET parts 1 rows)
  fxr_add_firmware(fxr_fw_lm3s6965evb_${kind}
    CPU cortex-m3
    LINKER_SCRIPT ${boards}/lm3s6965evb/lm3s6965.ld
    SOURCES ${common_sources} ${hal_sources} ${boards}/lm3s6965evb/main.cpp
    DEFINES FXR_BAND_ROWS=${rows})
endforeach()

# MPS2 boards (M3, M4, M7, M33): the demo frames' and the golden set's hashes over semihosting, 16-row bands and
# the whole frame. The golden set (tests/golden) is compiled in: `fxr_golden firmware-source`
# (a host tool of the test build) writes it as constexpr tables.
if(NOT FXR_BUILD_TESTS OR NOT FXR_ARM_NONE_EABI_GXX)
  message(STATUS "firmware/boards: no MPS2 firmware (needs FXR_BUILD_TESTS and arm-none-eabi)")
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
  COMMENT "Generating the golden set's tables for the MPS2 firmware"
  VERBATIM)
add_custom_target(fxr_fw_golden_source DEPENDS ${golden_source})
# Each board: image, CPU, processor clock (SysTick's) and linker script.
foreach(board IN ITEMS an385:cortex-m3:25000000:mps2 an386:cortex-m4:25000000:mps2
                       an500:cortex-m7:25000000:mps2 an505:cortex-m33:20000000:mps2_an505)
  string(REPLACE ":" ";" parts ${board})
  list(GET parts 0 image)
  list(GET parts 1 cpu)
  list(GET parts 2 core_hz)
  list(GET parts 3 ld)
  foreach(variant IN ITEMS banded:16 fullframe:240)
    string(REPLACE ":" ";" parts ${variant})
    list(GET parts 0 kind)
    list(GET parts 1 rows)
    fxr_add_firmware(fxr_fw_mps2_${image}_${kind}
      CPU ${cpu}
      LINKER_SCRIPT ${boards}/mps2/${ld}.ld
      SOURCES ${common_sources} ${boards}/mps2/main.cpp ${boards}/mps2/golden_render.cpp
              ${golden_source}
      DEFINES FXR_BAND_ROWS=${rows} "FXR_BOARD_NAME=\"mps2-${image}\"" FXR_CORE_HZ=${core_hz}u
      INCLUDES ${boards}/mps2
      OPT -O2)
    if(TARGET fxr_fw_mps2_${image}_${kind})  # fxr_add_firmware skips cross builds
      add_dependencies(fxr_fw_mps2_${image}_${kind} fxr_fw_golden_source)
    endif()
  endforeach()
endforeach()
