// Y4M (YUV4MPEG2) video of YCgCo frames. The stream header says full range and, as an
// X-parameter, that the planes are Y, Cg, Co (H.273 MatrixCoefficients 8) rather than YCbCr;
// players show them as YCbCr, which keeps luma right and chroma approximate.
#ifndef FXR_HOST_SIM_Y4M_HPP
#define FXR_HOST_SIM_Y4M_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/host_sim/atomic_file.hpp"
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
  /// The stream header (the bytes before the first frame).
  std::vector<uint8_t> header() const;

 private:
  int32_t width_;
  int32_t height_;
  Y4mChroma chroma_;
  uint32_t frames_ = 0;
  std::vector<uint8_t> bytes_;
  std::size_t header_bytes_ = 0;
};

/// The same video written as it is made: the header at open(), each frame as it comes, into
/// a temporary file (AtomicWriter) that commit() puts in place; memory holds no frames. A
/// stream that is not committed leaves nothing at the destination.
class Y4mStream {
 public:
  Y4mStream(int32_t width, int32_t height, Y4mChroma chroma, int32_t fps);

  Result open(const std::string& path);
  /// Append one frame (exactly frame_bytes() bytes: planes Y, Cg, Co).
  Result add_frame(const std::vector<uint8_t>& planes);
  uint32_t frame_count() const { return frames_; }
  std::size_t frame_bytes() const { return layout_.frame_bytes(); }
  /// The video of the frames added so far, in place.
  Result commit() { return file_.commit(); }
  void abort() { file_.abort(); }

 private:
  Y4mVideo layout_;  ///< no frames: the header and the frame size
  AtomicWriter file_;
  uint32_t frames_ = 0;
};

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_Y4M_HPP
