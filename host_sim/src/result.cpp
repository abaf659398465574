#include "fxr/host_sim/result.hpp"

#include <cstring>

namespace fxr::host_sim {

Result os_error(const std::string& path, const std::string& what, int errnum) {
  return Result::error(path + ": " + what + ": " + std::strerror(errnum));
}

}  // namespace fxr::host_sim
