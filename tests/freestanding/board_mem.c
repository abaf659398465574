/* memset and memcpy as a board provides them (the core links with -nostdlib; a board may
 * provide memset and memcpy). GCC may emit calls to them for struct copies and
 * zero-initialisation even under -ffreestanding; the probe links with -nostdlib, so no libc
 * is there to supply them.
 *
 * Compile with -fno-tree-loop-distribute-patterns, or GCC turns these very loops back into
 * calls to memset / memcpy. */
#include <stddef.h>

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
