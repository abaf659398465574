// What an SPI link allows. Full frames: fps = f_SCK / (W * H * c), c = SCK clocks per pixel
// (16 for RGB565, 24 for RGB666 sent as three bytes, 4 for Gray4); e.g. 240x240 RGB565 at
// 62.5 MHz: 62 500 000 / 921 600 = 67.8 fps. Any stream: fps = f_SCK / (8 * bytes per frame).
#ifndef FXR_HOST_SIM_PANELS_LINK_BUDGET_HPP
#define FXR_HOST_SIM_PANELS_LINK_BUDGET_HPP

#include <cstdint>

#include "fxr/hal/pixel_format.hpp"

namespace fxr::host_sim {

/// Frames per second when every frame sends W x H pixels of `bits_per_pixel` and nothing else.
double full_frame_fps(uint64_t sck_hz, int32_t width, int32_t height, uint32_t bits_per_pixel);

/// Frames per second when every frame sends `bytes_per_frame` bytes (commands included).
double link_fps(uint64_t sck_hz, double bytes_per_frame);

/// Bytes of one full-frame update: the pixels plus one window's addressing overhead.
uint64_t full_frame_bytes(int32_t width, int32_t height, hal::PixelFormat format,
                          uint32_t window_overhead_bytes);

/// SCK time for `bytes`, in nanoseconds, rounded up.
uint64_t transfer_ns(uint64_t sck_hz, uint64_t bytes);

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_PANELS_LINK_BUDGET_HPP
