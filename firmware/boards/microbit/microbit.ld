/* BBC micro:bit as QEMU models it (-M microbit): an nRF51822, Cortex-M0, 256 KiB of flash at
 * 0 and 16 KiB of RAM at 0x20000000. All working memory of the frame-report firmware's
 * compact build (.data + .bss + the stack) must fit in these 16 KiB: the link fails when it
 * does not. The golden frames' tables stay in flash. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 16K
}
FXR_STACK_SIZE = 6K;
INCLUDE bare_metal_sections.ld
