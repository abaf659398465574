#include "fxr/host_sim/panels/ssd1351_emulator.hpp"

#include <cstdio>
#include <sstream>
#include <string>
#include <utility>

#include "oled_address.hpp"

namespace fxr::host_sim {

namespace {

constexpr int kVariable = -2;
constexpr int kUnknown = -1;
constexpr int kPixels = -3;

/// Parameter bytes per opcode (docs/displays.md §5a); kVariable where the count is not
/// documented there.
// clang-format off
int ssd1351_params(uint8_t op) {
  switch (op) {
    case 0x15: case 0x75: return 2;
    case 0x5C: return kPixels;
    case 0x5D: return 0;
    case 0xA0: case 0xA1: case 0xA2: return 1;
    case 0xA4: case 0xA5: case 0xA6: case 0xA7: return 0;
    case 0xAB: return 1;
    case 0xAE: case 0xAF: return 0;
    case 0xB1: return 1;
    case 0xB2: return kVariable;
    case 0xB3: return 1;
    case 0xB4: return 3;
    case 0xB5: case 0xB6: return 1;
    case 0xB8: return 63;
    case 0xB9: return 0;
    case 0xBB: case 0xBE: return 1;
    case 0xC1: return 3;
    case 0xC7: case 0xCA: case 0xFD: return 1;
    case 0x96: return kVariable;
    case 0x9E: case 0x9F: return 0;
    default: return kUnknown;
  }
}
// clang-format on

bool is_protected(uint8_t op) {
  return op == 0xA2 || op == 0xB1 || op == 0xB3 || op == 0xBB || op == 0xBE || op == 0xC1;
}

std::string hex(uint32_t v) {
  char buf[8];
  const int n = std::snprintf(buf, sizeof buf, "0x%02X", v);
  return std::string(buf, n > 0 ? static_cast<size_t>(n) : 0u);
}

}  // namespace

Ssd1351Emulator::Ssd1351Emulator(GlassSpec glass) : glass_(glass), ram_(128u * 128u) {
  uint32_t h = 0x2545F491u;
  for (uint16_t& cell : ram_) {
    h ^= h << 13;
    h ^= h >> 17;
    h ^= h << 5;
    cell = static_cast<uint16_t>(h);
  }
}

void Ssd1351Emulator::on_reset(uint64_t /*time_ns*/) { reset_state(); }

void Ssd1351Emulator::reset_state() {
  expect_ = Expect::kNothing;
  interface_locked_ = false;
  protected_locked_ = true;
  remap_ = 0x40;
  start_line_ = 0;
  display_offset_ = 0;
  mode_ = 0xA6;
  asleep_ = true;
  col_start_ = row_start_ = 0;
  col_end_ = row_end_ = 127;
  col_seen_ = row_seen_ = false;
  have_hi_ = false;
}

void Ssd1351Emulator::on_byte(hal::DcLevel dc, uint8_t byte, uint64_t offset,
                              uint64_t /*time_ns*/) {
  if (dc == hal::DcLevel::kCommand) {
    end_command(offset);
    begin_command(byte, offset);
    return;
  }
  switch (expect_) {
    case Expect::kParams:
      params_[have_++] = byte;
      if (have_ == want_) {
        expect_ = Expect::kNothing;
        execute(offset);
      }
      return;
    case Expect::kPixels:
      pixel_byte(byte, offset);
      return;
    case Expect::kVariable:
    case Expect::kIgnore:
      return;
    case Expect::kNothing:
      if (!extra_reported_) {
        report(ProtocolErrorKind::kUnexpectedData, offset,
               "data byte " + hex(byte) + " after command " + hex(command_) +
                   ", which takes no more parameters");
        extra_reported_ = true;
      }
      return;
  }
}

void Ssd1351Emulator::end_command(uint64_t offset) {
  if (expect_ == Expect::kParams) {
    std::ostringstream m;
    m << "command " << hex(command_) << " at offset " << command_offset_ << " got " << int{have_}
      << " of its " << int{want_} << " parameter bytes before the next command";
    report(ProtocolErrorKind::kMissingParameters, offset, m.str());
  }
  if (expect_ == Expect::kPixels && have_hi_) {
    report(ProtocolErrorKind::kIncompletePixel, offset,
           "pixel data ended after the first byte of a two-byte pixel");
  }
  have_hi_ = false;
  expect_ = Expect::kNothing;
}

void Ssd1351Emulator::begin_command(uint8_t cmd, uint64_t offset) {
  command_ = cmd;
  command_offset_ = offset;
  have_ = 0;
  want_ = 0;
  extra_reported_ = false;
  const int n = ssd1351_params(cmd);
  if (n == kUnknown) {
    report(ProtocolErrorKind::kUnknownCommand, offset,
           "unknown command " + hex(cmd) + " for the SSD1351");
    expect_ = Expect::kIgnore;
    return;
  }
  if (interface_locked_ && cmd != 0xFD) {
    report(
        ProtocolErrorKind::kLocked, offset,
        "command " + hex(cmd) + " while the interface is locked (0xFD 0x16); send 0xFD 0x12 first");
    expect_ = Expect::kIgnore;
    return;
  }
  if (protected_locked_ && is_protected(cmd)) {
    report(ProtocolErrorKind::kLocked, offset,
           "command " + hex(cmd) + " is inaccessible until 0xFD 0xB1 (reset state: 0xFD 0xB0)");
    expect_ = Expect::kIgnore;
    return;
  }
  if (n == kVariable) {
    expect_ = Expect::kVariable;
  } else if (n == kPixels) {
    window_reported_ = false;
    if (col_seen_ && row_seen_ &&
        (col_start_ > col_end_ || row_start_ > row_end_ || col_end_ > 127 || row_end_ > 127)) {
      std::ostringstream m;
      m << "write RAM (0x5C) with window columns " << int{col_start_} << ".." << int{col_end_}
        << ", rows " << int{row_start_} << ".." << int{row_end_}
        << ": the RAM takes 0..127 each, start <= end";
      report(ProtocolErrorKind::kWindowOutsideRam, offset, m.str());
      expect_ = Expect::kIgnore;
      return;
    }
    col_ = col_start_;
    row_ = row_start_;
    expect_ = Expect::kPixels;
  } else if (n == 0) {
    expect_ = Expect::kNothing;
    execute(offset);
  } else {
    want_ = static_cast<uint8_t>(n);
    expect_ = Expect::kParams;
  }
}

void Ssd1351Emulator::execute(uint64_t offset) {
  switch (command_) {
    case 0x15:
      col_start_ = params_[0];
      col_end_ = params_[1];
      col_seen_ = true;
      break;
    case 0x75:
      row_start_ = params_[0];
      row_end_ = params_[1];
      row_seen_ = true;
      break;
    case 0xA0:
      if ((params_[0] >> 6) != 1u) {
        report(ProtocolErrorKind::kUnsupportedPixelFormat, offset,
               "remap " + hex(params_[0]) + " selects colour depth " +
                   std::to_string(params_[0] >> 6) + "; only 01 (65k, RGB565) is emulated");
      }
      remap_ = params_[0];
      break;
    case 0xA1:
      start_line_ = static_cast<uint8_t>(params_[0] & 127u);
      break;
    case 0xA2:
      display_offset_ = static_cast<uint8_t>(params_[0] & 127u);
      break;
    case 0xA4:
    case 0xA5:
    case 0xA6:
    case 0xA7:
      mode_ = command_;
      break;
    case 0xAE:
      asleep_ = true;
      break;
    case 0xAF:
      asleep_ = false;
      break;
    case 0xFD:
      if (params_[0] == 0x16) {
        interface_locked_ = true;
      } else if (params_[0] == 0x12) {
        interface_locked_ = false;
      } else if (params_[0] == 0xB0) {
        protected_locked_ = true;
      } else if (params_[0] == 0xB1) {
        protected_locked_ = false;
      }
      break;
    default:
      break;
  }
}

void Ssd1351Emulator::pixel_byte(uint8_t byte, uint64_t offset) {
  if (!col_seen_ || !row_seen_) {
    if (!window_reported_) {
      report(ProtocolErrorKind::kPixelsBeforeWindow, offset,
             "pixel data before both 0x15 (columns) and 0x75 (rows) since reset");
      window_reported_ = true;
    }
    return;
  }
  if (!have_hi_) {
    pixel_hi_ = byte;
    have_hi_ = true;
    return;
  }
  have_hi_ = false;
  ram_[static_cast<size_t>(row_) * 128u + col_] = static_cast<uint16_t>((pixel_hi_ << 8) | byte);
  advance_oled_address((remap_ & 0x01u) != 0, col_start_, col_end_, row_start_, row_end_, &col_,
                       &row_);
}

Image Ssd1351Emulator::glass() const {
  Image img = Image::make(glass_.width, glass_.height, 3, 8);
  if (in_reset() || asleep_ || mode_ == 0xA4) {
    return img;
  }
  const bool column_remap = (remap_ & 0x02u) != 0;
  const bool com_reversed = ((remap_ & 0x10u) != 0) != glass_.mirror_y;
  const bool swap = ((remap_ & 0x04u) != 0) != glass_.bgr_filters;
  for (int32_t gy = 0; gy < glass_.height; ++gy) {
    const int32_t scan = com_reversed ? 127 - gy : gy;
    const int32_t row = (scan + start_line_ + display_offset_) & 127;
    for (int32_t gx = 0; gx < glass_.width; ++gx) {
      const int32_t col = column_remap != glass_.mirror_x ? 127 - gx : gx;
      const uint32_t v = mode_ == 0xA5 ? 0xFFFFu : ram_cell(col, row);
      uint32_t a = v >> 11;
      const uint32_t g = (v >> 5) & 63u;
      uint32_t c = v & 31u;
      if (swap) {
        std::swap(a, c);
      }
      const bool inverse = mode_ == 0xA7;
      img.set_sample(gx, gy, 0, expand5(inverse ? 31u - a : a));
      img.set_sample(gx, gy, 1, expand6(inverse ? 63u - g : g));
      img.set_sample(gx, gy, 2, expand5(inverse ? 31u - c : c));
    }
  }
  return img;
}

}  // namespace fxr::host_sim
