// Whole-file I/O. Writes are atomic: the bytes go to a temporary file in the destination's
// directory, which is flushed to disk (fsync) and then renamed over the destination, so a
// reader sees the old file or the complete new one, never a partial one. On any failure the
// temporary file is removed and nothing is left at the destination.
#ifndef FXR_HOST_SIM_ATOMIC_FILE_HPP
#define FXR_HOST_SIM_ATOMIC_FILE_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/host_sim/result.hpp"

namespace fxr::host_sim {

/// Replace `path` with exactly `size` bytes of `data` (new files get mode 0666 & ~umask).
Result write_file_atomic(const std::string& path, const uint8_t* data, std::size_t size);

inline Result write_file_atomic(const std::string& path, const std::vector<uint8_t>& bytes) {
  return write_file_atomic(path, bytes.data(), bytes.size());
}

/// Read the whole of `path` into `out` (regular files only).
Result read_file(const std::string& path, std::vector<uint8_t>* out);

/// The same, refusing a file of more than `max_bytes` without reading past max_bytes + 64 KiB
/// ("<path>: more than N bytes, the limit of <what>"): a FIFO, a folder or a device is refused
/// after open (fstat), and a file that grows or lies about its size ends at the limit.
Result read_file(const std::string& path, std::vector<uint8_t>* out, std::size_t max_bytes,
                 const char* what);

/// Open `path` for reading if it is a regular file (checked with fstat on the open file, so
/// a FIFO is refused without blocking). On success *fd is the descriptor; close it.
Result open_regular_file(const std::string& path, int* fd);

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_ATOMIC_FILE_HPP
