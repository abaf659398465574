#include "fxr/hal/status.hpp"

namespace fxr::hal {

const char* status_code_name(StatusCode code) {
  switch (code) {
    case StatusCode::kOk:
      return "Ok";
    case StatusCode::kInvalidArgument:
      return "InvalidArgument";
    case StatusCode::kOutOfRange:
      return "OutOfRange";
    case StatusCode::kNotSupported:
      return "NotSupported";
    case StatusCode::kNotInitialized:
      return "NotInitialized";
    case StatusCode::kBufferTooSmall:
      return "BufferTooSmall";
    case StatusCode::kBadFormat:
      return "BadFormat";
    case StatusCode::kIoError:
      return "IoError";
    case StatusCode::kTimeout:
      return "Timeout";
    case StatusCode::kBusy:
      return "Busy";
  }
  return "Unknown";
}

}  // namespace fxr::hal
