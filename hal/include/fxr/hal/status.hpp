// The result of every HAL call: a code and an errno-like detail. The freestanding layers never
// throw; host code turns a Status into a message naming the device, the call and the fix
// (status_code_name() gives the code's name, the caller adds the context).
#ifndef FXR_HAL_STATUS_HPP
#define FXR_HAL_STATUS_HPP

#include <stdint.h>

namespace fxr::hal {

enum class StatusCode : uint8_t {
  kOk = 0,
  kInvalidArgument,  ///< an argument outside its documented range (null buffer, odd width...)
  kOutOfRange,       ///< a rectangle reaching outside the display
  kNotSupported,     ///< the panel or backend cannot do this (detail: 0)
  kNotInitialized,   ///< init() has not succeeded yet
  kBufferTooSmall,   ///< a caller buffer cannot hold the result (detail: bytes needed)
  kBadFormat,        ///< malformed input data (detail: byte offset of the first bad byte)
  kIoError,          ///< the backend failed (detail: the OS errno, or a backend's own code)
  kTimeout,          ///< the backend gave up waiting (detail: errno, e.g. ETIMEDOUT)
  kBusy,             ///< the device or bus is in use (detail: errno, e.g. EBUSY)
};

/// A StatusCode plus `detail`: an errno from an OS backend (kIoError, kTimeout, kBusy), a byte
/// offset (kBadFormat), a size (kBufferTooSmall), otherwise 0. Two words, returned by value.
struct [[nodiscard]] Status {
  StatusCode code = StatusCode::kOk;
  int32_t detail = 0;

  constexpr bool ok() const { return code == StatusCode::kOk; }
  static constexpr Status error(StatusCode c, int32_t d = 0) { return Status{c, d}; }
};

constexpr Status kOkStatus{};

/// The code's name without the k ("InvalidArgument"); a string literal, never null.
const char* status_code_name(StatusCode code);

}  // namespace fxr::hal

/// Return the status of `expr` from the enclosing function when it is not ok.
#define FXR_HAL_TRY(expr)                            \
  do {                                               \
    const ::fxr::hal::Status fxr_hal_status_ = expr; \
    if (!fxr_hal_status_.ok()) {                     \
      return fxr_hal_status_;                        \
    }                                                \
  } while (false)

#endif  // FXR_HAL_STATUS_HPP
