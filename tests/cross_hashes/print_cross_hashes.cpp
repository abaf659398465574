// Writes frame_hashes.txt: the hash line of every case of the cross-target frame set.
//
//   fxr_print_cross_hashes > tests/cross_hashes/frame_hashes.txt
//
// Run it on x86-64 only when a case is added or a frame is meant to change (say which in
// the commit); the armhf and aarch64 test runs compare against the committed file.
#include <iostream>

#include "frame_set.hpp"

int main() {
  std::cout << "# Cross-target frame hashes (tests/cross_hashes): <case> raw=<FNV-1a 64 of the\n"
               "# format's bytes> depth=<FNV-1a 64 of the D16 image> bytes=<raw size>.\n"
               "# Written by fxr_print_cross_hashes on x86-64; checked on every target.\n";
  int failed = 0;
  for (const fxr::cross::FrameCase& c : fxr::cross::frame_set()) {
    const fxr::cross::FrameHashes h = fxr::cross::render_case(c);
    if (!h.error.empty() || !h.band_mismatches.empty()) {
      std::cerr << "fxr_print_cross_hashes: " << c.id() << ": "
                << (h.error.empty() ? "a band height changed the bytes" : h.error) << "\n";
      ++failed;
      continue;
    }
    std::cout << fxr::cross::hash_line(c.id(), h) << "\n";
  }
  return failed == 0 ? 0 : 1;
}
