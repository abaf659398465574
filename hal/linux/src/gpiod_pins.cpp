#include "fxr/hal/linux/gpiod_pins.hpp"

#include <gpiod.h>

#include <cerrno>
#include <cstdlib>
#include <map>

#include "fxr/hal/linux/errno_text.hpp"

#ifndef FXR_GPIOD_API
#error "FXR_GPIOD_API (1 or 2) comes from hal/linux/CMakeLists.txt"
#endif

namespace fxr::hal::linux_backend {

namespace {

constexpr int kPinCount = 4;
constexpr const char* kRoles[kPinCount] = {"reset", "backlight", "D/C", "CS"};

int pin_index(Pin pin) { return static_cast<int>(pin); }

// Idle level requested at open(): reset released, D/C command, backlight off, CS deselected.
int idle_value(int index) {
  switch (static_cast<Pin>(index)) {
    case Pin::kReset:
    case Pin::kCs:
      return 1;
    case Pin::kBacklight:
    case Pin::kDc:
      return 0;
  }
  return 0;
}

}  // namespace

std::string GpioLine::chip_path() const {
  if (chip.find('/') != std::string::npos) {
    return chip;
  }
  return "/dev/" + chip;
}

std::string GpioLine::text() const { return chip + ":" + std::to_string(offset); }

bool parse_gpio_line(const std::string& text, GpioLine* line, std::string* error) {
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    *error = "'" + text + "' is not CHIP:LINE (e.g. gpiochip0:24)";
    return false;
  }
  const std::string digits = text.substr(colon + 1);
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 6) {
    *error = "'" + text + "': the line offset '" + digits + "' is not a number";
    return false;
  }
  line->chip = text.substr(0, colon);
  line->offset = static_cast<uint32_t>(std::strtoul(digits.c_str(), nullptr, 10));
  return true;
}

std::string describe_gpio_error(const GpioLine& line, const char* role, const std::string& what,
                                int err, const std::string& holder) {
  std::string msg =
      "GPIO " + line.text() + " (" + role + "): " + what + ": " + errno_text(err) + ".";
  switch (err) {
    case ENOENT:
    case ENODEV:
    case ENOTTY:
      msg += " No GPIO chip " + line.chip_path() + ": list the chips with gpiodetect.";
      break;
    case EACCES:
    case EPERM:
      msg += " Permission denied: add the user to the group owning " + line.chip_path() +
             " (Raspberry Pi OS: sudo usermod -aG gpio $USER, then log in again) or add a udev "
             "rule.";
      break;
    case EBUSY:
      msg += " The line is already in use by " +
             (holder.empty() ? std::string("another user (the kernel or a program)")
                             : "'" + holder + "'") +
             ": free it (stop that program, remove the overlay that claims the pin) or pick "
             "another line.";
      break;
    case EINVAL:
      msg += " The chip has no such line: see gpioinfo " + line.chip + ".";
      break;
    default:
      break;
  }
  return msg;
}

#if FXR_GPIOD_API == 1

const char* gpiod_library_version() { return gpiod_version_string(); }

struct GpiodPins::Impl {
  std::map<std::string, gpiod_chip*> chips;
  gpiod_line* lines[kPinCount] = {};

  ~Impl() { release(); }
  void release() {
    for (gpiod_line*& l : lines) {
      if (l != nullptr) {
        gpiod_line_release(l);
        l = nullptr;
      }
    }
    for (auto& entry : chips) {
      gpiod_chip_close(entry.second);
    }
    chips.clear();
  }
};

Status GpiodPins::open(const GpiodPinsConfig& config) {
  close();
  impl_ = std::make_unique<Impl>();
  const GpioLine* wanted[kPinCount] = {&config.reset, &config.backlight, &config.dc, &config.cs};
  for (int i = 0; i < kPinCount; ++i) {
    const GpioLine& line = *wanted[i];
    if (!line.wired()) {
      continue;
    }
    const std::string path = line.chip_path();
    gpiod_chip* chip = nullptr;
    auto found = impl_->chips.find(path);
    if (found != impl_->chips.end()) {
      chip = found->second;
    } else {
      chip = gpiod_chip_open(path.c_str());
      if (chip == nullptr) {
        const int err = errno;
        last_error_ = describe_gpio_error(line, kRoles[i], "open " + path, err);
        impl_.reset();
        return status_from_errno(err);
      }
      impl_->chips[path] = chip;
    }
    if (line.offset >= gpiod_chip_num_lines(chip)) {
      last_error_ = describe_gpio_error(line, kRoles[i],
                                        "line " + std::to_string(line.offset) + " of " +
                                            std::to_string(gpiod_chip_num_lines(chip)),
                                        EINVAL);
      impl_.reset();
      return Status::error(StatusCode::kInvalidArgument, EINVAL);
    }
    gpiod_line* l = gpiod_chip_get_line(chip, line.offset);
    if (l == nullptr) {
      const int err = errno;
      last_error_ = describe_gpio_error(line, kRoles[i], "get line", err);
      impl_.reset();
      return status_from_errno(err);
    }
    if (gpiod_line_request_output(l, config.consumer.c_str(), idle_value(i)) < 0) {
      const int err = errno;
      std::string holder;
      if (err == EBUSY && gpiod_line_update(l) == 0 && gpiod_line_consumer(l) != nullptr) {
        holder = gpiod_line_consumer(l);
      }
      last_error_ = describe_gpio_error(line, kRoles[i], "request as output", err, holder);
      impl_.reset();
      return status_from_errno(err);
    }
    impl_->lines[i] = l;
  }
  last_error_.clear();
  return kOkStatus;
}

