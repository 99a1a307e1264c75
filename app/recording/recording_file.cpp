#include "recording/recording_file.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <new>
#include <unordered_map>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config/json_file.h"
#include "recording/run_recorder.h"

namespace cranelab::recording {
namespace {
/// A row of this program is a few hundred bytes; a longer "line" is not a CSV of rows
/// (a binary file, a file without newlines) and is refused before it fills the memory.
constexpr std::size_t kMaxLineBytes = 1 << 20;
constexpr std::size_t kReadChunkBytes = 1 << 20;

std::string quoted(std::string_view text) {
  return "'" + std::string(text) + "'";
}

std::string at(const std::string& path, std::uint64_t line) {
  return quoted(path) + " line " + std::to_string(line);
}

/// A cell as quoted in a message: at most 60 characters of it.
std::string shown(std::string_view cell) {
  return cell.size() <= 60 ? quoted(cell) : quoted(cell.substr(0, 57)) + "...";
}

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string notRegular(const struct stat& st) {
  return S_ISDIR(st.st_mode) ? "is a folder, not a file"
                             : "not a regular file (a device, FIFO or socket is not read)";
}

/// Opens a regular file. stat() first: opening a FIFO or a serial device is itself an
/// action (it blocks, or resets a board); O_NONBLOCK guards the race between the two.
int openRegularFile(const std::string& path) {
  if (path.empty()) throw RecordingError{"cannot read '': empty file name (expected a CSV file)"};
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw RecordingError{"cannot read " + quoted(path) + ": " + notRegular(st)};
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw RecordingError{"cannot read " + quoted(path) + ": " + std::strerror(errno)};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const std::string reason = S_ISREG(st.st_mode) ? std::strerror(errno) : notRegular(st);
    ::close(fd);
    throw RecordingError{"cannot read " + quoted(path) + ": " + reason};
  }
  return fd;
}

/// The lines of a file, read in chunks; a line is handed out without its '\n'.
class LineReader {
 public:
  LineReader(int fd, const std::string& path) : fd_(fd), path_(path) {}

  /// The next line, or false at the end. `terminated` says whether it ended with '\n'.
  bool next(std::string_view* line, bool* terminated) {
    for (;;) {
      const std::size_t newline = buffer_.find('\n', start_);
      if (newline != std::string::npos) return take(newline, true, line, terminated);
      if (at_end_) return start_ < buffer_.size() && take(buffer_.size(), false, line, terminated);
      fill();
    }
  }
  std::uint64_t lineNumber() const { return line_number_; }

 private:
  bool take(std::size_t end, bool terminated, std::string_view* line, bool* was_terminated) {
    *line = std::string_view(buffer_).substr(start_, end - start_);
    *was_terminated = terminated;
    start_ = terminated ? end + 1 : end;
    ++line_number_;
    return true;
  }

  void fill() {
    buffer_.erase(0, start_);
    start_ = 0;
    if (buffer_.size() > kMaxLineBytes)
      throw RecordingError{at(path_, line_number_ + 1) +
                           ": longer than 1 MiB (expected lines of comma-separated cells: is "
                           "this a CSV file?)"};
    const std::size_t old_size = buffer_.size();
    buffer_.resize(old_size + kReadChunkBytes);
    ssize_t n = -1;
    while ((n = ::read(fd_, buffer_.data() + old_size, kReadChunkBytes)) < 0 && errno == EINTR) {
    }
    if (n < 0) throw RecordingError{"cannot read " + quoted(path_) + ": " + std::strerror(errno)};
    buffer_.resize(old_size + static_cast<std::size_t>(n));
    at_end_ = n == 0;
  }

