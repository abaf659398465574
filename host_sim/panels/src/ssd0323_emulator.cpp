#include "fxr/host_sim/panels/ssd0323_emulator.hpp"

#include <cstdio>
#include <sstream>
#include <string>

#include "oled_address.hpp"

namespace fxr::host_sim {

namespace {

/// Parameter bytes per opcode (docs/displays.md §5b); -1 = unknown.
// clang-format off
int ssd0323_params(uint8_t op) {
  switch (op) {
    case 0x15: case 0x75: return 2;
    case 0x81: return 1;
    case 0x84: case 0x85: case 0x86: return 0;
    case 0xA0: case 0xA1: case 0xA2: return 1;
    case 0xA4: case 0xA5: case 0xA6: case 0xA7: return 0;
    case 0xA8: case 0xAD: return 1;
    case 0xAE: case 0xAF: return 0;
    case 0xB1: case 0xB2: case 0xB3: return 1;
    case 0xB8: return 8;
    case 0xBC: case 0xBE: case 0xBF: return 1;
    case 0xE3: return 0;
    default: return -1;
  }
}
// clang-format on

std::string hex(uint32_t v) {
  char buf[8];
  const int n = std::snprintf(buf, sizeof buf, "0x%02X", v);
  return std::string(buf, n > 0 ? static_cast<size_t>(n) : 0u);
}

}  // namespace

Ssd0323Emulator::Ssd0323Emulator(GlassSpec glass) : glass_(glass), ram_(64u * 80u) {
  uint32_t h = 0x1B873593u;
  for (uint8_t& b : ram_) {
    h ^= h << 13;
    h ^= h >> 17;
    h ^= h << 5;
    b = static_cast<uint8_t>(h);
  }
}

void Ssd0323Emulator::on_reset(uint64_t /*time_ns*/) {
  pending_ = false;
  remap_ = 0;
  mode_ = 0xA4;
  display_on_ = false;
  col_start_ = row_start_ = 0;
  col_end_ = 63;
  row_end_ = 79;
  col_seen_ = row_seen_ = false;
  window_ = Window::kUnset;
  data_reported_ = false;
}

void Ssd0323Emulator::on_byte(hal::DcLevel dc, uint8_t byte, uint64_t offset,
                              uint64_t /*time_ns*/) {
  if (dc == hal::DcLevel::kData) {
    if (pending_) {
      std::ostringstream m;
      m << "GDDRAM byte while " << hex(command_) << " (offset " << command_offset_ << ") waits for "
        << int{want_ - have_} << " more parameter byte(s); SSD0323 parameters go with D/C low";
      report(ProtocolErrorKind::kMissingParameters, offset, m.str());
      pending_ = false;
    }
    data_byte(byte, offset);
    return;
  }
  if (pending_) {
    params_[have_++] = byte;
    if (have_ == want_) {
      pending_ = false;
      execute(offset);
    }
    return;
  }
  const int n = ssd0323_params(byte);
  command_ = byte;
  command_offset_ = offset;
  if (n < 0) {
    report(ProtocolErrorKind::kUnknownCommand, offset,
           "unknown command " + hex(byte) + " for the SSD0323");
    return;
  }
  want_ = static_cast<uint8_t>(n);
  have_ = 0;
  pending_ = n > 0;
  if (n == 0) {
    execute(offset);
  }
}

void Ssd0323Emulator::execute(uint64_t /*offset*/) {
  switch (command_) {
    case 0x15:
    case 0x75: {
      const bool columns = command_ == 0x15;
      const uint8_t limit = columns ? 63 : 79;
      if (params_[0] > params_[1] || params_[1] > limit) {
        std::ostringstream m;
        m << hex(command_) << " " << (columns ? "byte columns " : "rows ") << int{params_[0]}
          << ".." << int{params_[1]} << ": the GDDRAM takes 0.." << int{limit} << ", start <= end";
        report(ProtocolErrorKind::kWindowOutsideRam, command_offset_, m.str());
        window_ = Window::kInvalid;
        return;
      }
      if (columns) {
        col_start_ = params_[0];
        col_end_ = params_[1];
        col_seen_ = true;
      } else {
        row_start_ = params_[0];
        row_end_ = params_[1];
        row_seen_ = true;
      }
      col_ = col_start_;
      row_ = row_start_;
      window_ = col_seen_ && row_seen_ ? Window::kValid : Window::kUnset;
      data_reported_ = false;
      return;
    }
    case 0xA0:
      remap_ = params_[0];
      return;
    case 0xA4:
    case 0xA5:
    case 0xA6:
    case 0xA7:
      mode_ = command_;
      return;
    case 0xAE:
      display_on_ = false;
      return;
    case 0xAF:
      display_on_ = true;
      return;
    default:
      return;
  }
}

void Ssd0323Emulator::data_byte(uint8_t byte, uint64_t offset) {
  if (window_ == Window::kInvalid) {
    return;  // reported at the window command
  }
  if (window_ == Window::kUnset) {
    if (!data_reported_) {
      report(ProtocolErrorKind::kPixelsBeforeWindow, offset,
             "GDDRAM data before both 0x15 (columns) and 0x75 (rows) since reset");
      data_reported_ = true;
    }
    return;
  }
  ram_[static_cast<size_t>(row_) * 64u + col_] = byte;
  advance_oled_address((remap_ & 0x04u) != 0, col_start_, col_end_, row_start_, row_end_, &col_,
                       &row_);
}

Image Ssd0323Emulator::glass() const {
  Image img = Image::make(glass_.width, glass_.height, 1, 8);
  if (in_reset() || !display_on_ || mode_ == 0xA6) {
    return img;
  }
  const bool col_swap = ((remap_ & 0x01u) != 0) != glass_.mirror_x;
  const bool nibble_swap = ((remap_ & 0x02u) != 0) != glass_.mirror_x;
  const bool com_swap = ((remap_ & 0x10u) != 0) != glass_.mirror_y;
  for (int32_t gy = 0; gy < glass_.height; ++gy) {
    const int32_t row = com_swap ? 63 - gy : gy;
    for (int32_t gx = 0; gx < glass_.width; ++gx) {
      const int32_t bc = col_swap ? 63 - gx / 2 : gx / 2;
      const bool high = ((gx & 1) == 0) != nibble_swap;
      const uint8_t b = ram_byte(bc, row);
      uint32_t level = high ? b >> 4u : b & 0x0Fu;
      if (mode_ == 0xA5) {
        level = 15;
      } else if (mode_ == 0xA7) {
        level = 15u - level;
      }
      img.set_sample(gx, gy, 0, level * 17u);
    }
  }
  return img;
}

}  // namespace fxr::host_sim
