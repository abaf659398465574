# Firmware on emulated Cortex-M boards (QEMU). The ELFs are built in firmware/boards; these
# tests need qemu-system-arm (tools/apt-packages.txt) and fail, never skip, without it.
# The test drivers are Python 3 scripts (QMP over a Unix socket). Not REQUIRED, so the rest of
# the tree still configures without it; the tests then fail ("Could not find executable").
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(fxr_python ${Python3_EXECUTABLE})
else()
  set(fxr_python python3)
endif()
find_program(FXR_QEMU_SYSTEM_ARM qemu-system-arm)
if(NOT FXR_QEMU_SYSTEM_ARM)
  set(FXR_QEMU_SYSTEM_ARM qemu-system-arm)  # the test says what to install
endif()
find_program(FXR_QEMU_SYSTEM_RISCV32 qemu-system-riscv32)
if(NOT FXR_QEMU_SYSTEM_RISCV32)
  set(FXR_QEMU_SYSTEM_RISCV32 qemu-system-riscv32)
endif()

# Host side of the comparison: the same frames through the same driver into the emulator.
add_executable(fxr_board_oled_reference oled_reference.cpp)
target_link_libraries(fxr_board_oled_reference PRIVATE fxr_app fxr_panels fxr_panel_emulators)

set(fw_dir ${PROJECT_BINARY_DIR}/firmware/boards)
# The band pixels under the SSI0 interrupt (4096 bytes a Gray4 frame), or polled (0).
foreach(variant IN ITEMS banded:4096 fullframe:4096 banded_polled:0)
  string(REPLACE ":" ";" parts ${variant})
  list(GET parts 0 kind)
  list(GET parts 1 irq_bytes)
  add_test(NAME boards.lm3s6965evb.oled_${kind}
           COMMAND ${fxr_python} ${CMAKE_CURRENT_SOURCE_DIR}/qemu_oled_test.py
                   --qemu ${FXR_QEMU_SYSTEM_ARM}
                   --elf ${fw_dir}/fxr_fw_lm3s6965evb_${kind}.elf
                   --reference $<TARGET_FILE:fxr_board_oled_reference>
                   --frames 4 --timeout 40 --ssi-irq-bytes-per-frame ${irq_bytes}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/lm3s6965evb_${kind})
  set_tests_properties(boards.lm3s6965evb.oled_${kind} PROPERTIES LABELS "boards;qemu" TIMEOUT 55)
endforeach()

# MPS2 boards (M3, M4, M7, M33; AN521: two M33 cores, firmware/boards/mps2_an521): the demo
# frames' hashes over semihosting against the host's, and the golden set's (tests/golden)
# against the manifest.
add_executable(fxr_board_frame_hashes frame_hashes.cpp)
target_link_libraries(fxr_board_frame_hashes PRIVATE fxr_app)
set(fxr_textured_args --textured-manifest
                      ${PROJECT_SOURCE_DIR}/tests/tools/data/textured/manifest.txt)
foreach(image an385 an386 an500 an505 an521)
  # The frame-report firmware draws the textured frames; the two-core one (an521) does not.
  set(textured_args ${fxr_textured_args})
  if(image STREQUAL "an521")
    set(textured_args)
  endif()
  foreach(kind banded fullframe)
    add_test(NAME boards.mps2-${image}.hashes_${kind}
             COMMAND ${fxr_python} ${CMAKE_CURRENT_SOURCE_DIR}/qemu_hash_test.py
                     --qemu ${FXR_QEMU_SYSTEM_ARM} --machine mps2-${image}
                     --elf ${fw_dir}/fxr_fw_mps2_${image}_${kind}.elf
                     --host $<TARGET_FILE:fxr_board_frame_hashes> --frames 8 --timeout 40
                     --manifest ${PROJECT_SOURCE_DIR}/tests/golden/manifest.txt ${textured_args})
    set_tests_properties(boards.mps2-${image}.hashes_${kind} PROPERTIES LABELS "boards;qemu"
                         TIMEOUT 55)
  endforeach()
endforeach()

