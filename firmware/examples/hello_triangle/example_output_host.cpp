#include <cstdio>

#include "example_output.hpp"

int example_finish(const char* name, bool ok, uint32_t hash) {
  if (!ok) {
    std::printf("%s FAIL\n", name);
    return 1;
  }
  std::printf("%s hash 0x%08x\n", name, static_cast<unsigned>(hash));
  return 0;
}
