#include "fxr/host_sim/panels/mipi_dbi_text.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "fxr/host_sim/atomic_file.hpp"

namespace fxr::host_sim {

namespace {

bool parse_byte(const std::string& token, uint8_t* out) {
  if (token.empty()) {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const unsigned long v = std::strtoul(token.c_str(), &end, 0);
  if (errno != 0 || end == nullptr || *end != '\0' || v > 255 || token[0] == '-' ||
      token[0] == '+') {
    return false;
  }
  *out = static_cast<uint8_t>(v);
  return true;
}

const char* hex_byte(uint32_t v, char* buf, size_t size) {
  return std::snprintf(buf, size, "0x%02x", v) > 0 ? buf : "?";
}

}  // namespace

Result parse_mipi_dbi_text(const std::string& text, const std::string& source,
                           std::vector<uint8_t>* firmware) {
  std::vector<uint8_t> out(hal::kMipiDbiMagic, hal::kMipiDbiMagic + sizeof hal::kMipiDbiMagic);
  out.push_back(hal::kMipiDbiVersion);
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) {
      line.resize(hash);
    }
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword)) {
      continue;
    }
    std::vector<uint8_t> values;
    std::string token;
    while (words >> token) {
      uint8_t v = 0;
      if (!parse_byte(token, &v)) {
        return Result::error(source + ":" + std::to_string(number) + ": '" + token +
                             "' is not a number from 0 to 255");
      }
      values.push_back(v);
    }
    const std::string where = source + ":" + std::to_string(number) + ": ";
    if (keyword == "delay") {
      if (values.size() != 1) {
        return Result::error(where + "'delay' takes one value (milliseconds, 0..255)");
      }
      out.push_back(0x00);
      out.push_back(1);
      out.push_back(values[0]);
    } else if (keyword == "command") {
      if (values.empty() || values.size() > 256) {
        return Result::error(where + "'command' takes the command byte and up to 255 parameters");
      }
      if (values[0] == 0x00 && values.size() == 2) {
        return Result::error(where + "command 0x00 with one parameter would be read as a delay");
      }
      out.push_back(values[0]);
      out.push_back(static_cast<uint8_t>(values.size() - 1));
      out.insert(out.end(), values.begin() + 1, values.end());
    } else {
      return Result::error(where + "unknown keyword '" + keyword +
                           "' (expected 'command' or 'delay')");
    }
  }
  if (out.size() < hal::kMipiDbiMinFileBytes) {
    return Result::error(source + ": no command or delay (a firmware file needs at least one)");
  }
  *firmware = std::move(out);
  return Result();
}

std::string format_mipi_dbi_text(const hal::MipiDbiFirmware& firmware) {
  std::ostringstream out;
  hal::MipiDbiRecordReader reader = firmware.records();
  hal::MipiDbiRecord r;
  char buf[8];
  while (reader.next(&r)) {
    if (r.is_delay()) {
      out << "delay " << int{r.delay_ms()} << "\n";
      continue;
    }
    out << "command " << hex_byte(r.command, buf, sizeof buf);
    for (uint32_t i = 0; i < r.param_count; ++i) {
      out << " " << hex_byte(r.params[i], buf, sizeof buf);
    }
    out << "\n";
  }
  return out.str();
}

Result load_mipi_dbi_file(const std::string& path, std::vector<uint8_t>* bytes) {
  std::vector<uint8_t> data;
  const Result read =
      read_file(path, &data, kMaxMipiDbiFileBytes, "a panel-mipi-dbi firmware file");
  if (!read.ok()) {
    return read;
  }
  hal::MipiDbiFirmware fw;
  const hal::Status s = hal::MipiDbiFirmware::parse(data.data(), data.size(), &fw);
  if (!s.ok()) {
    std::string why = data.size() < hal::kMipiDbiMinFileBytes ? "shorter than 18 bytes"
                      : s.detail < 15                         ? "the magic \"MIPI DBI\" is missing"
                      : s.detail == 15                        ? "unsupported format version"
                                       : "a record runs past the end of the file";
    return Result::error(path + ": not a panel-mipi-dbi firmware file: " + why + " (byte offset " +
                         std::to_string(s.detail) + ")");
  }
  *bytes = std::move(data);
  return Result();
}

}  // namespace fxr::host_sim
