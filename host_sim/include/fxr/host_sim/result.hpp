// The result of a host-side operation: ok, or an error carrying a complete message for the
// user (it names the file and the OS error). Host code returns these instead of throwing.
#ifndef FXR_HOST_SIM_RESULT_HPP
#define FXR_HOST_SIM_RESULT_HPP

#include <cstddef>
#include <string>
#include <string_view>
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

/// How much of a value an error message echoes (echo_input): a short prefix is enough to
/// recognise it. Paths get more, to keep the folder and the file's name.
inline constexpr std::size_t kEchoedValueBytes = 64;
inline constexpr std::size_t kEchoedPathBytes = 160;

/// User input (an option's value, a path, a name) as an error message may show it, so that no
/// value can flood the terminal or drive it: at most the first `limit` bytes, each byte
/// outside printable ASCII written as \xNN; a value cut short ends in "...(N bytes)". The
/// result is printable ASCII, so echoing it again changes nothing (but the cut). Every error
/// that echoes user input goes through this.
std::string echo_input(std::string_view text, std::size_t limit = kEchoedValueBytes);

/// echo_input with the path limit.
inline std::string echo_path(std::string_view path) { return echo_input(path, kEchoedPathBytes); }

/// "<path>: <what>: <strerror(errnum)>", the shape of every file error (the path through
/// echo_path).
Result os_error(const std::string& path, const std::string& what, int errnum);

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_RESULT_HPP
