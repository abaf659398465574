// What `fxr run` keeps of the frames a display showed: frame_000.png ... and video.y4m (4:2:0,
// BT.601 YCbCr unless another matrix is asked for) in the output folder, written as the frames
// come (memory holds none of them), and frame_manifest.txt written last (frame_set.hpp): the
// frames and the video are one whole set when the manifest is there. A failed write removes the
// set (frames, video, manifest).
#ifndef FXR_TOOLS_RUN_RECORDING_HPP
#define FXR_TOOLS_RUN_RECORDING_HPP

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "commands/frame_set.hpp"
#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/result.hpp"
#include "fxr/host_sim/y4m.hpp"

namespace fxr::tools {

class RunRecording {
 public:
  /// `out_dir` is created if missing; `video`: also video.y4m, its planes in `matrix`.
  RunRecording(const std::string& out_dir, bool video, host_sim::VideoMatrix matrix);

  /// "fxr-out/": the folder with a final '/'.
  const std::string& prefix() const { return prefix_; }
  bool has_video() const { return video_wanted_; }
  uint32_t frame_count() const { return set_.frame_count(); }

  /// Before the first frame, so a bad --out fails before any rendering: create the folder,
  /// check the outputs of `frames` frames, and begin the set (FrameSet::begin).
  host_sim::Result open(uint32_t frames);
  /// Write the next frame (and encode it into the video).
  host_sim::Result add(const host_sim::Image& frame);
  /// The frames so far as a whole set: the video in place, the frames of an earlier longer
  /// run removed, the manifest last. `stopped_by`: the signal's name after an interruption.
  host_sim::Result finish(uint32_t requested, const char* stopped_by);
  /// After a failure: no frames, no video, no manifest of this run are left.
  void abandon();

 private:
  std::string dir_;
  std::string prefix_;
  bool video_wanted_;
  host_sim::VideoMatrix matrix_;
  FrameSet set_;
  std::unique_ptr<host_sim::Y4mStream> video_;
};

/// "frame_007.png": at least three digits, more when the frame number needs them.
std::string demo_frame_file_name(uint32_t frame);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_RUN_RECORDING_HPP
