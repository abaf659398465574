/* Arm MPS2 FPGA images AN385 (M3), AN386 (M4), AN500 (M7) as QEMU models them: code in
 * ZBT SSRAM1 at 0 (4 MiB), data in SSRAM 2&3 at 0x20000000 (4 MiB; 1 MiB used). */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 1M
}
FXR_STACK_SIZE = 8K;
INCLUDE bare_metal_sections.ld
