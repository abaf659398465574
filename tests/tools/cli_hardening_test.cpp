// End to end: the limits of the command line hold. No threshold value switches a check off
// (NaN, infinities and negative thresholds are errors); counts do not wrap at 2^32 and frame
// numbers do not wrap to 0; an error echoes at most a short, escaped prefix of a bad value;
// output that cannot be written (stdout included) is an error.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fxr::test {
namespace {

const char* const kSmallTriangle = "0 0 0.5 255 0 0  4 0 0.5 0 255 0  0 4 0.5 0 0 255\n";

/// A 2x1 binary PPM of two pixels.
std::string ppm_2x1(unsigned char a, unsigned char b) {
  return std::string("P6\n2 1\n255\n") + std::string(3, static_cast<char>(a)) +
         std::string(3, static_cast<char>(b));
}

TEST(CliThresholds, NoValueSwitchesACheckOff) {
  TempDir dir;
  write_text(dir.file("a.ppm"), ppm_2x1(0, 0));
  write_text(dir.file("b.ppm"), ppm_2x1(0, 200));  // one pixel off by 200 in each channel
  // The defaults judge the difference: exit 1.
  RunResult r = run_fxr({"compare", dir.file("a.ppm"), dir.file("b.ppm")}, dir);
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  // The tester's line: each value used to switch its check off and the run exited 0.
  r = run_fxr({"compare", dir.file("a.ppm"), dir.file("b.ppm"), "--min-psnr", "nan",
               "--max-channel-error", "-1", "--max-differing-pixels", "-1"},
              dir);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  const std::vector<std::string> options = {"--max-channel-error", "--max-coverage-mismatch",
                                            "--max-depth-error", "--max-differing-pixels",
                                            "--min-psnr"};
  for (const std::string& option : options) {
    for (const std::string value : {"nan", "-nan", "NaN", "-1", "-0.5", "inf", "-inf", "1e999"}) {
      r = run_fxr({"compare", dir.file("a.ppm"), dir.file("b.ppm"), option, value}, dir);
      EXPECT_EQ(r.exit_code, 2) << option << " " << value << ": exit " << r.exit_code << "\n"
                                << r.out << r.err;
      EXPECT_NE(r.err.find(option), std::string::npos) << option << " " << value << ": " << r.err;
      EXPECT_NE(r.err.find("expected a finite number >= 0"), std::string::npos)
          << option << " " << value << ": " << r.err;
    }
  }
  // Limits that are numbers still work: 255 LSB allows any channel error, 1 pixel may differ.
  r = run_fxr({"compare", dir.file("a.ppm"), dir.file("b.ppm"), "--max-channel-error", "255",
               "--max-differing-pixels", "1", "--min-psnr", "0"},
              dir);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run_fxr({"compare", dir.file("a.ppm"), dir.file("b.ppm"), "--max-channel-error", "255",
               "--max-differing-pixels", "0"},
              dir);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
}

TEST(CliThresholds, SceneModeRefusesNanPositionError) {
  TempDir dir;
  for (const std::string value : {"nan", "-1", "inf"}) {
    const RunResult r =
        run_fxr({"compare", "--scene", "shapes", "--max-position-error", value}, dir);
    EXPECT_EQ(r.exit_code, 2) << value << ": exit " << r.exit_code << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find("--max-position-error"), std::string::npos) << value << ": " << r.err;
  }
}

TEST(CliThresholds, CreaseAngleRefusesNan) {
  TempDir dir;
  for (const std::string value : {"nan", "-1", "181", "inf"}) {
    const RunResult r = run_fxr(
        {"convert", "torus-2304", "--header", dir.file("t.hpp"), "--crease-angle", value}, dir);
    EXPECT_EQ(r.exit_code, 2) << value << ": exit " << r.exit_code << "\n" << r.err;
    EXPECT_NE(r.err.find("expected a number in 0..180"), std::string::npos)
        << value << ": " << r.err;
    EXPECT_FALSE(file_exists(dir.file("t.hpp"))) << value;
  }
}

