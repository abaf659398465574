// Host-clock timing for the run's displays: a stopwatch whose laps split a frame's time
// between rendering and sending, and the report line every display starts with.
#ifndef FXR_TOOLS_HOST_TIMING_HPP
#define FXR_TOOLS_HOST_TIMING_HPP

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace fxr::tools {

class Stopwatch {
 public:
  void start() { mark_ = Clock::now(); }
  /// Seconds since start() or the last lap(); the next lap starts now.
  double lap() {
    const Clock::time_point now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - mark_).count();
    mark_ = now;
    return seconds;
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point mark_ = Clock::now();
};

/// "123.4": frames per second with one decimal; 0 when no time passed.
inline std::string fps_text(uint32_t frames, double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", seconds > 0 ? frames / seconds : 0.0);
  return buf;
}

/// "  rendered 1549.5 fps on this host, 23845 fragments/frame" (no newline).
inline std::string rendered_text(uint32_t frames, double render_seconds,
                                 uint64_t fragments_per_frame) {
  return "  rendered " + fps_text(frames, render_seconds) + " fps on this host, " +
         std::to_string(fragments_per_frame) + " fragments/frame";
}

}  // namespace fxr::tools

#endif  // FXR_TOOLS_HOST_TIMING_HPP
