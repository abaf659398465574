// How an example reports its result: example_output_host.cpp prints to stdout and returns
// the exit status; example_output_semihosting.cpp prints over Arm semihosting and ends the
// QEMU run with that status.
#ifndef FXR_EXAMPLES_EXAMPLE_OUTPUT_HPP
#define FXR_EXAMPLES_EXAMPLE_OUTPUT_HPP

#include <stdint.h>

/// Prints "<name> hash 0x<hash>" (or "<name> FAIL") and returns 0 (ok) or 1.
int example_finish(const char* name, bool ok, uint32_t hash);

#endif  // FXR_EXAMPLES_EXAMPLE_OUTPUT_HPP
