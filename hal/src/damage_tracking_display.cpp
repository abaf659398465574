#include "fxr/hal/damage_tracking_display.hpp"

namespace fxr::hal {

namespace {

uint32_t gray4_get(const uint8_t* row, int32_t x) {
  const uint8_t b = row[x >> 1];
  return (x & 1) != 0 ? b & 0x0Fu : b >> 4u;
}

void gray4_set(uint8_t* row, int32_t x, uint32_t v) {
  uint8_t* p = row + (x >> 1);
  *p = (x & 1) != 0 ? static_cast<uint8_t>((*p & 0xF0u) | v)
                    : static_cast<uint8_t>((*p & 0x0Fu) | (v << 4u));
}

}  // namespace

DamageTrackingDisplay::DamageTrackingDisplay(Panel& panel, uint8_t* framebuffer,
                                             uint32_t framebuffer_bytes, DamageOptions options)
    : panel_(&panel),
      fb_(framebuffer),
      fb_bytes_(framebuffer_bytes),
      options_(options),
      format_(panel.pixel_format()),
      width_(panel.width()),
      height_(panel.height()),
      stride_(row_bytes(panel.pixel_format(), panel.width())),
      alignment_(panel.alignment()),
      overhead_bytes_(options.rect_overhead_bytes != 0 ? options.rect_overhead_bytes
                                                       : panel.window_overhead_bytes()) {
  const uint32_t bpp = bits_per_pixel(format_);
  tracker_.set_cost(DamageCost{overhead_bytes_ * 8u, bpp});
  // A gap of g unchanged pixels costs g * bpp bits to resend: cheaper than a second
  // rectangle while g * bpp < overhead.
  span_gap_ = static_cast<int32_t>((overhead_bytes_ * 8u + bpp - 1u) / bpp);
  span_gap_ = span_gap_ < 1 ? 1 : span_gap_;
}

Status DamageTrackingDisplay::check() const {
  if (fb_ == nullptr || fb_bytes_ < stride_ * static_cast<uint32_t>(height_)) {
    return Status::error(StatusCode::kBufferTooSmall,
                         static_cast<int32_t>(stride_ * static_cast<uint32_t>(height_)));
  }
  if (panel_->width() != width_ || panel_->height() != height_) {
    return Status::error(StatusCode::kInvalidArgument);  // rotated since construction
  }
  return kOkStatus;
}

void DamageTrackingDisplay::add_span(int32_t y, int32_t x0, int32_t x1) {
  tracker_.add(align_outwards(Rect{x0, y, x1 - x0 + 1, 1}, alignment_, width_, height_));
}

Status DamageTrackingDisplay::write_rect(const Rect& rect, const uint8_t* pixels, uint32_t stride) {
  FXR_HAL_TRY(check());
  if (!rect.inside(width_, height_)) {
    return Status::error(StatusCode::kOutOfRange);
  }
  if (rect.empty()) {
    return kOkStatus;
  }
  if (pixels == nullptr || stride < row_bytes(format_, rect.width)) {
    return Status::error(StatusCode::kInvalidArgument);
  }
  const uint32_t bytes_pp = bits_per_pixel(format_) / 8u;  // 0 for Gray4
  for (int32_t r = 0; r < rect.height; ++r) {
    const uint8_t* src = pixels + static_cast<uint32_t>(r) * stride;
    uint8_t* dst = fb_ + static_cast<uint32_t>(rect.y + r) * stride_;
    int32_t span_start = -1;
    int32_t last_changed = -1;
    for (int32_t i = 0; i < rect.width; ++i) {
      const int32_t x = rect.x + i;
      bool changed = false;
      if (bytes_pp == 0) {
        const uint32_t v = gray4_get(src, i);
        changed = v != gray4_get(dst, x);
        if (changed) {
          gray4_set(dst, x, v);
        }
      } else {
        const uint8_t* s = src + static_cast<uint32_t>(i) * bytes_pp;
        uint8_t* d = dst + static_cast<uint32_t>(x) * bytes_pp;
        for (uint32_t b = 0; b < bytes_pp; ++b) {
          if (d[b] != s[b]) {
            d[b] = s[b];
            changed = true;
          }
        }
      }
      if (!changed) {
        continue;
      }
      if (span_start < 0) {
        span_start = x;
      } else if (x - last_changed - 1 >= span_gap_) {
        add_span(rect.y + r, span_start, last_changed);
        span_start = x;
      }
      last_changed = x;
    }
    if (span_start >= 0) {
      add_span(rect.y + r, span_start, last_changed);
    }
  }
  return kOkStatus;
}

Status DamageTrackingDisplay::flush() {
  FXR_HAL_TRY(check());
  const Rect full{0, 0, width_, height_};
  const bool send_full = whole_frame_dirty_ || options_.full_updates ||
                         tracker_.total_cost_bits() >= tracker_.cost().of(full);
  FlushStats stats;
  stats.full_frame = send_full;
  const uint32_t bpp = bits_per_pixel(format_);
  auto send = [&](const Rect& r) -> Status {
    const uint8_t* first = fb_ + static_cast<uint32_t>(r.y) * stride_ + pixel_offset(format_, r.x);
    FXR_HAL_TRY(panel_->write_rect(r, first, stride_));
    stats.rects += 1;
    stats.pixels += r.area();
    stats.bytes += overhead_bytes_ + (r.area() * bpp + 7u) / 8u;
    return kOkStatus;
  };
  if (send_full) {
    FXR_HAL_TRY(send(full));
  } else {
    for (const Rect& r : tracker_) {
      FXR_HAL_TRY(send(r));  // on failure the damage stays recorded for a retry
    }
  }
  tracker_.clear();
  whole_frame_dirty_ = false;
  last_flush_ = stats;
  return kOkStatus;
}

}  // namespace fxr::hal
