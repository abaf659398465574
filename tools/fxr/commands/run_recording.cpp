#include "commands/run_recording.hpp"

#include <filesystem>
#include <system_error>

#include "commands/frame_set.hpp"
#include "commands/output_files.hpp"
#include "commands/render_command.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "fxr/ycgco420.hpp"

namespace fxr::tools {
namespace {

/// Y4M frame (YCgCo 4:2:0) of an RGB888 or grey image, through the core's encoder.
std::vector<uint8_t> ycgco420_planes(const host_sim::Image& img) {
  const int32_t w = img.width;
  const int32_t h = img.height;
  const int32_t cw = (w + 1) / 2;
  const int32_t ch = (h + 1) / 2;
  std::vector<uint8_t> planes(static_cast<size_t>(w) * h + 2u * static_cast<size_t>(cw) * ch);
  std::vector<uint8_t> pending(3 * static_cast<size_t>(w));
  std::vector<uint8_t> row(3 * static_cast<size_t>(w));
  uint8_t* y = planes.data();
  uint8_t* cg = y + static_cast<size_t>(w) * h;
  uint8_t* co = cg + static_cast<size_t>(cw) * ch;
  Ycgco420Encoder enc(
      Ycgco420Planes{y, cg, co, static_cast<uint32_t>(w), static_cast<uint32_t>(cw)}, w, h,
      pending.data());
  for (int32_t j = 0; j < h; ++j) {
    for (int32_t i = 0; i < w; ++i) {
      for (int c = 0; c < 3; ++c) {
        row[3 * static_cast<size_t>(i) + c] =
            static_cast<uint8_t>(img.sample(i, j, img.channels == 3 ? c : 0));
      }
    }
    static_cast<void>(enc.push_row(j, row.data()));
  }
  return planes;
}

}  // namespace

std::string demo_frame_file_name(uint32_t frame) { return numbered_file_name("frame.png", frame); }

RunRecording::RunRecording(const std::string& out_dir, bool video, host_sim::VideoMatrix matrix)
    : dir_(out_dir),
      prefix_(!out_dir.empty() && out_dir.back() == '/' ? out_dir : out_dir + "/"),
      video_wanted_(video),
      matrix_(matrix),
      set_(prefix_ + "frame.png", frame_set_manifest_path(prefix_ + "frame.png")) {}

host_sim::Result RunRecording::open(uint32_t frames) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) {
    return host_sim::Result::error(host_sim::echo_path(dir_) +
                                   ": cannot create the directory: " + ec.message());
  }
  OutputFiles outputs;
  for (uint32_t i = 0; i < frames; ++i) {
    outputs.expect(set_.frame_path(i));
  }
  if (video_wanted_) {
    outputs.expect(prefix_ + "video.y4m");
  }
  outputs.expect(set_.manifest_path());
  host_sim::Result s = outputs.check_writable();
  return s.ok() ? set_.begin() : s;
}

host_sim::Result RunRecording::add(const host_sim::Image& frame) {
  if (video_wanted_) {
    if (!video_) {
      video_ = std::make_unique<host_sim::Y4mStream>(frame.width, frame.height,
                                                     host_sim::Y4mChroma::k420, 25, matrix_);
      if (host_sim::Result s = video_->open(prefix_ + "video.y4m"); !s.ok()) {
        return s;
      }
    }
    if (host_sim::Result s = video_->add_frame(matrix_ == host_sim::VideoMatrix::kYcgco
                                                   ? ycgco420_planes(frame)
                                                   : host_sim::ycbcr420_planes(frame, matrix_));
        !s.ok()) {
      return s;
    }
  }
  return set_.add(frame);
}

host_sim::Result RunRecording::finish(uint32_t requested, const char* stopped_by) {
  std::vector<std::string> extra;
  if (video_) {
    host_sim::Result s = video_->commit();
    if (!s.ok()) {
      return s;
    }
    extra.push_back("video video.y4m");
    extra.push_back("video_frames " + std::to_string(video_->frame_count()));
  } else if (video_wanted_) {
    // No frame came (interrupted before the first): no video either, and none of an earlier run.
    std::error_code ec;
    std::filesystem::remove(prefix_ + "video.y4m", ec);
  }
  return set_.finish(requested, extra, stopped_by);
}

void RunRecording::abandon() {
  if (video_) {
    video_->abort();
  }
  if (video_wanted_) {  // an earlier run's video would not match the frames (none) left
    std::error_code ec;
    std::filesystem::remove(prefix_ + "video.y4m", ec);
  }
  set_.abandon();
}

}  // namespace fxr::tools