/// The number after "<what> " in `text` (-1 when absent).
long long number_before(const std::string& text, const std::string& what) {
  const std::size_t at = text.find(" " + what);
  if (at == std::string::npos) {
    return -1;
  }
  std::size_t start = text.rfind(' ', at - 1);
  start = start == std::string::npos ? 0 : start + 1;
  return std::stoll(text.substr(start, at - start));
}

TEST(CliCounts, FragmentsOfOneFrameCountPast32Bits) {
  TempDir dir;
  // 1,100 copies of the frame as two triangles from -1 to 2047 (x, y snap into [-2048, 2048)):
  // each copy covers the 2047 x 2047 pixel centres up to 2046.5 once, 4,609,229,900 fragments
  // in all (> 2^32 = 4,294,967,296; the 32-bit count printed 314,262,604).
  std::string tris;
  const char* const kQuad =
      "-1 -1 0.5 255 0 0  2047 -1 0.5 0 255 0  -1 2047 0.5 0 0 255\n"
      "2047 -1 0.5 0 255 0  2047 2047 0.5 0 0 255  -1 2047 0.5 0 0 255\n";
  for (int i = 0; i < 1100; ++i) {
    tris += kQuad;
  }
  write_text(dir.file("t.tris"), tris);
  const RunResult r = run_fxr({"raster", dir.file("t.tris"), "--size", "2048x2048", "-o",
                               dir.file("o.png"), "--format", "gray4", "-v"},
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(number_before(r.err, "fragments"), 1100LL * 2047 * 2047) << r.err;
  EXPECT_EQ(number_before(r.err, "passed"), 2047LL * 2047) << r.err;  // the first copy only
  EXPECT_EQ(number_before(r.err, "drawn"), 2200) << r.err;
}

TEST(CliCounts, FrameNumbersDoNotWrapToZero) {
  TempDir dir;
  // The last frame number renders; one more would be frame 0 again: refused.
  RunResult r = run_fxr({"render", "shapes", "--size", "16x16", "--first-frame", "4294967295", "-o",
                         dir.file("last.png")},
                        dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_fxr({"render", "shapes", "--size", "16x16", "--first-frame", "4294967295", "--frames",
               "2", "-o", dir.file("f.png")},
              dir);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("runs past the last frame number, 4294967295"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir.file("f_000.png")));
  r = run_fxr(
      {"bench", "shapes", "--size", "16x16", "--first-frame", "4294967290", "--frames", "7"}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("runs past the last frame number"), std::string::npos) << r.err;
  for (const char* k : {"4294967296", "-1", "99999999999999999999"}) {
    r = run_fxr({"render", "shapes", "--first-frame", k, "-o", dir.file("g.png")}, dir);
    EXPECT_EQ(r.exit_code, 2) << k << ": " << r.err;
    r = run_fxr({"compare", "--scene", "shapes", "--frame", k}, dir);
    EXPECT_EQ(r.exit_code, 2) << k << ": " << r.err;
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"last.png"});
}

/// Every byte of `err` a terminal prints as text (newlines end the lines), no line longer
/// than `max_line`; the first offender described otherwise.
std::string terminal_safe(const std::string& err, std::size_t max_line) {
  std::size_t line = 0;
  for (std::size_t i = 0; i < err.size(); ++i) {
    const auto c = static_cast<unsigned char>(err[i]);
    if (c == '\n') {
      line = 0;
      continue;
    }
    if (c < 0x20 || c >= 0x7f) {
      char text[64];
      std::snprintf(text, sizeof text, "byte 0x%02x at %zu", c, i);
      return text;
    }
    if (++line > max_line) {
      return "a line longer than " + std::to_string(max_line) + " bytes at " + std::to_string(i);
    }
  }
  return std::string();
}