bool GpiodPins::has(Pin pin) const {
  return impl_ != nullptr && impl_->lines[pin_index(pin)] != nullptr;
}

Status GpiodPins::set(Pin pin, Level level) {
  if (!has(pin)) {
    return Status::error(StatusCode::kNotSupported);
  }
  const int i = pin_index(pin);
  if (gpiod_line_set_value(impl_->lines[i], level == Level::kHigh ? 1 : 0) < 0) {
    const int err = errno;
    GpioLine line;
    line.chip = gpiod_chip_name(gpiod_line_get_chip(impl_->lines[i]));
    line.offset = gpiod_line_offset(impl_->lines[i]);
    last_error_ = describe_gpio_error(line, kRoles[i], "set value", err);
    return status_from_errno(err);
  }
  ++sets_[i];
  return kOkStatus;
}

#else  // FXR_GPIOD_API == 2

const char* gpiod_library_version() { return gpiod_api_version(); }

struct GpiodPins::Impl {
  gpiod_line_request* requests[kPinCount] = {};
  uint32_t offsets[kPinCount] = {};
  GpioLine names[kPinCount];

  ~Impl() { release(); }
  void release() {
    for (gpiod_line_request*& r : requests) {
      if (r != nullptr) {
        gpiod_line_request_release(r);
        r = nullptr;
      }
    }
  }
};

namespace {

// Who holds `offset` on `chip`, from its line info ("" if unknown).
std::string line_holder(gpiod_chip* chip, uint32_t offset) {
  std::string holder;
  gpiod_line_info* info = gpiod_chip_get_line_info(chip, offset);
  if (info != nullptr) {
    if (gpiod_line_info_is_used(info) && gpiod_line_info_get_consumer(info) != nullptr) {
      holder = gpiod_line_info_get_consumer(info);
    }
    gpiod_line_info_free(info);
  }
  return holder;
}

gpiod_line_request* request_output(gpiod_chip* chip, uint32_t offset, const char* consumer,
                                   int value) {
  gpiod_line_settings* settings = gpiod_line_settings_new();
  gpiod_line_config* line_cfg = gpiod_line_config_new();
  gpiod_request_config* req_cfg = gpiod_request_config_new();
  gpiod_line_request* request = nullptr;
  if (settings != nullptr && line_cfg != nullptr && req_cfg != nullptr &&
      gpiod_line_settings_set_direction(settings, GPIOD_LINE_DIRECTION_OUTPUT) == 0 &&
      gpiod_line_settings_set_output_value(
          settings, value != 0 ? GPIOD_LINE_VALUE_ACTIVE : GPIOD_LINE_VALUE_INACTIVE) == 0 &&
      gpiod_line_config_add_line_settings(line_cfg, &offset, 1, settings) == 0) {
    gpiod_request_config_set_consumer(req_cfg, consumer);
    request = gpiod_chip_request_lines(chip, req_cfg, line_cfg);
  }
  const int err = errno;
  gpiod_request_config_free(req_cfg);
  gpiod_line_config_free(line_cfg);
  gpiod_line_settings_free(settings);
  errno = err;
  return request;
}

}  // namespace

Status GpiodPins::open(const GpiodPinsConfig& config) {
  close();
  impl_ = std::make_unique<Impl>();
  const GpioLine* wanted[kPinCount] = {&config.reset, &config.backlight, &config.dc, &config.cs};
  for (int i = 0; i < kPinCount; ++i) {
    const GpioLine& line = *wanted[i];
    if (!line.wired()) {
      continue;
    }
    const std::string path = line.chip_path();
    gpiod_chip* chip = gpiod_chip_open(path.c_str());
    if (chip == nullptr) {
      const int err = errno;
      last_error_ = describe_gpio_error(line, kRoles[i], "open " + path, err);
      impl_.reset();
      return status_from_errno(err);
    }
    gpiod_line_request* request =
        request_output(chip, line.offset, config.consumer.c_str(), idle_value(i));
    if (request == nullptr) {
      const int err = errno;
      const std::string holder = err == EBUSY ? line_holder(chip, line.offset) : std::string();
      gpiod_chip_close(chip);
      last_error_ = describe_gpio_error(line, kRoles[i], "request as output", err, holder);
      impl_.reset();
      return status_from_errno(err);
    }
    gpiod_chip_close(chip);  // a request outlives its chip handle in 2.x
    impl_->requests[i] = request;
    impl_->offsets[i] = line.offset;
    impl_->names[i] = line;
  }
  last_error_.clear();
  return kOkStatus;
}

bool GpiodPins::has(Pin pin) const {
  return impl_ != nullptr && impl_->requests[pin_index(pin)] != nullptr;
}

Status GpiodPins::set(Pin pin, Level level) {
  if (!has(pin)) {
    return Status::error(StatusCode::kNotSupported);
  }
  const int i = pin_index(pin);
  if (gpiod_line_request_set_value(
          impl_->requests[i], impl_->offsets[i],
          level == Level::kHigh ? GPIOD_LINE_VALUE_ACTIVE : GPIOD_LINE_VALUE_INACTIVE) < 0) {
    const int err = errno;
    last_error_ = describe_gpio_error(impl_->names[i], kRoles[i], "set value", err);
    return status_from_errno(err);
  }
  ++sets_[i];
  return kOkStatus;
}

#endif  // FXR_GPIOD_API

GpiodPins::GpiodPins() = default;
GpiodPins::~GpiodPins() = default;

void GpiodPins::close() { impl_.reset(); }

}  // namespace fxr::hal::linux_backend
