// The files one command writes: all of them or none. Each file is already atomic
// (write_file_atomic: a temporary file, then rename); this adds the set's rule, so a command
// that fails on its second output does not leave the first behind.
#ifndef FXR_TOOLS_OUTPUT_FILES_HPP
#define FXR_TOOLS_OUTPUT_FILES_HPP

#include <string>
#include <vector>

#include "fxr/host_sim/result.hpp"

namespace fxr::tools {

class OutputFiles {
 public:
  /// Record `path` as an output of this run (empty paths are ignored), remembering whether
  /// a file is there already.
  void expect(const std::string& path);
  /// Before anything is written: every output's folder exists and is writable, so the usual
  /// mistakes (a missing folder, no permission) fail before the first file appears; no output
  /// is something write_file_atomic refuses to replace (a device, a FIFO, a symbolic link, a
  /// file with several hard links); and no two outputs are the same file (the same path, or
  /// two names of one existing file), which would overwrite one with the other.
  /// Also removes the temporary files that killed fxr processes left in those folders
  /// (host_sim::remove_stale_temporaries).
  host_sim::Result check_writable() const;
  /// After a failure: remove the outputs this run created. A file that existed before keeps
  /// whatever complete content it has (it is never left partial).
  void remove_created() const;

 private:
  struct Output {
    std::string path;
    bool existed;
  };
  std::vector<Output> outputs_;
};

}  // namespace fxr::tools

#endif  // FXR_TOOLS_OUTPUT_FILES_HPP
