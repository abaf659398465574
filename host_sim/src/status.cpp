#include "fxr/host_sim/status.hpp"

#include <cstring>

namespace fxr::host_sim {

Status os_error(const std::string& path, const std::string& what, int errnum) {
  return Status::error(path + ": " + what + ": " + std::strerror(errnum));
}

}  // namespace fxr::host_sim
