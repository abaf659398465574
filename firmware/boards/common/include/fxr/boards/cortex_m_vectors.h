/* The Cortex-M system exception table (entries 0..15), shared by the boards' start-up
 * (common/startup_cortex_m.c) and the second core of the MPS2 AN521 (mps2_an521/
 * core1_start.c): the initial stack pointer, the reset handler, Fault_Handler for the
 * faults, SVCall, DebugMonitor and PendSV, and the SysTick handler. External interrupts are
 * not used. C, for the start-up files. */
#ifndef FXR_BOARDS_CORTEX_M_VECTORS_H
#define FXR_BOARDS_CORTEX_M_VECTORS_H

#include <stdint.h>

typedef void (*FxrVector)(void);

/* startup_cortex_m.c: reports the exception (fxr_board_fault) and stops. */
void Fault_Handler(void);

/* The initializer of a `const FxrVector table[16]`. */
#define FXR_CORTEX_M_VECTORS(stack_top, reset, systick)                           \
  {                                                                               \
    (FxrVector)(uintptr_t)(stack_top), (reset), Fault_Handler /* NMI */,          \
        Fault_Handler /* HardFault */, Fault_Handler /* MemManage */,             \
        Fault_Handler /* BusFault */, Fault_Handler /* UsageFault */, 0, 0, 0, 0, \
        Fault_Handler /* SVCall */, Fault_Handler /* DebugMonitor */, 0,          \
        Fault_Handler /* PendSV */, (systick)                                     \
  }

#endif /* FXR_BOARDS_CORTEX_M_VECTORS_H */
