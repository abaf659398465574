// The golden-frame set (tests/golden/manifest.txt): which scene frames are golden, how the
// host renders them (the fixed-point core through SceneRenderer into an RGB888 frame, D16
// depth) and their FNV-1a 64 hash over the raw RGB888 bytes (fxr/app/frame_hash.hpp).
//
// Manifest lines: `name scene frame WxH hash`, '#' starts a comment. `scene` is a built-in
// scene's name or a path relative to tests/golden (scenes/*.json); the PNG of an entry is
// frames/<name>.png.
//
// Each numeric profile (docs/contract.md rule 12) has its own set: manifest.txt and
// frames/ for the 64-bit profile, manifest32.txt and frames32/ for the 32-bit one, the same
// entries rendered with 4 subpixel bits.
#ifndef FXR_TESTS_GOLDEN_GOLDEN_SET_HPP
#define FXR_TESTS_GOLDEN_GOLDEN_SET_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/core.hpp"
#include "fxr/scene/scene.hpp"

namespace fxr::golden {

struct Entry {
  std::string name;
  std::string scene;  ///< built-in name or path relative to the golden folder
  uint32_t frame = 0;
  int32_t width = 0;  ///< as recorded; must equal the scene's
  int32_t height = 0;
  uint64_t hash = 0;
};

/// Parse the manifest file; false with `error` ("<path>:<line>: what") on a malformed line
/// or a duplicate name.
bool read_manifest(const std::string& path, std::vector<Entry>* entries, std::string* error);

/// A profile's files, relative to the golden folder: profile 64 or 32.
std::string manifest_file(int profile);
std::string frames_folder(int profile);
/// The subpixel bits the profile renders with (8 or 4).
int profile_subpixel_bits(int profile);

/// The manifest's text for `entries` (a fixed header comment, aligned columns).
std::string manifest_text(const std::vector<Entry>& entries, int profile = 64);

/// Load the scene of an entry (built-in, or JSON relative to `dir`).
bool load_entry_scene(const std::string& dir, const Entry& entry, scene::Scene* out,
                      std::string* error);

struct Frame {
  int32_t width = 0;
  int32_t height = 0;
  std::vector<uint8_t> rgb;  ///< RGB888, rows top to bottom, unpadded
  RasterStats stats;         ///< summed over the bands
};

/// Render frame `frame` of `desc` with the core in bands of `band_rows` rows (<= 0: whole),
/// in the profile of `subpixel_bits` (8 or 4).
bool render_golden(const scene::Scene& desc, uint32_t frame, int32_t band_rows, Frame* out,
                   std::string* error, int subpixel_bits = 8);

uint64_t hash_rgb(const std::vector<uint8_t>& rgb);

/// "0x" and 16 lower-case hex digits.
std::string hex64(uint64_t value);

/// The source folder of the golden set (compiled in).
std::string golden_dir();

}  // namespace fxr::golden

#endif  // FXR_TESTS_GOLDEN_GOLDEN_SET_HPP
