// Host reference for the lm3s6965evb firmware: renders the same demo frames with the same
// core configuration (Gray4 + dithering, D16), but each frame whole instead of in bands,
// sends them through the same SSD0323 panel driver into the host simulator's SSD0323
// emulator, and writes what its glass shows after the last frame magnified 4x as QEMU's
// model shows it (512x256, grey level i as (i << 4) | i, in RGB) as a binary PPM.
//
//   fxr_board_oled_reference <frames> <glass.ppm>
//
// Prints "fxr: frame <n> hash 0x<hash>" per frame, as the firmware does. Exit status 1 on a
// driver failure or any protocol error the emulator reports.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "fxr/app/demo_frame_loop.hpp"
#include "fxr/app/frame_hash.hpp"
#include "fxr/hal/clock.hpp"
#include "fxr/hal/panels/panel_ssd0323.hpp"
#include "fxr/hal/pins.hpp"
#include "fxr/host_sim/panels/emulator_catalog.hpp"
#include "fxr/host_sim/panels/panel_emulator.hpp"

namespace {

constexpr int kMagnify = 4;  // QEMU's ssd0323 model

/// Bytes straight into the emulator, one nanosecond apart.
class EmulatorBus final : public fxr::hal::Bus {
 public:
  explicit EmulatorBus(fxr::host_sim::PanelEmulator* e) : emulator_(e) {}
  fxr::hal::Status write(fxr::hal::DcLevel dc, const uint8_t* bytes, size_t count) override {
    emulator_->receive(dc, bytes, count, time_ns_);
    time_ns_ += count;
    return fxr::hal::kOkStatus;
  }

 private:
  fxr::host_sim::PanelEmulator* emulator_;
  uint64_t time_ns_ = 0;
};

class NullClock final : public fxr::hal::Clock {
 public:
  uint64_t now_us() override { return now_; }
  fxr::hal::Status delay_us(uint32_t us) override {
    now_ += us;
    return fxr::hal::kOkStatus;
  }

 private:
  uint64_t now_ = 0;
};

struct Sink {
  fxr::hal::PanelSsd0323* panel;
  fxr::app::FrameHash hash;
  bool operator()(const fxr::RenderTarget<fxr::app::DemoOledFormat, fxr::app::DemoDepth>& band) {
    hash.add_band(band);
    return panel
        ->write_rect(fxr::hal::Rect{0, band.band_y0, fxr::app::kOledWidth, band.band_rows},
                     band.plane[0], band.plane_stride[0])
        .ok();
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fxr_board_oled_reference <frames> <glass.ppm>\n";
    return 2;
  }
  const long frames = std::strtol(argv[1], nullptr, 10);
  if (frames < 1 || frames > 1000) {
    std::cerr << "fxr_board_oled_reference: frames must be 1..1000\n";
    return 2;
  }
  const fxr::host_sim::EmulatorModule* module =
      fxr::host_sim::find_emulator_module("ssd0323-128x64");
  if (module == nullptr) {
    std::cerr << "fxr_board_oled_reference: no ssd0323-128x64 emulator in the catalogue\n";
    return 1;
  }
  std::unique_ptr<fxr::host_sim::PanelEmulator> emulator = fxr::host_sim::make_emulator(*module);
  EmulatorBus bus(emulator.get());
  fxr::hal::NoPins pins;
  NullClock clock;
  fxr::hal::PanelSsd0323 panel(fxr::hal::PanelIo{&bus, &pins, &clock});
  if (!panel.init().ok()) {
    std::cerr << "fxr_board_oled_reference: panel init failed\n";
    return 1;
  }
  using Format = fxr::app::DemoOledFormat;
  const uint32_t stride = Format::row_bytes(fxr::app::kOledWidth, 0);
  std::vector<uint8_t> colour(stride * fxr::app::kOledHeight);
  std::vector<fxr::app::DemoDepth::value_type> depth(fxr::app::kOledWidth * fxr::app::kOledHeight);
  std::vector<fxr::RasterVertex> vertices(fxr::app::kDemoMaxVertices);
  fxr::app::DemoFrameBuffers<Format> buffers;
  // The whole frame in one band: the firmware uses bands.
  buffers.band = fxr::BandBuffers<Format, fxr::app::DemoDepth>::single_plane(
      colour.data(), stride, depth.data(), fxr::app::kOledHeight);
  buffers.vertices = vertices.data();
  for (long f = 0; f < frames; ++f) {
    Sink sink{&panel, {}};
    if (!fxr::app::render_demo_frame(static_cast<uint32_t>(f), fxr::app::kOledWidth,
                                     fxr::app::kOledHeight, buffers, sink)) {
      std::cerr << "fxr_board_oled_reference: frame " << f << " failed\n";
      return 1;
    }
    char hash[16];
    std::snprintf(hash, sizeof hash, "0x%08x", sink.hash.value);
    std::cout << "fxr: frame " << f << " hash " << hash << "\n";
  }
  if (emulator->error_count() != 0) {
    std::cerr << "fxr_board_oled_reference: the SSD0323 emulator reports:\n"
              << emulator->error_report();
    return 1;
  }
  const fxr::host_sim::Image glass = emulator->glass();
  const int32_t w = glass.width * kMagnify;
  const int32_t h = glass.height * kMagnify;
  std::vector<uint8_t> rgb(static_cast<size_t>(w) * static_cast<size_t>(h) * 3u);
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      const uint8_t v = static_cast<uint8_t>(glass.sample(x / kMagnify, y / kMagnify, 0));
      uint8_t* p =
          &rgb[(static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 3u];
      p[0] = p[1] = p[2] = v;
    }
  }
  const std::string path = argv[2];
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << "P6\n" << w << " " << h << "\n255\n";
    out.write(reinterpret_cast<const char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
    if (!out) {
      std::cerr << "fxr_board_oled_reference: " << tmp << ": cannot write\n";
      return 1;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::cerr << "fxr_board_oled_reference: cannot rename " << tmp << " to " << path << "\n";
    return 1;
  }
  return 0;
}
