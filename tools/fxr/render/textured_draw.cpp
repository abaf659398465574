#include "render/textured_draw.hpp"

namespace fxr::tools {

const Texture& white_texel() {
  static const uint8_t kWhite[3] = {255, 255, 255};
  static const Texture kTexture{kWhite, nullptr, 3, 1, 1, TexelFormat::kRgb888};
  return kTexture;
}

}  // namespace fxr::tools
