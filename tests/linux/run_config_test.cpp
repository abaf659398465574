// The display settings of `fxr run` (tools/fxr/options/run_config): config-file parsing, the errors
// for unknown keys and wrong types, the command line winning over the file, --usb selectors.
// Pure functions: no emulation needed.
#include <gtest/gtest.h>

#include <string>

#include "options/run_config.hpp"

namespace fxr::tools {
namespace {

TEST(RunConfig, ParsesEverySetting) {
  DisplaySettings s;
  std::string error;
  ASSERT_TRUE(
      parse_display_settings("# a Pi with an ST7789\n"
                             "display = st7789-240x240\n"
                             "\n"
                             "spi = /dev/spidev0.1\r\n"
                             "  spi-mode=3\n"
                             "speed = 62500000\n"
                             "dc = gpiochip0:24\n"
                             "reset = /dev/gpiochip4:25\n"
                             "backlight = gpiochip0:18\n"
                             "cs = gpiochip0:7\n"
                             "backlight-active-low = true\n"
                             "rotate = 270\n"
                             "usb = 16d0:10a9",
                             "pi.conf", &s, &error))
      << error;
  EXPECT_EQ(s.display.value_or(""), "st7789-240x240");
  EXPECT_EQ(s.spi.value_or(""), "/dev/spidev0.1");
  EXPECT_EQ(s.spi_mode.value_or(99), 3u);
  EXPECT_EQ(s.speed_hz.value_or(0), 62'500'000u);
  EXPECT_EQ(s.dc.value_or(""), "gpiochip0:24");
  EXPECT_EQ(s.reset.value_or(""), "/dev/gpiochip4:25");
  EXPECT_EQ(s.backlight.value_or(""), "gpiochip0:18");
  EXPECT_EQ(s.cs.value_or(""), "gpiochip0:7");
  EXPECT_TRUE(s.backlight_active_low.value_or(false));
  EXPECT_EQ(s.rotate.value_or(0), 270u);
  EXPECT_EQ(s.usb.value_or(""), "16d0:10a9");
}

TEST(RunConfig, UnknownKeysAndWrongTypesNameTheLineAndTheKey) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"display = st7789\nbaudrate = 9600\n", "pi.conf:2: unknown key 'baudrate' (known: display,"},
      {"speed = fast\n", "pi.conf:1: speed: 'fast' is not a whole number of Hz"},
      {"speed = 999\n", "pi.conf:1: speed: '999' is not a whole number of Hz in 1000..200000000"},
      {"speed = -5\n", "speed: '-5' is not"},
      {"rotate = 45\n", "pi.conf:1: rotate: '45' is not 0, 90, 180 or 270"},
      {"spi-mode = 4\n", "spi-mode: '4' is not an SPI mode"},
      {"\n\ndc = 24\n", "pi.conf:3: dc: '24' is not CHIP:LINE"},
      {"reset = gpiochip0:x\n", "reset: 'gpiochip0:x' is not CHIP:LINE"},
      {"backlight-active-low = yes\n", "backlight-active-low: 'yes' is not true or false"},
      {"usb = 1d50\n", "usb: '1d50' is neither VID:PID"},
      {"usb = 0/2\n", "usb: '0/2' is neither"},
      {"spi\n", "pi.conf:1: expected 'key = value', got 'spi'"},
      {"spi =\n", "pi.conf:1: spi: empty value"},
      {"rotate = 90\nrotate = 180\n", "pi.conf:2: key 'rotate' given twice"},
  };
  for (const Case& c : cases) {
    DisplaySettings s;
    s.rotate = 90;
    std::string error;
    EXPECT_FALSE(parse_display_settings(c.text, "pi.conf", &s, &error)) << c.text;
    EXPECT_NE(error.find(c.message), std::string::npos) << c.text << " -> " << error;
    EXPECT_EQ(s.rotate.value_or(0), 90u) << "a failed parse changed the settings: " << c.text;
  }
}

TEST(RunConfig, TheCommandLineOverridesTheFile) {
  DisplaySettings file;
  std::string error;
  ASSERT_TRUE(
      parse_display_settings("display = ili9341\nspi = /dev/spidev0.0\nrotate = 0\n"
                             "speed = 20000000\n",
                             "f", &file, &error))
      << error;
  DisplaySettings cli;
  ASSERT_TRUE(set_display_setting("rotate", "180", &cli, &error)) << error;
  ASSERT_TRUE(set_display_setting("dc", "gpiochip0:24", &cli, &error)) << error;
  overlay(cli, &file);
  EXPECT_EQ(file.display.value_or(""), "ili9341");    // only in the file
  EXPECT_EQ(file.speed_hz.value_or(0), 20'000'000u);  // only in the file
  EXPECT_EQ(file.rotate.value_or(0), 180u);           // both: the command line wins
  EXPECT_EQ(file.dc.value_or(""), "gpiochip0:24");    // only on the command line
  EXPECT_FALSE(file.backlight);                       // nowhere
  EXPECT_FALSE(set_display_setting("colour", "bgr", &cli, &error));
  EXPECT_NE(error.find("unknown key 'colour'"), std::string::npos) << error;
}

TEST(RunConfig, MissingFileIsAnError) {
  DisplaySettings s;
  std::string error;
  EXPECT_FALSE(load_display_settings("/nonexistent/fxr.conf", &s, &error));
  EXPECT_NE(error.find("/nonexistent/fxr.conf: cannot open: No such file or directory"),
            std::string::npos)
      << error;
}

TEST(RunConfig, UsbSelectors) {
  UsbSelector u;
  std::string error;
  ASSERT_TRUE(parse_usb_selector("1D50:614d", &u, &error)) << error;
  EXPECT_TRUE(u.by_ids);
  EXPECT_FALSE(u.by_address);
  EXPECT_EQ(u.vendor, 0x1d50);
  EXPECT_EQ(u.product, 0x614d);
  ASSERT_TRUE(parse_usb_selector("3/17", &u, &error)) << error;
  EXPECT_TRUE(u.by_address);
  EXPECT_FALSE(u.by_ids);
  EXPECT_EQ(u.bus, 3);
  EXPECT_EQ(u.address, 17);
  for (const char* bad : {"", "1d50:", ":614d", "12345:1", "1/128", "256/1", "1:2/3", "g/1"}) {
    EXPECT_FALSE(parse_usb_selector(bad, &u, &error)) << bad;
  }
}

}  // namespace
}  // namespace fxr::tools
