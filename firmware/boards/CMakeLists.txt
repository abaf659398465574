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

# MPS2 boards: the demo frames' hashes over semihosting, 16-row bands and the whole frame.
foreach(board IN ITEMS an385:cortex-m3 an386:cortex-m4 an500:cortex-m7)
  string(REPLACE ":" ";" parts ${board})
  list(GET parts 0 image)
  list(GET parts 1 cpu)
  foreach(variant IN ITEMS banded:16 fullframe:240)
    string(REPLACE ":" ";" parts ${variant})
    list(GET parts 0 kind)
    list(GET parts 1 rows)
    fxr_add_firmware(fxr_fw_mps2_${image}_${kind}
      CPU ${cpu}
      LINKER_SCRIPT ${boards}/mps2/mps2.ld
      SOURCES ${common_sources} ${boards}/mps2/main.cpp
      DEFINES FXR_BAND_ROWS=${rows} "FXR_BOARD_NAME=\"mps2-${image}\"")
  endforeach()
endforeach()
