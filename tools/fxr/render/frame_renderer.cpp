#include "render/frame_renderer.hpp"

#include <string>

#include "render/banded_frame.hpp"

namespace fxr::tools {
namespace {

const char* const kNoTarget = "the band buffers make no valid render target";

Result check_size(int32_t width, int32_t height) {
  if (width < 1 || width > kMaxFrameSide || height < 1 || height > kMaxFrameSide) {
    return Result::error("frame size must be 1..2048 on each side, got " + std::to_string(width) +
                         "x" + std::to_string(height));
  }
  return Result();
}

}  // namespace

Result render_frame(const RenderRequest& request, RenderedFrame* out) {
  Result size = check_size(request.width, request.height);
  if (!size.ok()) {
    return size;
  }
  if (request.subpixel_bits < 4 || request.subpixel_bits > 8) {
    return Result::error("subpixel bits must be 4..8");
  }
  if (request.vertices == nullptr && request.vertex_count != 0) {
    return Result::error("no vertices");
  }
  const bool drawn = dispatch_subpixel_bits(request.subpixel_bits, [&](auto s) {
    return render_triangle_list<decltype(s)::value>(request, out);
  });
  return drawn ? Result() : Result::error(kNoTarget);
}

Result render_scene_frame(const SceneRenderRequest& request, RenderedFrame* out) {
  Result size = check_size(request.width, request.height);
  if (!size.ok() || request.renderer == nullptr) {
    return size.ok() ? Result::error("no scene") : size;
  }
  const bool drawn = dispatch_format(request.format, request.dither, [&](auto tag) {
    return banded_frame::render_banded_frame<decltype(tag)>(
        request.width, request.height, request.band_height, *request.renderer, out);
  });
  return drawn ? Result() : Result::error(kNoTarget);
}

}  // namespace fxr::tools
