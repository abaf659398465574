// The frame-report firmware: the same program on QEMU's Arm MPS2 boards (mps2-an385
// Cortex-M3, mps2-an386 Cortex-M4, mps2-an500 Cortex-M7, mps2-an505 Cortex-M33), its
// RISC-V virt board (RV32IMAC) and the micro:bit (nRF51822, Cortex-M0, 16 KiB of RAM; the
// compact build, FXR_COMPACT_ONLY below), with no panel, printing over semihosting:
//
// 1. The demo frames (fxr/app/demo_frame_loop.hpp) band by band in two configurations; the
//    host computes the same hashes (fxr_board_frame_hashes):
//      gray4-128x64   Gray4 + dithering, D16 (the SSD0323 OLED of the lm3s6965evb firmware)
//      rgb565-240x240 RGB565 big-endian (wire order) + dithering, D16 (an ST7789 module)
//    "fxr: <config> frame <n> hash 0x<fnv1a32> ticks <SysTick> triangles <t> fragments <f>"
// 2. The golden-frame set of tests/golden (compiled in: golden_frames.hpp, generated from the
//    manifest), each frame through the 3D pipeline (fxr/app/compiled_scene.hpp) in RGB888 +
//    D16; its FNV-1a 64 must equal the manifest's:
//    "fxr: golden <name> <W>x<H> hash 0x<fnv1a64> ticks <t> hash_ticks <h> triangles <n>
//     fragments <f>" (ticks: vertex stage + bands without the hashing; hash_ticks: hashing)
// 3. The same golden frames through the compact banded renderer (fxr/banded_mesh.hpp) in one
//    BandedMeshWorkspace (RGB888 + D16, bands of 4 rows, vertex cache): the same hashes in
//    "fxr: compact <name> <W>x<H> hash 0x<fnv1a64> ram <workspace bytes> ticks <t> misses <m>
//     triangles <n> fragments <f>" (misses: the vertex cache's)
// then "fxr: stack <bytes used> of <stack bytes>" (the deepest the stack went, from a
// pattern painted at start-up), "fxr: done" and a semihosting exit (status 0; 1 after a
// failure, a fault or a stack that reached its bottom).
//
// Frame filter (for tests/boards/icount_report.py's traced runs): when the semihosting
// command line (QEMU's -semihosting-config ...,arg=<program>,arg=<name>...) names golden
// frames after the program's name, only those are rendered, in both passes, and the demo
// frames are skipped.
//
// FXR_COMPACT_ONLY (the micro:bit): no whole-vertex-stage pass 2 and none of its buffers;
// the demo frames render into the compact workspace's colour and depth bands (4 rows) with
// their vertices in its cache's vertex array (the cache is cleared before each compact
// frame), so .data + .bss + the stack fit in 16 KiB.
//
// Ticks: on the MPS2 boards SysTick counts the processor clock (FXR_CORE_HZ: 25 MHz, 20 MHz
// on AN505): under `qemu -icount shift=0` (1 ns per instruction) a tick is 40 instructions
// (50 on AN505), which is what tests/boards/icount_report.py uses; on RISC-V a tick is one
// retired instruction (minstret).
// RAM: one colour band of band_rows * 960 bytes (320 RGB888 pixels a row), a D16 band of
// band_rows * 320 values, 2048 vertex-stage outputs (ShadedVertex), the golden frames' band
// bins (fxr/band_bins.hpp: 4096 two-byte entries, 512 offsets, 4096 two-byte ranges;
// banded builds only), 8 KiB stack, and the compact workspace (compact_render.hpp);
// FXR_COMPACT_ONLY: the workspace and a 6 KiB stack.
#include <stdint.h>

#include "compact_render.hpp"
#include "frame_lines.hpp"
#include "fxr/app/compiled_scene.hpp"
#include "fxr/app/demo_frame_loop.hpp"
#include "fxr/app/frame_hash.hpp"
#include "fxr/boards/semihosting.hpp"
#if defined(__riscv)
#include "fxr/boards/riscv.hpp"
#else
#include "fxr/boards/cortex_m.hpp"
#endif
#include "golden_frames.hpp"
#include "golden_render.hpp"
#if FXR_TEXTURED
#include "textured_render.hpp"
#endif

#ifndef FXR_BAND_ROWS
#define FXR_BAND_ROWS 16
#endif
#ifndef FXR_FRAMES
#define FXR_FRAMES 8
#endif
#ifndef FXR_CORE_HZ
#define FXR_CORE_HZ 25000000u  // SysTick's clock: 25 MHz on AN385/386/500, 20 MHz on AN505
#endif
#ifndef FXR_COMPACT_ONLY
#define FXR_COMPACT_ONLY 0
#endif
// FXR_TEXTURED: the build links the textured frames (textured_frames.cpp, 64-bit profile).
#ifndef FXR_TEXTURED
#define FXR_TEXTURED 0
#endif

