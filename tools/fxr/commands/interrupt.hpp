// SIGINT and SIGTERM during a multi-frame command (`fxr render --frames N`, `fxr run`): while
// an InterruptGuard lives, the first of them only sets a flag; the command finishes the frame
// in flight, leaves the frames done as a whole set (with its manifest, frame_set.hpp) and
// exits with 128 + the signal's number. The handler is one-shot: a second Ctrl-C kills the
// process at once (the next run then removes what it left, frame_set.hpp).
#ifndef FXR_TOOLS_INTERRUPT_HPP
#define FXR_TOOLS_INTERRUPT_HPP

namespace fxr::tools {

class InterruptGuard {
 public:
  InterruptGuard();   ///< install the handlers
  ~InterruptGuard();  ///< restore the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  InterruptGuard(InterruptGuard&&) = delete;
  InterruptGuard& operator=(InterruptGuard&&) = delete;

  /// The signal received (SIGINT or SIGTERM), or 0.
  static int signal_received();
  /// "SIGINT" / "SIGTERM".
  static const char* signal_name(int signal_number);
};

}  // namespace fxr::tools

#endif  // FXR_TOOLS_INTERRUPT_HPP
