// host_sim file sinks and readers: exact round trips, byte layouts, atomic writes.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "fxr/host_sim/atomic_file.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "fxr/host_sim/png_codec.hpp"
#include "fxr/host_sim/pnm_codec.hpp"
#include "test_support.hpp"

namespace fxr::host_sim {
namespace {

/// A small image with every sample distinct (and, at 16 bits, both bytes varying).
Image pattern(int32_t w, int32_t h, int channels, int bits) {
  Image img = Image::make(w, h, channels, bits);
  uint32_t v = 1;
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      for (int c = 0; c < channels; ++c) {
        img.set_sample(x, y, c, bits == 16 ? (v * 4099u) & 0xFFFFu : v & 0xFFu);
        ++v;
      }
    }
  }
  return img;
}

void expect_same(const Image& a, const Image& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.channels, b.channels);
  EXPECT_EQ(a.bit_depth, b.bit_depth);
  EXPECT_EQ(a.data, b.data);
}

struct RoundTripCase {
  const char* name;
  int channels;
  int bits;
};

// Keeps the test names CTest sees short and deterministic (no raw bytes of the struct).
void PrintTo(const RoundTripCase& c, std::ostream* os) { *os << c.name; }

class ImageRoundTrip : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(ImageRoundTrip, WriteThenReadGivesTheSameSamples) {
  const RoundTripCase& c = GetParam();
  test::TempDir dir;
  const std::string path = dir.file(c.name);
  const Image original = pattern(7, 5, c.channels, c.bits);
  const Result w = write_image(path, original);
  ASSERT_TRUE(w.ok()) << w.message();
  Image back;
  const Result r = read_image(path, &back);
  ASSERT_TRUE(r.ok()) << r.message();
  expect_same(original, back);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{c.name});  // no temporary left behind
}

INSTANTIATE_TEST_SUITE_P(
    Formats, ImageRoundTrip,
    ::testing::Values(RoundTripCase{"rgb8.ppm", 3, 8}, RoundTripCase{"rgb16.ppm", 3, 16},
                      RoundTripCase{"gray8.pgm", 1, 8}, RoundTripCase{"gray16.pgm", 1, 16},
                      RoundTripCase{"rgb8.png", 3, 8}, RoundTripCase{"rgb16.png", 3, 16},
                      RoundTripCase{"gray8.png", 1, 8}, RoundTripCase{"gray16.PNG", 1, 16}),
    [](const auto& param_info) {
      std::string n = param_info.param.name;
      for (char& ch : n) {
        ch = ch == '.' ? '_' : ch;
      }
      return n;
    });

TEST(FileSinks, PpmBytesAreP6WithMaxval255) {
  test::TempDir dir;
  Image img = Image::make(2, 1, 3, 8);
  img.data = {1, 2, 3, 250, 251, 252};
  ASSERT_TRUE(write_image(dir.file("a.ppm"), img).ok());
  EXPECT_EQ(test::read_text(dir.file("a.ppm")),
            std::string("P6\n2 1\n255\n\x01\x02\x03\xFA\xFB\xFC"));
}

TEST(FileSinks, Pgm16IsBigEndianWithMaxval65535) {
  test::TempDir dir;
  Image img = Image::make(2, 1, 1, 16);
  img.set_sample(0, 0, 0, 0x1234);
  img.set_sample(1, 0, 0, 0xFFFF);
  ASSERT_TRUE(write_image(dir.file("d.pgm"), img).ok());
  EXPECT_EQ(test::read_text(dir.file("d.pgm")), std::string("P5\n2 1\n65535\n\x12\x34\xFF\xFF"));
}

