// Band rendering of an indexed mesh in a few kilobytes of RAM (contract rule 8): the same
// bytes as draw_shaded_mesh over the whole frame, without the vertex stage's 76-byte
// ShadedVertex per vertex.
//
// Pass 1, once per frame (classify_vertex_bands): per vertex only the position transform,
// the outcode and the snapped y, reduced to one byte: the bucket of rows the vertex lies in
// (kBandAll when it must be clipped). A triangle can only cover rows between its vertices'
// buckets, so per band the triangles whose bucket range misses the band are skipped after
// three byte loads, before any vertex work, and blocks of 32 triangles whose bucket range
// misses it after two (classify_triangle_blocks).
//
// Per band (draw_mesh_band): the triangles left take their snapped vertices from a small
// direct-mapped VertexCache (RasterVertex + outcode, 24 bytes a vertex); a miss runs
// shade_vertex, the vertex stage's own code, so every bit is the one shade_vertices gives.
// Triangles that need more than the snapped vertex (clipping, flat shading's face normal,
// Phong, perspective-correct colour) recompute the three full ShadedVertex on demand.
// Everything after that is draw_shaded_mesh's per-triangle sequence, unchanged.
//
// Namespace fxr::pipeline: as in mesh_pipeline.hpp, internal to the core (used by the mesh
// loops, the tools and the tests; not a stable user API).
#ifndef FXR_BANDED_MESH_HPP
#define FXR_BANDED_MESH_HPP

#include <stdint.h>

#include "fxr/band_driver.hpp"
#include "fxr/mesh_pipeline.hpp"
#include "fxr/render_target.hpp"

namespace fxr {

/// Bucket byte of a vertex that must be clipped (or has w <= 0): every band considers it.
constexpr uint8_t kBandAll = 255;
/// Buckets a frame may have (0 .. 254).
constexpr int32_t kMaxBandBuckets = 255;

/// How pass 1 grouped rows: bucket k holds frame rows [k * rows, (k + 1) * rows).
struct BandBuckets {
  int32_t rows = 0;          ///< rows per bucket, >= 1
  int32_t frame_height = 0;  ///< rows of the frame
};

/// Buckets for bands of `band_rows` rows: one per band when at most 255 bands, otherwise
/// coarser (a bucket then spans several bands; the filter stays conservative).
constexpr BandBuckets make_band_buckets(int32_t frame_height, int32_t band_rows) {
  const int32_t fewest = (frame_height + kMaxBandBuckets - 1) / kMaxBandBuckets;
  return BandBuckets{band_rows > fewest ? band_rows : (fewest > 0 ? fewest : 1), frame_height};
}

namespace pipeline {

/// Rows per bucket as pass 1 and the bands use them: at least the rows that keep bucket
/// indices in 0 .. 254, whatever BandBuckets the caller built by hand.
constexpr int32_t bucket_rows(const BandBuckets& b) {
  return make_band_buckets(b.frame_height, b.rows).rows;
}

}  // namespace pipeline

namespace detail {

/// Whether floor(id m / 2^shift) = floor(id / k) for every 16-bit id (checked one by one).
constexpr bool divides_every_id(uint32_t k, uint32_t m, int shift) {
  for (uint32_t id = 0; id <= 0xFFFFu; ++id) {
    if (((id * m) >> shift) != id / k) {
      return false;
    }
  }
  return true;
}

/// The smallest shift whose m = ceil(2^shift / k) divides every 16-bit id by k exactly
/// with a 32-bit product (m <= 65537, so id m < 2^32); -1 if none does.
constexpr int id_division_shift(uint32_t k) {
  for (int shift = 0; shift < 32; ++shift) {
    const uint64_t m = ((uint64_t{1} << shift) + k - 1) / k;
    if (m <= 65537u && divides_every_id(k, static_cast<uint32_t>(m), shift)) {
      return shift;
    }
  }
  return -1;
}

/// id mod k for ids below 2^16. ARMv6-M has no multiply-high, so GCC divides by the
/// constant k with a library call; there, where id_division_shift finds one (k = 96, the
/// boards' cache, and every power of two; not every k), one 32-bit multiply by a reciprocal
/// proved exact for every 16-bit id at compile time gives the quotient. Else the operator.
template <uint32_t k>
[[gnu::always_inline]] inline uint32_t id_mod(uint32_t id) {
#if defined(__ARM_ARCH_6M__)
  constexpr int kShift = id_division_shift(k);
  if constexpr (kShift >= 0) {
    constexpr uint32_t kM = static_cast<uint32_t>(((uint64_t{1} << kShift) + k - 1) / k);
    return id - k * ((id * kM) >> kShift);
  }
#endif
  return id % k;
}

}  // namespace detail

/// Direct-mapped cache of snapped vertices: slot = vertex id mod kEntries. Ids are the
/// mesh's vertex index plus the draw's vertex_base, so several meshes can share one cache.
template <uint32_t kEntries>
struct VertexCache {
  static_assert(kEntries >= 1 && kEntries <= 65535, "entries must fit 16-bit tags");
  static constexpr uint16_t kEmpty = 0xFFFFu;  ///< never an id: ids are at most 65534
  RasterVertex screen[kEntries];
  uint16_t outcode[kEntries];
  uint16_t tag[kEntries];
  uint32_t misses = 0;  ///< shade_vertex runs since clear() (for reports)

