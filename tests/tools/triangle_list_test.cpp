// The triangle list parser: exact snapping of every field and file:line errors.
#include "render/triangle_list.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fxr::tools {
namespace {

struct Parsed {
  Result status;
  std::vector<RasterVertex> vertices;
};

Parsed parse(const std::string& text, int subpixel_bits = 8) {
  std::istringstream in(text);
  Parsed p;
  p.status = parse_triangle_list(in, "scene.tris", subpixel_bits, &p.vertices);
  return p;
}

/// A line whose first vertex's `x` is `x` (the rest is a valid triangle).
std::string line_with_x(const std::string& x) {
  return x + " 0 0 0 0 0  1 0 0 0 0 0  0 1 0 0 0 0\n";
}

constexpr const char* kValidLine =
    "1.5 2.25 0.5 255 128 0.5   10 0 1 0 0 0   0.001953125 0.005859375 0 1 2 3\n";

TEST(TriangleList, ParsesAndSnapsEveryField) {
  const Parsed p = parse(kValidLine);
  ASSERT_TRUE(p.status.ok()) << p.status.message();
  ASSERT_EQ(p.vertices.size(), 3u);
  const RasterVertex& a = p.vertices[0];
  EXPECT_EQ(a.x, 384);
  EXPECT_EQ(a.y, 576);
  EXPECT_EQ(a.z.raw(), 1 << 29);
  EXPECT_EQ(a.r, 65280);
  EXPECT_EQ(a.g, 32768);
  EXPECT_EQ(a.b, 128);
  const RasterVertex& b = p.vertices[1];
  EXPECT_EQ(b.x, 2560);
  EXPECT_EQ(b.y, 0);
  EXPECT_EQ(b.z.raw(), 1 << 30);
  const RasterVertex& c = p.vertices[2];
  EXPECT_EQ(c.x, 0);  // 0.5 subpixel, a tie, to even
  EXPECT_EQ(c.y, 2);  // 1.5 subpixels, a tie, to even
  EXPECT_EQ(c.r, 256);
  EXPECT_EQ(c.g, 512);
  EXPECT_EQ(c.b, 768);
}

TEST(TriangleList, TheLongFormCarriesWAndTextureCoordinates) {
  std::istringstream in(
      "1 2 0.5 2.5 255 0 0 0.25 1.5   10 0 1 1 0 255 0 -0.125 0.0000000004656612873077392578125"
      "   0 10 0 0.0000152587890625 0 0 255 1 0\n");
  TriangleList list;
  const Result s = parse_triangle_list(in, "long.tris", 8, &list);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(list.vertices.size(), 3u);
  ASSERT_EQ(list.extras.size(), 3u);
  EXPECT_EQ(list.vertices[0].x, 256);
  EXPECT_EQ(list.vertices[0].r, 65280);
  EXPECT_EQ(list.vertices[1].g, 65280);
  EXPECT_EQ(list.extras[0].w, 5 << 15);           // 2.5 in Q16.16
  EXPECT_EQ(list.extras[0].u, int64_t{1} << 29);  // 0.25 in units of 2^-31
  EXPECT_EQ(list.extras[0].v, int64_t{3} << 30);
  EXPECT_EQ(list.extras[1].u, -(int64_t{1} << 28));
  EXPECT_EQ(list.extras[1].v, 1);  // 2^-31 exactly
  EXPECT_EQ(list.extras[2].w, 1);  // 2^-16, the smallest w
  // The texel coordinate: u * side to 2^-16, half to even.
  int32_t t = 0;
  ASSERT_TRUE(texel_coordinate(int64_t{1} << 29, 8, &t).ok());
  EXPECT_EQ(t, 2 << 16);  // 0.25 of 8 texels
  ASSERT_TRUE(texel_coordinate(int64_t{1} << 14, 1, &t).ok());
  EXPECT_EQ(t, 0);  // half of 2^-16: a tie, to even
  ASSERT_TRUE(texel_coordinate(int64_t{3} << 14, 1, &t).ok());
  EXPECT_EQ(t, 2);  // one and a half: to even
  ASSERT_TRUE(texel_coordinate(-(int64_t{1} << 14), 1, &t).ok());
  EXPECT_EQ(t, 0);
  EXPECT_FALSE(texel_coordinate(int64_t{4096} << 31, 8, &t).ok());  // 32768 texels
  ASSERT_TRUE(texel_coordinate((int64_t{4096} << 31) - (int64_t{1} << 16), 8, &t).ok());
}

TEST(TriangleList, OneFormPerListAndAPositiveW) {
  const std::string short_line = "0 0 0 0 0 0  1 0 0 0 0 0  0 1 0 0 0 0\n";
  const std::string long_line = "0 0 0 1 0 0 0 0 0  1 0 0 1 0 0 0 0 0  0 1 0 1 0 0 0 0 0\n";
  Parsed p = parse(short_line + long_line);
  EXPECT_FALSE(p.status.ok());
  EXPECT_EQ(
      p.status.message(),
      "scene.tris:2: a line of 27 numbers, but line 1 has 18: a list holds lines of one form");
  p = parse("0 0 0 0 0 0 0 0 0  1 0 0 1 0 0 0 0 0  0 1 0 1 0 0 0 0 0\n");
  EXPECT_FALSE(p.status.ok());
  EXPECT_NE(p.status.message().find("v0.w = '0': w must be positive"), std::string::npos)
      << p.status.message();
  p = parse("0 0 0 0.00000762939453125 0 0 0 0 0  1 0 0 1 0 0 0 0 0  0 1 0 1 0 0 0 0 0\n");
  EXPECT_FALSE(p.status.ok()) << "2^-17 rounds to w = 0";
  p = parse("0 0 0 1 0 0 0 0 0  1 0 0 1 0 0 0 0 0  0 1 0 1 0 0 0 0\n");
  EXPECT_EQ(
      p.status.message(),
      "scene.tris:1: expected 18 numbers (3 vertices of x y z r g b), 21 (3 of x y z r g b a) "
      "or 27 (3 of x y z w r g b u v), found 26");
}

TEST(TriangleList, NegativePositionsAndOtherSubpixelBits) {
  Parsed p = parse(line_with_x("-0.005859375"));
  ASSERT_TRUE(p.status.ok()) << p.status.message();
  EXPECT_EQ(p.vertices[0].x, -2);
  p = parse(line_with_x("-2048"));
  ASSERT_TRUE(p.status.ok()) << p.status.message();
  EXPECT_EQ(p.vertices[0].x, -2048 * 256);
  p = parse(line_with_x("0.09375"), 4);  // 1.5 / 16 px -> 2
  ASSERT_TRUE(p.status.ok()) << p.status.message();
  EXPECT_EQ(p.vertices[0].x, 2);
  EXPECT_EQ(p.vertices[1].x, 16);
}

TEST(TriangleList, CommentsBlankLinesTabsAndCrlf) {
  const std::string text = "# a scene\n\n   \t\n" + std::string(kValidLine) +
                           "# another comment\r\n"
                           "0\t0\t0\t0 0 0 4 0 0 0 0 0 0 4 0 0 0 0  # trailing comment\r\n";
  const Parsed p = parse(text);
  ASSERT_TRUE(p.status.ok()) << p.status.message();
  EXPECT_EQ(p.vertices.size(), 6u);
  EXPECT_EQ(p.vertices[4].x, 1024);
}

TEST(TriangleList, EmptyListIsValid) {
  const Parsed p = parse("# nothing to draw\n");
  ASSERT_TRUE(p.status.ok());
  EXPECT_TRUE(p.vertices.empty());
}

TEST(TriangleList, ExponentsAreAccepted) {
  const Parsed p = parse("1e1 2.5E-1 5e-1 2.55e2 0 0  1 0 0 0 0 0  0 1 0 0 0 0\n");
  ASSERT_TRUE(p.status.ok()) << p.status.message();
  EXPECT_EQ(p.vertices[0].x, 2560);
  EXPECT_EQ(p.vertices[0].y, 64);
  EXPECT_EQ(p.vertices[0].z.raw(), 1 << 29);
  EXPECT_EQ(p.vertices[0].r, 65280);
}

/// The message must start with "scene.tris:<line>: " and contain `what`.
void expect_error(const std::string& text, int line, const std::string& what) {
  const Parsed p = parse(text);
  ASSERT_FALSE(p.status.ok()) << text;
  const std::string prefix = "scene.tris:" + std::to_string(line) + ": ";
  EXPECT_EQ(p.status.message().rfind(prefix, 0), 0u) << p.status.message();
  EXPECT_NE(p.status.message().find(what), std::string::npos) << p.status.message();
  EXPECT_TRUE(p.vertices.empty());
}

TEST(TriangleList, WrongCountOfNumbers) {
  expect_error(
      "# c\n\n1 2 3\n", 3,
      "expected 18 numbers (3 vertices of x y z r g b), 21 (3 of x y z r g b a) or 27 (3 of x y "
      "z w r g b u v), found 3");
  expect_error(std::string(kValidLine) + "0 0 0 0 0 0 1 0 0 0 0 0 0 1 0 0 0 0 7\n", 2, "found 19");
}

TEST(TriangleList, NotANumberNamesTheField) {
  expect_error("0 0 0 0 abc 0 1 0 0 0 0 0 0 1 0 0 0 0\n", 1, "v0.g = 'abc' is not a number");
  expect_error("0 0 0 0 0 0 1 0 0 0 0 0 0 1 0 0 0 0x1\n", 1, "v2.b = '0x1' is not a number");
  expect_error("0 0 0 0 0 0 1 0 0 0 0 0 0 1,5 0 0 0 0\n", 1, "v2.y = '1,5' is not a number");
}

TEST(TriangleList, NanAndInfinity) {
  expect_error("nan 0 0 0 0 0 1 0 0 0 0 0 0 1 0 0 0 0\n", 1, "v0.x = 'nan'");
  expect_error("0 0 0 0 0 0 1 0 -inf 0 0 0 0 1 0 0 0 0\n", 1, "NaN and infinity are not allowed");
}

TEST(TriangleList, DepthOutOfRange) {
  expect_error("0 0 1.0000001 0 0 0 1 0 0 0 0 0 0 1 0 0 0 0\n", 1,
               "v0.z = '1.0000001': depth "
               "must be in [0, 1]");
  expect_error("0 0 0 0 0 0 1 0 -0.0001 0 0 0 0 1 0 0 0 0\n", 1, "v1.z");
  expect_error("0 0 0 0 0 0 1 0 0 0 0 0 0 1 2e0 0 0 0\n", 1, "v2.z");
  EXPECT_TRUE(parse("0 0 -0 0 0 0 1 0 1 0 0 0 0 1 1.000 0 0 0\n").status.ok());
}

TEST(TriangleList, ColourOutOfRange) {
  expect_error("0 0 0 255.001 0 0 1 0 0 0 0 0 0 1 0 0 0 0\n", 1,
               "v0.r = '255.001': colour channels must be in [0, 255]");
  expect_error("0 0 0 0 0 0 1 0 0 0 -1 0 0 1 0 0 0 0\n", 1, "v1.g");
  expect_error("0 0 0 0 0 0 1 0 0 0 0 1e3 0 1 0 0 0 0\n", 1, "v1.b");
}

TEST(TriangleList, GuardBand) {
  expect_error(line_with_x("2048"), 1, "v0.x = '2048' is outside the guard band");
  expect_error(line_with_x("-2048.01"), 1, "outside the guard band");
  expect_error(line_with_x("1e300"), 1, "outside the guard band");
  // 2047 + 511/512 px is a tie between 2047 + 255/256 and 2048: it rounds to even, 2048,
  // which is outside; 2047 + 255/256 itself is inside.
  expect_error(line_with_x("2047.998046875"), 1, "outside the guard band");
  const Parsed p = parse(line_with_x("2047.99609375"));
  ASSERT_TRUE(p.status.ok()) << p.status.message();
  EXPECT_EQ(p.vertices[0].x, 2048 * 256 - 1);
  expect_error("0 3000 0 0 0 0 1 0 0 0 0 0 0 1 0 0 0 0\n", 1, "v0.y");
}

TEST(TriangleList, LoadReportsMissingFiles) {
  std::vector<RasterVertex> v;
  const Result s = load_triangle_list("/nonexistent/dir/scene.tris", 8, &v);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "/nonexistent/dir/scene.tris: cannot open: No such file or directory");
}

