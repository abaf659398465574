// A numbered set of frame files ("f_000.ppm", "f_001.ppm" ...), written one by one as they
// are rendered (memory holds one frame, not the set), with a manifest written last that says
// how many frames the set holds:
//
//   begin()   removes the manifest of an earlier set (the folder claims no set while this one
//             is written) and the temporary files that killed fxr processes left there;
//   add()     writes the next frame (atomically: temporary file, then rename);
//   finish()  removes the frames of an earlier, longer set (files of this set's own naming
//             pattern numbered past the new count, nothing else), then writes the manifest;
//   abandon() after a failure: removes this pattern's frames and the manifest, leaving no set.
//
// So the manifest is there exactly when the frames beside it are one whole set: after a
// complete run, and after an interrupted one (SIGINT, SIGTERM: interrupt.hpp) with the frames
// it finished. A run killed outright (SIGKILL, a crash) leaves no manifest; the next run over
// the same names clears what it left.
#ifndef FXR_TOOLS_FRAME_SET_HPP
#define FXR_TOOLS_FRAME_SET_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/result.hpp"

namespace fxr::tools {

class FrameSet {
 public:
  /// Frame k is numbered_file_name(base, k); the manifest is `manifest`.
  FrameSet(std::string base, std::string manifest);

  std::string frame_path(uint32_t frame) const;
  const std::string& manifest_path() const { return manifest_; }
  uint32_t frame_count() const { return count_; }

  host_sim::Result begin();
  host_sim::Result add(const host_sim::Image& frame);
  /// `requested`: the frames the run was asked for; `extra`: "key value" lines for the
  /// manifest (the video's name); `stopped_by`: the signal's name after an interruption.
  host_sim::Result finish(uint32_t requested, const std::vector<std::string>& extra,
                          const char* stopped_by);
  void abandon();

 private:
  /// Remove this pattern's frames numbered `first` and up (regular files only).
  void remove_frames_from(uint32_t first) const;

  std::string base_;
  std::string manifest_;
  uint32_t count_ = 0;
};

}  // namespace fxr::tools

#endif  // FXR_TOOLS_FRAME_SET_HPP
