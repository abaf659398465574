// Demo firmware for QEMU's lm3s6965evb: renders the demo animation with the core in Gray4
// (the Y of YCgCo, ordered dithering) band by band and sends each band through the SSD0323
// panel driver over SSI0. After each frame it reports on UART0
//   "fxr: frame <n> hash 0x<fnv1a of the Gray4 bytes> ticks <SysTick> fragments <n>"
// and after the last frame "fxr: done", then sleeps with the last frame on the glass (the
// QMP screendump test compares it with the host's SSD0323 emulator).
//
// RAM budget (FXR_BAND_ROWS rows per band, 16 by default): colour band_rows * 64 bytes,
// depth band_rows * 256 bytes, 42 vertices * 24 bytes; 5 KiB in bands of 16 rows, 20 KiB
// for the whole 64-row frame, plus the 4 KiB stack.
#include <stdint.h>

#include "fxr/app/demo_frame_loop.hpp"
#include "fxr/app/frame_hash.hpp"
#include "fxr/hal/dc_pin_bus.hpp"
#include "fxr/hal/panels/panel_ssd0323.hpp"
#include "lm3s6965evb.hpp"

#ifndef FXR_BAND_ROWS
#define FXR_BAND_ROWS 16
#endif
#ifndef FXR_FRAMES
#define FXR_FRAMES 4
#endif

namespace {

namespace board = fxr::boards::lm3s6965evb;
using fxr::app::kOledHeight;
using fxr::app::kOledWidth;
using Format = fxr::app::DemoOledFormat;

constexpr int32_t kBandRows = FXR_BAND_ROWS;
static_assert(kBandRows >= 1 && kBandRows <= kOledHeight, "FXR_BAND_ROWS: 1..64");
constexpr uint32_t kStride = Format::row_bytes(kOledWidth, 0);

uint8_t g_colour[kBandRows * kStride];
fxr::app::DemoDepth::value_type g_depth[kBandRows * kOledWidth];

// The processor clock out of reset (no PLL set up): 12 MHz; under QEMU -icount shift=0 a
// tick measures ~83 instructions. Only now_us() uses it (the panel has no reset pin, so no
// delay is ever waited).
fxr::boards::SysTickClock g_clock(12000000u);

struct UartPut {
  void operator()(char c) const { board::uart_put(c); }
};
fxr::boards::TextOut<UartPut> g_out{};

/// Each finished band: into the frame hash, then to the panel.
struct PanelSink {
  fxr::hal::PanelSsd0323* panel;
  fxr::app::FrameHash hash;
  fxr::hal::Status status;
  bool operator()(const fxr::RenderTarget<Format, fxr::app::DemoDepth>& band) {
    hash.add_band(band);
    status = panel->write_rect(fxr::hal::Rect{0, band.band_y0, kOledWidth, band.band_rows},
                               band.plane[0], band.plane_stride[0]);
    return status.ok();
  }
};

void fail(const char* what, fxr::hal::Status s) {
  g_out.str("fxr: FAIL ");
  g_out.str(what);
  g_out.str(" status ");
  g_out.dec(static_cast<uint32_t>(s.code));
  g_out.str("\n");
}

}  // namespace

extern "C" void SysTick_Handler(void) { g_clock.on_wrap(); }

extern "C" void fxr_board_fault(uint32_t exception) {
  g_out.str("fxr: FAULT exception ");
  g_out.dec(exception);
  g_out.str("\n");
}

int main() {
  board::Pl022Spi spi;
  board::board_init(spi);
  g_clock.start();
  board::OledPins pins;
  fxr::hal::DcPinBus bus(spi, pins);
  fxr::hal::PanelSsd0323 panel(fxr::hal::PanelIo{&bus, &pins, &g_clock});
  g_out.str("fxr: lm3s6965evb ssd0323 128x64 gray4-dither band_rows ");
  g_out.dec(static_cast<uint32_t>(kBandRows));
  g_out.str("\n");
  const fxr::hal::Status init = panel.init();
  if (!init.ok()) {
    fail("panel init", init);
    return 1;
  }
  // On the stack: RasterVertex's WindowDepth has a non-constexpr constructor, so a global
  // array would need a start-up constructor.
  fxr::RasterVertex vertices[fxr::app::kDemoMaxVertices];
  fxr::app::DemoFrameBuffers<Format> buffers;
  buffers.band = fxr::BandBuffers<Format, fxr::app::DemoDepth>::single_plane(g_colour, kStride,
                                                                             g_depth, kBandRows);
  buffers.vertices = vertices;
  for (uint32_t frame = 0; frame < FXR_FRAMES; ++frame) {
    PanelSink sink{&panel, {}, fxr::hal::kOkStatus};
    fxr::RasterStats stats;
    const uint64_t t0 = g_clock.ticks();
    const bool ok =
        fxr::app::render_demo_frame(frame, kOledWidth, kOledHeight, buffers, sink, &stats);
    const uint64_t t1 = g_clock.ticks();
    if (!ok) {
      fail("frame", sink.status);
      return 1;
    }
    g_out.str("fxr: frame ");
    g_out.dec(frame);
    g_out.str(" hash ");
    g_out.hex32(sink.hash.value);
    g_out.str(" ticks ");
    g_out.dec(t1 - t0);
    g_out.str(" fragments ");
    g_out.dec(stats.fragments);
    g_out.str("\n");
  }
  g_out.str("fxr: done\n");
  return 0;
}
