#include "fxr/hal/panels/dcs_panel.hpp"

#include "fxr/hal/panels/dcs.hpp"
#include "fxr/hal/panels/init_records.hpp"

namespace fxr::hal {

DcsPanel::DcsPanel(const DcsModel& model, PanelIo io, const PanelGeometry& geometry,
                   const PanelOptions& options)
    : Panel(model.name, model.format, io, geometry, options),
      model_(&model),
      madctl_rotation0_(model.madctl_rotation0) {}

uint8_t DcsPanel::madctl() const {
  uint8_t m = dcs::madctl_for_rotation(madctl_rotation0_, rotation());
  m = static_cast<uint8_t>(m | madctl_extra_);
  if (options().colour_order == ColourOrder::kBgr) {
    m = static_cast<uint8_t>(m | dcs::kMadctlBGR);
  }
  return m;
}

void DcsPanel::offsets(uint16_t* column, uint16_t* row) const {
  const PanelGeometry& g = geometry();
  const uint8_t m = madctl();
  uint16_t ox = g.offset_x;
  uint16_t oy = g.offset_y;
  if ((m & dcs::kMadctlMX) != 0) {
    ox = static_cast<uint16_t>(g.ram_width - (g.width + g.offset_x));  // >= 0: geometry valid
  }
  if ((m & dcs::kMadctlMY) != 0) {
    oy = static_cast<uint16_t>(g.ram_height - (g.height + g.offset_y));
  }
  const bool mv = (m & dcs::kMadctlMV) != 0;
  *column = mv ? oy : ox;
  *row = mv ? ox : oy;
}

uint16_t DcsPanel::column_offset() const {
  uint16_t c = 0;
  uint16_t r = 0;
  offsets(&c, &r);
  return c;
}

uint16_t DcsPanel::row_offset() const {
  uint16_t c = 0;
  uint16_t r = 0;
  offsets(&c, &r);
  return r;
}

Status DcsPanel::use_firmware(const MipiDbiFirmware& firmware, bool adopt_settings) {
  if (firmware.empty()) {
    return Status::error(StatusCode::kInvalidArgument);
  }
  const MipiDbiRecord none;
  MipiDbiRecord madctl_record = none;
  MipiDbiRecord invert_record = none;
  bool have_madctl = false;
  bool have_invert = false;
  MipiDbiRecordReader reader = firmware.records();
  MipiDbiRecord r;
  while (reader.next(&r)) {
    if (r.command == dcs::kPixelFormat && r.param_count == 1 &&
        (r.params[0] & 0x07u) != (model_->colmod & 0x07u)) {
      return Status::error(StatusCode::kNotSupported, static_cast<int32_t>(r.offset));
    }
    if (r.command == dcs::kAddressMode && r.param_count == 1) {
      madctl_record = r;
      have_madctl = true;
    }
    if ((r.command == dcs::kInvertOn || r.command == dcs::kInvertOff) && r.param_count == 0) {
      invert_record = r;
      have_invert = true;
    }
  }
  if (adopt_settings && have_madctl) {
    const uint8_t m = madctl_record.params[0];
    const uint8_t orientation = m & dcs::kMadctlOrientation;
    Rotation rotation = Rotation::k0;
    if (rotation0_from_firmware_) {
      madctl_rotation0_ = orientation;
    } else {
      bool found = false;
      for (uint8_t i = 0; i < 4 && !found; ++i) {
        const Rotation candidate = static_cast<Rotation>(i);
        if (dcs::madctl_for_rotation(model_->madctl_rotation0, candidate) == orientation) {
          rotation = candidate;
          found = true;
        }
      }
      if (!found) {
        return Status::error(StatusCode::kNotSupported, static_cast<int32_t>(madctl_record.offset));
      }
    }
    madctl_extra_ = m & (dcs::kMadctlML | dcs::kMadctlMH);
    FXR_HAL_TRY(set_rotation(rotation));
    FXR_HAL_TRY(
        set_colour_order((m & dcs::kMadctlBGR) != 0 ? ColourOrder::kBgr : ColourOrder::kRgb));
  }
  if (adopt_settings && have_invert) {
    FXR_HAL_TRY(set_inversion(invert_record.command == dcs::kInvertOn));
  }
  firmware_ = firmware;
  return kOkStatus;
}

Status DcsPanel::do_init() {
  if (rotation0_from_firmware_ && firmware_.empty()) {
    return Status::error(StatusCode::kNotInitialized);  // the generic panel needs its file
  }
  if (has_pin(Pin::kReset)) {
    FXR_HAL_TRY(pulse_reset(kDcsResetPulseUs, model_->reset_wait_ms));
  } else {
    FXR_HAL_TRY(command(dcs::kSoftReset));
    FXR_HAL_TRY(delay_ms(clock(), model_->swreset_wait_ms));
  }
  // A reset leaves the controller in sleep-in: the 120 ms to the next SLPOUT count from here.
  last_sleep_change_us_ = clock().now_us();
  InitRecordsTrace trace;
  if (firmware_.empty()) {
    FXR_HAL_TRY(run_init_records(
        bus(), clock(), MipiDbiRecordReader(model_->init_records, model_->init_records_size, 0),
        &trace));
  } else {
    FXR_HAL_TRY(run_init_records(bus(), clock(), firmware_.records(), &trace));
  }
  if (trace.sleep_changed) {
    last_sleep_change_us_ = trace.last_sleep_change_us;
  }
  FXR_HAL_TRY(command1(dcs::kPixelFormat, model_->colmod));
  FXR_HAL_TRY(command1(dcs::kAddressMode, madctl()));
  FXR_HAL_TRY(command(options().invert ? dcs::kInvertOn : dcs::kInvertOff));
  FXR_HAL_TRY(command(dcs::kNormalMode));
  FXR_HAL_TRY(command(dcs::kDisplayOn));
  return delay_ms(clock(), model_->display_on_ms);
}

Status DcsPanel::do_apply_orientation() { return command1(dcs::kAddressMode, madctl()); }

Status DcsPanel::do_set_inversion(bool invert) {
  return command(invert ? dcs::kInvertOn : dcs::kInvertOff);
}

Status DcsPanel::wait_for_sleep_change() {
  const uint64_t now = clock().now_us();
  const uint64_t due = last_sleep_change_us_ + uint64_t{kDcsSleepToggleMs} * 1000u;
  if (now < due) {
    FXR_HAL_TRY(clock().delay_us(static_cast<uint32_t>(due - now)));  // < 120 000
  }
  return kOkStatus;
}

Status DcsPanel::do_set_sleep(bool asleep) {
  FXR_HAL_TRY(wait_for_sleep_change());
  FXR_HAL_TRY(command(asleep ? dcs::kEnterSleep : dcs::kExitSleep));
  last_sleep_change_us_ = clock().now_us();
  // DS: 5 ms before the next command after SLPIN/SLPOUT; sleep-out completes in 120 ms.
  return delay_ms(clock(), asleep ? 5u : model_->sleep_out_ms);
}

Status DcsPanel::do_set_display_on(bool on) {
  FXR_HAL_TRY(command(on ? dcs::kDisplayOn : dcs::kDisplayOff));
  return on ? delay_ms(clock(), model_->display_on_ms) : kOkStatus;
}

Status DcsPanel::do_write_rect(const Rect& rect, const uint8_t* pixels, uint32_t stride) {
  uint16_t column = 0;
  uint16_t row = 0;
  offsets(&column, &row);
  const uint32_t x0 = static_cast<uint32_t>(rect.x) + column;
  const uint32_t x1 = x0 + static_cast<uint32_t>(rect.width) - 1u;
  const uint32_t y0 = static_cast<uint32_t>(rect.y) + row;
  const uint32_t y1 = y0 + static_cast<uint32_t>(rect.height) - 1u;
  const uint8_t caset[4] = {static_cast<uint8_t>(x0 >> 8), static_cast<uint8_t>(x0),
                            static_cast<uint8_t>(x1 >> 8), static_cast<uint8_t>(x1)};
  const uint8_t raset[4] = {static_cast<uint8_t>(y0 >> 8), static_cast<uint8_t>(y0),
                            static_cast<uint8_t>(y1 >> 8), static_cast<uint8_t>(y1)};
  FXR_HAL_TRY(command(dcs::kColumnAddress, caset, 4));
  FXR_HAL_TRY(command(dcs::kPageAddress, raset, 4));
  FXR_HAL_TRY(command(dcs::kMemoryWrite));
  const uint32_t bytes = row_bytes(pixel_format(), rect.width);
  if (stride == bytes) {
    return bus().write(DcLevel::kData, pixels, size_t{bytes} * static_cast<uint32_t>(rect.height));
  }
  for (int32_t r = 0; r < rect.height; ++r) {
    FXR_HAL_TRY(bus().write(DcLevel::kData, pixels + static_cast<uint32_t>(r) * stride, bytes));
  }
  return kOkStatus;
}

}  // namespace fxr::hal
