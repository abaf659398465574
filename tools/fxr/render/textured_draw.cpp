#include "render/textured_draw.hpp"

namespace fxr::tools {

const Texture& white_texel() {
  static const uint8_t kWhite[3] = {255, 255, 255};
  static const Texture kTexture{kWhite, nullptr, 3, 1, 1, TexelFormat::kRgb888};
  return kTexture;
}

const std::map<std::string, TextureFilter>& texture_filter_names() {
  static const std::map<std::string, TextureFilter> kNames = {
      {"nearest", TextureFilter::kNearest}, {"bilinear", TextureFilter::kBilinear}};
  return kNames;
}

const std::map<std::string, TextureWrap>& texture_wrap_names() {
  static const std::map<std::string, TextureWrap> kNames = {
      {"repeat", TextureWrap::kRepeat},
      {"clamp", TextureWrap::kClampToEdge},
      {"mirror", TextureWrap::kMirroredRepeat}};
  return kNames;
}

const std::map<std::string, TextureCombine>& texture_combine_names() {
  static const std::map<std::string, TextureCombine> kNames = {
      {"modulate", TextureCombine::kModulate},
      {"replace", TextureCombine::kReplace},
      {"decal", TextureCombine::kDecal}};
  return kNames;
}

host_sim::Result textured_vertices(const TriangleList& list, const Texture& texture,
                                   std::vector<TexturedVertex>* out) {
  if (list.extras.size() != list.vertices.size()) {
    return host_sim::Result::error("needs lines of 27 numbers (3 vertices of x y z w r g b u v)");
  }
  out->assign(list.vertices.size(), TexturedVertex{});
  for (std::size_t i = 0; i + 3 <= list.extras.size(); i += 3) {
    int64_t w[3];
    for (std::size_t k = 0; k < 3; ++k) {
      const ListVertexExtras& e = list.extras[i + k];
      TexturedVertex& t = (*out)[i + k];
      host_sim::Result s = texel_coordinate(e.u, texture.width, &t.u);
      if (s.ok()) {
        s = texel_coordinate(e.v, texture.height, &t.v);
      }
      if (!s.ok()) {
        return host_sim::Result::error("triangle " + std::to_string(i / 3 + 1) + ", vertex " +
                                       std::to_string(k) + ": " + s.message() + " (texture " +
                                       std::to_string(texture.width) + "x" +
                                       std::to_string(texture.height) + ")");
      }
      w[k] = e.w;
    }
    int32_t q[3];
    perspective_q30(w, q);
    for (std::size_t k = 0; k < 3; ++k) {
      (*out)[i + k].q = q[k];
    }
  }
  return host_sim::Result();
}

}  // namespace fxr::tools
