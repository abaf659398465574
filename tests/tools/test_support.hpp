// Helpers for the tools tests: a private temporary directory, running the fxr binary, and
// reading back the images it wrote.
#ifndef FXR_TESTS_TOOLS_TEST_SUPPORT_HPP
#define FXR_TESTS_TOOLS_TEST_SUPPORT_HPP

#include <sys/types.h>

#include <string>
#include <vector>

#include "fxr/host_sim/image.hpp"

namespace fxr::test {

/// The image at `path` (PNG, PPM or PGM, host_sim::read_image); a failed read is a test
/// failure with its message, and gives an empty image.
host_sim::Image read_test_image(const std::string& path);

/// A fresh directory under $TMPDIR (or /tmp), removed with its contents at scope exit.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  /// Names of the entries in the directory, sorted.
  std::vector<std::string> entries() const;

 private:
  std::string path_;
};

void write_text(const std::string& path, const std::string& text);
std::string read_text(const std::string& path);
bool file_exists(const std::string& path);

/// Whether this build (and so the fxr it tests) runs under a sanitizer: they reserve
/// terabytes of address space and keep freed memory in quarantine, so address-space limits
/// and peak-RSS bounds do not apply.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || \
    __has_feature(thread_sanitizer)
constexpr bool kSanitizedBuild = true;
#else
constexpr bool kSanitizedBuild = false;
#endif
#else
constexpr bool kSanitizedBuild = false;
#endif

struct RunResult {
  int exit_code = -1;  ///< the exit status, or -1 if the process did not exit normally
  int signal = 0;      ///< the signal that ended it, or 0
  std::string out;
  std::string err;
};

/// Run the built fxr binary with `args` (through the cross emulator if there is one),
/// capturing stdout and stderr in files inside `scratch`.
RunResult run_fxr(const std::vector<std::string>& args, const TempDir& scratch);

/// Run `command` (searched on PATH, natively) the same way; exit_code -1 when it cannot start.
RunResult run_program(std::vector<std::string> command, const TempDir& scratch);

/// The same with stdout going to `stdout_path` (opened for writing, not created: /dev/full);
/// RunResult::out stays empty.
RunResult run_fxr_with_stdout(const std::vector<std::string>& args, const TempDir& scratch,
                              const std::string& stdout_path);

/// A started fxr process (start_fxr), for tests that signal it or measure it.
struct StartedFxr {
  pid_t pid = -1;
  std::string out_path;
  std::string err_path;
  bool own_stdout = true;
  std::string error;  ///< why it did not start
};

/// Start fxr as run_fxr does (stdout to `stdout_path` when given), without waiting.
StartedFxr start_fxr(const std::vector<std::string>& args, const TempDir& scratch,
                     const std::string* stdout_path = nullptr);
/// Wait for it; `peak_rss_kb`: its peak resident set in KiB (wait4's rusage), when not null.
RunResult wait_fxr(const StartedFxr& started, long* peak_rss_kb = nullptr);

}  // namespace fxr::test

#endif  // FXR_TESTS_TOOLS_TEST_SUPPORT_HPP
