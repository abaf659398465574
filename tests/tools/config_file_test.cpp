// `--config FILE` (tools/fxr/options/config_file): CLI11's reader applied to a command's
// options. Unit tests on a command of every kind of option fxr run has (text checked by its
// validator, ranged number, flag, flag callback, options excluding each other), then the
// real `fxr run --config` end to end.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "options/config_file.hpp"
#include "options/run_config.hpp"
#include "test_support.hpp"

namespace fxr::test {
namespace {

/// A parsed command line of a small `run`: what the file may add to.
struct Command {
  CLI::App app{"test", "run"};
  std::string display;
  std::string rotate;
  uint32_t frames = 8;
  bool active_low = false;
  bool video = true;
  std::string matrix;
  std::string render_cost;
  std::string config;

  explicit Command(std::vector<std::string> args = {}) {
    app.add_option("--display", display);
    app.add_option("--rotate", rotate)
        ->check(CLI::Validator(
            [](std::string& text) {
              tools::DisplaySettings scratch;
              std::string error;
              return tools::set_display_setting("rotate", text, &scratch, &error) ? std::string()
                                                                                  : error;
            },
            "", "rotate"));
    app.add_option("--frames", frames)->check(CLI::Range(1, 100000).description(""));
    app.add_flag("--backlight-active-low", active_low);
    CLI::Option* off = app.add_flag("--no-video", [this](int64_t) { video = false; });
    app.add_option("--video-matrix", matrix)->excludes(off);
    app.add_option("--render-cost", render_cost);
    app.add_option("--config", config)->configurable(false);
    std::reverse(args.begin(), args.end());  // CLI11 takes them last first
    app.parse(args);
  }

