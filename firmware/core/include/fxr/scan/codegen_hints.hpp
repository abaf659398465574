// Code generation hints of the fast paths: target-specific register tricks that emit no
// instruction of their own but steer GCC's register allocation in the row and pixel loops
// (walk_rows, FixedColumnBound). Each use says what it measured where it is used.
//
// Namespace fxr::scan: internal to the core: used by the mesh pipeline and the tests; not
// a stable user API (the draw calls of fxr/scan_conversion.hpp are).
#ifndef FXR_SCAN_CODEGEN_HINTS_HPP
#define FXR_SCAN_CODEGEN_HINTS_HPP

namespace fxr {

namespace scan {

/// Whether an add can take its second operand from memory (x86). The row loops then read
/// their loop-invariant steps from memory (keep_in_memory): one add a step, where GCC,
/// short of registers, reloads a spilled step into one first (two instructions).
#if defined(__x86_64__) || defined(__i386__)
inline constexpr bool kAddsFromMemory = true;
#else
inline constexpr bool kAddsFromMemory = false;
#endif

/// Publishes v's address to an empty asm: v then lives in memory that any store through a
/// pointer may alias, so a loop after this reads it where it is used, not from a register.
/// Emits no instruction.
template <class T>
[[gnu::always_inline]] inline void keep_in_memory(const T& v) {
  asm volatile("" : : "r"(&v) : "memory");
}

/// Makes v opaque to the optimizer at this point (no instruction), so what follows is
/// computed from v as it stands rather than rewritten into its operands.
template <class T>
[[gnu::always_inline]] inline void keep_as_value(T& v) {
  asm("" : "+r"(v));
}

}  // namespace scan
}  // namespace fxr

#endif  // FXR_SCAN_CODEGEN_HINTS_HPP
