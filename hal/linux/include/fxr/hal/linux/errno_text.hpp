// errno as text for the Linux backends' messages: "Input/output error (EIO)".
#ifndef FXR_HAL_LINUX_ERRNO_TEXT_HPP
#define FXR_HAL_LINUX_ERRNO_TEXT_HPP

#include <string>

#include "fxr/hal/status.hpp"

namespace fxr::hal::linux_backend {

/// The errno's symbolic name ("EIO"), or "errno N" for one not listed.
std::string errno_name(int err);
/// strerror text plus the name: "Input/output error (EIO)".
std::string errno_text(int err);
/// The Status code for an errno: EBUSY -> kBusy, ETIMEDOUT -> kTimeout, else kIoError.
Status status_from_errno(int err);

}  // namespace fxr::hal::linux_backend

#endif  // FXR_HAL_LINUX_ERRNO_TEXT_HPP
