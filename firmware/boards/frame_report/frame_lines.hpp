// The report lines of the frame-report firmware (main.cpp here): the demo frames' line, the
// head of a golden frame's line, the hash sink that times its hashing, and the loop over the
// golden set. Out is a fxr::boards::TextOut. The two-core firmware (mps2_an521/main.cpp)
// prints the same lines but keeps its own copies for now (see the note at its top).
// Freestanding, header-only.
#ifndef FXR_BOARDS_FRAME_REPORT_FRAME_LINES_HPP
#define FXR_BOARDS_FRAME_REPORT_FRAME_LINES_HPP

#include <stdint.h>

#include "fxr/app/compiled_scene.hpp"
#include "fxr/app/frame_hash.hpp"
#include "golden_frames.hpp"

namespace fxr::boards {

/// "fxr: <config> frame <n> hash 0x<fnv1a32> ticks <t> triangles <n> fragments <f>", or
/// "fxr: FAIL <config>" and false when the frame was not rendered.
template <class Out>
bool report_demo_frame(Out& out, const char* config, uint32_t frame, bool ok, uint32_t hash,
                       uint64_t ticks, const RasterStats& stats) {
  out.str(ok ? "fxr: " : "fxr: FAIL ");
  out.str(config);
  if (!ok) {
    out.str("\n");
    return false;
  }
  out.str(" frame ");
  out.dec(frame);
  out.str(" hash ");
  out.hex32(hash);
  out.figure(" ticks ", ticks)
      .figure(" triangles ", stats.drawn)
      .figure(" fragments ", stats.fragments)
      .str("\n");
  return true;
}

/// "fxr: <kind> <name> <W>x<H> hash 0x<fnv1a64>" (the caller adds its figures and the end of
/// the line), or "fxr: FAIL <kind> <name>" and false when the frame was not rendered.
template <class Out>
bool report_frame(Out& out, const char* kind, const app::CompiledFrame& f, bool ok, uint64_t hash) {
  out.str(ok ? "fxr: " : "fxr: FAIL ");
  out.str(kind);
  out.str(" ");
  out.str(f.name);
  if (!ok) {
    out.str("\n");
    return false;
  }
  out.str(" ");
  out.dec(static_cast<uint32_t>(f.width));
  out.str("x");
  out.dec(static_cast<uint32_t>(f.height));
  out.str(" hash ");
  out.hex64(hash);
  return true;
}

/// Hashes each band as it is finished and keeps the ticks spent hashing (clock: the board's
/// clock), so that a frame's ticks can be reported without them.
template <auto& clock>
struct TimedHash {
  app::FrameHash64 hash;
  uint64_t ticks;

  template <class Format, class Depth>
  [[gnu::always_inline]] bool add(const RenderTarget<Format, Depth>& band) {
    const uint64_t t0 = clock.ticks();
    hash.add_band(band);
    ticks += clock.ticks() - t0;
    return true;
  }
  /// The sink of a render in the same translation unit; not inlined, so that a profile
  /// (tests/boards/qemu_profile.py, qemu_core_icount.py) finds the hashing under its name.
  template <class Format, class Depth>
  [[gnu::noinline]] bool operator()(const RenderTarget<Format, Depth>& band) {
    return add(band);
  }
  /// The sink through a function pointer and a context (frame_report's GoldenBandSink).
  template <class Band>
  static bool band(void* context, const Band& band) {
    return static_cast<TimedHash*>(context)->add(band);
  }
};

/// report(frame) for each golden frame in `only` (bit i: frame i; 0: every frame) until one
/// returns false; false then.
template <class Report>
bool each_golden_frame(uint32_t only, Report report) {
  uint32_t count = 0;
  const app::CompiledFrame* frames = golden_frames(&count);
  for (uint32_t i = 0; i < count; ++i) {
    const bool selected = only == 0 || (i < 32 && (only >> i & 1u) != 0);
    if (selected && !report(frames[i])) {
      return false;
    }
  }
  return true;
}

}  // namespace fxr::boards

#endif  // FXR_BOARDS_FRAME_REPORT_FRAME_LINES_HPP
