// The golden-frame set compiled into the frame-report firmware: one CompiledFrame per entry of
// tests/golden/manifest.txt, in manifest order. The definition is generated at build time
// (`fxr_golden firmware-source`, see tests/golden/README.md) into golden_frames.cpp.
#ifndef FXR_BOARDS_FRAME_REPORT_GOLDEN_FRAMES_HPP
#define FXR_BOARDS_FRAME_REPORT_GOLDEN_FRAMES_HPP

#include <stdint.h>

#include "fxr/app/compiled_scene.hpp"

namespace fxr::boards {

/// The table and its length (*count entries).
const app::CompiledFrame* golden_frames(uint32_t* count);

}  // namespace fxr::boards

#endif  // FXR_BOARDS_FRAME_REPORT_GOLDEN_FRAMES_HPP