# RISC-V virt (RV32IMAC, the ESP32-C3 class of core): the same firmware, the same hashes.
foreach(kind banded fullframe)
  add_test(NAME boards.riscv-virt.hashes_${kind}
           COMMAND ${fxr_python} ${CMAKE_CURRENT_SOURCE_DIR}/qemu_hash_test.py
                   --qemu ${FXR_QEMU_SYSTEM_RISCV32} --machine virt --bios-none
                   --elf ${fw_dir}/fxr_fw_riscv_virt_${kind}.elf
                   --host $<TARGET_FILE:fxr_board_frame_hashes> --frames 8 --timeout 40
                   --manifest ${PROJECT_SOURCE_DIR}/tests/golden/manifest.txt ${fxr_textured_args})
  set_tests_properties(boards.riscv-virt.hashes_${kind} PROPERTIES LABELS "boards;qemu"
                       TIMEOUT 55)
endforeach()

# The 32-bit profile's firmware (S = 4) on the M4, the M33 and RV32: the golden set's hashes
# against the profile's manifest (tests/golden/manifest32.txt, the host's frames).
foreach(board mps2-an386:mps2_an386 mps2-an505:mps2_an505 riscv-virt:riscv_virt)
  string(REPLACE ":" ";" parts ${board})
  list(GET parts 0 test_name)
  list(GET parts 1 elf_name)
  if(test_name STREQUAL "riscv-virt")
    set(machine_args --qemu ${FXR_QEMU_SYSTEM_RISCV32} --machine virt --bios-none)
  else()
    set(machine_args --qemu ${FXR_QEMU_SYSTEM_ARM} --machine ${test_name})
  endif()
  foreach(kind banded fullframe)
    add_test(NAME boards.${test_name}.p32_hashes_${kind}
             COMMAND ${fxr_python} ${CMAKE_CURRENT_SOURCE_DIR}/qemu_hash_test.py ${machine_args}
                     --elf ${fw_dir}/fxr_fw_${elf_name}_p32_${kind}.elf
                     --host $<TARGET_FILE:fxr_board_frame_hashes> --frames 8 --timeout 40
                     --manifest ${PROJECT_SOURCE_DIR}/tests/golden/manifest32.txt)
    set_tests_properties(boards.${test_name}.p32_hashes_${kind} PROPERTIES LABELS "boards;qemu"
                         TIMEOUT 55)
  endforeach()
endforeach()

# micro:bit (nRF51822, Cortex-M0, 16 KiB RAM): the demo frames and the golden set through the
# compact renderer only; the Cortex-M0 build at -O2 and the Cortex-M0+ build at -Os.
# The p32_ builds in the 32-bit profile against manifest32.txt.
foreach(kind compact m0plus_os p32_compact p32_m0plus_os)
  if(kind MATCHES "^p32_")
    set(manifest ${PROJECT_SOURCE_DIR}/tests/golden/manifest32.txt)
    string(REPLACE "p32_" "" base_kind ${kind})
    set(test_name boards.microbit.p32_hashes_${base_kind})
  else()
    set(manifest ${PROJECT_SOURCE_DIR}/tests/golden/manifest.txt)
    set(test_name boards.microbit.hashes_${kind})
  endif()
  add_test(NAME ${test_name}
           COMMAND ${fxr_python} ${CMAKE_CURRENT_SOURCE_DIR}/qemu_hash_test.py
                   --qemu ${FXR_QEMU_SYSTEM_ARM} --machine microbit
                   --elf ${fw_dir}/fxr_fw_microbit_${kind}.elf
                   --host $<TARGET_FILE:fxr_board_frame_hashes> --frames 8 --timeout 40
                   --manifest ${manifest} --compact-only)
  set_tests_properties(${test_name} PROPERTIES LABELS "boards;qemu" TIMEOUT 55)
endforeach()

