// The one umockdev testbed of the test process. umockdev_testbed_new() points the preload at
// its new folder (UMOCKDEV_DIR), so a second testbed would hide the first one's devices: the
// spidev/GPIO rig and the USB GUD emulation add their devices to this one, through the two
// helpers below (which collect what failed, for the fixtures' ASSERT messages).
#ifndef FXR_TESTS_LINUX_SHARED_TESTBED_HPP
#define FXR_TESTS_LINUX_SHARED_TESTBED_HPP

#include <umockdev.h>

#include <string>

namespace fxr::linux_test {

inline UMockdevTestbed* shared_testbed() {
  static UMockdevTestbed* tb = umockdev_testbed_new();  // lives as long as the process
  return tb;
}

// Adds a device from a udev-style record (P:, N:, E:, A:, H: lines); a failure is appended to
// *errors.
inline void add_device(const std::string& record, std::string* errors) {
  GError* error = nullptr;
  if (umockdev_testbed_add_from_string(shared_testbed(), record.c_str(), &error) == FALSE) {
    *errors += std::string("add device: ") + (error != nullptr ? error->message : "?") + "\n";
    g_clear_error(&error);
  }
}

// Emulates the ioctls on `node` with a new handler: handle-ioctl goes to ioctl_cb and, unless
// null, client-vanished to vanished_cb, both with `data`. A failure is appended to *errors. The
// handler is never released: it serves for the rest of the process.
inline void attach_handler(const std::string& node, GCallback ioctl_cb, GCallback vanished_cb,
                           gpointer data, std::string* errors) {
  UMockdevIoctlBase* handler = umockdev_ioctl_base_new();
  g_signal_connect(handler, "handle-ioctl", ioctl_cb, data);
  if (vanished_cb != nullptr) {
    g_signal_connect(handler, "client-vanished", vanished_cb, data);
  }
  GError* error = nullptr;
  if (umockdev_testbed_attach_ioctl(shared_testbed(), node.c_str(), handler, &error) == FALSE) {
    *errors += "attach " + node + ": " + (error != nullptr ? error->message : "?") + "\n";
    g_clear_error(&error);
  }
}

}  // namespace fxr::linux_test

#endif  // FXR_TESTS_LINUX_SHARED_TESTBED_HPP
