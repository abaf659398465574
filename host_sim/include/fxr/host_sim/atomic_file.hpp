// Whole-file I/O. Writes are atomic: the bytes go to a temporary file in the destination's
// directory, which is flushed to disk (fsync) and then renamed over the destination, so a
// reader sees the old file or the complete new one, never a partial one. On any failure the
// temporary file is removed and nothing is left at the destination.
//
// Only a regular file is ever replaced: a destination that is a device node, a FIFO, a
// directory or a socket, a symbolic link (fxr does not write through links: it would replace
// the link, not its target) or a file with more than one hard link (the new file would split
// it from its other names) is refused with an error, untouched. A replaced file keeps its
// permission bits (and, for root, its owner and group).
#ifndef FXR_HOST_SIM_ATOMIC_FILE_HPP
#define FXR_HOST_SIM_ATOMIC_FILE_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/host_sim/result.hpp"

namespace fxr::host_sim {

/// Ok when `path` may be written by write_file_atomic: it does not exist, or it is a regular
/// file with one link (the checks above; done again by write_file_atomic itself).
Result check_replaceable(const std::string& path);

/// The start of every temporary file's name: ".fxr-tmp-<pid>-<n>-<destination's name>".
inline constexpr const char* kTemporaryPrefix = ".fxr-tmp-";

/// A file written in pieces and then put in place atomically (what write_file_atomic does in
/// one call): open() creates the temporary file, write() appends, commit() flushes it to disk
/// and renames it over the destination. Any failure, abort() or the destructor before
/// commit() removes the temporary file; the destination is then as it was.
class AtomicWriter {
 public:
  AtomicWriter() = default;
  ~AtomicWriter();
  AtomicWriter(const AtomicWriter&) = delete;
  AtomicWriter& operator=(const AtomicWriter&) = delete;
  AtomicWriter(AtomicWriter&&) = delete;
  AtomicWriter& operator=(AtomicWriter&&) = delete;

  /// Check `path` (check_replaceable) and create its temporary file.
  Result open(const std::string& path);
  Result write(const uint8_t* data, std::size_t size);
  Result commit();
  void abort();
  bool is_open() const { return fd_ >= 0; }

 private:
  Result fail(const char* what);  ///< abort, and the error of `what` with errno

  std::string path_;
  std::string tmp_;
  int fd_ = -1;
};

/// Remove the temporary files in `dir` that processes which no longer exist left behind
/// (killed before they could rename or remove them); returns how many.
std::size_t remove_stale_temporaries(const std::string& dir);

/// Replace `path` with exactly `size` bytes of `data` (new files get mode 0666 & ~umask; a
/// replaced file keeps its mode).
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
