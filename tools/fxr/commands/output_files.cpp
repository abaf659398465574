#include "commands/output_files.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <unordered_map>
#include <unordered_set>

#include "fxr/host_sim/atomic_file.hpp"

namespace fxr::tools {
namespace {

/// Which file `path` names: an existing file by its device and inode (so two names of it
/// match), a new one by its absolute path with the folders resolved ("./o.png" is "o.png").
std::string identity_of(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) == 0) {
    return "inode " + std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
  }
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(path, ec);
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(p, ec);
  return "path " + (ec ? p.lexically_normal() : canonical).string();
}

}  // namespace

void OutputFiles::expect(const std::string& path) {
  if (path.empty()) {
    return;
  }
  std::error_code ec;
  outputs_.push_back(Output{path, std::filesystem::exists(path, ec)});
}

host_sim::Result OutputFiles::check_writable() const {
  std::unordered_set<std::string> cleaned;  // folders whose stale temporary files are gone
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
      return host_sim::Result::error(
          host_sim::echo_path(o.path) + ": cannot create a temporary file in '" +
          host_sim::echo_path(dir.string()) + "': " + std::strerror(err));
    }
    if (host_sim::Result s = host_sim::check_replaceable(o.path); !s.ok()) {
      return s;
    }
    if (cleaned.insert(dir.string()).second) {
      static_cast<void>(host_sim::remove_stale_temporaries(dir.string()));
    }
  }
  std::unordered_map<std::string, std::size_t> seen;  // identity -> the first output's index
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    const auto [at, fresh] = seen.emplace(identity_of(outputs_[i].path), i);
    if (!fresh) {
      return host_sim::Result::error(host_sim::echo_path(outputs_[i].path) + " and " +
                                     host_sim::echo_path(outputs_[at->second].path) +
                                     " are the same file: give each output its own");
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
