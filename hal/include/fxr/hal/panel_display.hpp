// A Display with no frame buffer: every write_rect() goes straight to the panel and flush()
// has nothing left to do. For MCUs that render a band at a time (a 240x16 RGB565 band is
// 7.5 KiB); rectangles must honour the panel's alignment().
#ifndef FXR_HAL_PANEL_DISPLAY_HPP
#define FXR_HAL_PANEL_DISPLAY_HPP

#include "fxr/hal/display.hpp"
#include "fxr/hal/panel.hpp"

namespace fxr::hal {

class PanelDisplay final : public Display {
 public:
  explicit PanelDisplay(Panel& panel) : panel_(&panel) {}

  int32_t width() const override { return panel_->width(); }
  int32_t height() const override { return panel_->height(); }
  PixelFormat pixel_format() const override { return panel_->pixel_format(); }
  Status write_rect(const Rect& rect, const uint8_t* pixels, uint32_t stride) override {
    return panel_->write_rect(rect, pixels, stride);
  }
  Status flush() override { return kOkStatus; }

 private:
  Panel* panel_;
};

}  // namespace fxr::hal

#endif  // FXR_HAL_PANEL_DISPLAY_HPP
