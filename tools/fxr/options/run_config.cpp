#include "options/run_config.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "options/cli_text.hpp"

namespace fxr::tools {
namespace {

/// Decimal digits only (no sign, no spaces), value in [lo, hi].
bool parse_uint(const std::string& text, uint64_t lo, uint64_t hi, uint64_t* out) {
  if (text.empty() || text.size() > 12 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    return false;
  }
  const uint64_t v = std::strtoull(text.c_str(), nullptr, 10);  // <= 12 digits: no overflow
  if (v < lo || v > hi) {
    return false;
  }
  *out = v;
  return true;
}

bool parse_hex16(const std::string& text, uint16_t* out) {
  if (text.empty() || text.size() > 4 ||
      text.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) {
    return false;
  }
  *out = static_cast<uint16_t>(std::strtoul(text.c_str(), nullptr, 16));
  return true;
}

/// "gpiochip0:24" or "/dev/gpiochip0:24": a chip and a decimal line offset.
bool is_gpio_line(const std::string& text) {
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    return false;
  }
  uint64_t offset = 0;
  return parse_uint(text.substr(colon + 1), 0, 65535, &offset);
}

bool set_line(const std::string& key, const std::string& value, std::optional<std::string>* field,
              std::string* error) {
  if (!is_gpio_line(value)) {
    *error = key + ": '" + value + "' is not CHIP:LINE (e.g. gpiochip0:24)";
    return false;
  }
  *field = value;
  return true;
}

bool set_text(const std::string& key, const std::string& value, std::optional<std::string>* field,
              std::string* error) {
  if (value.empty()) {
    *error = key + ": empty value";
    return false;
  }
  // A device name or path never holds a control character, and one would garble the
  // messages that quote the value (a NUL also ends it for the C calls that open it).
  for (size_t i = 0; i < value.size(); ++i) {
    const auto c = static_cast<unsigned char>(value[i]);
    if (c < 0x20 || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", c);
      *error = key + ": the value holds a control character (byte " + code + " at offset " +
               std::to_string(i) + ")";
      return false;
    }
  }
  *field = value;
  return true;
}

}  // namespace

const std::vector<std::string>& display_setting_keys() {
  static const std::vector<std::string> keys = {"display",   "spi",    "spi-mode",
                                                "speed",     "dc",     "reset",
                                                "backlight", "cs",     "backlight-active-low",
                                                "overclock", "rotate", "usb",
                                                "firmware"};
  return keys;
}

bool parse_kernel_display(const std::string& display, KernelDisplayKind* kind, std::string* path) {
  struct Prefix {
    const char* name;
    KernelDisplayKind kind;
    const char* default_path;
  };
  const Prefix prefixes[] = {{"fbdev", KernelDisplayKind::kFbdev, kDefaultFbdevPath},
                             {"drm", KernelDisplayKind::kDrm, kDefaultDrmPath}};
  for (const Prefix& p : prefixes) {
    const size_t n = std::char_traits<char>::length(p.name);
    if (display == p.name) {
      *kind = p.kind;
      *path = p.default_path;
      return true;
    }
    if (display.size() > n && display.compare(0, n, p.name) == 0 && display[n] == ':') {
      *kind = p.kind;
      *path = display.substr(n + 1);
      return true;
    }
  }
  return false;
}

