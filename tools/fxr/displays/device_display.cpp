#include "displays/device_display.hpp"

#include "displays/panel_band.hpp"

namespace fxr::tools {
namespace {

constexpr uint32_t kMaxFailuresInARow = 3;

}  // namespace

int32_t DeviceRunDisplay::width() const { return display().width(); }
int32_t DeviceRunDisplay::height() const { return display().height(); }
FormatId DeviceRunDisplay::format() const { return wire_format_id(display().pixel_format()); }

Result DeviceRunDisplay::take_band(const Band& band) { return write_band(display(), band); }

Result DeviceRunDisplay::present(std::ostream& err) {
  render_seconds_ += clock_.lap();
  Result s;
  for (;;) {
    s = flush();
    if (s.ok()) {
      failures_ = 0;
      break;
    }
    err << s.message() << "\n";
    if (++failures_ >= kMaxFailuresInARow) {
      s = Result::error("fxr run: " + name() + ": " + std::to_string(kMaxFailuresInARow) +
                        " failed frames in a row; giving up");
      break;
    }
    s = recover(err);
    if (!s.ok()) {
      break;
    }
  }
  send_seconds_ += clock_.lap();
  return s;
}

std::string DeviceRunDisplay::figures_text(uint32_t frames, uint64_t fragments_per_frame) const {
  return rendered_text(frames, render_seconds_, fragments_per_frame) + "; sent " +
         fps_text(frames, send_seconds_) + " fps\n  " + summary_text() + "\n";
}

}  // namespace fxr::tools
