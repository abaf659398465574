#include "fxr/host_sim/panels/panel_emulator.hpp"

#include <sstream>
#include <utility>

#include "fxr/host_sim/image_file.hpp"

namespace fxr::host_sim {

const char* protocol_error_kind_name(ProtocolErrorKind kind) {
  switch (kind) {
    case ProtocolErrorKind::kUnknownCommand:
      return "UnknownCommand";
    case ProtocolErrorKind::kMissingParameters:
      return "MissingParameters";
    case ProtocolErrorKind::kUnexpectedData:
      return "UnexpectedData";
    case ProtocolErrorKind::kPixelsBeforeWindow:
      return "PixelsBeforeWindow";
    case ProtocolErrorKind::kWindowOutsideRam:
      return "WindowOutsideRam";
    case ProtocolErrorKind::kTooSoon:
      return "TooSoon";
    case ProtocolErrorKind::kBytesDuringReset:
      return "BytesDuringReset";
    case ProtocolErrorKind::kResetPulseTooShort:
      return "ResetPulseTooShort";
    case ProtocolErrorKind::kUnsupportedPixelFormat:
      return "UnsupportedPixelFormat";
    case ProtocolErrorKind::kIncompletePixel:
      return "IncompletePixel";
    case ProtocolErrorKind::kLocked:
      return "Locked";
  }
  return "Unknown";
}

void PanelEmulator::receive(hal::DcLevel dc, const uint8_t* bytes, size_t count, uint64_t time_ns) {
  for (size_t i = 0; i < count; ++i) {
    const uint64_t offset = offset_++;
    if (reset_low_) {
      if (!reset_bytes_reported_) {
        report(ProtocolErrorKind::kBytesDuringReset, offset,
               "byte sent while the reset line is low (the controller ignores it)");
        reset_bytes_reported_ = true;
      }
      continue;
    }
    on_byte(dc, bytes[i], offset, time_ns);
  }
}

void PanelEmulator::set_pin(hal::Pin pin, hal::Level level, uint64_t time_ns) {
  if (pin == hal::Pin::kBacklight) {
    backlight_high_ = level == hal::Level::kHigh;
    return;
  }
  if (pin != hal::Pin::kReset) {
    return;
  }
  if (level == hal::Level::kLow) {
    if (!reset_low_) {
      reset_low_ = true;
      reset_low_since_ns_ = time_ns;
      reset_bytes_reported_ = false;
    }
    return;
  }
  if (!reset_low_) {
    return;
  }
  reset_low_ = false;
  const uint64_t pulse = time_ns - reset_low_since_ns_;
  if (pulse < kMinResetPulseNs) {
    std::ostringstream m;
    m << "reset pulse of " << pulse << " ns; it must last at least " << kMinResetPulseNs / 1000
      << " us (no reset happens)";
    report(ProtocolErrorKind::kResetPulseTooShort, offset_, m.str());
    return;
  }
  on_reset(time_ns);
}

void PanelEmulator::report(ProtocolErrorKind kind, uint64_t offset, std::string message) {
  ++error_count_;
  if (errors_.size() < kMaxErrors) {
    errors_.push_back(ProtocolError{kind, offset, std::move(message)});
  }
}

std::string PanelEmulator::error_report() const {
  std::ostringstream out;
  for (const ProtocolError& e : errors_) {
    out << controller() << " emulator, byte offset " << e.offset << ": "
        << protocol_error_kind_name(e.kind) << ": " << e.message << "\n";
  }
  if (error_count_ > errors_.size()) {
    out << "... and " << error_count_ - errors_.size() << " more\n";
  }
  return out.str();
}

Result PanelEmulator::write_glass(const std::string& path) const {
  return write_image(path, glass());
}

bool inside_inscribed_circle(int32_t gx, int32_t gy, int32_t w, int32_t h) {
  // Centre (gx + 1/2, gy + 1/2) against the ellipse of radii w/2, h/2, in doubled units.
  const int64_t dx = 2 * int64_t{gx} + 1 - w;
  const int64_t dy = 2 * int64_t{gy} + 1 - h;
  return dx * dx * int64_t{h} * h + dy * dy * int64_t{w} * w <= int64_t{w} * w * h * h;
}

}  // namespace fxr::host_sim
