// panel-mipi-dbi firmware files: the writer and parser round-trip, the parser rejects what the
// kernel rejects (with the byte offset), the text form round-trips, and a driver initialised
// from a file shows the frame on the emulator exactly as with its built-in sequence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <vector>

#include "fxr/hal/mipi_dbi_firmware.hpp"
#include "fxr/hal/panels/panel_ili9341.hpp"
#include "fxr/hal/panels/panel_mipi_dbi.hpp"
#include "fxr/hal/panels/panel_st7789.hpp"
#include "fxr/host_sim/panels/emulator_catalog.hpp"
#include "fxr/host_sim/panels/mipi_dbi_text.hpp"
#include "fxr/host_sim/panels/sim_pins.hpp"
#include "fxr/host_sim/panels/sim_spi_link.hpp"
#include "hal_test_support.hpp"

namespace fxr::hal_test {
namespace {

struct Rec {
  uint8_t cmd;
  std::vector<uint8_t> params;
  bool delay;
};

std::vector<uint8_t> write_file(const std::vector<Rec>& recs) {
  std::vector<uint8_t> buf(4096);
  hal::MipiDbiWriter w(buf.data(), buf.size());
  for (const Rec& r : recs) {
    if (r.delay) {
      EXPECT_HAL_OK(w.delay_ms(r.params[0]));
    } else {
      EXPECT_HAL_OK(w.command(r.cmd, r.params.data(), r.params.size()));
    }
  }
  size_t size = 0;
  EXPECT_HAL_OK(w.finish(&size));
  buf.resize(size);
  return buf;
}

const std::vector<Rec> kSample = {
    {0x01, {}, false},     {0, {150}, true},
    {0x11, {}, false},     {0, {255}, true},
    {0x3A, {0x55}, false}, {0x36, {0x60}, false},
    {0x21, {}, false},     {0xB2, {0x0C, 0x0C, 0x00, 0x33, 0x33}, false},
    {0x00, {}, false},     {0x00, {1, 2}, false},
    {0x29, {}, false},
};

TEST(MipiDbiFirmware, WriterAndParserRoundTrip) {
  const std::vector<uint8_t> file = write_file(kSample);
  ASSERT_GE(file.size(), hal::kMipiDbiMinFileBytes);
  EXPECT_EQ(std::string(file.begin(), file.begin() + 8), "MIPI DBI");
  EXPECT_EQ(file[15], 1);
  hal::MipiDbiFirmware fw;
  ASSERT_HAL_OK(hal::MipiDbiFirmware::parse(file.data(), file.size(), &fw));
  hal::MipiDbiRecordReader reader = fw.records();
  hal::MipiDbiRecord r;
  size_t i = 0;
  size_t offset = hal::kMipiDbiHeaderBytes;
  while (reader.next(&r)) {
    ASSERT_LT(i, kSample.size());
    EXPECT_EQ(r.offset, offset);
    EXPECT_EQ(r.is_delay(), kSample[i].delay) << "record " << i;
    if (r.is_delay()) {
      EXPECT_EQ(r.delay_ms(), kSample[i].params[0]);
    } else {
      EXPECT_EQ(r.command, kSample[i].cmd);
      EXPECT_EQ(std::vector<uint8_t>(r.params, r.params + r.param_count), kSample[i].params);
    }
    offset += 2u + r.param_count;
    ++i;
  }
  EXPECT_EQ(i, kSample.size());
  EXPECT_EQ(offset, file.size());
}

TEST(MipiDbiFirmware, ParserRejectsWhatTheKernelRejects) {
  const std::vector<uint8_t> good = write_file(kSample);
  hal::MipiDbiFirmware fw;
  auto bad = [&](std::vector<uint8_t> bytes, int32_t offset) {
    const hal::Status s = hal::MipiDbiFirmware::parse(bytes.data(), bytes.size(), &fw);
    EXPECT_EQ(s.code, hal::StatusCode::kBadFormat);
    EXPECT_EQ(s.detail, offset);
  };
  bad(std::vector<uint8_t>(good.begin(), good.begin() + 17), 17);  // shorter than 18
  std::vector<uint8_t> magic = good;
  magic[3] = 'X';
  bad(magic, 3);
  std::vector<uint8_t> padding = good;
  padding[9] = 1;
  bad(padding, 9);
  std::vector<uint8_t> version = good;
  version[15] = 2;
  bad(version, 15);
  std::vector<uint8_t> truncated = good;
  truncated.pop_back();  // the last record (DISPON, 2 bytes) loses its count... it is at size-2
  bad(truncated, static_cast<int32_t>(good.size() - 2));
  std::vector<uint8_t> stray = good;
  stray.push_back(0x29);  // one byte left over: not a whole record
  bad(stray, static_cast<int32_t>(good.size()));
  std::vector<uint8_t> overlong = good;
  overlong.push_back(0xB2);
  overlong.push_back(5);  // says 5 parameters, none follow
  overlong.push_back(1);
  bad(overlong, static_cast<int32_t>(good.size()));
}

TEST(MipiDbiFirmware, WriterReportsSizeAndRefusesAmbiguousNop) {
  uint8_t small[20];
  hal::MipiDbiWriter w(small, sizeof small);
  const uint8_t p[4] = {1, 2, 3, 4};
  EXPECT_HAL_OK(w.command(0x11));
  const hal::Status s = w.command(0x2A, p, 4);  // 16 + 2 + 6 = 24 > 20
  EXPECT_EQ(s.code, hal::StatusCode::kBufferTooSmall);
  EXPECT_EQ(s.detail, 24);
  size_t size = 0;
  EXPECT_EQ(w.finish(&size).code, hal::StatusCode::kBufferTooSmall);

  uint8_t buf[64];
  hal::MipiDbiWriter nop(buf, sizeof buf);
  EXPECT_EQ(nop.command(0x00, p, 1).code, hal::StatusCode::kInvalidArgument);
  hal::MipiDbiWriter empty(buf, sizeof buf);
  EXPECT_EQ(empty.finish(&size).code, hal::StatusCode::kBadFormat);
}

TEST(MipiDbiFirmware, TextFormRoundTrips) {
  const char* text =
      "# kernel-style ST7789 init\n"
      "command 0x11\n"
      "delay 120\n"
      "command 0x3a 0x55   # 16 bpp\n"
      "command 0x36 0x60\n"
      "command 0xb2 0x0c 0x0c 0x00 0x33 0x33\n"
      "command 0x21\n"
      "command 0x29\n";
  std::vector<uint8_t> bin;
  const host_sim::Result parsed = host_sim::parse_mipi_dbi_text(text, "st7789.txt", &bin);
  ASSERT_TRUE(parsed.ok()) << parsed.message();
  hal::MipiDbiFirmware fw;
  ASSERT_HAL_OK(hal::MipiDbiFirmware::parse(bin.data(), bin.size(), &fw));
  const std::string back = host_sim::format_mipi_dbi_text(fw);
  EXPECT_EQ(back,
            "command 0x11\ndelay 120\ncommand 0x3a 0x55\ncommand 0x36 0x60\n"
            "command 0xb2 0x0c 0x0c 0x00 0x33 0x33\ncommand 0x21\ncommand 0x29\n");
  std::vector<uint8_t> again;
  ASSERT_TRUE(host_sim::parse_mipi_dbi_text(back, "back", &again).ok());
  EXPECT_EQ(again, bin);

  const host_sim::Result bad =
      host_sim::parse_mipi_dbi_text("command 0x11\ndelay 300\n", "x.txt", &bin);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("x.txt:2"), std::string::npos) << bad.message();
}

TEST(MipiDbiFirmware, LoadFileNamesFileAndOffset) {
  const std::string path = "hal-test-bad-firmware.bin";
  {
    const char bytes[18] = {
        'M', 'I', 'P', 'I', ' ', 'D', 'B', 'I', 0, 0, 0, 0, 0, 0, 0, 2 /* version */, 0x11, 0};
    std::ofstream out(path, std::ios::binary);
    out.write(bytes, sizeof bytes);
  }
  std::vector<uint8_t> bytes;
  const host_sim::Result s = host_sim::load_mipi_dbi_file(path, &bytes);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(path), std::string::npos);
  EXPECT_NE(s.message().find("version"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("15"), std::string::npos) << s.message();
  std::remove(path.c_str());
}

TEST(MipiDbiFirmware, LoadFileIsARegularFileOfAtMost64KiB) {
  // A valid file of exactly the limit loads; one record more is refused before it is read
  // whole (the loader had no cap: a device or a huge file grew without bound).
  std::vector<uint8_t> file(hal::kMipiDbiMagic, hal::kMipiDbiMagic + sizeof hal::kMipiDbiMagic);
  file.push_back(hal::kMipiDbiVersion);
  while (file.size() + 2 <= host_sim::kMaxMipiDbiFileBytes) {
    const size_t n = std::min<size_t>(255, host_sim::kMaxMipiDbiFileBytes - file.size() - 2);
    file.push_back(0x2c);
    file.push_back(static_cast<uint8_t>(n));
    file.insert(file.end(), n, 0);
  }
  ASSERT_EQ(file.size(), host_sim::kMaxMipiDbiFileBytes);
  const std::string path = "hal-test-big-firmware.bin";
  auto write = [&] {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(file.data()),
              static_cast<std::streamsize>(file.size()));
  };
  write();
  std::vector<uint8_t> bytes;
  host_sim::Result s = host_sim::load_mipi_dbi_file(path, &bytes);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(bytes.size(), 65536u);
  file.push_back(0x29);
  file.push_back(0);
  write();
  s = host_sim::load_mipi_dbi_file(path, &bytes);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(),
            path + ": more than 65536 bytes, the limit of a panel-mipi-dbi firmware file");
  std::remove(path.c_str());
  s = host_sim::load_mipi_dbi_file("/dev/zero", &bytes);
  EXPECT_EQ(s.message(), "/dev/zero: not a regular file");
  s = host_sim::load_mipi_dbi_file(".", &bytes);
  EXPECT_EQ(s.message(), ".: not a regular file");
}

