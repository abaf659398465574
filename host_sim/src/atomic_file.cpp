#include "fxr/host_sim/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <string>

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

/// Create a fresh temporary file beside `path`: ".fxr-tmp-<pid>-<n>-<name>", unique per
/// process and call, and recognisable by a later run (remove_stale_temporaries) if this
/// process dies before it renames or removes it. O_EXCL guarantees we never open somebody
/// else's file. Returns the fd or -1 (errno set).
int create_temporary(const std::string& path, std::string* tmp_path) {
  static std::atomic<unsigned> counter{0};
  const std::string prefix =
      directory_of(path) + "/" + kTemporaryPrefix + std::to_string(getpid()) + "-";
  for (int attempt = 0; attempt < 100; ++attempt) {
    *tmp_path = prefix + std::to_string(counter.fetch_add(1)) + "-" + file_name_of(path);
    // 0666 so that the umask, not us, decides the final permissions (as for any new file).
    const int fd = ::open(tmp_path->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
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

/// What `st` (from lstat) is, when it is not a regular file.
const char* kind_of(const struct stat& st) {
  if (S_ISLNK(st.st_mode)) {
    return "a symbolic link";
  }
  if (S_ISCHR(st.st_mode)) {
    return "a character device";
  }
  if (S_ISBLK(st.st_mode)) {
    return "a block device";
  }
  if (S_ISFIFO(st.st_mode)) {
    return "a FIFO";
  }
  if (S_ISDIR(st.st_mode)) {
    return "a directory";
  }
  if (S_ISSOCK(st.st_mode)) {
    return "a socket";
  }
  return "not a regular file";
}

/// The replaceability rule on lstat's answer for an existing `path`.
Result check_existing(const std::string& path, const struct stat& st) {
  if (S_ISLNK(st.st_mode)) {
    return Result::error(echo_path(path) +
                         ": is a symbolic link: refusing to replace it (fxr does not write "
                         "through links; name the file itself)");
  }
  if (!S_ISREG(st.st_mode)) {
    return Result::error(echo_path(path) + ": is " + kind_of(st) +
                         ", not a regular file: refusing to replace it");
  }
  if (st.st_nlink > 1) {
    return Result::error(echo_path(path) + ": has " + std::to_string(st.st_nlink) +
                         " hard links: refusing to replace it (the new file would not be "
                         "seen under its other names)");
  }
  return Result();
}

}  // namespace

Result check_replaceable(const std::string& path) {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) {
    // ENOENT: nothing to replace. Other errors (EACCES, ENOTDIR) show when writing.
    return Result();
  }
  return check_existing(path, st);
}

AtomicWriter::~AtomicWriter() { abort(); }

Result AtomicWriter::open(const std::string& path) {
  abort();
  if (path.empty() || path.back() == '/') {
    return Result::error("'" + echo_path(path) + "': not a file name");
  }
  struct stat old {};
  const bool replacing = lstat(path.c_str(), &old) == 0;
  if (replacing) {
    if (Result s = check_existing(path, old); !s.ok()) {
      return s;
    }
  }
  const int fd = create_temporary(path, &tmp_);
  if (fd < 0) {
    return os_error(
        path, "cannot create a temporary file in '" + echo_path(directory_of(path)) + "'", errno);
  }
  fd_ = fd;
  path_ = path;
  // The file being replaced keeps its permissions (a 0600 file must not become 0644) and,
  // when we may set them, its owner and group.
  if (replacing) {
    if (geteuid() == 0) {
      static_cast<void>(fchown(fd_, old.st_uid, old.st_gid));
    }
    if (fchmod(fd_, old.st_mode & 07777) != 0) {
      return fail("cannot set the permissions of the temporary file");
    }
  }
  return Result();
}

Result AtomicWriter::write(const uint8_t* data, std::size_t size) {
  if (fd_ < 0) {
    return Result::error("AtomicWriter: not open");
  }
  return write_all(fd_, data, size) ? Result() : fail("cannot write");
}

Result AtomicWriter::commit() {
  if (fd_ < 0) {
    return Result::error("AtomicWriter: not open");
  }
  if (fsync(fd_) != 0) {
    return fail("cannot flush to disk");
  }
  const int fd = fd_;
  fd_ = -1;
  if (close(fd) != 0) {
    return fail("cannot close");
  }
  if (rename(tmp_.c_str(), path_.c_str()) != 0) {
    return fail("cannot rename the temporary file into place");
  }
  tmp_.clear();
  sync_directory(directory_of(path_));
  return Result();
}

void AtomicWriter::abort() {
  if (fd_ >= 0) {
    static_cast<void>(close(fd_));
    fd_ = -1;
  }
  if (!tmp_.empty()) {
    static_cast<void>(unlink(tmp_.c_str()));
    tmp_.clear();
  }
}

Result AtomicWriter::fail(const char* what) {
  const int errnum = errno;
  abort();
  return os_error(path_, what, errnum);
}

Result write_file_atomic(const std::string& path, const uint8_t* data, std::size_t size) {
  AtomicWriter file;
  Result s = file.open(path);
  if (s.ok()) {
    s = file.write(data, size);
  }
  return s.ok() ? file.commit() : s;
}

std::size_t remove_stale_temporaries(const std::string& dir) {
  DIR* d = opendir(dir.empty() ? "." : dir.c_str());
  if (d == nullptr) {
    return 0;
  }
  std::size_t removed = 0;
  const std::string prefix = kTemporaryPrefix;
  while (const dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.compare(0, prefix.size(), prefix) != 0) {
      continue;
    }
    // ".fxr-tmp-<pid>-<n>-<name>": remove it when process <pid> is gone (kill(pid, 0) says
    // ESRCH); a live process's file, even another program's, stays.
    const std::size_t digits = name.find_first_not_of("0123456789", prefix.size());
    if (digits == prefix.size() || digits == std::string::npos || name[digits] != '-' ||
        digits - prefix.size() > 9) {
      continue;
    }
    const auto pid = static_cast<pid_t>(std::stol(name.substr(prefix.size(), digits)));
    if (pid <= 0 || pid == getpid() || kill(pid, 0) == 0 || errno != ESRCH) {
      continue;
    }
    const std::string path = (dir.empty() ? "." : dir) + "/" + name;
    struct stat st {};
    if (lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && unlink(path.c_str()) == 0) {
      ++removed;
    }
  }
  closedir(d);
  return removed;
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
    return Result::error(echo_path(path) + ": not a regular file");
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
