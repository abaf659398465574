// The examples' output on QEMU's MPS2 boards: one line over semihosting, then exit.
#include "example_output.hpp"
#include "fxr/boards/semihosting.hpp"

namespace {

void write(const char* s) { fxr::boards::semihost(fxr::boards::kSysWrite0, s); }

}  // namespace

int example_finish(const char* name, bool ok, uint32_t hash) {
  write(name);
  if (!ok) {
    write(" FAIL\n");
    fxr::boards::semihost_exit(false);
  }
  char hex[] = " hash 0x00000000\n";
  for (int i = 0; i < 8; ++i) {
    hex[8 + i] = "0123456789abcdef"[(hash >> (28 - 4 * i)) & 0xFu];
  }
  write(hex);
  fxr::boards::semihost_exit(true);
}

// What the start-up code's vector table needs from a board's program.
extern "C" void SysTick_Handler(void) {}
extern "C" void fxr_board_fault(uint32_t /*exception*/) { fxr::boards::semihost_exit(false); }
