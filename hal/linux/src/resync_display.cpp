#include "fxr/hal/linux/resync_display.hpp"

namespace fxr::hal::linux_backend {

Status ResyncDisplay::flush() {
  const Status s = inner_->flush();
  if (!s.ok()) {
    ++failed_flushes_;
    inner_->invalidate();
  }
  return s;
}

}  // namespace fxr::hal::linux_backend
