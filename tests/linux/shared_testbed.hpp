// The one umockdev testbed of the test process. umockdev_testbed_new() points the preload at
// its new folder (UMOCKDEV_DIR), so a second testbed would hide the first one's devices: the
// spidev/GPIO rig and the USB GUD emulation add their devices to this one.
#ifndef FXR_TESTS_LINUX_SHARED_TESTBED_HPP
#define FXR_TESTS_LINUX_SHARED_TESTBED_HPP

#include <umockdev.h>

namespace fxr::linux_test {

inline UMockdevTestbed* shared_testbed() {
  static UMockdevTestbed* tb = umockdev_testbed_new();  // lives as long as the process
  return tb;
}

}  // namespace fxr::linux_test

#endif  // FXR_TESTS_LINUX_SHARED_TESTBED_HPP
