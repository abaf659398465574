// A baked mesh as PLY bytes: `element vertex` with float x y z and uchar red green blue,
// `element face` with a uchar-counted list of uint vertex_indices (3 per face). Binary
// little-endian (whatever the host's byte order) or ASCII (floats with 9 significant
// digits, enough to give the same float back). The bytes depend only on the inputs.
#ifndef FXR_RADIOSITY_PLY_WRITER_HPP
#define FXR_RADIOSITY_PLY_WRITER_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/radiosity/patches.hpp"
#include "fxr/radiosity/vertex_radiosity.hpp"

namespace fxr::radiosity {

enum class PlyEncoding : uint8_t { kBinaryLittleEndian, kAscii };

/// `colours` has one entry per mesh position; `comment` (one line, no newline) goes into
/// the header.
std::vector<uint8_t> ply_bytes(const PatchMesh& mesh, const std::vector<Rgb8>& colours,
                               PlyEncoding encoding, const std::string& comment);

}  // namespace fxr::radiosity

#endif  // FXR_RADIOSITY_PLY_WRITER_HPP
