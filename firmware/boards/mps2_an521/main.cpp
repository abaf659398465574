// The frame-report firmware on two cores: QEMU's mps2-an521 (two Cortex-M33, SSE-200), core
// 0 driving each frame and core 1 drawing every other band (fxr/dual_band_driver.hpp)
// through a mailbox in the shared SRAM (fxr/boards/mailbox_worker.hpp). It prints what the
// one-core frame report (frame_report/main.cpp) prints, so that the same test
// (tests/boards/qemu_hash_test.py) checks the same hashes:
//
// 1. The demo frames on two cores (render_demo_frame_two_cores):
//    "fxr: <config> frame <n> hash 0x<fnv1a32> ticks <t> triangles <t> fragments <f>"
// 2. The golden set on two cores (render_compiled_frame_two_cores: the vertex stage split
//    between the cores, then the bands):
//    "fxr: golden <name> <W>x<H> hash 0x<fnv1a64> ticks <t> hash_ticks <h> core0_ticks <c0>
//     core1_ticks <c1> triangles <n> fragments <f>"
// 3. The golden set on core 0 alone, as the one-core boards render it (render_compiled_frame):
//    "fxr: one-core <name> <W>x<H> hash 0x<fnv1a64> ticks <t> hash_ticks <h> ..."
// 4. The golden set through the compact banded renderer, on core 0 alone: its view shares
//    one vertex cache, so it is not for two cores: "fxr: compact <name> ..."
// then "fxr: done" and a semihosting exit (status 0; 1 after a failure or fault).
//
// Ticks: each core's SysTick counts the 20 MHz processor clock; under `qemu -icount shift=0`
// a tick is 50 instructions of virtual time, which both vCPUs advance (QEMU runs them in
// turn in one thread). `ticks`: the frame without the hashing, so both cores' instructions;
// core1_ticks: core 1's ticks inside its jobs; core0_ticks: the frame less its hashing and
// the ticks core 0 spent waiting for core 1. On a real part these are each core's busy
// time; under QEMU, where a waiting core yields and the other runs, they count each core's
// instructions (unless QEMU switches vCPUs in the middle of a band, then part of core 1's
// band is counted on core 0). tests/boards/qemu_core_icount.py counts each vCPU's
// instructions exactly from QEMU's execution log.
// RAM: two colour bands of band_rows * 960 bytes and two D16 bands, 2048 vertex-stage
// outputs, 8 KiB stack per core.
//
// The reporting code repeats frame_report's (frame_report/frame_lines.hpp) on purpose, for
// now: here the renders are compiled in this translation unit, where GCC's unit-wide inlining
// budget (--param inline-unit-growth) runs out among the vertex stage's and the scan's calls,
// so any change to the size of this file's other code changes what is inlined into the hot
// code (sharing frame_lines.hpp: torus-2304-f0 one-core 123540 -> 125932 ticks). Sharing
// it needs the renders in a translation unit of their own first (as frame_report's
// golden_render.cpp), which changes the figures once.
#include <stdint.h>

#include "fxr/app/compiled_scene.hpp"
#include "fxr/app/compiled_scene_banded.hpp"
#include "fxr/app/frame_hash.hpp"
#include "fxr/app/two_core_frames.hpp"
#include "fxr/boards/cortex_m.hpp"
#include "fxr/boards/mailbox_worker.hpp"
#include "fxr/boards/semihosting.hpp"
#include "golden_frames.hpp"

#ifndef FXR_BAND_ROWS
#define FXR_BAND_ROWS 16
#endif
#ifndef FXR_FRAMES
#define FXR_FRAMES 8
#endif
#ifndef FXR_CORE_HZ
#define FXR_CORE_HZ 20000000u  // SysTick's clock on AN521, as on AN505
#endif

extern "C" {
void fxr_core1_main(void);
void fxr_core1_systick(void);
extern void (*const fxr_core1_vectors[16])(void);  // core1_start.c
}