// The stack's bounds (bare_metal_sections.ld).
extern "C" uint32_t __stack_bottom[];
extern "C" uint32_t __stack_top[];

namespace {

constexpr int32_t kMaxWidth = 320;
constexpr int32_t kBandRows = FXR_BAND_ROWS;
static_assert(kBandRows >= 1 && kBandRows <= 240, "FXR_BAND_ROWS: 1..240");
constexpr uint32_t kMaxStride = kMaxWidth * 3;  // RGB888; the demo needs 240 * 2
constexpr uint32_t kMaxSceneVertices = 2048;    // fxr::golden::kFirmwareMaxVertices

using fxr::boards::CompactWorkspace;
CompactWorkspace g_compact = {};

#if FXR_COMPACT_ONLY
// The demo's bands and vertices borrow the compact workspace (see the top of the file).
static_assert(kBandRows == CompactWorkspace::kRows && kMaxWidth == CompactWorkspace::kWidth,
              "the demo's bands are the workspace's");
static_assert(sizeof g_compact.colour == kBandRows * kMaxStride &&
                  sizeof g_compact.depth == kBandRows * kMaxWidth * sizeof(uint16_t),
              "RGB888 and D16 bands of the workspace's width");
static_assert(sizeof g_compact.cache.screen / sizeof g_compact.cache.screen[0] >=
                  fxr::app::kDemoMaxVertices,
              "the demo's vertices fit the cache's vertex array");
uint8_t* const g_colour = g_compact.colour;
fxr::app::DemoDepth::value_type* const g_depth = g_compact.depth;
#else
uint8_t g_colour[kBandRows * kMaxStride];
fxr::app::DemoDepth::value_type g_depth[kBandRows * kMaxWidth];
fxr::ShadedVertex g_shaded[kMaxSceneVertices] = {};  // aggregate-initialized: no start-up code
// The band bins of a golden frame: a triangle index per (triangle, band) pair and
// band_count + 1 offsets per object (torus-2304 frame 0 in 16-row bands: 3 200 entries, 16
// offsets). A frame whose bins do not fit walks every triangle in every band.
constexpr uint32_t kBinEntries = kBandRows < 240 ? 4096 : 1;
constexpr uint32_t kBinOffsets = kBandRows < 240 ? 512 : 1;
constexpr uint32_t kBinRanges = kBandRows < 240 ? 4096 : 1;  // scratch: one per triangle
uint16_t g_bin_entries[kBinEntries];
uint32_t g_bin_offsets[kBinOffsets];
uint16_t g_bin_ranges[kBinRanges];
#endif

#if defined(__riscv)
fxr::boards::InstretClock g_clock(FXR_CORE_HZ);  // one tick an instruction
#else
fxr::boards::SysTickClock g_clock(FXR_CORE_HZ);
#endif

using fxr::boards::kSysGetCmdline;
using fxr::boards::semihost;

fxr::boards::TextOut<fxr::boards::SemihostLine<160>> g_out{};
auto& g_line = g_out.put;  // the line being written

[[noreturn]] void exit_qemu(bool ok) { fxr::boards::semihost_exit(ok); }

/// The frame filter: bit i set = golden frame i is rendered; 0 = no filter (every frame and
/// the demo frames).
uint32_t g_only = 0;

bool same_word(const char* a, const char* word, uint32_t length) {
  for (uint32_t i = 0; i < length; ++i) {
    if (a[i] != word[i]) {
      return false;
    }
  }
  return a[length] == '\0';
}

/// Reads the semihosting command line into the (still unused) line buffer and sets g_only
/// from the names after the first word. False when a name is no golden frame's.
bool read_frame_filter() {
  struct {
    char* buffer;
    uint32_t length;
  } block{g_line.text, sizeof g_line.text};
  if (semihost(kSysGetCmdline, &block) != 0u) {
    return true;  // no command line (or too long for the buffer): no filter
  }
  uint32_t count = 0;
  const fxr::app::CompiledFrame* frames = fxr::boards::golden_frames(&count);
  bool ok = true;
  const char* p = g_line.text;
  const char* const end = g_line.text + (block.length < sizeof g_line.text ? block.length : 0u);
  for (uint32_t word = 0; p < end; ++word) {
    while (p < end && *p == ' ') {
      ++p;
    }
    const char* const start = p;
    while (p < end && *p != ' ' && *p != '\0') {
      ++p;
    }
    const auto length = static_cast<uint32_t>(p - start);
    if (word == 0 || length == 0) {
      continue;  // the program's name
    }
    bool found = false;
    for (uint32_t i = 0; i < count && i < 32; ++i) {
      if (same_word(frames[i].name, start, length)) {
        g_only |= 1u << i;
        found = true;
      }
    }
    ok = ok && found;
  }
  return ok;
}

template <class Format>
bool run(const char* name, int32_t width, int32_t height, fxr::RasterVertex* vertices) {
  fxr::app::DemoFrameBuffers<Format> buffers;
  buffers.band = fxr::BandBuffers<Format, fxr::app::DemoDepth>::single_plane(
      g_colour, Format::row_bytes(width, 0), g_depth, kBandRows < height ? kBandRows : height);
  buffers.vertices = vertices;
  for (uint32_t frame = 0; frame < FXR_FRAMES; ++frame) {
    fxr::app::HashingSink<fxr::app::FrameHash> sink{};
    fxr::RasterStats stats;
    const uint64_t t0 = g_clock.ticks();
    const bool ok = fxr::app::render_demo_frame(frame, width, height, buffers, sink, &stats);
    const uint64_t t1 = g_clock.ticks();
    if (!fxr::boards::report_demo_frame(g_out, name, frame, ok, sink.hash.value, t1 - t0, stats)) {
      return false;
    }
  }
  return true;
}

using TimedHash = fxr::boards::TimedHash<g_clock>;
using fxr::boards::report_frame;

#if !FXR_COMPACT_ONLY
bool run_golden() {
  using Format = fxr::FormatRgb888;
  return fxr::boards::each_golden_frame(g_only, [](const fxr::app::CompiledFrame& f) {
    fxr::boards::GoldenBuffers buffers;
    buffers.band = fxr::BandBuffers<Format, fxr::DepthD16>::single_plane(
        g_colour, Format::row_bytes(f.width, 0), g_depth,
        kBandRows < f.height ? kBandRows : f.height);
    buffers.shaded = g_shaded;
    buffers.shaded_capacity = kMaxSceneVertices;
    buffers.bins.entries = g_bin_entries;
    buffers.bins.entry_capacity = kBinEntries;
    buffers.bins.offsets = g_bin_offsets;
    buffers.bins.offset_capacity = kBinOffsets;
    buffers.bins.ranges = g_bin_ranges;
    buffers.bins.range_capacity = kBinRanges;
    TimedHash timed{{}, 0};
    const fxr::boards::GoldenBandSink sink{&TimedHash::band, &timed};
    fxr::RasterStats stats;
    const uint64_t t0 = g_clock.ticks();
    const bool ok =
        f.width <= kMaxWidth && fxr::boards::render_golden_frame(f, buffers, sink, &stats);
    const uint64_t t1 = g_clock.ticks();
    if (!report_frame(g_out, "golden", f, ok, timed.hash.value)) {
      return false;
    }
    g_out.figure(" ticks ", t1 - t0 - timed.ticks)
        .figure(" hash_ticks ", timed.ticks)
        .figure(" triangles ", stats.drawn)
        .figure(" fragments ", stats.fragments)
        .str("\n");
    return true;
  });
}
#endif

#if FXR_TEXTURED
/// "fxr: textured <name> <W>x<H> hash 0x<fnv1a64> ticks <t> hash_ticks <h> triangles <n>
/// fragments <f>" for each textured golden frame (tests/tools/data/textured/manifest.txt).
bool run_textured() {
  uint32_t count = 0;
  const fxr::boards::TexturedFrame* frames = fxr::boards::textured_frames(&count);
  const fxr::boards::TexturedScene& scene = fxr::boards::textured_scene();
  for (uint32_t i = 0; i < count; ++i) {
    TimedHash timed{{}, 0};
    const fxr::boards::GoldenBandSink sink{&TimedHash::band, &timed};
    fxr::RasterStats stats;
    const uint64_t t0 = g_clock.ticks();
    const bool ok = scene.width <= kMaxWidth &&
                    fxr::boards::render_textured_frame(scene, frames[i], g_colour, g_depth,
                                                       kBandRows, sink, &stats);
    const uint64_t t1 = g_clock.ticks();
    g_out.str(ok ? "fxr: textured " : "fxr: FAIL textured ");
    g_out.str(frames[i].name);
    if (!ok) {
      g_out.str("\n");
      return false;
    }
    g_out.str(" ");
    g_out.dec(static_cast<uint32_t>(scene.width));
    g_out.str("x");
    g_out.dec(static_cast<uint32_t>(scene.height));
    g_out.str(" hash ");
    g_out.hex64(timed.hash.value);
    g_out.figure(" ticks ", t1 - t0 - timed.ticks)
        .figure(" hash_ticks ", timed.ticks)
        .figure(" triangles ", stats.drawn)
        .figure(" fragments ", stats.fragments)
        .str("\n");
  }
  return true;
}
#endif

bool run_compact() {
  return fxr::boards::each_golden_frame(g_only, [](const fxr::app::CompiledFrame& f) {
    TimedHash timed{{}, 0};
    fxr::boards::GoldenBandSink sink{&TimedHash::band, &timed};
    fxr::RasterStats stats;
    const uint64_t t0 = g_clock.ticks();
    const bool ok = fxr::boards::render_compact_frame(f, g_compact, sink, &stats);
    const uint64_t t1 = g_clock.ticks();
    if (!report_frame(g_out, "compact", f, ok, timed.hash.value)) {
      return false;
    }
    g_out.figure(" ram ", CompactWorkspace::kBytes)
        .figure(" ticks ", t1 - t0 - timed.ticks)
        .figure(" misses ", g_compact.cache.misses)
        .figure(" triangles ", stats.drawn)
        .figure(" fragments ", stats.fragments)
        .str("\n");
    return true;
  });
}

constexpr uint32_t kStackPaint = 0x5AC3A53Cu;

/// Fill the stack below the caller's frame (minus a margin) with kStackPaint.
inline void paint_stack() {
  uintptr_t sp;
#if defined(__riscv)
  __asm__ volatile("mv %0, sp" : "=r"(sp));
#else
  __asm__ volatile("mov %0, sp" : "=r"(sp));
#endif
  volatile uint32_t* const end = reinterpret_cast<volatile uint32_t*>(sp - 64u);
  for (volatile uint32_t* p = __stack_bottom; p < end; ++p) {
    *p = kStackPaint;
  }
}

/// "fxr: stack <used> of <size>": the bytes above the lowest word no longer painted; false
/// when the bottom word was overwritten (the stack may have overflowed into .bss).
bool report_stack() {
  const volatile uint32_t* p = __stack_bottom;
  while (p < __stack_top && *p == kStackPaint) {
    ++p;
  }
  const auto used = static_cast<uint32_t>(reinterpret_cast<uintptr_t>(__stack_top) -
                                          reinterpret_cast<uintptr_t>(p));
  const auto size = static_cast<uint32_t>(reinterpret_cast<uintptr_t>(__stack_top) -
                                          reinterpret_cast<uintptr_t>(__stack_bottom));
  g_out.str("fxr: stack ");
  g_out.dec(used);
  g_out.str(" of ");
  g_out.dec(size);
  g_out.str("\n");
  return used < size;
}

}  // namespace