  bool apply(const std::string& text, std::string* error) {
    return tools::apply_config_text(&app, text, "pi.conf", error);
  }
};

TEST(ConfigFile, EveryOptionIsAKeyWithInlineComments) {
  Command c;
  std::string error;
  ASSERT_TRUE(
      c.apply("# fxr run on a Pi\n"
              "frames = 2\n"
              "display = st7789   # the 240x240 module\n"
              "  rotate=270\r\n"
              "; an INI comment\n"
              "\n"
              "backlight-active-low = true\n"
              "no-video = true\n"
              "render-cost = 239000,4,440\n",
              &error))
      << error;
  EXPECT_EQ(c.frames, 2u);
  EXPECT_EQ(c.display, "st7789");
  EXPECT_EQ(c.rotate, "270");
  EXPECT_TRUE(c.active_low);
  EXPECT_FALSE(c.video);
  EXPECT_EQ(c.render_cost, "239000,4,440");  // one value, not split at the commas
}

TEST(ConfigFile, QuotedValuesFalseFlagsAndBareFlags) {
  Command c;
  std::string error;
  ASSERT_TRUE(
      c.apply("display = \"ili9341 # not a comment inside quotes?\"\n"
              "no-video = false\n"
              "backlight-active-low\n",
              &error))
      << error;
  // CLI11 ends a value at '#' even inside quotes: the quote is then unbalanced and stays.
  EXPECT_EQ(c.display, "\"ili9341");
  EXPECT_TRUE(c.video);  // false: the flag is not given
  EXPECT_TRUE(c.active_low);
  Command d;
  ASSERT_TRUE(d.apply("display = 'gc9a01'\nframes = \"3\"\n", &error)) << error;
  EXPECT_EQ(d.display, "gc9a01");
  EXPECT_EQ(d.frames, 3u);
}

TEST(ConfigFile, TheCommandLineWins) {
  Command c({"--frames", "5", "--video-matrix", "bt709"});
  std::string error;
  ASSERT_TRUE(c.apply("frames = 2\ndisplay = gud\n", &error)) << error;
  EXPECT_EQ(c.frames, 5u);
  EXPECT_EQ(c.display, "gud");
  EXPECT_EQ(c.matrix, "bt709");
}

TEST(ConfigFile, RefusalsNameTheFileTheLineAndTheKey) {
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"frames = 2\nframe = 3\n", "pi.conf:2: unknown key 'frame'; did you mean 'frames'?"},
      {"rotat = 90\n", "pi.conf:1: unknown key 'rotat'; did you mean 'rotate'?"},
      {"\nbaudrate = 9600\n",
       "pi.conf:2: unknown key 'baudrate' (known: display, rotate, frames, backlight-active-low, "
       "no-video, video-matrix, render-cost)"},
      {"config = other.conf\n", "pi.conf:1: unknown key 'config' (known: display,"},
      {"help = true\n", "pi.conf:1: unknown key 'help' (known:"},
      {"frames = 0\n", "pi.conf:1: frames: Value 0 not in range 1 to 100000"},
      {"frames = two  # words\n", "pi.conf:1: frames: "},
      {"rotate = 45\n", "pi.conf:1: rotate: '45' is not 0, 90, 180 or 270"},
      {"backlight-active-low = yes\n",
       "pi.conf:1: backlight-active-low: 'yes' is not true or false"},
      {"rotate = 90\n\nrotate = 180\n", "pi.conf:3: key 'rotate' given twice (first on line 1)"},
      {"display\n", "pi.conf:1: expected 'display = value', got 'display' alone"},
      {"display =\n", "pi.conf:1: display: empty value"},
      {"display = # nothing\n", "pi.conf:1: display: empty value"},
      {"[run]\nframes = 2\n", "pi.conf:1: sections ([run]) are not used"},
      {"run.frames = 2\n", "pi.conf:1: unknown key 'run.frames'"},
      {"no-video = true\nvideo-matrix = bt709\n", "pi.conf: --no-video excludes --video-matrix"},
      {"x\n", "pi.conf:1: expected 'key = value', got 'x'"},
      // An array would run on to the end of the file, the keys between swallowed.
      {"display = [ file,\nframes = 2\n", "pi.conf:1: display: a list ('[...') is not a value"},
      {"display = [file, usb]\n", "pi.conf:1: display: a list ('[...') is not a value"},
  };
  for (const auto& c : cases) {
    Command cmd;
    std::string error;
    EXPECT_FALSE(cmd.apply(c.text, &error)) << c.text;
    EXPECT_NE(error.find(c.message), std::string::npos) << c.text << " -> " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  // A file that excludes an option of the command line.
  Command cmd({"--video-matrix", "ycgco"});
  std::string error;
  EXPECT_FALSE(cmd.apply("no-video = true\n", &error));
  EXPECT_EQ(error, "pi.conf: --no-video excludes --video-matrix");
}

TEST(ConfigFile, FxrRunTakesFramesAndCommentsFromTheFile) {
  TempDir dir;
  write_text(dir.file("run.conf"),
             "# a quick look into files\n"
             "display = file   # no panel\n"
             "frames = 2\n"
             "size = 32x24\n"
             "no-video = true\n");
  RunResult r = run_fxr({"run", "--config", dir.file("run.conf"), "--out", dir.file("out")}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("fxr run: 2 frames of 'demo' on files (32x24)"), std::string::npos) << r.out;
  EXPECT_TRUE(file_exists(dir.file("out/frame_000.png")));
  EXPECT_TRUE(file_exists(dir.file("out/frame_001.png")));
  EXPECT_FALSE(file_exists(dir.file("out/frame_002.png")));
  EXPECT_FALSE(file_exists(dir.file("out/video.y4m")));
  // The command line wins: one frame.
  r = run_fxr({"run", "--config", dir.file("run.conf"), "--frames", "1", "--out", dir.file("one")},
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("fxr run: 1 frame of 'demo' on files (32x24)"), std::string::npos) << r.out;
  EXPECT_FALSE(file_exists(dir.file("one/frame_001.png")));
}

TEST(ConfigFile, FxrRunRefusesAMisspeltKeyAndRunsNothing) {
  TempDir dir;
  write_text(dir.file("run.conf"), "display = file\nframs = 2\n");
  const RunResult r =
      run_fxr({"run", "--config", dir.file("run.conf"), "--out", dir.file("out")}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fxr run: --config " + dir.file("run.conf") +
                       ":2: unknown key 'frams'; did you mean 'frames'?\n");
  EXPECT_FALSE(file_exists(dir.file("out")));
}

}  // namespace
}  // namespace fxr::test