  int fd_;
  const std::string& path_;
  std::string buffer_;
  std::size_t start_ = 0;
  bool at_end_ = false;
  std::uint64_t line_number_ = 0;
};

std::string_view trimmed(std::string_view cell) {
  const auto first = cell.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return cell.substr(first, cell.find_last_not_of(" \t") - first + 1);
}

/// Splits at ',' into `cells` (reused from row to row: no allocation per row).
void splitCells(std::string_view line, std::vector<std::string_view>* cells) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  cells->clear();
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    cells->push_back(trimmed(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

/// std::from_chars: the same text in every locale (strtod follows LC_NUMERIC, which a Qt
/// program sets from the environment). A leading '+' is taken too.
bool parseNumber(std::string_view cell, double* value) {
  if (cell.size() > 1 && cell[0] == '+' && cell[1] != '-') cell.remove_prefix(1);
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), *value);
  return r.ec == std::errc() && r.ptr == cell.data() + cell.size() && !cell.empty();
}

bool isBlank(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return trimmed(line).empty();
}

void checkHeaderText(const std::string& path, std::string_view line) {
  const bool binary = std::any_of(line.begin(), line.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r';
  });
  if (binary)
    throw RecordingError{at(path, 1) +
                         ": expected a header line of column names, got binary data (is this "
                         "a CSV file?)"};
}

std::vector<RecordingColumn> headerColumns(const std::string& path, std::string_view line,
                                           const RecordingReadOptions& options) {
  checkHeaderText(path, line);
  std::vector<std::string_view> cells;
  splitCells(line, &cells);
  double ignored = 0;
  if (std::all_of(cells.begin(), cells.end(), [&](auto c) { return parseNumber(c, &ignored); }))
    throw RecordingError{at(path, 1) + ": expected a header line of column names, got numbers (" +
                         shown(line) + ")"};
  std::vector<RecordingColumn> columns;
  std::unordered_map<std::string_view, std::size_t> seen;  // name -> column number
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string where = at(path, 1) + ", column " + std::to_string(i + 1);
    if (cells[i].empty())
      throw RecordingError{where + ": expected a column name, got an empty cell"};
    if (const auto [it, added] = seen.try_emplace(cells[i], i + 1); !added)
      throw RecordingError{where + ": expected a column name of its own, got " + shown(cells[i]) +
                           " again (as column " + std::to_string(it->second) + ")"};
    RecordingColumn c;
    c.name = std::string(cells[i]);
    c.is_text = std::find(options.text_columns.begin(), options.text_columns.end(), c.name) !=
                options.text_columns.end();
    columns.push_back(std::move(c));
  }
  return columns;
}

/// Adds one row's cells to the columns. A text column maps its text to an index through
/// `index_of` (one map per column).
class RowParser {
 public:
  RowParser(const std::string& path, std::vector<RecordingColumn>& columns)
      : path_(path), columns_(columns), index_of_(columns.size()) {}

  void add(std::uint64_t line, const std::vector<std::string_view>& cells) {
    if (cells.size() != columns_.size())
      throw RecordingError{at(path_, line) + ": expected " + std::to_string(columns_.size()) +
                           " cells (one per column of the header), got " +
                           std::to_string(cells.size())};
    for (std::size_t i = 0; i < cells.size(); ++i) addCell(line, i, cells[i]);
  }

 private:
  void addCell(std::uint64_t line, std::size_t i, std::string_view cell) {
    RecordingColumn& c = columns_[i];
    if (c.is_text) {
      c.label_index.push_back(labelIndex(i, cell));
      return;
    }
    double v = 0;
    if (!parseNumber(cell, &v))
      throw RecordingError{at(path_, line) + ", column " + quoted(c.name) +
                           ": expected a number, got " + shown(cell)};
    c.numbers.push_back(v);
  }

  std::uint32_t labelIndex(std::size_t i, std::string_view cell) {
    RecordingColumn& c = columns_[i];
    // Nearly every row repeats the row before: look there first, without hashing.
    if (!c.label_index.empty() && c.labels[c.label_index.back()] == cell)
      return c.label_index.back();
    auto [it, added] =
        index_of_[i].try_emplace(std::string(cell), static_cast<std::uint32_t>(c.labels.size()));
    if (added) c.labels.emplace_back(cell);
    return it->second;
  }

