#include "commands/output_files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace fxr::tools {

void OutputFiles::expect(const std::string& path) {
  if (path.empty()) {
    return;
  }
  std::error_code ec;
  outputs_.push_back(Output{path, std::filesystem::exists(path, ec)});
}

host_sim::Result OutputFiles::check_writable() const {
  for (const Output& o : outputs_) {
    std::filesystem::path dir = std::filesystem::path(o.path).parent_path();
    if (dir.empty()) {
      dir = ".";
    }
    // The words write_file_atomic uses for the same failure, so the message does not depend
    // on which output would have failed first.
    std::error_code ec;
    int err = 0;
    if (!std::filesystem::exists(dir, ec)) {
      err = ENOENT;
    } else if (!std::filesystem::is_directory(dir, ec)) {
      err = ENOTDIR;
    } else if (::access(dir.c_str(), W_OK | X_OK) != 0) {
      err = errno;
    }
    if (err != 0) {
      return host_sim::Result::error(o.path + ": cannot create a temporary file in '" +
                                     dir.string() + "': " + std::strerror(err));
    }
  }
  return host_sim::Result();
}

void OutputFiles::remove_created() const {
  for (const Output& o : outputs_) {
    if (!o.existed) {
      std::error_code ec;
      std::filesystem::remove(o.path, ec);  // best effort: it may never have been written
    }
  }
}

}  // namespace fxr::tools
