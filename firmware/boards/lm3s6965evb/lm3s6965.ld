/* TI Stellaris LM3S6965: 256 KiB flash at 0, 64 KiB SRAM at 0x20000000. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 64K
}
FXR_STACK_SIZE = 4K;
INCLUDE bare_metal_sections.ld
