// The display settings of `fxr run` (tools/fxr/options/run_config): the one validator of the
// command line and the config file (tests/tools/config_file_test.cpp reads files), the
// overlay, --usb selectors. Pure functions: no emulation needed.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "options/run_config.hpp"

namespace fxr::tools {
namespace {

TEST(RunConfig, SetsEverySetting) {
  DisplaySettings s;
  std::string error;
  const char* const settings[][2] = {
      {"display", "st7789-240x240"},
      {"spi", "/dev/spidev0.1"},
      {"spi-mode", "3"},
      {"speed", "62.5 MHz"},
      {"dc", "gpiochip0:24"},
      {"reset", "/dev/gpiochip4:25"},
      {"backlight", "gpiochip0:18"},
      {"cs", "gpiochip0:7"},
      {"backlight-active-low", "true"},
      {"rotate", "270"},
      {"usb", "16d0:10a9"},
  };
  for (const auto& kv : settings) {
    ASSERT_TRUE(set_display_setting(kv[0], kv[1], &s, &error)) << kv[0] << ": " << error;
  }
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

TEST(RunConfig, WrongValuesNameTheKey) {
  const char* const cases[][3] = {
      {"speed", "fast", "speed: 'fast' is not a whole number of Hz"},
      {"speed", "999", "speed: '999' is not a whole number of Hz in 1000..200000000"},
      {"speed", "-5", "speed: '-5' is not"},
      {"rotate", "45", "rotate: '45' is not 0, 90, 180 or 270"},
      {"spi-mode", "4", "spi-mode: '4' is not an SPI mode"},
      {"dc", "24", "dc: '24' is not CHIP:LINE"},
      {"reset", "gpiochip0:x", "reset: 'gpiochip0:x' is not CHIP:LINE"},
      {"backlight-active-low", "yes", "backlight-active-low: 'yes' is not true or false"},
      {"usb", "1d50", "usb: '1d50' is neither VID:PID"},
      {"usb", "0/2", "usb: '0/2' is neither"},
      {"spi", "", "spi: empty value"},
      {"baudrate", "9600", "unknown key 'baudrate' (known: display,"},
  };
  for (const auto& c : cases) {
    DisplaySettings s;
    s.rotate = 90;
    std::string error;
    EXPECT_FALSE(set_display_setting(c[0], c[1], &s, &error)) << c[0] << " = " << c[1];
    EXPECT_NE(error.find(c[2]), std::string::npos) << c[0] << " = " << c[1] << " -> " << error;
    EXPECT_EQ(s.rotate.value_or(0), 90u) << "a refused value changed the settings: " << c[0];
  }
}

TEST(RunConfig, ATextValueWithAControlCharacterIsRefused) {
  // A NUL would end the name for the calls that open it; written back to a config file the
  // value would not read the same (a fuzz finding).
  const std::pair<std::string, std::string> cases[] = {
      {"display", std::string("2d50:6\0\0", 8)},
      {"spi", "/dev/spidev0.0\r"},
      {"firmware", "panel\x7f.bin"},
  };
  for (const auto& [key, value] : cases) {
    DisplaySettings s;
    std::string error;
    EXPECT_FALSE(set_display_setting(key, value, &s, &error)) << key;
    EXPECT_NE(error.find(key + ": the value holds a control character (byte 0x"), std::string::npos)
        << error;
    EXPECT_FALSE(s.display.has_value() || s.spi.has_value() || s.firmware.has_value()) << key;
  }
  DisplaySettings s;
  std::string error;
  ASSERT_FALSE(set_display_setting("display", std::string("file\0", 5), &s, &error));
  EXPECT_EQ(error, "display: the value holds a control character (byte 0x00 at offset 4)");
}

TEST(RunConfig, OverlayTakesEverySettingTheTopHas) {
  DisplaySettings base;
  std::string error;
  for (const auto& kv : {std::pair{"display", "ili9341"}, std::pair{"rotate", "0"},
                         std::pair{"speed", "20000000"}}) {
    ASSERT_TRUE(set_display_setting(kv.first, kv.second, &base, &error)) << error;
  }
  DisplaySettings top;
  ASSERT_TRUE(set_display_setting("rotate", "180", &top, &error)) << error;
  ASSERT_TRUE(set_display_setting("dc", "gpiochip0:24", &top, &error)) << error;
  overlay(top, &base);
  EXPECT_EQ(base.display.value_or(""), "ili9341");    // only in the base
  EXPECT_EQ(base.speed_hz.value_or(0), 20'000'000u);  // only in the base
  EXPECT_EQ(base.rotate.value_or(0), 180u);           // both: the top wins
  EXPECT_EQ(base.dc.value_or(""), "gpiochip0:24");    // only in the top
  EXPECT_FALSE(base.backlight);                       // nowhere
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
