// What `fxr run` keeps of the frames a display showed: frame_000.png ... and video.y4m (4:2:0,
// BT.601 YCbCr unless another matrix is asked for) in the output folder. The files are written at
// the end, all or none: a failed write removes the files this run created.
#ifndef FXR_TOOLS_RUN_RECORDING_HPP
#define FXR_TOOLS_RUN_RECORDING_HPP

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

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

  /// Create the folder. Before the first frame, so a bad --out fails before any rendering.
  host_sim::Result open() const;
  /// Keep the next frame (and encode it for the video).
  host_sim::Result add(host_sim::Image frame);
  /// Write every frame kept, then the video.
  host_sim::Result write() const;

 private:
  std::string dir_;
  std::string prefix_;
  bool video_wanted_;
  host_sim::VideoMatrix matrix_;
  std::unique_ptr<host_sim::Y4mVideo> video_;
  std::vector<host_sim::Image> frames_;
};

/// "frame_007.png": at least three digits, more when the frame number needs them.
std::string demo_frame_file_name(uint32_t frame);

}  // namespace fxr::tools

#endif  // FXR_TOOLS_RUN_RECORDING_HPP
