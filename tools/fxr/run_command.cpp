#include "run_command.hpp"

#include <filesystem>
#include <system_error>
#include <vector>

#include "frame_renderer.hpp"
#include "fxr/app/demo_scene.hpp"
#include "fxr/host_sim/image_file.hpp"

namespace fxr::tools {
namespace {

Status make_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    return Status::error(dir + ": cannot create the directory: " + ec.message());
  }
  return Status();
}

Status render_demo_frame(const RunOptions& o, uint32_t index, const std::string& path) {
  std::vector<RasterVertex> vertices(app::kDemoMaxVertices);
  const uint32_t count = app::demo_frame(index, o.size.width, o.size.height, vertices.data(),
                                         static_cast<uint32_t>(vertices.size()));
  RenderRequest request;
  request.vertices = vertices.data();
  request.vertex_count = count;
  request.width = o.size.width;
  request.height = o.size.height;
  request.format = o.format;
  request.dither = o.dither;
  request.subpixel_bits = app::kDemoSubpixelBits;
  RenderedFrame frame;
  Status s = render_frame(request, &frame);
  return s.ok() ? host_sim::write_image(path, frame.rgb) : s;
}

}  // namespace

std::string demo_frame_file_name(uint32_t frame) {
  std::string number = std::to_string(frame);
  if (number.size() < 3) {
    number.insert(0, 3 - number.size(), '0');
  }
  return "frame_" + number + ".png";
}

int run_demo(const RunOptions& options, std::ostream& out, std::ostream& err) {
  if (options.frames == 0 || options.out_dir.empty()) {
    err << "fxr run: --frames must be at least 1 and --out must name a directory\n";
    return 1;
  }
  Status s = make_directory(options.out_dir);
  const std::string prefix =
      options.out_dir.back() == '/' ? options.out_dir : options.out_dir + "/";
  for (uint32_t i = 0; s.ok() && i < options.frames; ++i) {
    s = render_demo_frame(options, i, prefix + demo_frame_file_name(i));
  }
  if (!s.ok()) {
    err << s.message() << "\n";
    return 1;
  }
  out << "fxr run: wrote " << options.frames << (options.frames == 1 ? " frame" : " frames") << " ("
      << options.size.width << "x" << options.size.height << ", "
      << format_info(options.format).name << ") to " << prefix << demo_frame_file_name(0);
  if (options.frames > 1) {
    out << " ... " << prefix << demo_frame_file_name(options.frames - 1);
  }
  out << "\n";
  return 0;
}

}  // namespace fxr::tools
