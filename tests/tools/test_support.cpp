#include "test_support.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <gtest/gtest.h>

#include "fxr/host_sim/image_file.hpp"

extern char** environ;

namespace fxr::test {

TempDir::TempDir() {
  const char* base = std::getenv("TMPDIR");
  std::string pattern =
      std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/fxr-tools-test-XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("mkdtemp failed for " + pattern);
  }
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::vector<std::string> TempDir::entries() const {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(path_)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) {
    throw std::runtime_error("cannot write " + path);
  }
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool file_exists(const std::string& path) { return std::filesystem::exists(path); }

namespace {

std::vector<std::string> emulator_prefix() {
  std::vector<std::string> parts;
  std::stringstream list(FXR_TOOL_EMULATOR);
  std::string part;
  while (std::getline(list, part, '|')) {
    if (!part.empty()) {
      parts.push_back(part);
    }
  }
  return parts;
}

}  // namespace

namespace {

/// Spawn `command` (searched on PATH) with stdout to `stdout_path` (or a scratch file) and
/// stderr to a scratch file, without waiting.
StartedFxr start_program(std::vector<std::string> command, const TempDir& scratch,
                         const std::string* stdout_path) {
  std::vector<char*> argv;
  for (std::string& a : command) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);

  StartedFxr started;
  started.own_stdout = stdout_path == nullptr;
  started.out_path = stdout_path != nullptr ? *stdout_path : scratch.file(".fxr-stdout");
  started.err_path = scratch.file(".fxr-stderr");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, started.out_path.c_str(),
                                   started.own_stdout ? O_WRONLY | O_CREAT | O_TRUNC : O_WRONLY,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, started.err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int rc = posix_spawnp(&started.pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    started.pid = -1;
    started.error = "posix_spawn failed for " + command[0];
  }
  return started;
}

}  // namespace

StartedFxr start_fxr(const std::vector<std::string>& args, const TempDir& scratch,
                     const std::string* stdout_path) {
  std::vector<std::string> command = emulator_prefix();
  command.emplace_back(FXR_TOOL_PATH);
  command.insert(command.end(), args.begin(), args.end());
  return start_program(std::move(command), scratch, stdout_path);
}

RunResult run_program(std::vector<std::string> command, const TempDir& scratch) {
  return wait_fxr(start_program(std::move(command), scratch, nullptr));
}

RunResult wait_fxr(const StartedFxr& started, long* peak_rss_kb) {
  RunResult result;
  if (started.pid <= 0) {
    result.err = started.error;
    return result;
  }
  int status = 0;
  struct rusage usage {};
  while (wait4(started.pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  if (peak_rss_kb != nullptr) {
    *peak_rss_kb = usage.ru_maxrss;
  }
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  if (started.own_stdout) {
    result.out = read_text(started.out_path);
    std::filesystem::remove(started.out_path);
  }
  result.err = read_text(started.err_path);
  std::filesystem::remove(started.err_path);
  return result;
}

namespace {

RunResult run_fxr_to(const std::vector<std::string>& args, const TempDir& scratch,
                     const std::string* stdout_path) {
  return wait_fxr(start_fxr(args, scratch, stdout_path));
}

}  // namespace

RunResult run_fxr(const std::vector<std::string>& args, const TempDir& scratch) {
  return run_fxr_to(args, scratch, nullptr);
}

RunResult run_fxr_with_stdout(const std::vector<std::string>& args, const TempDir& scratch,
                              const std::string& stdout_path) {
  return run_fxr_to(args, scratch, &stdout_path);
}

host_sim::Image read_test_image(const std::string& path) {
  host_sim::Image image;
  const host_sim::Result s = host_sim::read_image(path, &image);
  EXPECT_TRUE(s.ok()) << s.message();
  return image;
}

}  // namespace fxr::test