TEST(TriangleList, LoadUsesThePathInErrors) {
  test::TempDir dir;
  const std::string path = dir.file("bad.tris");
  test::write_text(path, std::string(kValidLine) + "1 2\n");
  std::vector<RasterVertex> v;
  const Result s = load_triangle_list(path, 8, &v);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message().rfind(path + ":2: ", 0), 0u) << s.message();
  EXPECT_TRUE(v.empty());
}

TEST(TriangleList, RejectsBadSubpixelBits) {
  EXPECT_FALSE(parse(kValidLine, 3).status.ok());
  EXPECT_FALSE(parse(kValidLine, 9).status.ok());
}

TEST(TriangleList, LinesAreBoundedAndNamed) {
  // A valid line padded with blanks to exactly the limit is read; one byte more is an error
  // naming the line, found without reading the rest of it.
  std::string line = kValidLine;
  line.pop_back();
  line.append(kMaxTriangleListLineBytes - line.size(), ' ');
  Parsed p = parse("# first\n" + line + "\n");
  ASSERT_TRUE(p.status.ok()) << p.status.message();
  EXPECT_EQ(p.vertices.size(), 3u);
  p = parse("# first\n" + line + " \n" + kValidLine);
  EXPECT_FALSE(p.status.ok());
  EXPECT_EQ(p.status.message(),
            "scene.tris:2: the line is longer than 4096 bytes, the limit of a "
            "triangle list line");
  EXPECT_TRUE(p.vertices.empty());
  // A comment counts too: the limit is on the bytes of a line.
  p = parse(kValidLine + std::string("#") + std::string(5000, 'x'));
  EXPECT_EQ(p.status.message(),
            "scene.tris:2: the line is longer than 4096 bytes, the limit of a "
            "triangle list line");
}

