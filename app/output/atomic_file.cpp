#include "output/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace cranelab::output {
namespace {
std::string folderOf(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

/// Writes all of `bytes`, retrying short writes; false with errno set on failure.
bool writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

void syncFolder(const std::string& folder) {
  // Makes the rename itself durable. Some file systems refuse fsync on a folder: not an error.
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}
}  // namespace

std::string writeFailure(const std::string& path, int errnum) {
  return "cannot write '" + path + "': " + std::strerror(errnum);
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  if (path.empty()) throw WriteError{"cannot write '': empty file name"};
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw WriteError{"cannot write '" + path + "': not a regular file"};
  // A symbolic link is followed: its target is replaced, the link stays.
  char resolved[PATH_MAX];
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode) && ::realpath(path.c_str(), resolved))
    return writeFileAtomically(resolved, bytes);
  // A short name of this process's own in the same folder (a long target name still fits),
  // O_EXCL, created 0666 & ~umask; an existing file keeps its permission bits.
  static std::atomic<unsigned> counter{0};
  const std::string temp = folderOf(path) + "/.#cl-" + std::to_string(::getpid()) + "-" +
                           std::to_string(counter.fetch_add(1));
  struct stat old {};
  const bool replacing = ::stat(path.c_str(), &old) == 0;
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw WriteError{writeFailure(path, errno)};  // the name the user gave
  if (replacing) ::fchmod(fd, old.st_mode & 07777);
  const bool ok = writeAll(fd, bytes) && ::fsync(fd) == 0;
  const int write_errno = errno;
  const bool closed = ::close(fd) == 0;
  const int close_errno = errno;
  if (!ok || !closed) {
    ::unlink(temp.c_str());
    throw WriteError{writeFailure(path, !ok ? write_errno : close_errno)};
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(temp.c_str());
    throw WriteError{writeFailure(path, e)};
  }
  syncFolder(folderOf(path));
}

}  // namespace cranelab::output
