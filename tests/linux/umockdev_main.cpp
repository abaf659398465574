// main() of the umockdev tests: run the tests in a child started with the umockdev preload
// (libasan first under ASan) and TMPDIR in a scratch folder that is removed afterwards, so a
// crashed testbed leaves nothing behind. Listing the tests (CTest discovery) needs no preload.
// The child gives up after kChildTimeoutS (SIGALRM), so a wedged ioctl cannot hang CTest.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

constexpr unsigned kChildTimeoutS = 25;
constexpr const char* kChildMarker = "FXR_UMOCKDEV_CHILD";

bool listing(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--gtest_list_tests", 18) == 0) {
      return true;
    }
  }
  return false;
}

int run_child_under_preload(char** argv) {
  std::string scratch_template =
      (std::filesystem::temp_directory_path() / "fxr-umockdev-XXXXXX").string();
  std::vector<char> scratch(scratch_template.begin(), scratch_template.end());
  scratch.push_back('\0');
  if (mkdtemp(scratch.data()) == nullptr) {
    std::perror("fxr_linux_tests: mkdtemp");
    return 1;
  }
  std::string preload = "libumockdev-preload.so.0";
#ifdef FXR_LIBASAN
  preload = std::string(FXR_LIBASAN) + ":" + preload;
#endif
  if (const char* old = std::getenv("LD_PRELOAD"); old != nullptr && *old != '\0') {
    preload += ":" + std::string(old);
  }
  const pid_t pid = fork();
  if (pid < 0) {
    std::perror("fxr_linux_tests: fork");
    return 1;
  }
  if (pid == 0) {
    setenv("LD_PRELOAD", preload.c_str(), 1);
    setenv("TMPDIR", scratch.data(), 1);
    setenv(kChildMarker, "1", 1);
    execv("/proc/self/exe", argv);
    std::perror("fxr_linux_tests: execv /proc/self/exe");
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  std::error_code ec;
  std::filesystem::remove_all(scratch.data(), ec);
  if (WIFSIGNALED(status)) {
    std::fprintf(
        stderr, "fxr_linux_tests: the test process died of signal %d%s\n", WTERMSIG(status),
        WTERMSIG(status) == SIGALRM ? " (timeout: an emulated ioctl never returned?)" : "");
    return 1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const bool list_only = listing(argc, argv);  // before InitGoogleTest removes the flag
  if (!list_only && std::getenv(kChildMarker) == nullptr) {
    return run_child_under_preload(argv);
  }
  testing::InitGoogleTest(&argc, argv);
  if (!list_only) {
    const char* preload = std::getenv("LD_PRELOAD");
    if (preload == nullptr || std::strstr(preload, "libumockdev-preload") == nullptr) {
      std::fprintf(stderr, "fxr_linux_tests: libumockdev-preload.so.0 is not loaded\n");
      return 1;
    }
    alarm(kChildTimeoutS);
  }
  return RUN_ALL_TESTS();
}
