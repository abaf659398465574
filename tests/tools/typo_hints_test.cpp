// Misspelt subcommands and options get the nearest known name, and --speed takes units.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "options/cli_text.hpp"
#include "test_support.hpp"

namespace fxr::test {
namespace {

TEST(CliText, EditDistanceCountsASwapOnce) {
  EXPECT_EQ(tools::edit_distance("run", "run"), 0u);
  EXPECT_EQ(tools::edit_distance("rnu", "run"), 1u);
  EXPECT_EQ(tools::edit_distance("--dispaly", "--display"), 1u);
  EXPECT_EQ(tools::edit_distance("rnder", "render"), 1u);
  EXPECT_EQ(tools::edit_distance("", "abc"), 3u);
  EXPECT_EQ(tools::edit_distance("kitten", "sitting"), 3u);
}

TEST(CliText, NearestNameOnlyForCloseTypos) {
  const std::vector<std::string> commands = {"raster",  "run",     "render",
                                             "convert", "compare", "bench"};
  EXPECT_EQ(tools::nearest_name("rnu", commands), "run");
  EXPECT_EQ(tools::nearest_name("rendr", commands), "render");
  EXPECT_EQ(tools::nearest_name("benhc", commands), "bench");
  EXPECT_EQ(tools::nearest_name("xyzzy", commands), "");
  EXPECT_EQ(tools::nearest_name("ab", commands), "");  // too short to guess
}

TEST(CliText, HertzWithUnits) {
  struct Case {
    const char* text;
    uint64_t hz;
  };
  for (const Case& c :
       {Case{"62500000", 62'500'000}, Case{"62500000Hz", 62'500'000}, Case{"62.5MHz", 62'500'000},
        Case{"62.5mhz", 62'500'000}, Case{"62.5 MHz", 62'500'000}, Case{"500kHz", 500'000},
        Case{"0.001MHz", 1'000}, Case{"48MHz", 48'000'000}, Case{"1.25kHz", 1'250}}) {
    uint64_t hz = 0;
    EXPECT_TRUE(tools::parse_hertz(c.text, &hz)) << c.text;
    EXPECT_EQ(hz, c.hz) << c.text;
  }
  for (const char* bad : {"", "MHz", "62.5", "1.0001kHz", "62.5GHz", "62,5MHz", "-1MHz", "+5",
                          "62.5MHz ", "1e6", ".", "99999999999999999999"}) {
    uint64_t hz = 0;
    EXPECT_FALSE(tools::parse_hertz(bad, &hz)) << "'" << bad << "' gave " << hz;
  }
}

TEST(TypoHints, MisspeltCommandsAndOptionsGetTheNearestName) {
  TempDir dir;
  struct Case {
    std::vector<std::string> args;
    std::string hint;
  };
  const std::vector<Case> cases = {
      {{"run", "--dispaly", "st7789"},
       "fxr run: unknown option '--dispaly'; did you mean '--display'?"},
      {{"rnu"}, "fxr: 'rnu' is not a command; did you mean 'run'?"},
      {{"rnder", "demo", "-o", "x.png"}, "did you mean 'render'?"},
      {{"compare", "a.png", "b.png", "--bitexact"}, "did you mean '--bit-exact'?"},
      {{"bench", "demo", "--frmaes=2"}, "unknown option '--frmaes'; did you mean '--frames'?"},
      {{"run", "--zzzzzz"}, "fxr run: unknown option '--zzzzzz' (fxr run --help lists them)"},
      {{"xyzzy"}, "fxr: 'xyzzy' is not a command\n"},
  };
  for (const Case& c : cases) {
    const RunResult r = run_fxr(c.args, dir);
    EXPECT_EQ(r.exit_code, 2) << c.args[0] << ": " << r.err;
    EXPECT_NE(r.err.find(c.hint), std::string::npos) << "want '" << c.hint << "' in:\n" << r.err;
  }
  // A valid command line gets no hint.
  const RunResult ok = run_fxr({"bench", "pinwheel", "--frames", "1", "--size", "16x16"}, dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.err.find("did you mean"), std::string::npos) << ok.err;
}

TEST(TypoHints, SpeedTakesUnits) {
  TempDir dir;
  for (const char* speed : {"62.5MHz", "62500000", "500kHz"}) {
    const RunResult r = run_fxr(
        {"run", "--frames", "1", "--no-video", "--speed", speed, "--out", dir.file("o")}, dir);
    EXPECT_EQ(r.exit_code, 0) << speed << ": " << r.err;
    const std::string at = std::string(speed) == "500kHz" ? "at 0.50 MHz" : "at 62.50 MHz";
    EXPECT_NE(r.out.find(at), std::string::npos) << speed << ":\n" << r.out;
  }
  const RunResult r = run_fxr({"run", "--speed", "62.5GHz", "--out", dir.file("p")}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'62.5GHz' is not a whole number of Hz in 1000..200000000 (units Hz, kHz, "
                       "MHz: 62.5MHz)"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace fxr::test