TEST(CliEcho, ErrorsQuoteAShortEscapedPrefix) {
  TempDir dir;
  // 100,000 bytes (argv allows 128 KB) of a value that would clear the screen and set the
  // window title if it reached the terminal raw.
  std::string bad = "\x1b[2J\x1b]0;owned\x07\x7f\x9b";
  bad += std::string(100000 - bad.size(), 'A');
  const std::vector<std::vector<std::string>> commands = {
      {"render", bad, "-o", dir.file("o.png")},                              // scene name
      {"render", "shapes", "-o", dir.file(bad + "/o.png")},                  // output folder
      {"render", "shapes", "-o", dir.file("o" + bad)},                       // extension
      {"raster", dir.file(bad), "--size", "4x4", "-o", dir.file("o.png")},   // input file
      {"raster", dir.file("t"), "--size", bad, "-o", dir.file("o.png")},     // --size check
      {"bench", "shapes", "--frames", bad},                                  // CLI11's range
      {"bench", bad},                                                        // bench scene
      {"run", "--render-cost", bad},                                         // render cost
      {"run", "--out", dir.file("x") + "/" + bad, "--frames", "1"},          // run folder
      {"compare", dir.file("a.ppm"), dir.file("b.ppm"), "--min-psnr", bad},  // threshold
      {"compare", dir.file(bad), dir.file("b.ppm")},                         // image file
      {"compare", "--scene", bad},                                           // compare scene
      {"convert", "torus-2304", "--header", dir.file("h.hpp"), "--crease-angle", bad},
  };
  write_text(dir.file("x"), "a file, not a folder");
  for (const std::vector<std::string>& args : commands) {
    const RunResult r = run_fxr(args, dir);
    const std::string what = args[0] + " #" + std::to_string(&args - commands.data());
    EXPECT_NE(r.exit_code, 0) << what;
    EXPECT_NE(r.exit_code, -1) << what;
    EXPECT_LT(r.err.size(), 2000u) << what << ": " << r.err.size() << " bytes on stderr";
    EXPECT_EQ(terminal_safe(r.err, 500), "") << what << ": " << r.err.substr(0, 600);
    EXPECT_NE(r.err.find("\\x1b[2J\\x1b]0;owned\\x07\\x7f\\x9bAAA"), std::string::npos)
        << what << ": " << r.err.substr(0, 600);
  }
}

TEST(CliOutput, EveryCommandFailsWhenStdoutCannotBeWritten) {
  TempDir dir;
  write_text(dir.file("a.ppm"), ppm_2x1(0, 0));
  struct Case {
    std::vector<std::string> args;
    int exit_code;  ///< compare's error status is 2, the others' 1
  };
  const std::vector<Case> cases = {
      {{"bench", "shapes", "--size", "16x16"}, 1},
      {{"render", "shapes", "--size", "16x16", "-o", dir.file("f.png")}, 1},
      {{"run", "--display", "file", "--size", "16x16", "--frames", "1", "--out", dir.file("run")},
       1},
      {{"convert", "torus-2304", "--header", dir.file("t.hpp")}, 1},
      {{"compare", dir.file("a.ppm"), dir.file("a.ppm")}, 2},
      {{"compare", "--scene", "shapes"}, 2},
      {{"--help"}, 1},
      {{"--version"}, 1},
  };
  for (const Case& c : cases) {
    // The same command with stdout on /dev/null succeeds: the failure below is the write's.
    RunResult r = run_fxr_with_stdout(c.args, dir, "/dev/null");
    EXPECT_EQ(r.exit_code, 0) << c.args[0] << ": " << r.err;
    r = run_fxr_with_stdout(c.args, dir, "/dev/full");
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args[0] << ": exit " << r.exit_code << ", " << r.err;
    // The reason (ENOSPC) is named when the failing write is the final flush.
    EXPECT_NE(r.err.find("fxr: cannot write to standard output"), std::string::npos)
        << c.args[0] << ": " << r.err;
  }
  const RunResult bench =
      run_fxr_with_stdout({"bench", "shapes", "--size", "16x16"}, dir, "/dev/full");
  EXPECT_NE(bench.err.find("fxr: cannot write to standard output: No space left on device"),
            std::string::npos)
      << bench.err;
}

/// lstat's file type bits of `path` (0 when it does not exist).
mode_t file_type(const std::string& path) {
  struct stat st {};
  return lstat(path.c_str(), &st) == 0 ? (st.st_mode & S_IFMT) : 0;
}