TEST(FileSinks, UnknownExtensionIsAnErrorAndWritesNothing) {
  test::TempDir dir;
  for (const char* name : {"a.jpg", "a", "a.ppm.bak", "dir.png/a"}) {
    const Result s = write_image(dir.file(name), pattern(2, 2, 3, 8));
    ASSERT_FALSE(s.ok()) << name;
    EXPECT_NE(s.message().find("unknown image file extension"), std::string::npos) << s.message();
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(FileSinks, FileTypeMustHoldTheImage) {
  test::TempDir dir;
  Result s = write_image(dir.file("grey.ppm"), pattern(2, 2, 1, 8));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("a PPM file cannot hold a grey image"), std::string::npos);
  s = write_image(dir.file("rgb.pgm"), pattern(2, 2, 3, 8));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("a PGM file cannot hold an RGB image"), std::string::npos);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(FileSinks, MissingDirectoryNamesPathAndOsError) {
  test::TempDir dir;
  const std::string path = dir.file("no/such/dir/out.png");
  const Result s = write_image(path, pattern(2, 2, 3, 8));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message().rfind(path + ": cannot create a temporary file", 0), 0u) << s.message();
  EXPECT_NE(s.message().find("No such file or directory"), std::string::npos) << s.message();
  EXPECT_TRUE(dir.entries().empty());
}

TEST(FileSinks, UnwritableDirectoryNamesPathAndOsError) {
  if (geteuid() == 0) {
    GTEST_SKIP() << "root may write into a read-only directory";
  }
  test::TempDir dir;
  const std::string ro = dir.file("ro");
  ASSERT_EQ(mkdir(ro.c_str(), 0555), 0);
  const Result s = write_image(ro + "/out.ppm", pattern(2, 2, 3, 8));
  chmod(ro.c_str(), 0755);  // so that TempDir can clean up
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(ro + "/out.ppm: cannot create a temporary file"), std::string::npos)
      << s.message();
  EXPECT_NE(s.message().find("Permission denied"), std::string::npos) << s.message();
  EXPECT_TRUE(std::filesystem::is_empty(ro));
}

TEST(FileSinks, ParentIsAFileIsAnError) {
  test::TempDir dir;
  test::write_text(dir.file("plain"), "x");
  const Result s = write_image(dir.file("plain/out.ppm"), pattern(2, 2, 3, 8));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("Not a directory"), std::string::npos) << s.message();
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"plain"});
}

TEST(FileSinks, RenameOntoADirectoryFailsAndLeavesNoTemporary) {
  test::TempDir dir;
  test::write_text(dir.file("keep"), "");
  ASSERT_EQ(mkdir(dir.file("target.png").c_str(), 0755), 0);
  const Result s = write_image(dir.file("target.png"), pattern(2, 2, 3, 8));
  ASSERT_FALSE(s.ok());
  // Refused before any temporary file is made: only a regular file is ever replaced.
  EXPECT_NE(s.message().find("target.png: is a directory, not a regular file"), std::string::npos)
      << s.message();
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"keep", "target.png"}));
}

/// A write that fails half way (the file size limit stops it after 1000 bytes) must leave
/// neither the destination nor a temporary file.
TEST(FileSinks, FailedWriteLeavesNoPartialFile) {
  test::TempDir dir;
  struct rlimit old_limit {};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);  // make write() fail with EFBIG
  struct rlimit small = old_limit;
  small.rlim_cur = 1000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::vector<uint8_t> bytes(100000, 0xAB);
  const Result s = write_file_atomic(dir.file("big.bin"), bytes);
  setrlimit(RLIMIT_FSIZE, &old_limit);
  signal(SIGXFSZ, old_handler);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("cannot write"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("File too large"), std::string::npos) << s.message();
  EXPECT_TRUE(dir.entries().empty());
}

TEST(FileSinks, ReplacesAnExistingFileWhole) {
  test::TempDir dir;
  const std::string path = dir.file("f.bin");
  ASSERT_TRUE(write_file_atomic(path, std::vector<uint8_t>(5000, 1)).ok());
  ASSERT_TRUE(write_file_atomic(path, std::vector<uint8_t>{7, 8, 9}).ok());
  EXPECT_EQ(test::read_text(path), "\x07\x08\x09");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"f.bin"});
}