  /// Forget every vertex: once per frame, before its first band.
  void clear() {
    for (uint32_t i = 0; i < kEntries; ++i) {
      tag[i] = kEmpty;
    }
    misses = 0;
  }
};

/// Pass 1 for one mesh draw: bands[i] = bucket of vertex i's snapped y (clamped to the
/// frame), or kBandAll. Cost per vertex: two matrix-vector products, the outcode, one divide
/// (projection's x and z are dead code and fold away).
template <int S>
void classify_vertex_bands(const MeshView& mesh, const MeshDraw& draw, const Viewport& vp,
                           const BandBuckets& buckets, uint8_t* bands) {
  const int32_t last_row = buckets.frame_height - 1;
  const int32_t rows = pipeline::bucket_rows(buckets);
  const bool perspective = mat4_is_perspective_shaped(draw.projection);
  for (uint32_t i = 0; i < mesh.vertex_count; ++i) {
    // The first three steps of shade_vertex: the same products, so the same outcode and y.
    const Vec4 view4 = mat4_transform_point(draw.model_view, mesh.positions[i]);
    const Vec3 view{view4.x, view4.y, view4.z};
    const Vec4 clip4 = perspective ? perspective_transform_point(draw.projection, view)
                                   : mat4_transform_point(draw.projection, view);
    const ClipVertex clip{clip4.x, clip4.y, clip4.z, clip4.w, 0, 0, 0, Unit3{0, 0, 0}, view};
    const uint16_t outcode = clip_outcode(clip, vp);
    if ((outcode & kClipMustClip) != 0 || clip.w <= 0) {
      bands[i] = kBandAll;
      continue;
    }
    // Inside the guard band: |y| < 2^(11+S), so the row fits int32 and floors by shifting.
    const int32_t row = project_position<S>(clip, vp).y >> S;
    const int32_t clamped = row < 0 ? 0 : row > last_row ? last_row : row;
    bands[i] = static_cast<uint8_t>(clamped / rows);
  }
}

/// Triangles per block of classify_triangle_blocks.
constexpr uint32_t kTriangleBlock = 32;

/// Bytes classify_triangle_blocks writes for a mesh of `triangles` triangles.
constexpr uint32_t triangle_block_bytes(uint32_t triangles) {
  return 2 * ((triangles + kTriangleBlock - 1) / kTriangleBlock);
}

/// Pass 1, second half: for each block of kTriangleBlock consecutive triangles the lowest
/// and highest bucket its triangles can touch (0 and 254 when one has a vertex to clip;
/// 255 and 0, touching none, when all its indices are out of range), so a band skips whole
/// blocks. `blocks` holds triangle_block_bytes(mesh.triangle_count) bytes.
inline void classify_triangle_blocks(const MeshView& mesh, const uint8_t* vertex_buckets,
                                     uint8_t* blocks) {
  for (uint32_t first = 0; first < mesh.triangle_count; first += kTriangleBlock) {
    uint32_t lo = kBandAll;
    uint32_t hi = 0;
    const uint32_t end =
        mesh.triangle_count - first < kTriangleBlock ? mesh.triangle_count : first + kTriangleBlock;
    for (uint32_t t = first; t < end; ++t) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t i = mesh.indices[3 * t + k];
        if (i >= mesh.vertex_count) {
          continue;  // the triangle draws nothing; its other vertices widen the range harmlessly
        }
        const uint32_t b = vertex_buckets[i];
        lo = b == kBandAll ? 0 : (b < lo ? b : lo);
        hi = b == kBandAll ? kBandAll - 1 : (b > hi ? b : hi);
      }
    }
    blocks[2 * (first / kTriangleBlock)] = static_cast<uint8_t>(lo);
    blocks[2 * (first / kTriangleBlock) + 1] = static_cast<uint8_t>(hi);
  }
}