namespace {

constexpr int32_t kMaxWidth = 320;
constexpr int32_t kBandRows = FXR_BAND_ROWS;
static_assert(kBandRows >= 1 && kBandRows <= 240, "FXR_BAND_ROWS: 1..240");
constexpr uint32_t kMaxStride = kMaxWidth * 3;  // RGB888; the demo needs 240 * 2
constexpr uint32_t kMaxSceneVertices = 2048;    // fxr::golden::kFirmwareMaxVertices

// One band's colour and depth per core.
uint8_t g_colour[2][kBandRows * kMaxStride];
fxr::DepthD16::value_type g_depth[2][kBandRows * kMaxWidth];
fxr::ShadedVertex g_shaded[kMaxSceneVertices] = {};  // aggregate-initialized: no start-up code

using CompactWorkspace = fxr::BandedMeshWorkspace<fxr::FormatRgb888, fxr::DepthD16, kMaxWidth, 4,
                                                  kMaxSceneVertices, 4096, 201>;
CompactWorkspace g_compact = {};

fxr::boards::SysTickClock g_clock(FXR_CORE_HZ);   // core 0's SysTick
fxr::boards::SysTickClock g_clock1(FXR_CORE_HZ);  // core 1's (each core has its own)
fxr::boards::MailboxWorker g_worker;

// The SSE-200 system control block (Secure only): CPU 1's initial Secure VTOR and the
// CPUWAIT bits that hold each CPU in reset.
constexpr uint32_t kSysCtlInitSvtor1 = 0x50021114u;
constexpr uint32_t kSysCtlCpuWait = 0x50021118u;

/// Release core 1 at fxr_core1_vectors (core1_start.c).
void start_core1() {
  fxr::boards::reg(kSysCtlInitSvtor1) =
      static_cast<uint32_t>(reinterpret_cast<uintptr_t>(fxr_core1_vectors));
  fxr::boards::data_sync_barrier();
  fxr::boards::reg(kSysCtlCpuWait) = fxr::boards::reg(kSysCtlCpuWait) & ~2u;
}

using fxr::boards::kSysWrite0;
using fxr::boards::semihost;

struct LineBuffer {
  char text[192];
  uint32_t n;
};
LineBuffer g_line{};

struct SemihostPut {
  void operator()(char c) const {
    if (g_line.n < sizeof g_line.text - 1u) {
      g_line.text[g_line.n++] = c;
    }
    if (c == '\n' || g_line.n == sizeof g_line.text - 1u) {
      g_line.text[g_line.n] = '\0';
      semihost(kSysWrite0, g_line.text);
      g_line.n = 0;
    }
  }
};
fxr::boards::TextOut<SemihostPut> g_out{};

/// The worker as core 0 sees it, keeping the ticks core 0 spends waiting.
struct TimedWorker {
  uint64_t wait_ticks;
  void start(const fxr::BandJob& job) { g_worker.start(job); }
  void wait() {
    const uint64_t t0 = g_clock.ticks();
    g_worker.wait();
    wait_ticks += g_clock.ticks() - t0;
  }
};

fxr::RasterStats sum(const fxr::RasterStats& a, const fxr::RasterStats& b) {
  fxr::RasterStats s;
  s.drawn = a.drawn + b.drawn;
  s.fragments = a.fragments + b.fragments;
  return s;
}

template <class Format>
bool run(const char* name, int32_t width, int32_t height, fxr::RasterVertex* vertices) {
  using Band = fxr::BandBuffers<Format, fxr::app::DemoDepth>;
  const int32_t rows = kBandRows < height ? kBandRows : height;
  fxr::app::DemoFrameBuffers<Format> buffers;
  buffers.band = Band::single_plane(g_colour[0], Format::row_bytes(width, 0), g_depth[0], rows);
  buffers.vertices = vertices;
  const Band band1 = Band::single_plane(g_colour[1], Format::row_bytes(width, 0), g_depth[1], rows);
  for (uint32_t frame = 0; frame < FXR_FRAMES; ++frame) {
    fxr::app::HashingSink<fxr::app::FrameHash> sink{};
    fxr::RasterStats stats0;
    fxr::RasterStats stats1;
    TimedWorker worker{0};
    const uint64_t t0 = g_clock.ticks();
    const bool ok = fxr::app::render_demo_frame_two_cores(frame, width, height, buffers, band1,
                                                          sink, worker, &stats0, &stats1);
    const uint64_t t1 = g_clock.ticks();
    if (!ok) {
      g_out.str("fxr: FAIL ");
      g_out.str(name);
      g_out.str("\n");
      return false;
    }
    const fxr::RasterStats stats = sum(stats0, stats1);
    g_out.str("fxr: ");
    g_out.str(name);
    g_out.str(" frame ");
    g_out.dec(frame);
    g_out.str(" hash ");
    g_out.hex32(sink.hash.value);
    g_out.str(" ticks ");
    g_out.dec(t1 - t0);
    g_out.str(" triangles ");
    g_out.dec(stats.drawn);
    g_out.str(" fragments ");
    g_out.dec(stats.fragments);
    g_out.str("\n");
  }
  return true;
}

void hex64(uint64_t v) {
  g_out.str("0x");
  for (int shift = 60; shift >= 0; shift -= 4) {
    const char digit[2] = {"0123456789abcdef"[(v >> shift) & 0xFu], '\0'};
    g_out.str(digit);
  }
}

/// Hashes each band as it is finished (on core 0) and keeps the ticks spent hashing. Not
/// inlined, so that qemu_core_icount.py finds the hashing under its name.
struct TimedHash {
  fxr::app::FrameHash64 hash;
  uint64_t ticks;
  template <class Format, class Depth>
  [[gnu::noinline]] bool operator()(const fxr::RenderTarget<Format, Depth>& band) {
    const uint64_t t0 = g_clock.ticks();
    hash.add_band(band);
    ticks += g_clock.ticks() - t0;
    return true;
  }
};

bool report_frame(const char* kind, const fxr::app::CompiledFrame& f, bool ok,
                  const TimedHash& timed) {
  g_out.str(ok ? "fxr: " : "fxr: FAIL ");
  g_out.str(kind);
  g_out.str(" ");
  g_out.str(f.name);
  if (!ok) {
    g_out.str("\n");
    return false;
  }
  g_out.str(" ");
  g_out.dec(static_cast<uint32_t>(f.width));
  g_out.str("x");
  g_out.dec(static_cast<uint32_t>(f.height));
  g_out.str(" hash ");
  hex64(timed.hash.value);
  return true;
}

using GoldenBand = fxr::BandBuffers<fxr::FormatRgb888, fxr::DepthD16>;

fxr::app::CompiledFrameBuffers<fxr::FormatRgb888, fxr::DepthD16> golden_buffers(
    const fxr::app::CompiledFrame& f) {
  fxr::app::CompiledFrameBuffers<fxr::FormatRgb888, fxr::DepthD16> buffers;
  buffers.band = GoldenBand::single_plane(g_colour[0], fxr::FormatRgb888::row_bytes(f.width, 0),
                                          g_depth[0], kBandRows < f.height ? kBandRows : f.height);
  buffers.shaded = g_shaded;
  buffers.shaded_capacity = kMaxSceneVertices;
  return buffers;
}

// The frames' renders, each a function of its own (not inlined into the reporting loops),
// so that qemu_core_icount.py tells them from the reporting.
[[gnu::noinline]] bool render_two_cores(
    const fxr::app::CompiledFrame& f,
    const fxr::app::CompiledFrameBuffers<fxr::FormatRgb888, fxr::DepthD16>& buffers,
    const GoldenBand& band1, TimedHash& timed, TimedWorker& worker, fxr::RasterStats* stats0,
    fxr::RasterStats* stats1) {
  return fxr::app::render_compiled_frame_two_cores(f, buffers, band1, timed, worker, stats0,
                                                   stats1);
}

[[gnu::noinline]] bool render_one_core(
    const fxr::app::CompiledFrame& f,
    const fxr::app::CompiledFrameBuffers<fxr::FormatRgb888, fxr::DepthD16>& buffers,
    TimedHash& timed, fxr::RasterStats* stats) {
  return fxr::app::render_compiled_frame(f, buffers, timed, stats);
}

bool run_golden_two_cores() {
  uint32_t count = 0;
  const fxr::app::CompiledFrame* frames = fxr::boards::golden_frames(&count);
  for (uint32_t i = 0; i < count; ++i) {
    const fxr::app::CompiledFrame& f = frames[i];
    const auto buffers = golden_buffers(f);
    const GoldenBand band1 = GoldenBand::single_plane(
        g_colour[1], fxr::FormatRgb888::row_bytes(f.width, 0), g_depth[1], buffers.band.band_rows);
    TimedHash timed{{}, 0};
    TimedWorker worker{0};
    fxr::RasterStats stats0;
    fxr::RasterStats stats1;
    const uint64_t busy0 = g_worker.busy_ticks();
    const uint64_t t0 = g_clock.ticks();
    const bool ok = f.width <= kMaxWidth &&
                    render_two_cores(f, buffers, band1, timed, worker, &stats0, &stats1);
    const uint64_t t1 = g_clock.ticks();
    const uint64_t core1 = g_worker.busy_ticks() - busy0;
    if (!report_frame("golden", f, ok, timed)) {
      return false;
    }
    const fxr::RasterStats stats = sum(stats0, stats1);
    g_out.str(" ticks ");
    g_out.dec(t1 - t0 - timed.ticks);
    g_out.str(" hash_ticks ");
    g_out.dec(timed.ticks);
    g_out.str(" core0_ticks ");
    g_out.dec(t1 - t0 - timed.ticks - worker.wait_ticks);
    g_out.str(" core1_ticks ");
    g_out.dec(core1);
    g_out.str(" triangles ");
    g_out.dec(stats.drawn);
    g_out.str(" fragments ");
    g_out.dec(stats.fragments);
    g_out.str("\n");
  }
  return true;
}

bool run_golden_one_core() {
  uint32_t count = 0;
  const fxr::app::CompiledFrame* frames = fxr::boards::golden_frames(&count);
  for (uint32_t i = 0; i < count; ++i) {
    const fxr::app::CompiledFrame& f = frames[i];
    const auto buffers = golden_buffers(f);
    TimedHash timed{{}, 0};
    fxr::RasterStats stats;
    const uint64_t t0 = g_clock.ticks();
    const bool ok = f.width <= kMaxWidth && render_one_core(f, buffers, timed, &stats);
    const uint64_t t1 = g_clock.ticks();
    if (!report_frame("one-core", f, ok, timed)) {
      return false;
    }
    g_out.str(" ticks ");
    g_out.dec(t1 - t0 - timed.ticks);
    g_out.str(" hash_ticks ");
    g_out.dec(timed.ticks);
    g_out.str(" triangles ");
    g_out.dec(stats.drawn);
    g_out.str(" fragments ");
    g_out.dec(stats.fragments);
    g_out.str("\n");
  }
  return true;
}

bool run_compact() {
  uint32_t count = 0;
  const fxr::app::CompiledFrame* frames = fxr::boards::golden_frames(&count);
  for (uint32_t i = 0; i < count; ++i) {
    const fxr::app::CompiledFrame& f = frames[i];
    TimedHash timed{{}, 0};
    fxr::RasterStats stats;
    const uint64_t t0 = g_clock.ticks();
    const bool ok = fxr::app::render_compiled_frame_compact(f, g_compact, timed, &stats);
    const uint64_t t1 = g_clock.ticks();
    if (!report_frame("compact", f, ok, timed)) {
      return false;
    }
    g_out.str(" ram ");
    g_out.dec(CompactWorkspace::kBytes);
    g_out.str(" ticks ");
    g_out.dec(t1 - t0 - timed.ticks);
    g_out.str(" misses ");
    g_out.dec(g_compact.cache.misses);
    g_out.str(" fragments ");
    g_out.dec(stats.fragments);
    g_out.str("\n");
  }
  return true;
}

}  // namespace

