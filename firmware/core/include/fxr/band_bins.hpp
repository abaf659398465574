// Band bins: a frame's triangles sorted to the bands they can touch, once per frame after
// the vertex stage, so that each band walks only its own triangles instead of the whole
// mesh (draw_shaded_mesh's band loop tests every triangle against every band).
//
// bin_mesh_triangles takes the vertex stage's output (place_vertices or shade_vertices)
// and the band layout the band driver will use (bands of band_rows rows from row 0), and
// gives each triangle its first and last band from its snapped vertices' y: the bands in
// which misses_rows (mesh_pipeline.hpp) would not skip it, so the same triangles reach
// setup in the same order. A triangle to be clipped goes into every band (as today, it is
// not tested); one outside a plane of the view volume, or with an index out of range, into
// none. A counting sort then writes the triangle indices band by band into one caller array
// (2 bytes an entry; a triangle in k bands appears k times, ascending within a band) with
// band_count + 1 offsets. draw_binned_mesh draws a band from its slice; the bytes and the
// counts are draw_shaded_mesh's.
//
// When the caller's RAM is too small (entries or offsets), the mesh has more than 65536
// triangles or more bands than the offsets can take, the mesh is left unbinned and
// draw_binned_mesh takes draw_shaded_mesh's walk of the whole mesh: never wrong, only slower.
//
// Freestanding: no heap, no libc, no floating point, no exceptions.
#ifndef FXR_BAND_BINS_HPP
#define FXR_BAND_BINS_HPP

#include <stdint.h>

#include "fxr/mesh_pipeline.hpp"
#include "fxr/render_target.hpp"

namespace fxr {

/// Caller-owned RAM for the bins of one frame (all its meshes). bin_mesh_triangles takes
/// what each mesh needs of entries and offsets from the front and advances the pointers.
/// `ranges` (optional) is scratch for one mesh at a time: with one per triangle (and at most
/// 256 bands) the binning keeps each triangle's bands from its count pass for its fill pass
/// instead of working them out again.
struct BandBinStorage {
  uint16_t* entries = nullptr;  ///< triangle indices, band by band
  uint32_t entry_capacity = 0;
  uint32_t* offsets = nullptr;  ///< band_count + 1 per binned mesh
  uint32_t offset_capacity = 0;
  uint16_t* ranges = nullptr;  ///< scratch: first band | last band << 8, per triangle
  uint32_t range_capacity = 0;
};

/// One mesh draw's bins: band b (frame rows [b * band_rows, (b + 1) * band_rows)) draws the
/// triangles entries[offsets[b]] .. entries[offsets[b + 1] - 1]. offsets == nullptr: not
/// binned (draw_binned_mesh walks the whole mesh).
struct MeshBands {
  const uint16_t* entries = nullptr;
  const uint32_t* offsets = nullptr;
  int32_t band_rows = 0;
  int32_t frame_height = 0;

