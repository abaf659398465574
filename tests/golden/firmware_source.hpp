// Writes the golden set as a C++17 source file for firmware: per entry, the frame's plan
// (FixedScene::plan_frame: model-view and projection matrices, view-space lights, materials,
// shading options) and the quantized meshes, as constexpr data that needs no start-up code
// (firmware/app/include/fxr/app/compiled_scene.hpp; declared in
// firmware/boards/frame_report/golden_frames.hpp). Identical meshes are written once.
#ifndef FXR_TESTS_GOLDEN_FIRMWARE_SOURCE_HPP
#define FXR_TESTS_GOLDEN_FIRMWARE_SOURCE_HPP

#include <ostream>
#include <string>
#include <vector>

#include "golden_set.hpp"

namespace fxr::golden {

/// Largest total vertex count of one frame the firmware's vertex buffer holds.
constexpr uint32_t kFirmwareMaxVertices = 2048;

/// False with `error` when a scene does not load or a frame needs more than
/// kFirmwareMaxVertices vertices.
bool write_firmware_source(const std::vector<Entry>& entries, const std::string& dir,
                           std::ostream& out, std::string* error);

}  // namespace fxr::golden

#endif  // FXR_TESTS_GOLDEN_FIRMWARE_SOURCE_HPP
