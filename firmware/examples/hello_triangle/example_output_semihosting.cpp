// The examples' output on QEMU's MPS2 boards: one line over semihosting, then exit.
#include "example_output.hpp"
#include "fxr/boards/semihosting.hpp"
#include "fxr/boards/text_out.hpp"

namespace {

/// One character a semihosting call (SYS_WRITEC): the examples print one short line.
struct SemihostChar {
  void operator()(char c) const { fxr::boards::semihost(fxr::boards::kSysWriteC, &c); }
};

}  // namespace

int example_finish(const char* name, bool ok, uint32_t hash) {
  fxr::boards::TextOut<SemihostChar> out{};
  out.str(name);
  if (!ok) {
    out.str(" FAIL\n");
    fxr::boards::semihost_exit(false);
  }
  out.str(" hash ");
  out.hex32(hash);
  out.str("\n");
  fxr::boards::semihost_exit(true);
}

// What the start-up code's vector table needs from a board's program.
extern "C" void SysTick_Handler(void) {}
extern "C" void fxr_board_fault(uint32_t /*exception*/) { fxr::boards::semihost_exit(false); }
