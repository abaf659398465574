/* QEMU's RISC-V virt board with -bios none: the reset stub jumps to 0x80000000, the start of
 * DRAM (128 MiB). Code and its data load image from there (4 MiB), data at 0x80400000 (1 MiB
 * used), far below the device tree QEMU places in the top 2 MiB. */
OUTPUT_ARCH(riscv)
MEMORY
{
  FLASH (rx) : ORIGIN = 0x80000000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x80400000, LENGTH = 1M
}
FXR_STACK_SIZE = 8K;
INCLUDE bare_metal_sections.ld
