// Helpers for the tools tests: a private temporary directory and running the fxr binary.
#ifndef FXR_TESTS_TOOLS_TEST_SUPPORT_HPP
#define FXR_TESTS_TOOLS_TEST_SUPPORT_HPP

#include <string>
#include <vector>

namespace fxr::test {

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

struct RunResult {
  int exit_code = -1;  ///< the exit status, or -1 if the process did not exit normally
  std::string out;
  std::string err;
};

/// Run the built fxr binary with `args` (through the cross emulator if there is one),
/// capturing stdout and stderr in files inside `scratch`.
RunResult run_fxr(const std::vector<std::string>& args, const TempDir& scratch);

/// Run `command` (searched on PATH, natively) the same way; exit_code -1 when it cannot start.
RunResult run_program(std::vector<std::string> command, const TempDir& scratch);

}  // namespace fxr::test

#endif  // FXR_TESTS_TOOLS_TEST_SUPPORT_HPP