  const std::string& path_;
  std::vector<RecordingColumn>& columns_;
  std::vector<std::unordered_map<std::string, std::uint32_t>> index_of_;
};

/// A recording still being written (or one whose program was killed): its last line may be
/// cut anywhere, even inside a number.
bool recordingInProgress(const Recording& r) {
  return r.metadata.value("recording").toString() == "in progress";
}

void readRows(Recording& r, LineReader& lines) {
  RowParser parser(r.csv_path, r.columns);
  std::vector<std::string_view> cells;
  std::string_view line;
  bool terminated = true;
  std::uint64_t first_blank = 0;  // a blank line is only an error when a row follows it
  while (lines.next(&line, &terminated)) {
    if (isBlank(line)) {
      if (first_blank == 0) first_blank = lines.lineNumber();
      continue;
    }
    if (first_blank != 0)
      throw RecordingError{at(r.csv_path, first_blank) + ": expected " +
                           std::to_string(r.columns.size()) + " cells, got an empty line"};
    if (!terminated && recordingInProgress(r)) {
      r.warnings.push_back(at(r.csv_path, lines.lineNumber()) +
                           " has no newline and the side file says the recording was in "
                           "progress: a torn last row, dropped");
      break;
    }
    splitCells(line, &cells);
    parser.add(lines.lineNumber(), cells);
    ++r.rows;
  }
}

void readHeader(Recording& r, LineReader& lines, const RecordingReadOptions& options) {
  std::string_view line;
  bool terminated = false;
  if (!lines.next(&line, &terminated) || isBlank(line))
    throw RecordingError{quoted(r.csv_path) +
                         (lines.lineNumber() == 0 ? " is empty" : " line 1 is empty") +
                         ": expected a header line of column names (e.g. t,x,theta,...)"};
  r.columns = headerColumns(r.csv_path, line, options);
}

/// A missing side file is no error (a `cranelab simulate --out` CSV has none).
void readSideFile(Recording& r) {
  struct stat st {};
  if (::stat(r.side_path.c_str(), &st) != 0 && errno == ENOENT) return;
  try {
    r.metadata = config::readJsonObject(r.side_path);
  } catch (const config::ConfigError& e) {
    // "PATH: reason" as the other messages of this file put it: 'PATH': reason.
    const std::string prefix = r.side_path + ": ";
    const bool named = e.message.compare(0, prefix.size(), prefix) == 0;
    throw RecordingError{"side file " + quoted(r.side_path) + ": " +
                         (named ? e.message.substr(prefix.size()) : e.message)};
  }
  r.has_side_file = true;
}

void checkSampleCount(Recording& r) {
  const QJsonValue samples = r.metadata.value("samples");
  if (samples.isDouble() && samples.toDouble() != static_cast<double>(r.rows))
    r.warnings.push_back("the side file " + quoted(r.side_path) + " says " +
                         std::to_string(static_cast<long long>(samples.toDouble())) + " samples, " +
                         quoted(r.csv_path) + " has " + std::to_string(r.rows) + " rows");
}
}  // namespace

const RecordingColumn* Recording::column(std::string_view name) const {
  for (const RecordingColumn& c : columns)
    if (c.name == name) return &c;
  return nullptr;
}

Recording readRecording(const std::string& csv_path, const RecordingReadOptions& options) {
  Recording r;
  r.csv_path = csv_path;
  r.side_path = RunRecorder::sidePath(csv_path);
  const FileDescriptor fd(openRegularFile(csv_path));
  readSideFile(r);  // first: it says whether a last line may be torn
  LineReader lines(fd.get(), r.csv_path);
  try {
    readHeader(r, lines, options);
    readRows(r, lines);
  } catch (const std::bad_alloc&) {
    throw RecordingError{"cannot read " + quoted(csv_path) + ": not enough memory (at line " +
                         std::to_string(lines.lineNumber()) + ")"};
  }
  checkSampleCount(r);
  return r;
}

}  // namespace cranelab::recording