extern "C" void SysTick_Handler(void) { g_clock.on_wrap(); }
extern "C" void fxr_core1_systick(void) { g_clock1.on_wrap(); }

extern "C" void fxr_board_fault(uint32_t exception) {
  g_out.str("fxr: FAULT exception ");
  g_out.dec(exception);
  g_out.str("\n");
  fxr::boards::semihost_exit(false);
}

/// Core 1: its clock, then the mailbox's jobs for ever.
extern "C" void fxr_core1_main(void) {
  g_clock1.start();
  g_worker.serve([] { return g_clock1.ticks(); });
}

int main() {
  g_clock.start();
  start_core1();
  g_out.str("fxr: " FXR_BOARD_NAME " band_rows ");
  g_out.dec(static_cast<uint32_t>(kBandRows));
  g_out.str(" cores 2\n");
  // On the stack: RasterVertex has a non-constexpr constructor (no start-up constructors).
  fxr::RasterVertex vertices[fxr::app::kDemoMaxVertices];
  const bool ok = run<fxr::app::DemoOledFormat>("gray4-128x64", 128, 64, vertices) &&
                  run<fxr::FormatRgb565<fxr::ByteOrder::kBigEndian, true>>("rgb565-240x240", 240,
                                                                           240, vertices) &&
                  run_golden_two_cores() && run_golden_one_core() && run_compact();
  g_out.str("fxr: core 1 ran ");
  g_out.dec(g_worker.jobs());
  g_out.str(" jobs\n");
  g_out.str(ok ? "fxr: done\n" : "fxr: FAIL\n");
  fxr::boards::semihost_exit(ok);
}
