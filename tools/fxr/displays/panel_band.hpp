// A finished band into a HAL display (a panel's frame buffer, damage tracked): the rows go
// out unchanged, since the band is rendered in the panel's wire format (wire_format_id).
#ifndef FXR_TOOLS_PANEL_BAND_HPP
#define FXR_TOOLS_PANEL_BAND_HPP

#include "displays/run_display.hpp"
#include "fxr/hal/display.hpp"
#include "fxr/host_sim/panels/simulated_display.hpp"

namespace fxr::tools {

inline Result write_band(hal::Display& display, const Band& band) {
  const hal::Status s = display.write_rect(hal::Rect{0, band.y0, display.width(), band.rows},
                                           band.plane[0], band.stride[0]);
  return s.ok() ? Result() : Result::error(host_sim::describe(s, "write_rect"));
}

}  // namespace fxr::tools

#endif  // FXR_TOOLS_PANEL_BAND_HPP
