/* What a -nostdlib C++ link needs from the board: memset / memcpy / memmove (GCC emits them
 * for struct copies and zeroing even under -ffreestanding) and __cxa_pure_virtual (the HAL's
 * abstract interfaces have vtables; no pure virtual is ever called).
 *
 * Compiled with -fno-tree-loop-distribute-patterns, or GCC turns these loops back into calls
 * to themselves. */
#include <stddef.h>
#include <stdint.h>

void fxr_board_fault(uint32_t exception);

/* Word-wise where the pointers allow it: GCC calls these for every struct copy and zeroing
 * it does not inline at -Os, and a byte loop costs three instructions a byte. Four words an
 * iteration once the destination is word-aligned (memcpy: when the source is too). */
typedef uint32_t __attribute__((__may_alias__)) fxr_word;

void* memset(void* dest, int c, size_t n) {
  unsigned char* d = (unsigned char*)dest;
  const unsigned char byte = (unsigned char)c;
  while (n != 0 && ((uintptr_t)d & 3u) != 0) {
    *d++ = byte;
    --n;
  }
  const fxr_word pattern = byte * 0x01010101u;
  fxr_word* w = (fxr_word*)(void*)d;
  for (; n >= 16; n -= 16) {
    w[0] = pattern;
    w[1] = pattern;
    w[2] = pattern;
    w[3] = pattern;
    w += 4;
  }
  for (; n >= 4; n -= 4) {
    *w++ = pattern;
  }
  d = (unsigned char*)w;
  while (n-- != 0) {
    *d++ = byte;
  }
  return dest;
}

void* memcpy(void* restrict dest, const void* restrict src, size_t n) {
  unsigned char* d = (unsigned char*)dest;
  const unsigned char* s = (const unsigned char*)src;
  if ((((uintptr_t)d ^ (uintptr_t)s) & 3u) == 0) {
    while (n != 0 && ((uintptr_t)d & 3u) != 0) {
      *d++ = *s++;
      --n;
    }
    fxr_word* wd = (fxr_word*)(void*)d;
    const fxr_word* ws = (const fxr_word*)(const void*)s;
    for (; n >= 16; n -= 16) {
      const fxr_word a = ws[0];
      const fxr_word b = ws[1];
      const fxr_word e = ws[2];
      const fxr_word f = ws[3];
      wd[0] = a;
      wd[1] = b;
      wd[2] = e;
      wd[3] = f;
      wd += 4;
      ws += 4;
    }
    for (; n >= 4; n -= 4) {
      *wd++ = *ws++;
    }
    d = (unsigned char*)wd;
    s = (const unsigned char*)ws;
  }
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
