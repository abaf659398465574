/* Arm MPS2 FPGA image AN505 (Cortex-M33, IoTKit) as QEMU models it, run entirely in Secure
 * state (the reset state; with the SAU off every address is Secure): code in SSRAM0's Secure
 * alias at 0x10000000 (4 MiB), where the Secure vector table must be (INITSVTOR), data in
 * SSRAM1's Secure alias at 0x38000000 (2 MiB; 1 MiB used). */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x10000000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x38000000, LENGTH = 1M
}
FXR_STACK_SIZE = 8K;
INCLUDE bare_metal_sections.ld
