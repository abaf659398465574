// Semihosting (Arm and RISC-V), as QEMU offers it with -semihosting-config
// enable=on,target=native: the firmware's text output and its exit status, with no UART.
// Freestanding, header-only.
#ifndef FXR_BOARDS_SEMIHOSTING_HPP
#define FXR_BOARDS_SEMIHOSTING_HPP

#include <stdint.h>

namespace fxr::boards {

constexpr uint32_t kSysWriteC = 0x03;              ///< write the character at the argument
constexpr uint32_t kSysWrite0 = 0x04;              ///< write a NUL-terminated string
constexpr uint32_t kSysGetCmdline = 0x15;          ///< the command line into {buffer, length}
constexpr uint32_t kSysExit = 0x18;                ///< stop the target
constexpr uint32_t kAdpApplicationExit = 0x20026;  ///< SYS_EXIT reason: exit status 0
constexpr uint32_t kAdpRunTimeError = 0x20023;     ///< SYS_EXIT reason: exit status 1

#if defined(__riscv)
/// One semihosting call: operation in a0, argument in a1, and the trap the RISC-V
/// semihosting specification defines: slli x0, x0, 0x1f; ebreak; srai x0, x0, 7, three
/// uncompressed instructions in one page (aligned to 16 bytes, so they never straddle one;
/// the padding comes before norvc, so it may hold a compressed nop).
inline uint32_t semihost(uint32_t op, const void* arg) {
  register uint32_t a0 __asm__("a0") = op;
  register const void* a1 __asm__("a1") = arg;
  __asm__ volatile(
      ".balign 16\n\t.option push\n\t.option norvc\n\t"
      "slli x0, x0, 0x1f\n\tebreak\n\tsrai x0, x0, 7\n\t"
      ".option pop"
      : "+r"(a0)
      : "r"(a1)
      : "memory");
  return a0;
}
#else
/// One semihosting call (BKPT 0xAB on M-profile cores): operation in r0, argument in r1.
inline uint32_t semihost(uint32_t op, const void* arg) {
  register uint32_t r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
#endif

/// A line buffer of N characters, written with SYS_WRITE0 at each newline (or when full): the
/// character sink of TextOut on the semihosting boards.
template <uint32_t N>
struct SemihostLine {
  char text[N];
  uint32_t n;
  void operator()(char c) {
    if (n < N - 1u) {
      text[n++] = c;
    }
    if (c == '\n' || n == N - 1u) {
      text[n] = '\0';
      semihost(kSysWrite0, text);
      n = 0;
    }
  }
};

/// Ends the QEMU run with exit status 0 (ok) or 1.
[[noreturn]] inline void semihost_exit(bool ok) {
  semihost(kSysExit, reinterpret_cast<const void*>(
                         static_cast<uintptr_t>(ok ? kAdpApplicationExit : kAdpRunTimeError)));
  for (;;) {
  }
}

}  // namespace fxr::boards

#endif  // FXR_BOARDS_SEMIHOSTING_HPP