TEST(TriangleList, LoadStreamsTheFile) {
  test::TempDir dir;
  std::string text;
  for (int i = 0; i < 1000; ++i) {
    text += kValidLine;
  }
  test::write_text(dir.file("a.tris"), text + std::string(1 << 20, 'x'));
  std::vector<RasterVertex> v;
  Result s = load_triangle_list(dir.file("a.tris"), 8, &v);
  EXPECT_EQ(s.message(), dir.file("a.tris") +
                             ":1001: the line is longer than 4096 bytes, the limit of a triangle "
                             "list line");
  EXPECT_TRUE(v.empty());
  test::write_text(dir.file("a.tris"), text);
  s = load_triangle_list(dir.file("a.tris"), 8, &v);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(v.size(), 3000u);
}

}  // namespace
}  // namespace fxr::tools

namespace fxr::tools {
namespace {

TEST(TriangleList, TheAlphaFormCarriesEightBitAlphaRoundedHalfToEven) {
  // a * 255: 0.5 -> 127.5 -> 128 (even), 0.3 -> 76.5 -> 76 (even), 0.1 -> 25.5 -> 26 (even),
  // 0.30000000000000000000001 -> just above 76.5 -> 77, 1 -> 255, 0 -> 0, 2e-3 -> 0.51 -> 1.
  std::istringstream in(
      "0 0 0.5 10 20 30 0.5  4 0 0.5 0 0 0 0.3  0 4 0.5 0 0 0 1\n"
      "0 0 0.5 0 0 0 0  4 0 0.5 0 0 0 0.1  0 4 0.5 0 0 0 0.30000000000000000000001\n"
      "0 0 0.5 0 0 0 2e-3  4 0 0.5 0 0 0 1.0  0 4 0.5 0 0 0 .25\n");
  TriangleList list;
  const Result s = parse_triangle_list(in, "scene.tris", 8, &list);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(list.vertices.size(), 9u);
  EXPECT_TRUE(list.extras.empty());
  EXPECT_EQ(list.alpha, (std::vector<uint8_t>{128, 76, 255, 0, 26, 77, 1, 255, 64}));
  EXPECT_EQ(list.vertices[0].r, 10 * 256);
  EXPECT_EQ(list.vertices[0].b, 30 * 256);
}

TEST(TriangleList, AlphaOutsideZeroToOneIsAnError) {
  expect_error("0 0 0 0 0 0 -0.1  1 0 0 0 0 0 1  0 1 0 0 0 0 1\n", 1,
               "v0.a = '-0.1': alpha must be in [0, 1]");
  expect_error("0 0 0 0 0 0 1  1 0 0 0 0 0 1.001  0 1 0 0 0 0 1\n", 1,
               "v1.a = '1.001': alpha must be in [0, 1]");
  expect_error("0 0 0 0 0 0 1  1 0 0 0 0 0 1  0 1 0 0 0 0 nan\n", 1,
               "v2.a = 'nan': NaN and infinity are not allowed");
  expect_error("0 0 0 0 0 0 1  1 0 0 0 0 0 1  0 1 0 0 0 0 x\n", 1, "v2.a = 'x' is not a number");
  expect_error("0 0 0 0 0 0 0." + std::string(70, '1') + "  1 0 0 0 0 0 1  0 1 0 0 0 0 1\n", 1,
               "alpha takes at most 64 digits after the point");
  const std::string plain = "0 0 0 0 0 0  1 0 0 0 0 0  0 1 0 0 0 0\n";
  expect_error(plain + "0 0 0 0 0 0 1  1 0 0 0 0 0 1  0 1 0 0 0 0 1\n", 2,
               "a line of 21 numbers, but line 1 has 18");
}

TEST(TriangleList, ParseAlphaOfAnOption) {
  uint8_t a = 0;
  ASSERT_TRUE(parse_alpha("0.5", "--alpha-test", &a).ok());
  EXPECT_EQ(a, 128);
  ASSERT_TRUE(parse_alpha("1", "--alpha-test", &a).ok());
  EXPECT_EQ(a, 255);
  for (const char* bad : {"-1", "1.5", "nan", "inf", "", "half"}) {
    const Result s = parse_alpha(bad, "--alpha-test", &a);
    EXPECT_EQ(s.message(),
              std::string("--alpha-test must be a number in [0, 1], got '") + bad + "'");
  }
}

}  // namespace
}  // namespace fxr::tools