TEST(CliOutputPaths, OnlyRegularFilesOfOneLinkAreReplaced) {
  TempDir dir;
  write_text(dir.file("t.tris"), kSmallTriangle);
  auto raster_to = [&](const std::string& output) {
    return run_fxr({"raster", dir.file("t.tris"), "--size", "4x4", "-o", output}, dir);
  };
  // A FIFO (and, where we may make one, a character device: the tester's /dev/full).
  ASSERT_EQ(mkfifo(dir.file("fifo.png").c_str(), 0644), 0);
  RunResult r = raster_to(dir.file("fifo.png"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("fifo.png: is a FIFO, not a regular file: refusing"), std::string::npos)
      << r.err;
  EXPECT_EQ(file_type(dir.file("fifo.png")), static_cast<mode_t>(S_IFIFO));
  if (mknod(dir.file("null.png").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
    r = raster_to(dir.file("null.png"));
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("is a character device"), std::string::npos) << r.err;
    EXPECT_EQ(file_type(dir.file("null.png")), static_cast<mode_t>(S_IFCHR));
  }
  // A symbolic link: refused, the link and its target as they were.
  write_text(dir.file("target.png"), "keep");
  ASSERT_EQ(symlink(dir.file("target.png").c_str(), dir.file("link.png").c_str()), 0);
  r = raster_to(dir.file("link.png"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("link.png: is a symbolic link: refusing"), std::string::npos) << r.err;
  EXPECT_EQ(file_type(dir.file("link.png")), static_cast<mode_t>(S_IFLNK));
  EXPECT_EQ(read_text(dir.file("target.png")), "keep");
  // A file with two names.
  ASSERT_EQ(link(dir.file("target.png").c_str(), dir.file("other.png").c_str()), 0);
  r = raster_to(dir.file("other.png"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("other.png: has 2 hard links: refusing"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir.file("target.png")), "keep");
  // A regular file is replaced and keeps its mode.
  for (const mode_t mode : {0600, 0640, 0604}) {
    write_text(dir.file("o.png"), "old");
    ASSERT_EQ(chmod(dir.file("o.png").c_str(), mode), 0);
    r = raster_to(dir.file("o.png"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    struct stat st {};
    ASSERT_EQ(stat(dir.file("o.png").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, mode)
        << std::oct << "mode 0" << (st.st_mode & 07777) << ", was 0" << mode;
    EXPECT_NE(read_text(dir.file("o.png")), "old");
  }
  // Several frames: one refused output refuses the run before any frame is written.
  ASSERT_EQ(symlink(dir.file("target.png").c_str(), dir.file("f_001.png").c_str()), 0);
  r = run_fxr({"render", "shapes", "--size", "8x8", "--frames", "3", "-o", dir.file("f.png")}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_FALSE(file_exists(dir.file("f_000.png")));
  EXPECT_FALSE(file_exists(dir.file("f_002.png")));
}

TEST(CliOutputPaths, TwoOutputsMayNotBeOneFile) {
  TempDir dir;
  write_text(dir.file("t.tris"), kSmallTriangle);
  ASSERT_EQ(mkdir(dir.file("sub").c_str(), 0755), 0);
  const std::vector<std::vector<std::string>> pairs = {
      {"-o", dir.file("o.png"), "--raw", dir.file("o.png")},
      {"-o", dir.file("o.png"), "--depth", dir.path() + "/./o.png"},
      {"-o", dir.file("o.png"), "--depth", dir.file("sub/../o.png")},
  };
  for (const std::vector<std::string>& outputs : pairs) {
    std::vector<std::string> args = {"raster", dir.file("t.tris"), "--size", "4x4"};
    args.insert(args.end(), outputs.begin(), outputs.end());
    const RunResult r = run_fxr(args, dir);
    EXPECT_EQ(r.exit_code, 1) << outputs[3] << ": " << r.err;
    EXPECT_NE(r.err.find("are the same file"), std::string::npos) << outputs[3] << ": " << r.err;
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"sub", "t.tris"})) << outputs[3];
  }
  // Two names of one existing file (a hard link is refused anyway; a bind of the folder is
  // the same inode): the folder through a symbolic link.
  ASSERT_EQ(symlink(dir.path().c_str(), dir.file("alias").c_str()), 0);
  write_text(dir.file("o.png"), "old");
  const RunResult r = run_fxr({"raster", dir.file("t.tris"), "--size", "4x4", "-o",
                               dir.file("o.png"), "--depth", dir.file("alias/o.png")},
                              dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("are the same file"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir.file("o.png")), "old");
}

}  // namespace
}  // namespace fxr::test
