// Y4M (YUV4MPEG2) video. By default the planes are BT.601 YCbCr in limited ("studio") range,
// chroma 4:2:0 sited at the centre of each 2x2 block (C420jpeg): what the format implies and
// what players (ffmpeg's swscale among them) assume for a stream that names no matrix, so
// the colours show right. BT.709 is an option for pipelines that are told the matrix (Y4M has
// no tag for it). YCgCo keeps the core's own encoder's planes (full range, an X-parameter
// naming the matrix, H.273 MatrixCoefficients 8); players show those as YCbCr, so luma is
// right and chroma wrong.
#ifndef FXR_HOST_SIM_Y4M_HPP
#define FXR_HOST_SIM_Y4M_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fxr/host_sim/atomic_file.hpp"
#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/result.hpp"

namespace fxr::host_sim {

enum class Y4mChroma { k420, k444 };

/// The matrix of a video's planes (--video-matrix).
enum class VideoMatrix { kBt601, kBt709, kYcgco };

/// "bt601" | "bt709" | "ycgco"; false on any other text.
bool parse_video_matrix(const std::string& text, VideoMatrix* matrix);
const char* video_matrix_name(VideoMatrix matrix);

/// Y, Cb, Cr planes (limited range, 4:2:0 at the 2x2 blocks' centres) of an 8-bit RGB or grey
/// image, all integer (docs/architecture.md, "Video"): with the matrix's 16-bit
/// coefficients, Y = 16 + floor((yr R + yg G + yb B + 2^15) / 2^16) per pixel, and each
/// chroma sample is 128 + floor((sum over the block's n pixels of cr R + cg G + cb B) /
/// (n 2^16) + 1/2), n = 4, or 2 or 1 at an odd right or bottom edge. `matrix` is kBt601 or
/// kBt709.
std::vector<uint8_t> ycbcr420_planes(const Image& rgb, VideoMatrix matrix);

/// Collects frames in memory and writes the whole video atomically.
class Y4mVideo {
 public:
  Y4mVideo(int32_t width, int32_t height, Y4mChroma chroma, int32_t fps, VideoMatrix matrix);

  /// Bytes of one frame's planes: Y (w * h), then the two chroma planes (w * h each for
  /// 4:4:4, ceil(w/2) * ceil(h/2) each for 4:2:0).
  std::size_t frame_bytes() const;

  /// Append one frame (exactly frame_bytes() bytes: planes Y, Cb, Cr or Y, Cg, Co).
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
  Y4mStream(int32_t width, int32_t height, Y4mChroma chroma, int32_t fps, VideoMatrix matrix);

  Result open(const std::string& path);
  /// Append one frame (exactly frame_bytes() bytes: planes Y, Cb, Cr or Y, Cg, Co).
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
