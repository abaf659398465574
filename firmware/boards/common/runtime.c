/* What a -nostdlib C++ link needs from the board: memset / memcpy / memmove (GCC emits them
 * for struct copies and zeroing even under -ffreestanding) and __cxa_pure_virtual (the HAL's
 * abstract interfaces have vtables; no pure virtual is ever called).
 *
 * Compiled with -fno-tree-loop-distribute-patterns, or GCC turns these loops back into calls
 * to themselves. */
#include <stddef.h>
#include <stdint.h>

void fxr_board_fault(uint32_t exception);

void* memset(void* dest, int c, size_t n) {
  unsigned char* d = (unsigned char*)dest;
  while (n-- != 0) {
    *d++ = (unsigned char)c;
  }
  return dest;
}

void* memcpy(void* restrict dest, const void* restrict src, size_t n) {
  unsigned char* d = (unsigned char*)dest;
  const unsigned char* s = (const unsigned char*)src;
  while (n-- != 0) {
    *d++ = *s++;
  }
  return dest;
}

void* memmove(void* dest, const void* src, size_t n) {
  unsigned char* d = (unsigned char*)dest;
  const unsigned char* s = (const unsigned char*)src;
  if (d < s) {
    while (n-- != 0) {
      *d++ = *s++;
    }
  } else {
    while (n-- != 0) {
      d[n] = s[n];
    }
  }
  return dest;
}

void __cxa_pure_virtual(void);
void __cxa_pure_virtual(void) { fxr_board_fault(0x100u); }
