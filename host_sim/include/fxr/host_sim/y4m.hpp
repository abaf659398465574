// Y4M (YUV4MPEG2) video of YCgCo frames. The stream header says full range and, as an
// X-parameter, that the planes are Y, Cg, Co (H.273 MatrixCoefficients 8) rather than YCbCr;
// players show them as YCbCr, which keeps luma right and chroma approximate.
#ifndef FXR_HOST_SIM_Y4M_HPP
#define FXR_HOST_SIM_Y4M_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/host_sim/result.hpp"

namespace fxr::host_sim {

enum class Y4mChroma { k420, k444 };

/// Collects frames in memory and writes the whole video atomically.
class Y4mVideo {
 public:
  Y4mVideo(int32_t width, int32_t height, Y4mChroma chroma, int32_t fps);

  /// Bytes of one frame's planes: Y (w * h), then Cg and Co (w * h each for 4:4:4,
  /// ceil(w/2) * ceil(h/2) each for 4:2:0).
  std::size_t frame_bytes() const;

  /// Append one frame (exactly frame_bytes() bytes: planes Y, Cg, Co).
  Result add_frame(const std::vector<uint8_t>& planes);

  uint32_t frame_count() const { return frames_; }
  Result write(const std::string& path) const;

 private:
  int32_t width_;
  int32_t height_;
  Y4mChroma chroma_;
  uint32_t frames_ = 0;
  std::vector<uint8_t> bytes_;
};

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_Y4M_HPP