namespace pipeline {

/// A cache miss: shade_vertex into the slot. Out of line, so the hit path stays small.
template <int S, uint32_t kEntries>
__attribute__((noinline)) void refill_slot(const MeshView& mesh, const MeshDraw& draw,
                                           const Viewport& vp, const VertexStageSetup& setup,
                                           uint32_t index, uint32_t id, uint32_t slot,
                                           VertexCache<kEntries>* cache) {
  ShadedVertex sv;
  shade_vertex<S>(mesh, draw, vp, setup, index, sv);
  cache->screen[slot] = sv.screen;
  cache->outcode[slot] = sv.outcode;
  cache->tag[slot] = static_cast<uint16_t>(id);
  ++cache->misses;
}

/// The vertex's snapped position and outcode, from the cache or from shade_vertex.
template <int S, uint32_t kEntries>
inline void fetch_vertex(const MeshView& mesh, const MeshDraw& draw, const Viewport& vp,
                         const VertexStageSetup& setup, uint32_t index, uint32_t id,
                         VertexCache<kEntries>* cache, RasterVertex* screen, uint16_t* outcode) {
  const uint32_t slot = detail::id_mod<kEntries>(id);
  if (cache->tag[slot] != id) {
    refill_slot<S>(mesh, draw, vp, setup, index, id, slot, cache);
  }
  // Member by member: as one assignment GCC calls memcpy for the 20 bytes on ARMv6-M.
  const RasterVertex& cached = cache->screen[slot];
  screen->x = cached.x;
  screen->y = cached.y;
  screen->z = cached.z;
  screen->r = cached.r;
  screen->g = cached.g;
  screen->b = cached.b;
  *outcode = cache->outcode[slot];
}

}  // namespace pipeline

