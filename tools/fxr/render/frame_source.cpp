#include "render/frame_source.hpp"

#include "options/profile_option.hpp"
#include "render/scene_source.hpp"

namespace fxr::tools {

host_sim::Result FrameSource::load(const std::string& name, int32_t width, int32_t height,
                                   int subpixel_bits) {
  width_ = width;
  height_ = height;
  if (is_pinwheel(name)) {
    return host_sim::Result();
  }
  scene::Scene desc;
  host_sim::Result s = load_scene_by_name(name, &desc);
  if (!s.ok()) {
    return s;
  }
  desc.width = width;
  desc.height = height;
  if (s = check_frame_fits_profile(name, width, height, subpixel_bits); !s.ok()) {
    return s;
  }
  std::string error;
  fixed_ = std::make_unique<scene::FixedScene>();
  if (!fixed_->load(desc, &error)) {
    return host_sim::Result::error(host_sim::echo_path(name) + ": " + error);
  }
  renderer_ = std::make_unique<scene::SceneRenderer>(*fixed_, subpixel_bits);
  return host_sim::Result();
}

uint32_t FrameSource::vertex_count() const {
  if (!fixed_) {
    return count_;
  }
  uint32_t n = 0;
  for (const scene::FixedObject& o : fixed_->objects()) {
    n += static_cast<uint32_t>(o.mesh.positions.size());
  }
  return n;
}

void FrameSource::prepare(uint32_t frame) {
  if (renderer_) {
    renderer_->prepare(frame);
    return;
  }
  vertices_.resize(app::kDemoMaxVertices);
  count_ = app::demo_frame(frame, width_, height_, vertices_.data(),
                           static_cast<uint32_t>(vertices_.size()));
}

}  // namespace fxr::tools