# The core's code in the Cortex-M0+ builds at -Os (fxr_fw_microbit_m0plus_os, and _p32_ for
# the 32-bit profile, whose demo frames still take the 64-bit profile's 2D path): the functions
# of namespace fxr outside fxr::app / fxr::boards. Goal 12 KiB in the 32-bit profile; each limit
# is the latest figure measured (GCC 12.2), so that the code cannot grow: 22,266 B and
# 24,882 B since these builds leave the fast paths out (FXR_FAST_PATHS=0, fxr/code_size.hpp;
# 36,970 B and 42,810 B with them, 37,148 B when the first check was added), 34 B of each for
# the vertex colours of unlit draws (MeshView::colors; 22,232 B and 24,848 B before).
foreach(check IN ITEMS m0plus:m0plus_os:22266 m0plus_p32:p32_m0plus_os:24882)
  string(REPLACE ":" ";" parts ${check})
  list(GET parts 0 name)
  list(GET parts 1 kind)
  list(GET parts 2 limit)
  add_test(NAME boards.microbit.core_code_${name}
           COMMAND ${fxr_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware.py --core-limit ${limit}
                   ${fw_dir}/fxr_fw_microbit_${kind}.elf)
  set_tests_properties(boards.microbit.core_code_${name} PROPERTIES LABELS "boards;freestanding")
endforeach()

# The cycle model of icount_report.py (cycle_model.py) on sample in_asm lines of each ISA.
add_test(NAME boards.cycle_model COMMAND ${fxr_python} ${CMAKE_CURRENT_SOURCE_DIR}/cycle_model.py)
set_tests_properties(boards.cycle_model PROPERTIES LABELS boards)

# Benchmark, not a test: `cmake --build <dir> --target fxr_board_icount_report` prints
# instructions per frame / triangle / pixel on the MPS2 boards, RISC-V virt and the micro:bit,
# estimated cycles of torus-2304-f0 (about 90 s in all), and every ELF's flash and RAM.
add_custom_target(fxr_board_icount_report
  COMMAND ${fxr_python} ${CMAKE_CURRENT_SOURCE_DIR}/icount_report.py
          --fw-dir ${fw_dir} --qemu ${FXR_QEMU_SYSTEM_ARM}
  USES_TERMINAL VERBATIM)

# The by-function profile of a frame (qemu_profile.py, a benchmark tool) must add up to the
# instructions the firmware's SysTick reports for it: two independent counts of one frame.
add_test(NAME boards.mps2-an386.profile_matches_systick
         COMMAND ${fxr_python} ${CMAKE_CURRENT_SOURCE_DIR}/qemu_profile.py
                 --qemu ${FXR_QEMU_SYSTEM_ARM} --elf ${fw_dir}/fxr_fw_mps2_an386_fullframe.elf
                 --line "golden ambient" --check 0.5 --timeout 60)
set_tests_properties(boards.mps2-an386.profile_matches_systick PROPERTIES LABELS "boards;qemu"
                     TIMEOUT 90)

# Two cores (mps2-an521): each vCPU's instructions for torus-2304 frame 0 in 16-row bands,
# from QEMU's execution log; the busier core must run at most 0.6 of one core's.
add_test(NAME boards.mps2-an521.two_core_share
         COMMAND ${fxr_python} ${CMAKE_CURRENT_SOURCE_DIR}/qemu_core_icount.py
                 --qemu ${FXR_QEMU_SYSTEM_ARM} --elf ${fw_dir}/fxr_fw_mps2_an521_banded.elf
                 --line "golden torus-2304-f0 " --baseline "one-core torus-2304-f0 "
                 --baseline-ticks --check 0.6 --timeout 150)
set_tests_properties(boards.mps2-an521.two_core_share PROPERTIES LABELS "boards;qemu"
                     TIMEOUT 180)

# Every firmware ELF: no soft float, heap, stdio or C++ runtime; no start-up constructors.
set(all_elfs)
foreach(name lm3s6965evb_banded lm3s6965evb_fullframe lm3s6965evb_banded_polled
             mps2_an385_banded mps2_an385_fullframe
             mps2_an386_banded mps2_an386_fullframe mps2_an500_banded mps2_an500_fullframe
             mps2_an505_banded mps2_an505_fullframe mps2_an521_banded mps2_an521_fullframe
             riscv_virt_banded riscv_virt_fullframe
             mps2_an386_p32_banded mps2_an386_p32_fullframe mps2_an505_p32_banded
             mps2_an505_p32_fullframe riscv_virt_p32_banded riscv_virt_p32_fullframe
             microbit_compact microbit_m0plus_os microbit_p32_compact microbit_p32_m0plus_os)
  list(APPEND all_elfs ${fw_dir}/fxr_fw_${name}.elf)
endforeach()
list(APPEND all_elfs ${PROJECT_BINARY_DIR}/firmware/examples/fxr_fw_hello_triangle_mps2_an386.elf)
add_test(NAME boards.firmware_freestanding
         COMMAND ${fxr_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware.py ${all_elfs})
set_tests_properties(boards.firmware_freestanding PROPERTIES LABELS "boards;freestanding")
