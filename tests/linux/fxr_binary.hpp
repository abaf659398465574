// Running the fxr binary (FXR_CLI_PATH) from a umockdev test: the child inherits LD_PRELOAD
// and UMOCKDEV_DIR, so its open()/ioctl() calls reach the handlers of this process (all but
// fds a handler opens for the client, such as GPIO line handles: those live here).
#ifndef FXR_TESTS_LINUX_FXR_BINARY_HPP
#define FXR_TESTS_LINUX_FXR_BINARY_HPP

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fxr::linux_test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Run the fxr binary with `args`; it inherits LD_PRELOAD and UMOCKDEV_DIR, so its ioctls
/// reach this process's handlers.
inline CommandResult run_fxr_binary(const std::vector<std::string>& args,
                                    const std::filesystem::path& dir) {
  const std::string out_file = (dir / "stdout").string();
  const std::string err_file = (dir / "stderr").string();
  std::vector<char*> argv;
  std::vector<std::string> storage = args;
  storage.insert(storage.begin(), "fxr");
  for (std::string& a : storage) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  CommandResult r;
  const pid_t pid = fork();
  if (pid < 0) {
    return r;
  }
  if (pid == 0) {
    if (freopen(out_file.c_str(), "w", stdout) == nullptr ||
        freopen(err_file.c_str(), "w", stderr) == nullptr) {
      _exit(126);
    }
    execv(FXR_CLI_PATH, argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(out_file);
  r.err = read_text(err_file);
  return r;
}

}  // namespace fxr::linux_test

#endif  // FXR_TESTS_LINUX_FXR_BINARY_HPP