// A user's kernel file for a 240x240 ST7789 module, set up for 90 degrees: the driver adopts
// its rotation and inversion, and the glass shows the frame turned clockwise.
TEST(MipiDbiFirmware, St7789DriverRunsAKernelFileUnchanged) {
  std::vector<uint8_t> bin;
  ASSERT_TRUE(host_sim::parse_mipi_dbi_text(
                  "command 0x11\ndelay 120\ncommand 0x3a 0x55\ncommand 0x36 0x60\n"
                  "command 0x21\ncommand 0x13\ncommand 0x29\ndelay 20\n",
                  "st7789-240x240.txt", &bin)
                  .ok());
  hal::MipiDbiFirmware fw;
  ASSERT_HAL_OK(hal::MipiDbiFirmware::parse(bin.data(), bin.size(), &fw));
  EmulatorBench bench("st7789-240x240");
  hal::PanelSt7789 panel(bench.io(), hal::St7789Variant::k240x240, hal::PanelOptions{});
  ASSERT_HAL_OK(panel.use_firmware(fw));
  EXPECT_EQ(panel.rotation(), hal::Rotation::k90);
  EXPECT_TRUE(panel.options().invert);
  EXPECT_EQ(panel.options().colour_order, hal::ColourOrder::kRgb);
  ASSERT_HAL_OK(panel.init());
  const TestFrame f = render_test_frame(hal::PixelFormat::kRgb565, 240, 240, 11);
  ASSERT_HAL_OK(panel.write_rect(hal::Rect{0, 0, 240, 240}, f.bytes.data(), f.stride));
  EXPECT_EQ(bench.emulator->error_count(), 0u) << bench.emulator->error_report();
  const Comparison c = compare_glass(*bench.emulator, f, hal::Rotation::k90, "firmware-st7789");
  EXPECT_EQ(c.mismatched, 0u) << c.first_mismatch;
}

