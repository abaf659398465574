/* What a board supplies to a -nostdlib link (the compiler may emit calls to these). */
#include <stddef.h>

void* memset(void* d, int c, size_t n) {
  unsigned char* p = (unsigned char*)d;
  while (n-- > 0) *p++ = (unsigned char)c;
  return d;
}

void* memcpy(void* d, const void* s, size_t n) {
  unsigned char* p = (unsigned char*)d;
  const unsigned char* q = (const unsigned char*)s;
  while (n-- > 0) *p++ = *q++;
  return d;
}