TEST(FileSinks, NewFilesFollowTheUmask) {
  test::TempDir dir;
  const mode_t old = umask(022);
  ASSERT_TRUE(write_file_atomic(dir.file("m.bin"), std::vector<uint8_t>{1}).ok());
  umask(old);
  struct stat st {};
  ASSERT_EQ(stat(dir.file("m.bin").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST(FileReaders, MissingFile) {
  Image img;
  const Result s = read_image("/nonexistent/x.png", &img);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "/nonexistent/x.png: cannot open: No such file or directory");
}

TEST(FileReaders, RejectsADirectory) {
  test::TempDir dir;
  ASSERT_EQ(mkdir(dir.file("d.ppm").c_str(), 0755), 0);
  Image img;
  const Result s = read_image(dir.file("d.ppm"), &img);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not a regular file"), std::string::npos) << s.message();
}

Result decode_text(const std::string& bytes, Image* img) {
  const auto* p = reinterpret_cast<const uint8_t*>(bytes.data());
  return decode_pnm(p, bytes.size(), "t.ppm", img);
}

TEST(FileReaders, PnmHeaderVariants) {
  Image img;
  // Comments and arbitrary whitespace in the header.
  ASSERT_TRUE(decode_text(std::string("P6 # comment\n2\t1 # w h\n255\n") + "abcdef", &img).ok());
  EXPECT_EQ(img.width, 2);
  EXPECT_EQ(img.data, (std::vector<uint8_t>{'a', 'b', 'c', 'd', 'e', 'f'}));
  ASSERT_TRUE(decode_text("P5\n1 1\n65535\n\x01\x02", &img).ok());
  EXPECT_EQ(img.sample(0, 0, 0), 0x0102u);
}

TEST(FileReaders, PnmErrors) {
  Image img;
  auto message = [&](const std::string& bytes) {
    const Result s = decode_text(bytes, &img);
    EXPECT_FALSE(s.ok()) << bytes;
    return s.message();
  };
  EXPECT_NE(message("P3\n1 1\n255\n0 0 0").find("expected P5 or P6"), std::string::npos);
  EXPECT_NE(message("P6\n0 1\n255\n").find("bad width or height"), std::string::npos);
  EXPECT_NE(message("P6\n99999 1\n255\n").find("bad width or height"), std::string::npos);
  EXPECT_NE(message("P6\n1 1\n100\nabc").find("unsupported maxval 100"), std::string::npos);
  EXPECT_NE(message("P6\n2 2\n255\nabc").find("truncated pixel data (3 of 12 bytes)"),
            std::string::npos);
  EXPECT_NE(message("P6\n1 1\n255").find("bad maxval"), std::string::npos);
}

TEST(FileReaders, ExtensionMustMatchTheMagic) {
  test::TempDir dir;
  ASSERT_TRUE(write_image(dir.file("g.pgm"), pattern(2, 2, 1, 8)).ok());
  ASSERT_EQ(rename(dir.file("g.pgm").c_str(), dir.file("g.ppm").c_str()), 0);
  Image img;
  const Result s = read_image(dir.file("g.ppm"), &img);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("must hold P6, found P5"), std::string::npos) << s.message();
}

TEST(FileReaders, PngErrors) {
  Image img;
  const std::string junk = "definitely not a png";
  Result s = decode_png(reinterpret_cast<const uint8_t*>(junk.data()), junk.size(), "j.png", &img);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "j.png: not a PNG file");
  std::vector<uint8_t> good;
  ASSERT_TRUE(encode_png(pattern(16, 16, 3, 8), &good).ok());
  for (std::size_t cut : {std::size_t{8}, std::size_t{20}, good.size() / 2, good.size() - 13}) {
    s = decode_png(good.data(), cut, "cut.png", &img);
    EXPECT_FALSE(s.ok()) << cut;
    EXPECT_EQ(s.message().rfind("cut.png: ", 0), 0u) << s.message();
  }
  good[45] ^= 0xFF;  // corrupt the compressed data (CRC and zlib checks)
  s = decode_png(good.data(), good.size(), "bad.png", &img);
  EXPECT_FALSE(s.ok());
}

}  // namespace
}  // namespace fxr::host_sim
