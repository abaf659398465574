// Host side of the MPS2 hash tests: the demo frames' hashes in the configurations the MPS2
// firmware renders (firmware/boards/frame_report/main.cpp), each frame rendered whole on the host
// while the firmware renders bands, printed as "fxr: <config> frame <n> hash 0x<fnv1a>".
//
//   fxr_board_frame_hashes <frames>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "fxr/app/demo_frame_loop.hpp"
#include "fxr/app/frame_hash.hpp"

namespace {

template <class Format>
bool print_hashes(const char* name, int32_t width, int32_t height, uint32_t frames) {
  const uint32_t stride = Format::row_bytes(width, 0);
  std::vector<uint8_t> colour(static_cast<size_t>(stride) * static_cast<size_t>(height));
  std::vector<fxr::app::DemoDepth::value_type> depth(static_cast<size_t>(width) *
                                                     static_cast<size_t>(height));
  std::vector<fxr::RasterVertex> vertices(fxr::app::kDemoMaxVertices);
  fxr::app::DemoFrameBuffers<Format> buffers;
  buffers.band = fxr::BandBuffers<Format, fxr::app::DemoDepth>::single_plane(colour.data(), stride,
                                                                             depth.data(), height);
  buffers.vertices = vertices.data();
  for (uint32_t f = 0; f < frames; ++f) {
    fxr::app::HashingSink<fxr::app::FrameHash> sink{};
    if (!fxr::app::render_demo_frame(f, width, height, buffers, sink)) {
      std::cerr << "fxr_board_frame_hashes: " << name << " frame " << f << " failed\n";
      return false;
    }
    char hash[16];
    std::snprintf(hash, sizeof hash, "0x%08x", sink.hash.value);
    std::cout << "fxr: " << name << " frame " << f << " hash " << hash << "\n";
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const long frames = argc == 2 ? std::strtol(argv[1], nullptr, 10) : 0;
  if (frames < 1 || frames > 1000) {
    std::cerr << "usage: fxr_board_frame_hashes <frames 1..1000>\n";
    return 2;
  }
  const auto n = static_cast<uint32_t>(frames);
  const bool ok = print_hashes<fxr::app::DemoOledFormat>("gray4-128x64", 128, 64, n) &&
                  print_hashes<fxr::FormatRgb565<fxr::ByteOrder::kBigEndian, true>>(
                      "rgb565-240x240", 240, 240, n);
  return ok ? 0 : 1;
}