/// Draw the mesh's triangles that can touch the target (one band, or any row range of the
/// frame) from pass 1's vertex `bands`, its triangle `blocks` (optional: nullptr tests every
/// triangle) and the cache. The bytes are those draw_shaded_mesh writes
/// into the same target from shade_vertices' output. `vertex_base` offsets this mesh's ids
/// in the cache (0 for a single mesh; the sum of the earlier meshes' vertex counts
/// otherwise); base + vertex_count must stay <= 65535.
template <int S = kDefaultSubpixelBits, uint32_t kEntries, class Format, class Depth>
void draw_mesh_band(const RenderTarget<Format, Depth>& target, const RasterState& base_state,
                    const MeshView& mesh, const MeshDraw& draw, const Viewport& vp,
                    const BandBuckets& buckets, const uint8_t* bands, const uint8_t* blocks,
                    uint32_t vertex_base, VertexCache<kEntries>* cache,
                    RasterStats* stats = nullptr) {
  RasterState state = base_state;
  state.cull = draw.cull_back_faces ? CullMode::kCw : CullMode::kNone;
  state.shade = draw.shade == ShadeModel::kFlat ? ShadeModel::kFlat : ShadeModel::kGouraud;
  // Pass 1 clamped rows to its frame: a target of another frame height would be misjudged.
  if (!valid_in_profile<S>(target) || target.frame_height != buckets.frame_height ||
      vertex_base + mesh.vertex_count > 65535u) {
    return;
  }
  // The buckets this target's rows fall in; a triangle is drawn when its range meets them.
  const int32_t rows = pipeline::bucket_rows(buckets);
  const uint32_t first = static_cast<uint32_t>(target.band_y0 / rows);
  const uint32_t last = static_cast<uint32_t>((target.band_end() - 1) / rows);
  // The cull of a snapped triangle needs no full vertex; clipping, the face normal, Phong's
  // varyings and perspective weights do.
  const bool needs_full = draw.shade != ShadeModel::kGouraud || draw.perspective_correct;
  const VertexStageSetup setup = make_vertex_stage(draw);
  // In locals: the stores below (stats, cache) could otherwise alias them for the compiler.
  const uint16_t* const indices = mesh.indices;
  const uint32_t vertex_count = mesh.vertex_count;
  const uint32_t triangle_count = mesh.triangle_count;
  for (uint32_t t = 0; t < triangle_count; ++t) {
    if (blocks != nullptr && t % kTriangleBlock == 0) {
      const uint32_t block = t / kTriangleBlock;
      if (blocks[2 * block + 1] < first || blocks[2 * block] > last) {
        t += kTriangleBlock - 1;  // no triangle of the block touches this band
        continue;
      }
    }
    const uint32_t i0 = indices[3 * t];
    const uint32_t i1 = indices[3 * t + 1];
    const uint32_t i2 = indices[3 * t + 2];
    const uint32_t i_max = i0 > i1 ? (i0 > i2 ? i0 : i2) : (i1 > i2 ? i1 : i2);
    if (i_max >= vertex_count) {
      continue;  // as draw_shaded_mesh: an index out of range draws nothing
    }
    const uint32_t b0 = bands[i0];
    const uint32_t b1 = bands[i1];
    const uint32_t b2 = bands[i2];
    const uint32_t lo = b0 < b1 ? (b0 < b2 ? b0 : b2) : (b1 < b2 ? b1 : b2);
    const uint32_t hi = b0 > b1 ? (b0 > b2 ? b0 : b2) : (b1 > b2 ? b1 : b2);
    if (hi != kBandAll && (hi < first || lo > last)) {
      continue;  // every covered row lies in another band
    }
    RasterVertex sa;
    RasterVertex sb;
    RasterVertex sc;
    uint16_t oa = 0;
    uint16_t ob = 0;
    uint16_t oc = 0;
    // Copies, not pointers: two vertices of one triangle may share a cache slot.
    pipeline::fetch_vertex<S>(mesh, draw, vp, setup, i0, vertex_base + i0, cache, &sa, &oa);
    pipeline::fetch_vertex<S>(mesh, draw, vp, setup, i1, vertex_base + i1, cache, &sb, &ob);
    pipeline::fetch_vertex<S>(mesh, draw, vp, setup, i2, vertex_base + i2, cache, &sc, &oc);
    if ((oa & ob & oc) != 0) {
      continue;  // all three outside the same plane
    }
    const bool unclipped = ((oa | ob | oc) & kClipMustClip) == 0;
    int64_t area2 = 0;
    if (unclipped && pipeline::dropped_on_snapped<S>(sa, sb, sc, state.cull, stats, &area2)) {
      continue;  // draw_shaded_mesh's cull on the snapped positions, with its counts
    }
    if (unclipped && !needs_full) {
      if (area2 != 0) {  // draw_pipeline_triangle's choice for Gouraud, without its dispatch
        scan::draw_classified_triangle<S, true>(target, state, sa, sb, sc, area2, stats);
        continue;
      }
      const RasterVertex* const screen[3] = {&sa, &sb, &sc};
      const ClipVertex* const clip[3] = {nullptr, nullptr, nullptr};  // unused by Gouraud
      pipeline::draw_pipeline_triangle<S>(target, state, draw, screen, clip, area2, stats);
      continue;
    }
    ShadedVertex full[3];
    shade_vertex<S>(mesh, draw, vp, setup, i0, full[0]);
    shade_vertex<S>(mesh, draw, vp, setup, i1, full[1]);
    shade_vertex<S>(mesh, draw, vp, setup, i2, full[2]);
    pipeline::draw_full_triangle<S>(target, state, draw, vp, full[0], full[1], full[2], unclipped,
                                    area2, stats);
  }
}

