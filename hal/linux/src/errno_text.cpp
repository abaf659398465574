#include "fxr/hal/linux/errno_text.hpp"

#include <cerrno>
#include <cstring>

namespace fxr::hal::linux_backend {

std::string errno_name(int err) {
  switch (err) {
    case ENOENT:
      return "ENOENT";
    case EACCES:
      return "EACCES";
    case EPERM:
      return "EPERM";
    case EBUSY:
      return "EBUSY";
    case EIO:
      return "EIO";
    case EINVAL:
      return "EINVAL";
    case EMSGSIZE:
      return "EMSGSIZE";
    case ENODEV:
      return "ENODEV";
    case ENXIO:
      return "ENXIO";
    case ENOTTY:
      return "ENOTTY";
    case ETIMEDOUT:
      return "ETIMEDOUT";
    case EAGAIN:
      return "EAGAIN";
    case EINTR:
      return "EINTR";
    case ENOMEM:
      return "ENOMEM";
    case EFAULT:
      return "EFAULT";
    case ESHUTDOWN:
      return "ESHUTDOWN";
    case EPROTO:
      return "EPROTO";
    default:
      return "errno " + std::to_string(err);
  }
}

std::string errno_text(int err) {
  return std::string(std::strerror(err)) + " (" + errno_name(err) + ")";
}

Status status_from_errno(int err) {
  switch (err) {
    case EBUSY:
      return Status::error(StatusCode::kBusy, err);
    case ETIMEDOUT:
      return Status::error(StatusCode::kTimeout, err);
    default:
      return Status::error(StatusCode::kIoError, err);
  }
}

}  // namespace fxr::hal::linux_backend
