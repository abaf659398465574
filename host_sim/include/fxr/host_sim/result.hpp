// The result of a host-side operation: ok, or an error carrying a complete message for the
// user (it names the file and the OS error). Host code returns these instead of throwing.
#ifndef FXR_HOST_SIM_RESULT_HPP
#define FXR_HOST_SIM_RESULT_HPP

#include <string>
#include <utility>

namespace fxr::host_sim {

class [[nodiscard]] Result {
 public:
  /// The ok result.
  Result() = default;

  static Result error(std::string message) {
    Result s;
    s.failed_ = true;
    s.message_ = std::move(message);
    return s;
  }

  bool ok() const { return !failed_; }
  const std::string& message() const { return message_; }

 private:
  bool failed_ = false;
  std::string message_;
};

/// "<path>: <what>: <strerror(errnum)>", the shape of every file error.
Result os_error(const std::string& path, const std::string& what, int errnum);

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_RESULT_HPP
