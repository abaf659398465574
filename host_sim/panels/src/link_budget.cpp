#include "fxr/host_sim/panels/link_budget.hpp"

namespace fxr::host_sim {

double full_frame_fps(uint64_t sck_hz, int32_t width, int32_t height, uint32_t bits_per_pixel) {
  const double clocks = static_cast<double>(width) * height * bits_per_pixel;
  return clocks > 0 ? static_cast<double>(sck_hz) / clocks : 0.0;
}

double link_fps(uint64_t sck_hz, double bytes_per_frame) {
  return bytes_per_frame > 0 ? static_cast<double>(sck_hz) / (8.0 * bytes_per_frame) : 0.0;
}

uint64_t full_frame_bytes(int32_t width, int32_t height, hal::PixelFormat format,
                          uint32_t window_overhead_bytes) {
  return uint64_t{hal::row_bytes(format, width)} * static_cast<uint64_t>(height) +
         window_overhead_bytes;
}

uint64_t transfer_ns(uint64_t sck_hz, uint64_t bytes) {
  if (sck_hz == 0) {
    return 0;
  }
  // bytes < 2^40 in any simulation, so bytes * 8e9 < 2^73 would overflow: split the division.
  const uint64_t bits = bytes * 8u;
  const uint64_t whole = bits / sck_hz;
  const uint64_t rest = bits % sck_hz;
  return whole * 1000000000u + (rest * 1000000000u + sck_hz - 1u) / sck_hz;
}

}  // namespace fxr::host_sim
