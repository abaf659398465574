// End to end: several frames are a set written as they are rendered (memory holds one frame),
// with a manifest written last. An interrupted run (SIGINT, SIGTERM) leaves the frames it
// finished as a whole set; a failed run leaves none; a killed run's leftovers (temporary
// files, frames past the new count) are removed by the next run over the same names.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "test_support.hpp"

namespace fxr::test {
namespace {

/// The number after "<key> " on a line of `text` (-1 when absent).
long long value_of(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\n" + key + " ");
  if (at == std::string::npos) {
    return -1;
  }
  return std::stoll(text.substr(at + key.size() + 2));
}

bool wait_for_file(const std::string& path, int seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (file_exists(path)) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

std::vector<std::string> temporaries(const TempDir& dir) {
  std::vector<std::string> found;
  for (const std::string& name : dir.entries()) {
    if (name.rfind(".fxr-tmp-", 0) == 0) {
      found.push_back(name);
    }
  }
  return found;
}

std::string frame_name(const char* stem, long long k, const char* ext) {
  char text[64];
  std::snprintf(text, sizeof text, "%s_%03lld%s", stem, k, ext);
  return text;
}

/// Peak RSS in KiB of one fxr run (which must succeed).
long peak_rss_kb(const std::vector<std::string>& args, const TempDir& dir) {
  long kb = 0;
  const RunResult r = wait_fxr(start_fxr(args, dir), &kb);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return kb;
}

TEST(FrameSets, FramesStreamToTheirFilesInBoundedMemory) {
  if (kSanitizedBuild) {
    GTEST_SKIP() << "the sanitizers' quarantine keeps freed frames: peak RSS grows with --frames";
  }
  TempDir dir;
  // 512x512: a frame is 768 KiB as RGB888 and 384 KiB in the video. Holding 60 more frames
  // costs 45 MiB (images) or 22 MiB (video); streaming costs nothing per frame.
  constexpr long kSlackKb = 8 * 1024;
  struct Case {
    const char* what;
    std::vector<std::string> args;  ///< without --frames
  };
  const std::vector<Case> cases = {
      {"render images", {"render", "shapes", "--size", "512x512", "-o", dir.file("f.ppm")}},
      {"render video", {"render", "shapes", "--size", "512x512", "-o", dir.file("v.y4m")}},
      {"run", {"run", "--display", "file", "--size", "512x512", "--out", dir.file("run")}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> few = c.args;
    few.insert(few.end(), {"--frames", "4"});
    std::vector<std::string> many = c.args;
    many.insert(many.end(), {"--frames", "64"});
    const long few_kb = peak_rss_kb(few, dir);
    const long many_kb = peak_rss_kb(many, dir);
    std::printf("%s: peak RSS %ld KiB for 4 frames, %ld KiB for 64\n", c.what, few_kb, many_kb);
    EXPECT_LT(many_kb - few_kb, kSlackKb)
        << c.what << ": 4 frames " << few_kb << " KiB, 64 frames " << many_kb << " KiB";
  }
  EXPECT_EQ(value_of("\n" + read_text(dir.file("f_manifest.txt")), "frames"), 64);
  EXPECT_TRUE(file_exists(dir.file("f_063.ppm")));
  EXPECT_EQ(value_of("\n" + read_text(dir.file("run/frame_manifest.txt")), "video_frames"), 64);
}

/// Interrupt a long run with `signal_number` once `first_file` exists; the exit status and
/// the manifest's frame count.
struct Interrupted {
  RunResult result;
  long long frames = -1;
  std::string manifest;
};

Interrupted interrupt(const std::vector<std::string>& args, const TempDir& dir,
                      const std::function<bool(pid_t)>& running, const std::string& manifest,
                      int signal_number) {
  Interrupted out;
  const StartedFxr started = start_fxr(args, dir);
  EXPECT_GT(started.pid, 0) << started.error;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!running(started.pid) && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(running(started.pid)) << "no frames after 120 s";
  kill(started.pid, signal_number);
  out.result = wait_fxr(started);
  out.manifest = file_exists(manifest) ? read_text(manifest) : std::string();
  out.frames = value_of("\n" + out.manifest, "frames");
  return out;
}

/// "the frames are being written": `path` exists.
std::function<bool(pid_t)> exists(const std::string& path) {
  return [path](pid_t) { return file_exists(path); };
}

TEST(FrameSets, SigintDuringRunLeavesTheFramesDoneAsAWholeSet) {
  TempDir dir;
  const Interrupted r = interrupt({"run", "--display", "file", "--size", "32x32", "--frames",
                                   "100000", "--out", dir.file("out")},
                                  dir, exists(dir.file("out/frame_005.png")),
                                  dir.file("out/frame_manifest.txt"), SIGINT);
  EXPECT_EQ(r.result.exit_code, 128 + SIGINT) << r.result.err;
  EXPECT_NE(r.result.err.find("fxr run: interrupted by SIGINT after"), std::string::npos)
      << r.result.err;
  ASSERT_GE(r.frames, 6) << r.manifest;
  EXPECT_LT(r.frames, 100000) << r.manifest;
  EXPECT_NE(r.manifest.find("complete no\ninterrupted SIGINT\n"), std::string::npos) << r.manifest;
  // frame_000 .. frame_<N-1>, the video of N frames, the manifest: nothing else.
  std::vector<std::string> want;
  for (long long k = 0; k < r.frames; ++k) {
    want.push_back(frame_name("frame", k, ".png"));
  }
  want.push_back("frame_manifest.txt");
  want.push_back("video.y4m");
  std::vector<std::string> got;
  for (const auto& e : std::filesystem::directory_iterator(dir.file("out"))) {
    got.push_back(e.path().filename().string());
  }
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want) << got.size() << " files, " << want.size() << " expected";
  EXPECT_EQ(value_of("\n" + r.manifest, "video_frames"), r.frames);
  const std::string video = read_text(dir.file("out/video.y4m"));
  const std::size_t header = video.find('\n') + 1;
  const std::size_t frame = 6 + 32 * 32 + 2 * 16 * 16;  // "FRAME\n", Y, Cg, Co (4:2:0)
  EXPECT_EQ(video.size(), header + static_cast<std::size_t>(r.frames) * frame);
}

TEST(FrameSets, SigtermDuringRenderLeavesTheFramesDoneAsAWholeSet) {
  TempDir dir;
  const Interrupted r = interrupt(
      {"render", "shapes", "--size", "32x32", "--frames", "100000", "-o", dir.file("f.ppm")}, dir,
      exists(dir.file("f_005.ppm")), dir.file("f_manifest.txt"), SIGTERM);
  EXPECT_EQ(r.result.exit_code, 128 + SIGTERM) << r.result.err;
  ASSERT_GE(r.frames, 6) << r.manifest;
  std::vector<std::string> want;
  for (long long k = 0; k < r.frames; ++k) {
    want.push_back(frame_name("f", k, ".ppm"));
  }
  want.push_back("f_manifest.txt");
  EXPECT_EQ(dir.entries(), want) << dir.entries().size() << " entries, " << want.size()
                                 << " expected";
  // A video stopped the same way is a whole Y4M of the frames done: interrupted once its
  // temporary file holds 5 frames (the first temporary file of the process is number 0).
  const std::size_t frame = 6 + 32 * 32 + 2 * 16 * 16;  // "FRAME\n", Y, Cg, Co (4:2:0)
  const std::string scratch = dir.path();
  auto five_frames = [&](pid_t pid) {
    struct stat st {};
    const std::string tmp = scratch + "/.fxr-tmp-" + std::to_string(pid) + "-0-v.y4m";
    return stat(tmp.c_str(), &st) == 0 && static_cast<std::size_t>(st.st_size) > 5 * frame + 100;
  };
  const Interrupted v = interrupt(
      {"render", "shapes", "--size", "32x32", "--frames", "100000", "-o", dir.file("v.y4m")}, dir,
      five_frames, dir.file("none"), SIGINT);
  EXPECT_EQ(v.result.exit_code, 128 + SIGINT) << v.result.err;
  const std::size_t after = v.result.err.find("after ");
  ASSERT_NE(after, std::string::npos) << v.result.err;
  const long long frames = std::stoll(v.result.err.substr(after + 6));
  EXPECT_GE(frames, 5);
  const std::string video = read_text(dir.file("v.y4m"));
  const std::size_t header = video.find('\n') + 1;
  EXPECT_EQ(video.size(), header + static_cast<std::size_t>(frames) * frame) << frames << " frames";
  EXPECT_TRUE(temporaries(dir).empty());
}

TEST(FrameSets, TheNextRunClearsAKilledRunsLeftovers) {
  if (!std::string(FXR_TOOL_EMULATOR).empty()) {
    // Under qemu-user (the cross suites) the dead runs' temporaries stay: not understood yet.
    GTEST_SKIP() << "not under qemu-user: its runs' leftovers are not seen as a dead process's";
  }
  TempDir dir;
  // A run killed outright (no handler runs) leaves frames and perhaps a temporary file.
  const StartedFxr killed = start_fxr(
      {"render", "shapes", "--size", "32x32", "--frames", "100000", "-o", dir.file("f.ppm")}, dir);
  ASSERT_TRUE(wait_for_file(dir.file("f_020.ppm"), 120));
  kill(killed.pid, SIGKILL);
  const RunResult k = wait_fxr(killed);
  ASSERT_EQ(k.signal, SIGKILL);
  // A dead process's temporary file, and one of a live process (this test) that must stay.
  const StartedFxr gone = start_fxr({"--version"}, dir);
  static_cast<void>(wait_fxr(gone));
  const std::string dead = ".fxr-tmp-" + std::to_string(gone.pid) + "-0-f_000.ppm";
  const std::string live = ".fxr-tmp-" + std::to_string(getpid()) + "-0-f_001.ppm";
  write_text(dir.file(dead), "partial");
  write_text(dir.file(live), "in flight");
  write_text(dir.file("f_1.ppm"), "not of the pattern");  // numbered_file_name gives f_001
  const RunResult r = run_fxr(
      {"render", "shapes", "--size", "32x32", "--frames", "3", "-o", dir.file("f.ppm")}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{live, "f_000.ppm", "f_001.ppm", "f_002.ppm",
                                                     "f_1.ppm", "f_manifest.txt"}));
  EXPECT_EQ(value_of("\n" + read_text(dir.file("f_manifest.txt")), "frames"), 3);
}

TEST(FrameSets, AShorterRunRemovesTheFramesOfALongerOne) {
  TempDir dir;
  const std::vector<std::string> run = {"run",   "--display", "file",         "--size",
                                        "16x16", "--out",     dir.file("out")};
  std::vector<std::string> six = run;
  six.insert(six.end(), {"--frames", "6"});
  std::vector<std::string> two = run;
  two.insert(two.end(), {"--frames", "2"});
  ASSERT_EQ(run_fxr(six, dir).exit_code, 0);
  ASSERT_TRUE(file_exists(dir.file("out/frame_005.png")));
  const RunResult r = run_fxr(two, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int k = 2; k < 6; ++k) {
    EXPECT_FALSE(file_exists(dir.file("out/" + frame_name("frame", k, ".png")))) << k;
  }
  EXPECT_TRUE(file_exists(dir.file("out/frame_001.png")));
  EXPECT_EQ(value_of("\n" + read_text(dir.file("out/frame_manifest.txt")), "frames"), 2);
}

/// Start fxr with files limited to `bytes` (RLIMIT_FSIZE, SIGXFSZ ignored: a write past it
/// fails with EFBIG, as on a full disk).
StartedFxr start_with_file_limit(const std::vector<std::string>& args, const TempDir& dir,
                                 rlim_t bytes) {
  struct rlimit old {};
  getrlimit(RLIMIT_FSIZE, &old);
  struct rlimit small = old;
  small.rlim_cur = bytes;
  struct sigaction ignore {};
  struct sigaction previous {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGXFSZ, &ignore, &previous);
  setrlimit(RLIMIT_FSIZE, &small);
  StartedFxr started = start_fxr(args, dir);
  setrlimit(RLIMIT_FSIZE, &old);
  sigaction(SIGXFSZ, &previous, nullptr);
  return started;
}

TEST(FrameSets, AFailedRunLeavesNoFrames) {
  TempDir dir;
  const std::vector<std::string> run = {"run",      "--display", "file",  "--size",       "64x64",
                                        "--frames", "40",        "--out", dir.file("out")};
  ASSERT_EQ(run_fxr(run, dir).exit_code, 0);  // an earlier, complete set
  // Files may grow to 100,000 bytes: the video (6,150 bytes a frame) fails at frame 16, as
  // on a full disk (EFBIG instead of ENOSPC; SIGXFSZ ignored, so the write returns it).
  const StartedFxr started = start_with_file_limit(run, dir, 100000);
  const RunResult r = wait_fxr(started);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("video.y4m: cannot write: File too large"), std::string::npos) << r.err;
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::directory_iterator(dir.file("out"))) {
    left.push_back(e.path().filename().string());
  }
  EXPECT_TRUE(left.empty()) << left.size() << " files left, the first " << left.front();
}

TEST(FrameSets, AFailedSingleFrameLeavesTheSetOfItsNameAlone) {
  TempDir dir;
  ASSERT_EQ(
      run_fxr({"render", "shapes", "--size", "32x32", "--frames", "2", "-o", dir.file("f.ppm")},
              dir)
          .exit_code,
      0);
  // One frame to f.ppm (3,087 bytes) fails at 1,000 bytes: f_000.ppm, f_001.ppm and their
  // manifest are another output's, and stay.
  const RunResult r = wait_fxr(start_with_file_limit(
      {"render", "shapes", "--size", "32x32", "-o", dir.file("f.ppm")}, dir, 1000));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"f_000.ppm", "f_001.ppm", "f_manifest.txt"}));
}

}  // namespace
}  // namespace fxr::test
