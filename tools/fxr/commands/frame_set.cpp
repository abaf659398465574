#include "commands/frame_set.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <system_error>
#include <utility>

#include "commands/render_command.hpp"
#include "fxr/host_sim/atomic_file.hpp"
#include "fxr/host_sim/image_file.hpp"

namespace fxr::tools {
namespace {

std::string folder_of(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
}

std::string name_of(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

bool is_regular_file(const std::string& path) {
  struct stat st {};
  return lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

FrameSet::FrameSet(std::string base, std::string manifest)
    : base_(std::move(base)), manifest_(std::move(manifest)) {}

std::string FrameSet::frame_path(uint32_t frame) const { return numbered_file_name(base_, frame); }

host_sim::Result FrameSet::begin() {
  count_ = 0;
  if (is_regular_file(manifest_) && unlink(manifest_.c_str()) != 0) {
    return host_sim::os_error(manifest_, "cannot remove the earlier set's manifest", errno);
  }
  static_cast<void>(host_sim::remove_stale_temporaries(folder_of(base_)));
  if (folder_of(manifest_) != folder_of(base_)) {
    static_cast<void>(host_sim::remove_stale_temporaries(folder_of(manifest_)));
  }
  return host_sim::Result();
}

host_sim::Result FrameSet::add(const host_sim::Image& frame) {
  host_sim::Result s = host_sim::write_image(frame_path(count_), frame);
  count_ += s.ok() ? 1 : 0;
  return s;
}

void FrameSet::remove_frames_from(uint32_t first) const {
  // The pattern: the names numbered_file_name gives, exactly ("f_0007.ppm" is not one).
  const std::string stem = std::filesystem::path(base_).stem().string() + "_";
  const std::string ext = std::filesystem::path(base_).extension().string();
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder_of(base_), ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= stem.size() + ext.size() || name.compare(0, stem.size(), stem) != 0 ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0) {
      continue;
    }
    const std::string digits = name.substr(stem.size(), name.size() - stem.size() - ext.size());
    if (digits.size() > 10 || digits.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    const uint64_t k = std::stoull(digits);
    if (k < first || k > UINT32_MAX || name_of(frame_path(static_cast<uint32_t>(k))) != name) {
      continue;
    }
    const std::string path = it->path().string();
    if (is_regular_file(path)) {
      static_cast<void>(unlink(path.c_str()));
    }
  }
}

host_sim::Result FrameSet::finish(uint32_t requested, const std::vector<std::string>& extra,
                                  const char* stopped_by) {
  remove_frames_from(count_);
  std::string text =
      "# fxr frame set: this file is written last; the frames it names are one whole set\n";
  text += "frames " + std::to_string(count_) + "\n";
  if (count_ > 0) {
    text += "first " + name_of(frame_path(0)) + "\n";
    text += "last " + name_of(frame_path(count_ - 1)) + "\n";
  }
  text += "requested " + std::to_string(requested) + "\n";
  text += std::string("complete ") + (stopped_by == nullptr ? "yes" : "no") + "\n";
  if (stopped_by != nullptr) {
    text += std::string("interrupted ") + stopped_by + "\n";
  }
  for (const std::string& line : extra) {
    text += line + "\n";
  }
  return host_sim::write_file_atomic(manifest_, reinterpret_cast<const uint8_t*>(text.data()),
                                     text.size());
}

void FrameSet::abandon() {
  remove_frames_from(0);
  if (is_regular_file(manifest_)) {
    static_cast<void>(unlink(manifest_.c_str()));
  }
  count_ = 0;
}

}  // namespace fxr::tools
