// End to end: input files whose claims (a header's counts, a line's length, a file's size) or
// kind (a FIFO, a folder, a device) would make fxr allocate without bound are refused with a
// message, before the allocation. The binary runs under an address-space limit (setrlimit), so
// a check that comes after the allocation shows up as a failed allocation, not as a machine
// out of memory.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fxr::test {
namespace {

constexpr bool kSanitized = kSanitizedBuild;

/// The address space fxr gets: its libraries and a frame fit many times over; the inputs
/// below made it allocate gigabytes.
constexpr rlim_t kAddressSpaceLimit = rlim_t{1} << 30;

struct LimitedRun {
  int exit_code = -1;  ///< -1 when killed
  std::string err;
  double seconds = 0;
};

/// Run the fxr binary with `args` under an address-space limit, 20 s of CPU and 30 s of time.
LimitedRun run_fxr_limited(const std::vector<std::string>& args, const TempDir& scratch,
                           rlim_t address_space = kAddressSpaceLimit) {
  std::vector<std::string> command = {FXR_TOOL_PATH};
  command.insert(command.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : command) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  const std::string err_path = scratch.file(".fxr-limited-stderr");
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const rlimit as{address_space, address_space};
    const rlimit cpu{20, 20};
    const int out = open("/dev/null", O_WRONLY);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    alarm(30);  // a blocked open uses no CPU time: SIGALRM ends a hang
    if (setrlimit(RLIMIT_AS, &as) != 0 || setrlimit(RLIMIT_CPU, &cpu) != 0 || out < 0 || err < 0 ||
        dup2(out, 1) < 0 || dup2(err, 2) < 0) {
      _exit(127);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  LimitedRun result;
  int status = 0;
  while (pid > 0 && waitpid(pid, &status, 0) < 0) {
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.exit_code = pid > 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = read_text(err_path);
  return result;
}

bool can_limit() {
  return !kSanitized && std::string(FXR_TOOL_EMULATOR).empty();  // qemu-user maps its own
}

#define FXR_REQUIRE_LIMITS()                                                           \
  if (!can_limit()) {                                                                  \
    GTEST_SKIP() << "address-space limits do not apply under sanitizers or qemu-user"; \
  }

std::string ply_header(const char* format, uint64_t vertices, uint64_t faces) {
  return std::string("ply\nformat ") + format + " 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

void expect_refused(const LimitedRun& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
}

TEST(InputLimits, PlyCountsBeyondTheBody) {
  FXR_REQUIRE_LIMITS();
  TempDir dir;
  // 198 bytes claiming 999,999,999 vertices and faces: assimp reserved 11.7 GB for them.
  write_text(dir.file("lie.ply"),
             ply_header("ascii", 999999999, 999999999) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  LimitedRun r =
      run_fxr_limited({"convert", dir.file("lie.ply"), "--header", dir.file("x.hpp")}, dir);
  expect_refused(
      r, dir.file("lie.ply") + ": vertex 4: the body ends before the values its header declares");
  std::string body;
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  body.append(reinterpret_cast<const char*>(v), sizeof v);
  body += '\3';
  body.append(12, '\0');
  write_text(dir.file("lieb.ply"), ply_header("binary_little_endian", 999999999, 999999999) + body);
  r = run_fxr_limited({"convert", dir.file("lieb.ply"), "--header", dir.file("x.hpp")}, dir);
  expect_refused(r, dir.file("lieb.ply") + ": vertex 4: the body ends before");
  EXPECT_FALSE(file_exists(dir.file("x.hpp")));
}

TEST(InputLimits, ObjTriangleBudgetBeforeReading) {
  FXR_REQUIRE_LIMITS();
  TempDir dir;
  // 4,000,000 faces (32 MB): assimp took 1.2 GB (10M faces: 2.96 GB) before the budget's
  // check; the faces are now counted first.
  {
    std::ofstream out(dir.file("big.obj"), std::ios::binary);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    const std::string faces = [] {
      std::string f;
      for (int i = 0; i < 1000; ++i) {
        f += "f 1 2 3\n";
      }
      return f;
    }();
    for (int i = 0; i < 4000; ++i) {
      out << faces;
    }
  }
  const LimitedRun r =
      run_fxr_limited({"convert", dir.file("big.obj"), "--header", dir.file("x.hpp")}, dir);
  expect_refused(r,
                 dir.file("big.obj") + ": 4000000 triangles exceed the triangle budget of 1000000");
  EXPECT_LT(r.seconds, 10) << "counting 32 MB of faces";
}

TEST(InputLimits, TriangleListLineIsBounded) {
  FXR_REQUIRE_LIMITS();
  TempDir dir;
  // One line of 16 MB: it was copied three times and split into tokens before the check of
  // its count (a 64 MB line took 729 MB and 27 s, 1 GB ended in std::bad_alloc).
  {
    std::ofstream out(dir.file("long.tris"), std::ios::binary);
    out << "0 0 0.5 255 0 0  4 0 0.5 0 255 0  0 4 0.5 0 0 255\n";
    const std::string chunk(1 << 20, '7');
    for (int i = 0; i < 16; ++i) {
      out << chunk << ' ';
    }
  }
  const LimitedRun r = run_fxr_limited(
      {"raster", dir.file("long.tris"), "--size", "8x8", "-o", dir.file("o.png")}, dir);
  expect_refused(r, dir.file("long.tris") +
                        ":2: the line is longer than 4096 bytes, the limit of a triangle list "
                        "line");
  EXPECT_LT(r.seconds, 2) << "the error comes at the line's first 4 KiB";
  EXPECT_FALSE(file_exists(dir.file("o.png")));
}

TEST(InputLimits, ConfigIsARegularFileOfAtMostOneMiB) {
  FXR_REQUIRE_LIMITS();
  TempDir dir;
  const std::string fifo = dir.file("fifo.conf");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  std::filesystem::create_directory(dir.file("folder.conf"));
  const std::string sparse = dir.file("sparse.conf");
  {
    // 4 GiB of holes: off64_t, since off_t is 32-bit on armhf.
    const int fd = open64(sparse.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(ftruncate64(fd, off64_t{4} << 30), 0) << std::strerror(errno);
    close(fd);
  }
  // Before: the FIFO hung, the folder ran as an empty config (exit 0), /dev/zero grew to
  // 4.2 GB and the 4 GiB file reached 8.4 GB before its own 1 MiB refusal.
  const struct {
    std::string path;
    std::string message;
  } cases[] = {
      {fifo, fifo + ": not a regular file"},
      {dir.file("folder.conf"), dir.file("folder.conf") + ": not a regular file"},
      {"/dev/zero", "/dev/zero: not a regular file"},
      {sparse, sparse + ": more than 1048576 bytes, the limit of a config file"},
  };
  for (const auto& c : cases) {
    const LimitedRun r = run_fxr_limited(
        {"run", "--config", c.path, "--display", "file", "--frames", "1", "--out", dir.file("out")},
        dir);
    expect_refused(r, c.message);
    EXPECT_LT(r.seconds, 5) << c.path;
  }
}

TEST(InputLimits, SceneJsonSizeAndDepth) {
  FXR_REQUIRE_LIMITS();
  TempDir dir;
  // 20 MB of brackets took 2.2 GB (2.8 GB peak) in the JSON parser.
  write_text(dir.file("deep.json"), std::string(20u << 20, '['));
  LimitedRun r = run_fxr_limited({"render", dir.file("deep.json"), "-o", dir.file("o.png")}, dir);
  expect_refused(r, dir.file("deep.json") + ": more than 4194304 bytes, the limit of a scene file");
  write_text(dir.file("deep.json"), std::string(4u << 20, '['));
  r = run_fxr_limited({"render", dir.file("deep.json"), "-o", dir.file("o.png")}, dir);
  expect_refused(r, dir.file("deep.json") +
                        ": line 1, column 33: arrays and objects nested deeper than 32 levels");
  EXPECT_FALSE(file_exists(dir.file("o.png")));
}

TEST(InputLimits, PnmSizeIsCheckedBeforeTheAllocation) {
  FXR_REQUIRE_LIMITS();
  TempDir dir;
  // 33 bytes claiming 8192 x 8192 RGB at 16 bits: 400 MB were allocated before "truncated".
  write_text(dir.file("a.ppm"), "P6\n8192 8192\n65535\nabcdefghijklmn");
  write_text(dir.file("b.ppm"), "P6\n1 1\n255\nabc");
  const LimitedRun r =
      run_fxr_limited({"compare", dir.file("a.ppm"), dir.file("b.ppm")}, dir, rlim_t{256} << 20);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(dir.file("a.ppm") + ": truncated pixel data (14 of 402653184 bytes)"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace fxr::test