#if !defined(__riscv)
extern "C" void SysTick_Handler(void) { g_clock.on_wrap(); }
#endif

extern "C" void fxr_board_fault(uint32_t exception) {
  g_out.str("fxr: FAULT exception ");
  g_out.dec(exception);
  g_out.str("\n");
  exit_qemu(false);
}

int main() {
  paint_stack();
  const bool filter_ok = read_frame_filter();
  g_clock.start();
  g_out.str("fxr: " FXR_BOARD_NAME " band_rows ");
  g_out.dec(static_cast<uint32_t>(kBandRows));
  g_out.str(" profile ");
  g_out.dec(static_cast<uint32_t>(fxr::profile_bits<FXR_SUBPIXEL_BITS>()));
  g_out.str("\n");
#if FXR_COMPACT_ONLY
  fxr::RasterVertex* const vertices = g_compact.cache.screen;
#else
  // On the stack: RasterVertex has a non-constexpr constructor (no start-up constructors).
  fxr::RasterVertex vertices[fxr::app::kDemoMaxVertices];
#endif
  if (!filter_ok) {
    g_out.str("fxr: FAIL the command line names a frame the golden set does not have\n");
  }
  bool ok = filter_ok &&
            (g_only != 0 || (run<fxr::app::DemoOledFormat>("gray4-128x64", 128, 64, vertices) &&
                             run<fxr::FormatRgb565<fxr::ByteOrder::kBigEndian, true>>(
                                 "rgb565-240x240", 240, 240, vertices)));
#if !FXR_COMPACT_ONLY
  ok = ok && run_golden();
#endif
#if FXR_TEXTURED
  ok = ok && (g_only != 0 || run_textured());
#endif
  ok = ok && run_compact() && report_stack();
  g_out.str(ok ? "fxr: done\n" : "fxr: FAIL\n");
  exit_qemu(ok);
}
