#include "output/row_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "output/atomic_file.h"

namespace cranelab::output {
namespace {
/// EISDIR and friends before open(): O_CREAT on a folder or a FIFO gives unclear errors.
int notARegularFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return 0;
  if (S_ISDIR(st.st_mode)) return EISDIR;
  return S_ISREG(st.st_mode) ? 0 : EINVAL;
}

std::string failure(const std::string& path, int errnum) {
  return errnum == EINVAL ? "cannot write '" + path + "': not a regular file"
                          : writeFailure(path, errnum);
}
}  // namespace

RowFile::RowFile(std::string path, Mode mode)
    : path_(std::move(path)),
      file_path_(mode == Mode::kViaTemporary ? path_ + ".partial" : path_),
      mode_(mode) {
  if (path_.empty()) throw WriteError{"cannot write '': empty file name"};
  if (const int e = notARegularFile(path_)) throw WriteError{failure(path_, e)};
  fd_ = ::open(file_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw WriteError{failure(path_, errno)};
}

RowFile::~RowFile() {
  abandon();
}

void RowFile::fail(int errnum) {
  // Cut a partly written batch back to its last whole row: shrinking needs no free space.
  int cut = -1;
  while ((cut = ::ftruncate(fd_, static_cast<off_t>(bytes_))) != 0 && errno == EINTR) {
  }
  ::lseek(fd_, static_cast<off_t>(bytes_), SEEK_SET);
  error_ = writeFailure(path_, errnum);
  struct stat st {};
  if (cut != 0 || ::fstat(fd_, &st) != 0 || st.st_size != static_cast<off_t>(bytes_))
    error_ += " (and it could not be cut back: the file may end in a partial row)";
}

bool RowFile::append(std::string_view rows, std::uint64_t count) {
  if (failed() || fd_ < 0) return false;
  std::size_t done = 0;
  while (done < rows.size()) {
    const ssize_t n = ::write(fd_, rows.data() + done, rows.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n == 0 ? ENOSPC : errno;
      // Keep the whole rows the disk did take; only the torn one at the end goes.
      const std::string_view taken = rows.substr(0, done);
      const std::size_t whole =
          taken.rfind('\n') == std::string_view::npos ? 0 : taken.rfind('\n') + 1;
      bytes_ += whole;
      rows_ += static_cast<std::uint64_t>(std::count(taken.begin(), taken.begin() + whole, '\n'));
      fail(e);
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  bytes_ += rows.size();
  rows_ += count;
  return true;
}

bool RowFile::sync() {
  if (fd_ < 0) return !failed();
  if (::fdatasync(fd_) != 0 && !failed()) error_ = writeFailure(path_, errno);
  return !failed();
}

bool RowFile::commit() {
  if (fd_ < 0) return !failed();
  sync();
  if (::close(fd_) != 0 && !failed()) error_ = writeFailure(path_, errno);
  fd_ = -1;
  if (mode_ == Mode::kViaTemporary) {
    if (!failed() && ::rename(file_path_.c_str(), path_.c_str()) != 0)
      error_ = writeFailure(path_, errno);
    if (failed()) ::unlink(file_path_.c_str());
  }
  return !failed();
}

void RowFile::abandon() {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
  if (mode_ == Mode::kViaTemporary) ::unlink(file_path_.c_str());
}

std::string RowFile::probe(const std::string& path) {
  if (path.empty()) return "cannot write '': empty file name";
  if (const int e = notARegularFile(path)) return failure(path, e);
  struct stat st {};
  const bool existed = ::lstat(path.c_str(), &st) == 0;  // a dangling link counts as there
  if (existed) {
    // An existing file: may it be opened for writing (no O_TRUNC: nothing changes)?
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) return failure(path, errno);
    ::close(fd);
  }
  // The folder must take a new file too: the file itself (if new) and the temporaries of
  // atomic replacement are created there.
  const auto slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? std::string(".")
                             : slash == 0               ? "/"
                                                        : path.substr(0, slash);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string test = folder + "/.#cl-probe-" + std::to_string(::getpid());
  const int fd = ::open(test.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return failure(existed ? folder : path, errno);
  ::close(fd);
  ::unlink(test.c_str());
  // NAME_MAX is 255: ".partial" (simulate --out) must still fit behind the name.
  if (name.size() > 247) return failure(path, ENAMETOOLONG);
  return {};
}

}  // namespace cranelab::output
