#include "fxr/host_sim/result.hpp"

#include <cstring>

namespace fxr::host_sim {

std::string echo_input(std::string_view text, std::size_t limit) {
  static const char kHex[] = "0123456789abcdef";
  const std::size_t shown = text.size() < limit ? text.size() : limit;
  std::string out;
  out.reserve(shown + 24);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15u];
    }
  }
  if (shown < text.size()) {
    out += "...(" + std::to_string(text.size()) + " bytes)";
  }
  return out;
}

Result os_error(const std::string& path, const std::string& what, int errnum) {
  return Result::error(echo_path(path) + ": " + what + ": " + std::strerror(errnum));
}

}  // namespace fxr::host_sim