  bool binned() const { return offsets != nullptr; }
  int32_t band_count() const { return (frame_height + band_rows - 1) / band_rows; }
  /// Entries of all bands (the RAM the mesh took: 2 bytes each).
  uint32_t entry_count() const { return binned() ? offsets[band_count()] : 0; }
};

namespace pipeline {

/// The bands [*first, *last] (frame rows in bands of band_rows) in which a triangle of
/// snapped y0, y1, y2 (subpixels) is not skipped by misses_rows: band k meets it when its
/// first pixel centre is at most the highest y and its last centre at least the lowest.
/// False when no band does (*first > *last).
template <int S>
[[gnu::always_inline]] inline bool band_range(int32_t y0, int32_t y1, int32_t y2, int32_t band_rows,
                                              int32_t frame_height, int32_t band_count,
                                              int32_t* first, int32_t* last) {
  const int32_t lo = y0 < y1 ? (y0 < y2 ? y0 : y2) : (y1 < y2 ? y1 : y2);
  const int32_t hi = y0 > y1 ? (y0 > y2 ? y0 : y2) : (y1 > y2 ? y1 : y2);
  const int32_t half = int32_t{1} << (S - 1);
  // The first row whose centre is >= lo and the last whose centre is <= hi (they may cross:
  // then the bands in between still pass misses_rows, whose test is on the band's ends).
  // Inside the guard band |y| < 2^(11+S): no overflow; the shifts floor.
  const int32_t row_lo = (lo - half + (int32_t{1} << S) - 1) >> S;
  const int32_t row_hi = (hi - half) >> S;
  if (row_lo > frame_height - 1 || row_hi < 0) {
    return false;
  }
  *first = row_lo <= 0 ? 0 : row_lo / band_rows;
  const int32_t k = row_hi / band_rows;
  *last = k < band_count - 1 ? k : band_count - 1;
  return *first <= *last;
}

/// bin_mesh_triangles' decision for triangle t: false when no band draws it, else its bands.
template <int S>
[[gnu::always_inline]] inline bool triangle_bands(const uint16_t* indices, uint32_t vertex_count,
                                                  const ShadedVertex* shaded, uint32_t t,
                                                  int32_t band_rows, int32_t frame_height,
                                                  int32_t band_count, int32_t* first,
                                                  int32_t* last) {
  const uint32_t first_index = 3 * t;
  const uint32_t i0 = indices[first_index];
  const uint32_t i1 = indices[first_index + 1];
  const uint32_t i2 = indices[first_index + 2];
  if (i0 >= vertex_count || i1 >= vertex_count || i2 >= vertex_count) {
    return false;  // draws nothing in any band
  }
  const ShadedVertex& a = shaded[i0];
  const ShadedVertex& b = shaded[i1];
  const ShadedVertex& c = shaded[i2];
  if ((a.outcode & b.outcode & c.outcode) != 0) {
    return false;  // all three outside the same plane: rejected in every band
  }
  if (((a.outcode | b.outcode | c.outcode) & kClipMustClip) != 0) {
    *first = 0;  // clipped in each band, untested: every band
    *last = band_count - 1;
    return true;
  }
  return band_range<S>(a.screen.y, b.screen.y, c.screen.y, band_rows, frame_height, band_count,
                       first, last);
}

}  // namespace pipeline

/// Bin the mesh's triangles to bands of `band_rows` rows of a frame `frame_height` rows high,
/// from the vertex stage's output `shaded` (its outcodes and snapped y; vertices need not be
/// finished). Takes band_count + 1 offsets and one entry per (triangle, band) pair from
/// `storage`, or nothing, returning unbinned bands, when they do not fit.
/// Cost: two walks of the triangles (count, then fill; the fill reads storage->ranges when
/// given) and one of the bands.
template <int S = kDefaultSubpixelBits>
MeshBands bin_mesh_triangles(const MeshView& mesh, const ShadedVertex* shaded, int32_t frame_height,
                             int32_t band_rows, BandBinStorage* storage) {
  MeshBands out;
  if (band_rows <= 0 || frame_height <= 0 || frame_height > kMaxFrameSide ||
      mesh.triangle_count > 65536u || storage == nullptr || storage->offsets == nullptr) {
    return out;
  }
  const int32_t band_count = (frame_height + band_rows - 1) / band_rows;
  const uint32_t offset_count = static_cast<uint32_t>(band_count) + 1u;
  if (offset_count > storage->offset_capacity) {
    return out;
  }
  const uint16_t* const indices = mesh.indices;
  const uint32_t vertex_count = mesh.vertex_count;
  const uint32_t triangle_count = mesh.triangle_count;
  uint32_t* const offsets = storage->offsets;
  for (uint32_t b = 0; b < offset_count; ++b) {
    offsets[b] = 0;
  }
  uint16_t* const ranges =
      storage->ranges != nullptr && storage->range_capacity >= triangle_count && band_count <= 256
          ? storage->ranges
          : nullptr;
  // Count: +1 at the first band, -1 after the last (mod 2^32).
  for (uint32_t t = 0; t < triangle_count; ++t) {
    int32_t first = 0;
    int32_t last = 0;
    const bool drawn = pipeline::triangle_bands<S>(indices, vertex_count, shaded, t, band_rows,
                                                   frame_height, band_count, &first, &last);
    if (drawn) {
      ++offsets[first];
      --offsets[last + 1];
    }
    if (ranges != nullptr) {  // no band: first 255 > last 0
      ranges[t] = drawn ? static_cast<uint16_t>(first | (last << 8)) : uint16_t{0x00FF};
    }
  }
  // offsets[b + 1] = where band b starts (offsets[0] = 0); the fill moves each to its end.
  uint32_t per_band = 0;
  uint32_t start = 0;
  uint32_t delta = offsets[0];
  offsets[0] = 0;
  for (uint32_t b = 0; b + 1 < offset_count; ++b) {
    per_band += delta;
    delta = offsets[b + 1];
    offsets[b + 1] = start;
    start += per_band;
  }
  if (start > storage->entry_capacity || (start > 0 && storage->entries == nullptr)) {
    return out;  // unbinned; the offsets stay free for the next mesh
  }
  uint16_t* const entries = storage->entries;
  for (uint32_t t = 0; t < triangle_count; ++t) {
    int32_t first = 0;
    int32_t last = -1;
    if (ranges != nullptr) {
      first = ranges[t] & 0xFF;
      last = ranges[t] >> 8;
    } else if (!pipeline::triangle_bands<S>(indices, vertex_count, shaded, t, band_rows,
                                            frame_height, band_count, &first, &last)) {
      continue;
    }
    for (int32_t b = first; b <= last; ++b) {
      entries[offsets[b + 1]++] = static_cast<uint16_t>(t);
    }
  }
  out.entries = entries;
  out.offsets = offsets;
  out.band_rows = band_rows;
  out.frame_height = frame_height;
  storage->entries += start;
  storage->entry_capacity -= start;
  storage->offsets += offset_count;
  storage->offset_capacity -= offset_count;
  return out;
}

/// draw_shaded_mesh into the target from the mesh's bins: when the target is one of the
/// bands they were made for (same frame height, band_y0 a multiple of band_rows, the band
/// driver's rows), only that band's triangles; otherwise (or unbinned) the whole mesh. The
/// same bytes and counts as draw_shaded_mesh.
template <int S = kDefaultSubpixelBits, class Format, class Depth>
void draw_binned_mesh(const RenderTarget<Format, Depth>& target, const RasterState& base_state,
                      const MeshView& mesh, const MeshDraw& draw, const Viewport& vp,
                      ShadedVertex* shaded, const MeshBands& bands, RasterStats* stats = nullptr) {
  const int32_t rows = bands.band_rows;
  if (bands.binned() && target.frame_height == bands.frame_height && target.band_y0 >= 0 &&
      target.band_y0 < bands.frame_height && target.band_y0 % rows == 0 &&
      target.band_rows == (bands.frame_height - target.band_y0 < rows
                               ? bands.frame_height - target.band_y0
                               : rows)) {
    const uint32_t b = static_cast<uint32_t>(target.band_y0 / rows);
    pipeline::draw_mesh_triangles<S, false, Format, Depth, true>(
        target, base_state, mesh, draw, vp, shaded, stats, bands.entries + bands.offsets[b],
        bands.offsets[b + 1] - bands.offsets[b]);
    return;
  }
  draw_shaded_mesh<S>(target, base_state, mesh, draw, vp, shaded, stats);
}

}  // namespace fxr

#endif  // FXR_BAND_BINS_HPP
