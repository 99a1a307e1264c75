#pragma once
// An append-only text file of whole rows (the trajectory and recording CSVs). Rows are
// handed over in batches of complete lines; a batch the disk does not take whole (full
// disk, I/O error) is cut back to the last whole row with ftruncate, and the file takes
// no more rows after that: a reader never finds a torn row or a gap, only an earlier end.
// kInPlace writes under the final name from the first row (a recording: a crash keeps
// what was synced); kViaTemporary writes PATH.partial and renames it at commit(), so
// nothing half-written is ever found under the final name (`cranelab simulate --out`).
#include <cstdint>
#include <string>
#include <string_view>

namespace cranelab::output {

class RowFile {
 public:
  enum class Mode { kInPlace, kViaTemporary };

  /// Creates (truncates) the file; throws WriteError naming the path and the OS reason.
  RowFile(std::string path, Mode mode);
  ~RowFile();  ///< abandon() unless committed
  RowFile(const RowFile&) = delete;
  RowFile& operator=(const RowFile&) = delete;

  /// Appends `rows` (complete lines, `count` of them). False, with error() set, if the file
  /// failed now or before; the file then ends at the last whole row.
  bool append(std::string_view rows, std::uint64_t count);
  /// fdatasync: rows appended so far survive a crash or a power loss.
  bool sync();
  /// Syncs and closes; kViaTemporary also renames to the final name. False on any failure.
  bool commit();
  /// Closes; kViaTemporary removes the temporary. The final name is left untouched.
  void abandon();

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  /// Rows on disk, whole (the header counts as one).
  std::uint64_t rows() const { return rows_; }
  const std::string& path() const { return path_; }

  /// Checks that `path` can be created or replaced as a regular file, without changing an
  /// existing file. Empty on success, else "cannot write 'PATH': REASON".
  static std::string probe(const std::string& path);

 private:
  void fail(int errnum);
  std::string path_, file_path_;
  Mode mode_;
  int fd_ = -1;
  std::uint64_t bytes_ = 0, rows_ = 0;
  std::string error_;
};

}  // namespace cranelab::output