bool set_display_setting(const std::string& key, const std::string& value, DisplaySettings* s,
                         std::string* error) {
  uint64_t n = 0;
  if (key == "display") {
    KernelDisplayKind kind{};
    std::string path;
    if (parse_kernel_display(value, &kind, &path) && (path.empty() || path[0] != '/')) {
      const std::string prefix = kind == KernelDisplayKind::kFbdev ? "fbdev:" : "drm:";
      *error = key + ": '" + value + "' needs an absolute device path after '" + prefix +
               "' (e.g. " + prefix +
               (kind == KernelDisplayKind::kFbdev ? kDefaultFbdevPath : kDefaultDrmPath) + ")";
      return false;
    }
    return set_text(key, value, &s->display, error);
  }
  if (key == "spi") {
    return set_text(key, value, &s->spi, error);
  }
  if (key == "firmware") {
    return set_text(key, value, &s->firmware, error);
  }
  if (key == "spi-mode") {
    if (!parse_uint(value, 0, 3, &n)) {
      *error = key + ": '" + value + "' is not an SPI mode 0, 1, 2 or 3";
      return false;
    }
    s->spi_mode = static_cast<uint32_t>(n);
    return true;
  }
  if (key == "speed") {
    if (!parse_hertz(value, &n) || n < 1000 || n > 200'000'000) {
      *error = key + ": '" + value +
               "' is not a whole number of Hz in 1000..200000000 (units Hz, kHz, MHz: 62.5MHz)";
      return false;
    }
    s->speed_hz = static_cast<uint32_t>(n);
    return true;
  }
  if (key == "dc") {
    return set_line(key, value, &s->dc, error);
  }
  if (key == "reset") {
    return set_line(key, value, &s->reset, error);
  }
  if (key == "backlight") {
    return set_line(key, value, &s->backlight, error);
  }
  if (key == "cs") {
    return set_line(key, value, &s->cs, error);
  }
  if (key == "backlight-active-low" || key == "overclock") {
    if (value != "true" && value != "false") {
      *error = key + ": '" + value + "' is not true or false";
      return false;
    }
    (key == "overclock" ? s->overclock : s->backlight_active_low) = value == "true";
    return true;
  }
  if (key == "rotate") {
    if (!parse_uint(value, 0, 270, &n) || n % 90 != 0) {
      *error = key + ": '" + value + "' is not 0, 90, 180 or 270";
      return false;
    }
    s->rotate = static_cast<uint32_t>(n);
    return true;
  }
  if (key == "usb") {
    UsbSelector selector;
    if (!parse_usb_selector(value, &selector, error)) {
      *error = key + ": " + *error;
      return false;
    }
    s->usb = value;
    return true;
  }
  std::string known;
  for (const std::string& k : display_setting_keys()) {
    known += (known.empty() ? "" : ", ") + k;
  }
  *error = "unknown key '" + key + "' (known: " + known + ")";
  return false;
}

void overlay(const DisplaySettings& top, DisplaySettings* base) {
  auto take = [](const auto& from, auto* to) {
    if (from) {
      *to = from;
    }
  };
  take(top.display, &base->display);
  take(top.spi, &base->spi);
  take(top.spi_mode, &base->spi_mode);
  take(top.speed_hz, &base->speed_hz);
  take(top.dc, &base->dc);
  take(top.reset, &base->reset);
  take(top.backlight, &base->backlight);
  take(top.cs, &base->cs);
  take(top.backlight_active_low, &base->backlight_active_low);
  take(top.overclock, &base->overclock);
  take(top.rotate, &base->rotate);
  take(top.usb, &base->usb);
  take(top.firmware, &base->firmware);
}

bool parse_usb_selector(const std::string& text, UsbSelector* selector, std::string* error) {
  UsbSelector s;
  const size_t colon = text.find(':');
  const size_t slash = text.find('/');
  if (colon != std::string::npos && slash == std::string::npos) {
    s.by_ids = parse_hex16(text.substr(0, colon), &s.vendor) &&
               parse_hex16(text.substr(colon + 1), &s.product);
  } else if (slash != std::string::npos && colon == std::string::npos) {
    uint64_t bus = 0;
    uint64_t address = 0;
    s.by_address = parse_uint(text.substr(0, slash), 1, 255, &bus) &&
                   parse_uint(text.substr(slash + 1), 1, 127, &address);
    s.bus = static_cast<uint8_t>(bus);
    s.address = static_cast<uint8_t>(address);
  }
  if (!s.by_ids && !s.by_address) {
    *error = "'" + text +
             "' is neither VID:PID (hex, e.g. 1d50:614d) nor BUS/ADDRESS (decimal, "
             "e.g. 1/2, as lsusb prints them)";
    return false;
  }
  *selector = s;
  return true;
}

}  // namespace fxr::tools