// The generic panel-mipi-dbi driver: geometry from the user, orientation from the file
// (an ILI9341 module, MADCTL 0x48 = MX | BGR), other rotations derived from it.
TEST(MipiDbiFirmware, GenericPanelTakesOrientationFromTheFile) {
  std::vector<uint8_t> bin;
  ASSERT_TRUE(host_sim::parse_mipi_dbi_text(
                  "command 0x28\ncommand 0xc0 0x23\ncommand 0xc5 0x3e 0x28\n"
                  "command 0x3a 0x55\ncommand 0x36 0x48\ncommand 0x11\ndelay 100\n"
                  "command 0x29\ndelay 100\n",
                  "ili9341.txt", &bin)
                  .ok());
  hal::MipiDbiFirmware fw;
  ASSERT_HAL_OK(hal::MipiDbiFirmware::parse(bin.data(), bin.size(), &fw));
  for (int r = 0; r < 4; ++r) {
    EmulatorBench bench("ili9341-240x320");
    hal::PanelMipiDbi panel(bench.io(), hal::PixelFormat::kRgb565,
                            hal::PanelGeometry{240, 320, 240, 320, 0, 0});
    EXPECT_EQ(panel.init().code, hal::StatusCode::kNotInitialized);  // no file yet
    ASSERT_HAL_OK(panel.use_firmware(fw));
    EXPECT_EQ(panel.options().colour_order, hal::ColourOrder::kBgr);
    ASSERT_HAL_OK(panel.set_rotation(static_cast<hal::Rotation>(r)));
    ASSERT_HAL_OK(panel.init());
    const TestFrame f = render_test_frame(hal::PixelFormat::kRgb565, panel.width(), panel.height(),
                                          20 + static_cast<uint32_t>(r));
    ASSERT_HAL_OK(
        panel.write_rect(hal::Rect{0, 0, panel.width(), panel.height()}, f.bytes.data(), f.stride));
    EXPECT_EQ(bench.emulator->error_count(), 0u) << bench.emulator->error_report();
    const Comparison c = compare_glass(*bench.emulator, f, static_cast<hal::Rotation>(r),
                                       "firmware-generic-r" + std::to_string(90 * r));
    EXPECT_EQ(c.mismatched, 0u) << "rotation " << 90 * r << ": " << c.first_mismatch;
  }
}

TEST(MipiDbiFirmware, DriverRefusesAFileForAnotherPixelFormat) {
  std::vector<uint8_t> bin;
  ASSERT_TRUE(
      host_sim::parse_mipi_dbi_text("command 0x11\ndelay 120\ncommand 0x3a 0x66\n", "t", &bin)
          .ok());
  hal::MipiDbiFirmware fw;
  ASSERT_HAL_OK(hal::MipiDbiFirmware::parse(bin.data(), bin.size(), &fw));
  EmulatorBench bench("ili9341-240x320");
  hal::PanelIli9341 panel(bench.io());
  const hal::Status s = panel.use_firmware(fw);
  EXPECT_EQ(s.code, hal::StatusCode::kNotSupported);
  EXPECT_EQ(s.detail, 16 + 2 + 3);  // SLPOUT (2 bytes), delay (3), then COLMOD
}

}  // namespace
}  // namespace fxr::hal_test
