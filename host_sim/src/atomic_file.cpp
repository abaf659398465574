#include "fxr/host_sim/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cstdint>

namespace fxr::host_sim {
namespace {

/// The directory holding `path` ("." for a bare file name).
std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) {
    return ".";
  }
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string file_name_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// Create a fresh temporary file beside `path`. The name is unique per process and call;
/// O_EXCL guarantees we never open somebody else's file. Returns the fd or -1 (errno set).
int create_temporary(const std::string& path, std::string* tmp_path) {
  static std::atomic<unsigned> counter{0};
  const std::string prefix =
      directory_of(path) + "/." + file_name_of(path) + ".tmp-" + std::to_string(getpid()) + "-";
  for (int attempt = 0; attempt < 100; ++attempt) {
    *tmp_path = prefix + std::to_string(counter.fetch_add(1));
    // 0666 so that the umask, not us, decides the final permissions (as for any new file).
    const int fd = open(tmp_path->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) {
      return fd;
    }
  }
  return -1;
}

/// write(2) until everything is written, retrying on EINTR and short writes.
bool write_all(int fd, const uint8_t* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/// Flush the directory entry too (best effort: some file systems refuse fsync on a dir).
void sync_directory(const std::string& dir) {
  const int fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    static_cast<void>(fsync(fd));
    static_cast<void>(close(fd));
  }
}

/// Remove the temporary file after a failure, keeping the errno of that failure.
Result fail_and_remove(const std::string& path, const std::string& tmp, const char* what) {
  const int errnum = errno;
  static_cast<void>(unlink(tmp.c_str()));
  return os_error(path, what, errnum);
}

}  // namespace

Result write_file_atomic(const std::string& path, const uint8_t* data, std::size_t size) {
  if (path.empty() || path.back() == '/') {
    return Result::error("'" + path + "': not a file name");
  }
  std::string tmp;
  const int fd = create_temporary(path, &tmp);
  if (fd < 0) {
    return os_error(path, "cannot create a temporary file in '" + directory_of(path) + "'", errno);
  }
  if (!write_all(fd, data, size)) {
    const int errnum = errno;
    static_cast<void>(close(fd));
    errno = errnum;
    return fail_and_remove(path, tmp, "cannot write");
  }
  if (fsync(fd) != 0) {
    const int errnum = errno;
    static_cast<void>(close(fd));
    errno = errnum;
    return fail_and_remove(path, tmp, "cannot flush to disk");
  }
  if (close(fd) != 0) {
    return fail_and_remove(path, tmp, "cannot close");
  }
  if (rename(tmp.c_str(), path.c_str()) != 0) {
    return fail_and_remove(path, tmp, "cannot rename the temporary file into place");
  }
  sync_directory(directory_of(path));
  return Result();
}

Result open_regular_file(const std::string& path, int* fd_out) {
  // O_NONBLOCK: opening a FIFO must not hang; it is rejected below as not a regular file.
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    return os_error(path, "cannot open", errno);
  }
  struct stat st {};
  if (fstat(fd, &st) != 0) {
    const int errnum = errno;
    static_cast<void>(close(fd));
    return os_error(path, "cannot stat", errnum);
  }
  if (!S_ISREG(st.st_mode)) {
    static_cast<void>(close(fd));
    return Result::error(path + ": not a regular file");
  }
  *fd_out = fd;
  return Result();
}

Result read_file(const std::string& path, std::vector<uint8_t>* out, std::size_t max_bytes,
                 const char* what) {
  int fd = -1;
  Result s = open_regular_file(path, &fd);
  if (!s.ok()) {
    return s;
  }
  struct stat st {};
  const bool sized = fstat(fd, &st) == 0 && st.st_size >= 0;
  out->clear();
  // The size is only a hint (the file can change): never reserve past the limit.
  out->reserve(sized ? std::min<std::size_t>(static_cast<std::size_t>(st.st_size), max_bytes) : 0);
  std::array<uint8_t, 65536> buffer{};
  for (;;) {
    const ssize_t n = read(fd, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n < 0) {
      const int errnum = errno;
      static_cast<void>(close(fd));
      return os_error(path, "cannot read", errnum);
    }
    if (n == 0) {
      break;
    }
    if (static_cast<std::size_t>(n) > max_bytes - out->size()) {
      static_cast<void>(close(fd));
      out->clear();
      return Result::error(path + ": more than " + std::to_string(max_bytes) +
                           " bytes, the limit of " + what);
    }
    out->insert(out->end(), buffer.data(), buffer.data() + n);
  }
  static_cast<void>(close(fd));
  return Result();
}

Result read_file(const std::string& path, std::vector<uint8_t>* out) {
  return read_file(path, out, SIZE_MAX, "a file");
}

}  // namespace fxr::host_sim
