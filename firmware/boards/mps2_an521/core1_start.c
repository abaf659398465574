/* Core 1 of the MPS2 AN521 (SSE-200): its vector table, stack and reset. The SSE-200 holds
 * CPU 1 in reset while bit 1 of the system control block's CPUWAIT register is set (its
 * reset value, 2, as QEMU models it); core 0 writes this table's address to INITSVTOR1 and
 * then clears that bit (main.cpp, start_core1), and CPU 1 starts here: SP from entry 0, then
 * the reset handler. Core 0 has copied .data and zeroed .bss by then, so core 1 only runs
 * its loop (fxr_core1_main, which does not return). */
#include <stdint.h>

#include "fxr/boards/cortex_m_vectors.h"

void fxr_core1_main(void);
void fxr_core1_systick(void);

static uint64_t core1_stack[1024]; /* 8 KiB, 8-byte aligned */

static void core1_reset(void) {
  fxr_core1_main();
  for (;;) {
    __asm__ volatile("wfi");
  }
}

/* VTOR wants the table aligned to its size rounded up to a power of two, at least 128
 * bytes. */
__attribute__((aligned(256), used)) const FxrVector fxr_core1_vectors[16] = FXR_CORTEX_M_VECTORS(
    core1_stack + sizeof core1_stack / sizeof core1_stack[0], core1_reset, fxr_core1_systick);