/// Everything the banded renderer needs for frames up to kMaxWidth pixels wide in one
/// single-plane colour format and a depth format, bands of kBandRows rows and meshes of up
/// to kMaxVertices vertices and kMaxTriangles triangles in all: the band's colour and depth
/// buffers, pass 1's bucket and block bytes and the vertex cache. Its size is the working memory
/// (besides the stack).
template <class Format, class Depth, int32_t kMaxWidth, int32_t kBandRows, uint32_t kMaxVertices,
          uint32_t kMaxTriangles, uint32_t kCacheEntries>
struct BandedMeshWorkspace {
  static_assert(Format::kPlanes == 1, "one colour plane");
  static_assert(kMaxWidth >= 1 && kMaxWidth <= kMaxFrameSide && kBandRows >= 1, "sizes");
  static_assert(kMaxVertices >= 1 && kMaxVertices <= 65535, "16-bit vertex ids");
  static constexpr int32_t kWidth = kMaxWidth;
  static constexpr int32_t kRows = kBandRows;
  static constexpr uint32_t kVertices = kMaxVertices;
  static constexpr uint32_t kColourStride = Format::row_bytes(kMaxWidth, 0);
  static constexpr uint32_t kColourBytes = kColourStride * kBandRows;
  static constexpr uint32_t kDepthBytes =
      Depth::kEnabled ? sizeof(typename Depth::value_type) * kMaxWidth * kBandRows : 0;
  static constexpr uint32_t kBucketBytes = kMaxVertices;
  static constexpr uint32_t kBlockBytes = triangle_block_bytes(kMaxTriangles);
  static constexpr uint32_t kCacheBytes = sizeof(VertexCache<kCacheEntries>);
  static constexpr uint32_t kBytes =
      kColourBytes + kDepthBytes + kBucketBytes + kBlockBytes + kCacheBytes;

  uint8_t colour[kColourBytes];
  typename Depth::value_type depth[Depth::kEnabled ? kMaxWidth * kBandRows : 1];
  uint8_t buckets[kBucketBytes];
  uint8_t blocks[kBlockBytes];
  VertexCache<kCacheEntries> cache;

  /// This workspace's colour and depth as the band driver's buffers for a frame `width`
  /// pixels wide (width <= kMaxWidth: wider frames give invalid targets).
  BandBuffers<Format, Depth> band_buffers(int32_t width) {
    return BandBuffers<Format, Depth>::single_plane(
        colour, Format::row_bytes(width <= kMaxWidth ? width : 0, 0),
        Depth::kEnabled ? depth : nullptr, kBandRows);
  }
};

}  // namespace fxr

#endif  // FXR_BANDED_MESH_HPP
