/* Arm MPS2 FPGA image AN521 (two Cortex-M33, SSE-200) as QEMU models it: the AN505 memory
 * map (mps2/mps2_an505.ld), run entirely in Secure state by both cores. Code in SSRAM0's
 * Secure alias at 0x10000000 (4 MiB), where CPU 0's Secure vector table must be (INITSVTOR0);
 * data in SSRAM1's Secure alias at 0x38000000, which both cores see: core 0's stack here,
 * core 1's stack and the mailbox between them in .bss (core1_start.c, main.cpp). */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x10000000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x38000000, LENGTH = 1M
}
FXR_STACK_SIZE = 8K;
INCLUDE bare_metal_sections.ld
