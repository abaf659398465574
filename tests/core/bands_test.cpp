// Band rendering (contract rule 8): a scene of many overlapping random triangles with LESS on
// D16, rendered whole and band by band at band heights 1, 2, 3, 5, 7, 13, 16, 240 and the whole
// height, gives byte-identical colour planes and depth buffers in every output format —
// including the dithered ones, whose pattern is keyed to window coordinates — and identical
// YCgCo 4:2:0 planes when the Ycgco420Encoder is fed RGB888 rows band by band.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "raster_test_support.hpp"

namespace fxr_test {
namespace {

using fxr::ByteOrder;
using fxr::DepthD16;

constexpr int32_t kWidth = 67;  // odd: Gray4's last byte holds one pixel, 4:2:0 an odd column
constexpr int32_t kHeight = 250;
constexpr int32_t kBandHeights[] = {1, 2, 3, 5, 7, 13, 16, 240, kHeight};
const fxr::Rgb8 kClear{20, 40, 60};

/// The scene as consecutive vertex triples (the layout draw_triangles takes).
const std::vector<RasterVertex>& scene() {
  static const std::vector<RasterVertex> vertices = [] {
    Rng rng(501);
    const Shape shapes[] = {Shape::kTiny,      Shape::kMedium,     Shape::kMedium,
                            Shape::kLarge,     Shape::kHuge,       Shape::kSliver,
                            Shape::kOnCentres, Shape::kRightAngle, Shape::kLongSliver};
    std::vector<RasterVertex> v;
    for (int i = 0; i < 150; ++i) {
      const Tri t = random_triangle<8>(rng, shapes[i % 9], kWidth, kHeight);
      v.insert(v.end(), t.v, t.v + 3);
    }
    return v;
  }();
  return vertices;
}

uint32_t scene_triangles() { return static_cast<uint32_t>(scene().size() / 3); }

/// Planes and depth of a whole frame, assembled from bands when needed.
struct FrameBytes {
  std::vector<uint8_t> plane[3];
  std::vector<uint16_t> depth;
  fxr::RasterStats stats;
};

template <class Format>
FrameBytes render_whole() {
  Surface<Format, DepthD16> s(kWidth, kHeight);
  fxr::clear_target(s.target(), kClear);
  FrameBytes f;
  fxr::draw_triangles<8>(s.target(), fxr::RasterState{}, scene().data(), scene_triangles(),
                         &f.stats);
  for (int p = 0; p < Format::kPlanes; ++p) {
    f.plane[p] = s.plane(p);
  }
  f.depth = s.depth();
  return f;
}

template <class Format>
FrameBytes render_in_bands(int32_t band_height) {
  FrameBytes f;
  for (int p = 0; p < Format::kPlanes; ++p) {
    f.plane[p].reserve(static_cast<size_t>(Format::row_bytes(kWidth, p)) * kHeight);
  }
  for (int32_t y0 = 0; y0 < kHeight; y0 += band_height) {
    const int32_t rows = std::min(band_height, kHeight - y0);
    Surface<Format, DepthD16> band(kWidth, kHeight, y0, rows);
    fxr::clear_target(band.target(), kClear);
    fxr::draw_triangles<8>(band.target(), fxr::RasterState{}, scene().data(), scene_triangles(),
                           &f.stats);
    for (int p = 0; p < Format::kPlanes; ++p) {
      f.plane[p].insert(f.plane[p].end(), band.plane(p).begin(), band.plane(p).end());
    }
    f.depth.insert(f.depth.end(), band.depth().begin(), band.depth().end());
  }
  return f;
}

/// Byte-compares two buffers; on a difference names the first offset, its row and the bytes.
template <class T>
::testing::AssertionResult SameBytes(const std::vector<T>& whole, const std::vector<T>& banded,
                                     size_t row_elems, const std::string& what) {
  if (whole.size() != banded.size()) {
    return ::testing::AssertionFailure()
           << what << ": sizes " << whole.size() << " vs " << banded.size();
  }
  const auto diff = std::mismatch(whole.begin(), whole.end(), banded.begin());
  if (diff.first == whole.end()) {
    return ::testing::AssertionSuccess();
  }
  const size_t at = static_cast<size_t>(diff.first - whole.begin());
  const size_t count = static_cast<size_t>(
      std::inner_product(whole.begin(), whole.end(), banded.begin(), size_t{0}, std::plus<>(),
                         [](T a, T b) { return a != b ? size_t{1} : size_t{0}; }));
  return ::testing::AssertionFailure()
         << what << ": first difference at element offset " << at << " (row " << at / row_elems
         << ", element " << at % row_elems << " of the row): whole frame " << +*diff.first
         << ", banded " << +*diff.second << "; " << count << " elements differ";
}

template <class Format>
class Bands : public ::testing::Test {};

using AllFormats = ::testing::Types<
    fxr::FormatRgb565<ByteOrder::kNative, false>, fxr::FormatRgb565<ByteOrder::kNative, true>,
    fxr::FormatRgb565<ByteOrder::kBigEndian, false>, fxr::FormatRgb565<ByteOrder::kBigEndian, true>,
    fxr::FormatRgb666<false>, fxr::FormatRgb666<true>, fxr::FormatRgb888, fxr::FormatXrgb8888,
    fxr::FormatGray8, fxr::FormatGray4<false>, fxr::FormatGray4<true>, fxr::FormatYcgco444,
    fxr::FormatYcgcoRe444, fxr::FormatYcgcoRo444>;

TYPED_TEST_SUITE(Bands, AllFormats);

TYPED_TEST(Bands, EveryBandHeightGivesTheWholeFramesBytes) {
  using Format = TypeParam;
  const FrameBytes whole = render_whole<Format>();
  ASSERT_GT(whole.stats.written, 5000u) << "the scene should draw a good number of pixels";
  ASSERT_GT(whole.stats.fragments, whole.stats.written) << "and hide some behind others";
  for (const int32_t bh : kBandHeights) {
    const FrameBytes banded = render_in_bands<Format>(bh);
    for (int p = 0; p < Format::kPlanes; ++p) {
      std::ostringstream what;
      what << "band height " << bh << ", plane " << p;
      EXPECT_TRUE(
          SameBytes(whole.plane[p], banded.plane[p], Format::row_bytes(kWidth, p), what.str()));
    }
    EXPECT_TRUE(SameBytes(whole.depth, banded.depth, kWidth,
                          "band height " + std::to_string(bh) + ", D16"));
    EXPECT_EQ(banded.stats.fragments, whole.stats.fragments) << "band height " << bh;
    EXPECT_EQ(banded.stats.written, whole.stats.written) << "band height " << bh;
  }
}

struct Planes420 {
  std::vector<uint8_t> y;
  std::vector<uint8_t> cg;
  std::vector<uint8_t> co;
};

/// RGB888 rows of the frame, rendered whole (band_height = kHeight) or in bands, fed to the
/// 4:2:0 encoder as each band completes.
Planes420 encode_420(int32_t band_height) {
  const int32_t cw = (kWidth + 1) / 2;
  const int32_t ch = (kHeight + 1) / 2;
  Planes420 out{std::vector<uint8_t>(static_cast<size_t>(kWidth * kHeight)),
                std::vector<uint8_t>(static_cast<size_t>(cw * ch)),
                std::vector<uint8_t>(static_cast<size_t>(cw * ch))};
  std::vector<uint8_t> pending(3 * kWidth);
  fxr::Ycgco420Encoder enc(
      fxr::Ycgco420Planes{out.y.data(), out.cg.data(), out.co.data(), static_cast<uint32_t>(kWidth),
                          static_cast<uint32_t>(cw)},
      kWidth, kHeight, pending.data());
  for (int32_t y0 = 0; y0 < kHeight; y0 += band_height) {
    const int32_t rows = std::min(band_height, kHeight - y0);
    Surface<fxr::FormatRgb888, DepthD16> band(kWidth, kHeight, y0, rows);
    fxr::clear_target(band.target(), kClear);
    fxr::draw_triangles<8>(band.target(), fxr::RasterState{}, scene().data(), scene_triangles());
    for (int32_t y = y0; y < y0 + rows; ++y) {
      EXPECT_TRUE(enc.push_row(y, band.row(0, y))) << "row " << y;
    }
  }
  return out;
}

TEST(Ycgco420Bands, EncoderFedFromRgb888BandsGivesTheWholeFramesPlanes) {
  const Planes420 whole = encode_420(kHeight);
  const int32_t cw = (kWidth + 1) / 2;
  // The whole-frame planes follow the definition: Y is Gray8's value of each pixel.
  const FrameBytes gray = render_whole<fxr::FormatGray8>();
  EXPECT_TRUE(SameBytes(gray.plane[0], whole.y, kWidth, "4:2:0 Y vs Gray8"));
  for (const int32_t bh : kBandHeights) {
    const Planes420 banded = encode_420(bh);
    const std::string tag = "band height " + std::to_string(bh);
    EXPECT_TRUE(SameBytes(whole.y, banded.y, kWidth, tag + ", Y"));
    EXPECT_TRUE(SameBytes(whole.cg, banded.cg, cw, tag + ", Cg"));
    EXPECT_TRUE(SameBytes(whole.co, banded.co, cw, tag + ", Co"));
  }
}

/// clear_target into one buffer layout: planes at `offset` bytes into their buffers, rows
/// `pad` bytes longer than the pixels (filled with a canary that must survive), a band of
/// `rows` rows at window row y0; compared with every pixel stored through the format.
template <class Format, class Depth>
void expect_clear_equals_pixel_stores(int32_t width, int32_t y0, int32_t rows, uint32_t offset,
                                      uint32_t pad) {
  constexpr uint8_t kCanary = 0x5A;
  const fxr::Rgb8 colour{201, 87, 14};
  std::vector<uint8_t> planes[3];
  std::vector<uint8_t> expected[3];
  fxr::RenderTarget<Format, Depth> cleared;
  fxr::RenderTarget<Format, Depth> stored;
  for (auto* t : {&cleared, &stored}) {
    t->frame_width = width;
    t->frame_height = y0 + rows;
    t->band_y0 = y0;
    t->band_rows = rows;
  }
  for (int p = 0; p < Format::kPlanes; ++p) {
    const uint32_t stride = Format::row_bytes(width, p) + pad;
    planes[p].assign(offset + size_t{stride} * rows, kCanary);
    expected[p].assign(planes[p].size(), kCanary);
    cleared.plane[p] = planes[p].data() + offset;
    stored.plane[p] = expected[p].data() + offset;
    cleared.plane_stride[p] = stored.plane_stride[p] = stride;
  }
  std::vector<typename Depth::value_type> depth(size_t(width) * rows + 3, 7);
  cleared.depth = depth.data() + 1;  // never 4-byte aligned for D16 when the vector is
  std::vector<typename Depth::value_type> no_depth(size_t(width) * rows, 0);
  stored.depth = no_depth.data();
  fxr::clear_target(cleared, colour, 0xABCDu);
  for (int32_t row = 0; row < rows; ++row) {
    const fxr::PlaneRows r = stored.rows_at(row);
    for (int32_t x = 0; x < width; ++x) {
      Format::store(r, x, y0 + row, colour.r, colour.g, colour.b);
    }
    if (Format::row_bytes(width + 1, 0) == Format::row_bytes(width, 0)) {
      Format::store(r, width, y0 + row, colour.r, colour.g, colour.b);  // Gray4's pad pixel
    }
  }
  const std::string what = "width " + std::to_string(width) + " band " + std::to_string(y0) + "+" +
                           std::to_string(rows) + " offset " + std::to_string(offset) + " pad " +
                           std::to_string(pad);
  for (int p = 0; p < Format::kPlanes; ++p) {
    const auto diff = std::mismatch(planes[p].begin(), planes[p].end(), expected[p].begin());
    EXPECT_TRUE(diff.first == planes[p].end())
        << what << ": plane " << p << " differs first at byte " << (diff.first - planes[p].begin())
        << ", " << int{*diff.first} << " instead of " << int{*diff.second};
  }
  if constexpr (Depth::kEnabled) {
    const size_t n = size_t(width) * rows;
    const size_t wrong = static_cast<size_t>(std::count_if(depth.begin() + 1,
                                                           depth.begin() + 1 + static_cast<long>(n),
                                                           [](auto d) { return d != 0xABCDu; }));
    EXPECT_EQ(wrong, 0u) << what << ": depth values not cleared";
    EXPECT_EQ(depth.front(), 7u) << what << ": depth before the band";
    EXPECT_EQ(depth[n + 1], 7u) << what << ": depth after the band";
  }
}

TEST(ClearTarget, RepeatedBlockEqualsTheForwardCopyForAnyBlock) {
  // A block of 32 distinct bytes, so a wrong index into it shows; lengths around whole
  // blocks, at word-aligned and unaligned starts.
  for (const uint32_t offset : {0u, 1u, 4u}) {
    for (const uint32_t n : {0u, 1u, 31u, 32u, 33u, 95u, 100u, 640u}) {
      std::vector<uint8_t> got(offset + 32 + n + 8, 0xEE);
      for (uint32_t i = 0; i < 32; ++i) {
        got[offset + i] = static_cast<uint8_t>(3 * i + 1);
      }
      std::vector<uint8_t> want = got;
      for (uint32_t i = 0; i < n; ++i) {
        want[offset + 32 + i] = want[offset + i];  // the forward copy, byte by byte
      }
      fxr::detail::repeat_block(got.data() + offset, n);
      const auto diff = std::mismatch(got.begin(), got.end(), want.begin());
      EXPECT_TRUE(diff.first == got.end())
          << "offset " << offset << " n " << n << ": differs first at byte "
          << (diff.first - got.begin()) << ", " << int{*diff.first} << " instead of "
          << int{*diff.second};
    }
  }
  std::vector<uint8_t> row(96);
  for (uint32_t i = 0; i < row.size(); ++i) {
    row[i] = static_cast<uint8_t>(i % 32);
  }
  EXPECT_TRUE(fxr::detail::repeats_first_block(row.data(), 96));
  row[95] = 0;
  EXPECT_FALSE(fxr::detail::repeats_first_block(row.data(), 96)) << "last byte";
  row[95] = 31;
  row[40] = 0;
  EXPECT_FALSE(fxr::detail::repeats_first_block(row.data(), 96)) << "a middle byte";
}

TEST(ClearTarget, EveryLayoutEqualsStoringEachPixel) {
  // Widths from one pixel (rows shorter than one 32-byte block) to a panel's, some rows
  // whole 32-byte blocks (the clear then repeats one block); bands of one
  // row to many; planes word-aligned or not; rows adjacent or padded (the padding must keep
  // its bytes: it may belong to a wider framebuffer).
  for (const int32_t width : {1, 2, 3, 7, 16, 17, 48, 64, 320}) {
    for (const int32_t rows : {1, 2, 8, 9, 37}) {
      for (const uint32_t offset : {0u, 1u, 2u}) {
        for (const uint32_t pad : {0u, 1u, 4u}) {
          expect_clear_equals_pixel_stores<fxr::FormatRgb565<>, fxr::DepthD16>(width, 3, rows,
                                                                               offset, pad);
          expect_clear_equals_pixel_stores<fxr::FormatRgb565<ByteOrder::kBigEndian, true>,
                                           fxr::DepthD16>(width, 5, rows, offset, pad);
          expect_clear_equals_pixel_stores<fxr::FormatRgb888, fxr::DepthD24>(width, 0, rows, offset,
                                                                             pad);
          expect_clear_equals_pixel_stores<fxr::FormatGray4<true>, fxr::DepthNone>(width, 1, rows,
                                                                                   offset, pad);
          expect_clear_equals_pixel_stores<fxr::FormatYcgco444, fxr::DepthD16>(width, 2, rows,
                                                                               offset, pad);
        }
      }
    }
  }
}

TEST(ClassifiedTriangles, DrawTheSameBytesAndCountsAsDrawTriangle) {
  // The mesh loop classifies a triangle itself and hands the area to
  // draw_classified_triangle; for every triangle classify_triangle passes, that must give
  // draw_triangle's bytes and counts (refused ones are counted by the caller, as here).
  for (const fxr::CullMode cull : {fxr::CullMode::kNone, fxr::CullMode::kCw, fxr::CullMode::kCcw}) {
    for (const fxr::ShadeModel shade : {fxr::ShadeModel::kGouraud, fxr::ShadeModel::kFlat}) {
      for (const int32_t band_height : {7, kHeight}) {
        fxr::RasterState state;
        state.cull = cull;
        state.shade = shade;
        fxr::RasterStats want;
        fxr::RasterStats got;
        int classified = 0;
        for (int32_t y0 = 0; y0 < kHeight; y0 += band_height) {
          const int32_t rows = std::min(band_height, kHeight - y0);
          Surface<fxr::FormatRgb565<>, DepthD16> expected(kWidth, kHeight, y0, rows);
          Surface<fxr::FormatRgb565<>, DepthD16> actual(kWidth, kHeight, y0, rows);
          fxr::clear_target(expected.target(), kClear);
          fxr::clear_target(actual.target(), kClear);
          for (uint32_t i = 0; i < scene_triangles(); ++i) {
            const RasterVertex* v = &scene()[size_t{3} * i];
            const fxr::TriangleResult w =
                fxr::draw_triangle<8>(expected.target(), state, v[0], v[1], v[2], &want);
            int64_t area2 = 0;
            const fxr::TriangleResult c = fxr::classify_triangle<8>(v[0], v[1], v[2], cull, &area2);
            if (c != fxr::TriangleResult::kDrawn) {
              ASSERT_EQ(c, w) << "triangle " << i << " " << describe(Tri{{v[0], v[1], v[2]}});
              fxr::draw_triangle<8>(actual.target(), state, v[0], v[1], v[2], &got);
              continue;
            }
            ++classified;
            const fxr::TriangleResult g = fxr::scan::draw_classified_triangle<8>(
                actual.target(), state, v[0], v[1], v[2], area2, &got);
            ASSERT_EQ(g, w) << "triangle " << i << " " << describe(Tri{{v[0], v[1], v[2]}});
          }
          ASSERT_EQ(actual.plane(0), expected.plane(0)) << "band " << y0 << "+" << rows;
          ASSERT_EQ(actual.depth(), expected.depth()) << "band " << y0 << "+" << rows;
        }
        const std::string what = "cull " + std::to_string(static_cast<int>(cull)) + " shade " +
                                 std::to_string(static_cast<int>(shade)) + " bands of " +
                                 std::to_string(band_height);
        EXPECT_GT(classified, 50) << what;
        EXPECT_EQ(got.drawn, want.drawn) << what;
        EXPECT_EQ(got.outside_target, want.outside_target) << what;
        EXPECT_EQ(got.culled, want.culled) << what;
        EXPECT_EQ(got.degenerate, want.degenerate) << what;
        EXPECT_EQ(got.outside_guard_band, want.outside_guard_band) << what;
        EXPECT_EQ(got.fragments, want.fragments) << what;
        EXPECT_EQ(got.written, want.written) << what;
      }
    }
  }
}

}  // namespace
}  // namespace fxr_test
