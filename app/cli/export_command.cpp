#include "cli/export_command.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <memory>
#include <new>
#include <unordered_set>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <matio.h>
#include <zlib.h>
#include <QJsonArray>
#include <QJsonObject>

#include "cli/argument_parser.h"
#include "output/atomic_file.h"
#include "output/row_file.h"
#include "recording/recording_file.h"
#include "recording/run_recorder.h"

#ifndef CRANELAB_VERSION
#define CRANELAB_VERSION "unknown"
#endif

namespace cranelab::cli {

// --- MATLAB names --------------------------------------------------------------------------
namespace {
constexpr std::size_t kMaxNameLength = 63;  // MATLAB's namelengthmax

bool isLetter(unsigned char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

bool isKeyword(const std::string& id) {
  static const char* const kKeywords[] = {"break",  "case",   "catch",     "classdef", "continue",
                                          "else",   "elseif", "end",       "for",      "function",
                                          "global", "if",     "otherwise", "parfor",   "persistent",
                                          "return", "spmd",   "switch",    "try",      "while"};
  return std::any_of(std::begin(kKeywords), std::end(kKeywords),
                     [&](const char* k) { return id == k; });
}

/// Like MATLAB's matlab.lang.makeValidName (which its jsondecode applies to keys), but
/// simpler to predict: every character that may not be in a name becomes one '_'.
std::string matlabIdentifier(std::string_view name) {
  std::string id;
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte: one '_' per character
    id += isLetter(c) || std::isdigit(c) || c == '_' ? ch : '_';
  }
  if (id.empty() || !isLetter(static_cast<unsigned char>(id[0]))) {
    id = "x" + id;
  } else if (isKeyword(id)) {
    id[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(id[0])));
    id = "x" + id;
  }
  if (id.size() > kMaxNameLength) id.resize(kMaxNameLength);
  return id;
}
}  // namespace

std::vector<std::string> matlabNames(const std::vector<std::string>& names,
                                     const std::vector<std::string>& reserved) {
  std::unordered_set<std::string> taken(reserved.begin(), reserved.end());
  std::vector<std::string> result;
  for (const std::string& name : names) {
    const std::string id = matlabIdentifier(name);
    std::string unique = id;
    for (int n = 1; taken.count(unique) != 0; ++n) {
      const std::string suffix = "_" + std::to_string(n);
      unique = id.substr(0, kMaxNameLength - suffix.size()) + suffix;
    }
    taken.insert(unique);
    result.push_back(unique);
  }
  return result;
}

// --- libmatio variables ----------------------------------------------------------------------
namespace {
struct MatVarFree {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatVar = std::unique_ptr<matvar_t, MatVarFree>;

/// Mat_VarCreate fails (nullptr) only when memory runs out, for the arguments given here.
MatVar created(matvar_t* v) {
  if (v == nullptr) throw std::bad_alloc();
  return MatVar(v);
}

MatVar emptyDouble() {
  size_t dims[2] = {0, 0};
  return created(Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, nullptr, 0));
}

/// An n×1 double column (copied); one value is 1×1.
MatVar doubleColumn(std::vector<double> values) {
  size_t dims[2] = {values.size(), 1};
  return created(Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, values.data(), 0));
}

/// An n×1 logical column (copied); one value is 1×1.
MatVar logicalColumn(std::vector<std::uint8_t> values) {
  size_t dims[2] = {values.size(), 1};
  return created(
      Mat_VarCreate(nullptr, MAT_C_UINT8, MAT_T_UINT8, 2, dims, values.data(), MAT_F_LOGICAL));
}

/// A 1×n char row in UTF-16, as MATLAB keeps char (any text survives, not only ASCII);
/// the empty text is 0×0, as MATLAB's ''.
MatVar charRow(const QString& text) {
  std::vector<std::uint16_t> units(text.utf16(), text.utf16() + text.size());
  size_t dims[2] = {1, units.size()};
  if (units.empty()) dims[0] = 0;
  return created(Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT16, 2, dims, units.data(), 0));
}

/// Hands `field` to element `index` of struct `s` (which then frees it).
void setField(matvar_t* s, std::size_t field_index, std::size_t index, MatVar field) {
  matvar_t* raw = field.release();
  Mat_VarFree(Mat_VarSetStructFieldByIndex(s, field_index, index, raw));
  if (Mat_VarGetStructFieldByIndex(s, field_index, index) != raw) {  // refused: still ours
    Mat_VarFree(raw);
    throw std::bad_alloc();
  }
}

void setCell(matvar_t* cell, std::size_t index, MatVar element) {
  matvar_t* raw = element.release();
  Mat_VarFree(Mat_VarSetCell(cell, static_cast<int>(index), raw));
  if (Mat_VarGetCell(cell, static_cast<int>(index)) != raw) {
    Mat_VarFree(raw);
    throw std::bad_alloc();
  }
}

MatVar jsonToMat(const QJsonValue& v);

std::vector<std::string> keysOf(const QJsonObject& o) {
  std::vector<std::string> keys;
  for (const QString& k : o.keys()) keys.push_back(k.toStdString());
  return keys;
}

/// An n×1 struct array (1×1 for one object) of objects with the same keys, the fields in
/// the keys' order (QJsonObject sorts them), named by matlabNames().
MatVar structArray(const std::vector<QJsonObject>& objects, const char* name) {
  const QJsonObject first = objects.empty() ? QJsonObject() : objects.front();
  const QStringList keys = first.keys();
  const std::vector<std::string> fields = matlabNames(keysOf(first));
  std::vector<const char*> field_names;
  for (const std::string& f : fields) field_names.push_back(f.c_str());
  size_t dims[2] = {objects.size(), 1};
  MatVar s = created(Mat_VarCreateStruct(name, 2, dims, field_names.data(),
                                         static_cast<unsigned>(field_names.size())));
  for (std::size_t i = 0; i < objects.size(); ++i)
    for (qsizetype f = 0; f < keys.size(); ++f)
      setField(s.get(), static_cast<std::size_t>(f), i, jsonToMat(objects[i].value(keys[f])));
  return s;
}

MatVar cellColumn(const QJsonArray& a) {
  size_t dims[2] = {static_cast<size_t>(a.size()), 1};
  MatVar cell = created(Mat_VarCreate(nullptr, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
  for (qsizetype i = 0; i < a.size(); ++i)
    setCell(cell.get(), static_cast<std::size_t>(i), jsonToMat(a[i]));
  return cell;
}

bool allOf(const QJsonArray& a, bool (QJsonValue::*is)() const) {
  return std::all_of(a.begin(), a.end(), [&](const QJsonValue& v) { return (v.*is)(); });
}

/// An array as MATLAB's jsondecode makes it: numbers (null as NaN) a double column,
/// booleans a logical column, objects with the same keys a struct array, anything else a
/// cell column; [] is [].
MatVar jsonArrayToMat(const QJsonArray& a) {
  if (a.isEmpty()) return emptyDouble();
  const bool numbers =
      std::all_of(a.begin(), a.end(),
                  [](const QJsonValue& v) { return v.isDouble() || v.isNull(); }) &&
      !allOf(a, &QJsonValue::isNull);
  if (numbers) {
    std::vector<double> values;
    for (const QJsonValue& v : a) values.push_back(v.isNull() ? std::nan("") : v.toDouble());
    return doubleColumn(std::move(values));
  }
  if (allOf(a, &QJsonValue::isBool)) {
    std::vector<std::uint8_t> values;
    for (const QJsonValue& v : a) values.push_back(v.toBool() ? 1 : 0);
    return logicalColumn(std::move(values));
  }
  if (allOf(a, &QJsonValue::isObject)) {
    std::vector<QJsonObject> objects;
    for (const QJsonValue& v : a) objects.push_back(v.toObject());
    const QStringList keys = objects.front().keys();
    if (std::all_of(objects.begin(), objects.end(),
                    [&](const QJsonObject& o) { return o.keys() == keys; }))
      return structArray(objects, nullptr);
  }
  return cellColumn(a);
}

/// null is [] (as in jsondecode), a number a double, a boolean a logical, a text a char row.
MatVar jsonToMat(const QJsonValue& v) {
  switch (v.type()) {
    case QJsonValue::Bool:
      return logicalColumn({static_cast<std::uint8_t>(v.toBool() ? 1 : 0)});
    case QJsonValue::Double:
      return doubleColumn({v.toDouble()});
    case QJsonValue::String:
      return charRow(v.toString());
    case QJsonValue::Array:
      return jsonArrayToMat(v.toArray());
    case QJsonValue::Object:
      return structArray({v.toObject()}, nullptr);
    default:
      return emptyDouble();
  }
}

/// A text column as an n×1 cell of char rows. The rows share one variable per distinct text
/// (a recording has a handful of fault and controller names over up to millions of rows),
/// so the cell does not own its elements: MAT_F_DONT_COPY_DATA, freed here.
class TextColumn {
 public:
  TextColumn(const char* name, const recording::RecordingColumn& column) {
    for (const std::string& label : column.labels)
      labels_.push_back(
          charRow(QString::fromUtf8(label.data(), static_cast<qsizetype>(label.size()))));
    cells_.reserve(column.label_index.size());
    for (const std::uint32_t i : column.label_index) cells_.push_back(labels_[i].get());
    size_t dims[2] = {cells_.size(), 1};
    cell_ = created(Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims,
                                  cells_.empty() ? nullptr : cells_.data(), MAT_F_DONT_COPY_DATA));
  }
  matvar_t* get() const { return cell_.get(); }

 private:
  std::vector<MatVar> labels_;
  std::vector<matvar_t*> cells_;
  MatVar cell_;  // declared last: freed first, while the elements it points to still exist
};

/// The variables of the file, in order: the columns, then `metadata`.
class MatContents {
 public:
  void add(MatVar v) {
    order_.push_back(v.get());
    owned_.push_back(std::move(v));
  }
  void add(std::unique_ptr<TextColumn> t) {
    order_.push_back(t->get());
    text_.push_back(std::move(t));
  }
  const std::vector<matvar_t*>& variables() const { return order_; }

 private:
  std::vector<MatVar> owned_;
  std::vector<std::unique_ptr<TextColumn>> text_;
  std::vector<matvar_t*> order_;
};

/// A MAT v5 variable is at most 4 GiB before compression: its sizes are 32-bit.
constexpr std::uint64_t kMaxVariableBytes = 0xFFFFFFFFull - 4096;

std::uint64_t roundUp8(std::uint64_t n) {
  return (n + 7) / 8 * 8;
}

/// An upper bound of a column's size in the file before compression: a matrix header of
/// 64 bytes, then 8 bytes a number, or for text a char row (a header, and 2 bytes of UTF-16
/// for each UTF-8 byte at most) a row.
std::uint64_t uncompressedBytes(const recording::RecordingColumn& c) {
  if (!c.is_text) return 64 + 8 * static_cast<std::uint64_t>(c.numbers.size());
  std::vector<std::uint64_t> label_bytes;
  for (const std::string& label : c.labels) label_bytes.push_back(64 + roundUp8(2 * label.size()));
  std::uint64_t total = 64;
  for (const std::uint32_t i : c.label_index) total += label_bytes[i];
  return total;
}

void checkFitsMat5(const recording::Recording& r) {
  for (const recording::RecordingColumn& c : r.columns)
    if (const std::uint64_t bytes = uncompressedBytes(c); bytes > kMaxVariableBytes)
      throw recording::RecordingError{
          "'" + r.csv_path + "': column '" + c.name + "' of " + std::to_string(r.rows) +
          " rows would take " + std::to_string(bytes >> 20) +
          " MiB; a MAT version 5 variable takes at most 4 GiB (split the recording)"};
}

/// A numeric column points at the recording's numbers (MAT_F_DONT_COPY_DATA): no copy of
/// what may be hundreds of megabytes.
MatVar numericColumn(const char* name, recording::RecordingColumn& column) {
  size_t dims[2] = {column.numbers.size(), 1};
  void* data = column.numbers.empty() ? nullptr : column.numbers.data();
  return created(
      Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data, MAT_F_DONT_COPY_DATA));
}

MatContents matContents(recording::Recording& r, const std::vector<std::string>& names) {
  MatContents contents;
  for (std::size_t i = 0; i < r.columns.size(); ++i) {
    recording::RecordingColumn& c = r.columns[i];
    if (c.is_text)
      contents.add(std::make_unique<TextColumn>(names[i].c_str(), c));
    else
      contents.add(numericColumn(names[i].c_str(), c));
  }
  contents.add(structArray({r.metadata}, "metadata"));
  return contents;
}

// --- checking the written file -----------------------------------------------------------------
constexpr std::uint32_t kMiMatrix = 14, kMiCompressed = 15;

class InputFile {
 public:
  explicit InputFile(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {}
  ~InputFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  int fd() const { return fd_; }
  /// Reads exactly `n` bytes; false at an early end or an error.
  bool read(void* data, std::size_t n) {
    auto* p = static_cast<unsigned char*>(data);
    while (n > 0) {
      const ssize_t got = ::read(fd_, p, n);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) return false;
      p += got;
      n -= static_cast<std::size_t>(got);
    }
    return true;
  }

 private:
  int fd_;
};

/// Inflates a compressed element of `size` bytes to its end; empty if it is one whole zlib
/// stream holding a matrix.
std::string checkCompressed(InputFile& in, std::uint32_t size) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return "zlib cannot start";
  std::vector<unsigned char> input(64 * 1024), output(64 * 1024);
  int status = Z_OK;
  bool first = true;
  std::string problem;
  for (std::uint32_t left = size; problem.empty() && status != Z_STREAM_END;) {
    if (z.avail_in == 0) {
      const auto n = std::min(left, static_cast<std::uint32_t>(input.size()));
      if (n == 0) {
        problem = "a compressed variable does not end where its size says";
        break;
      }
      if (!in.read(input.data(), n)) {
        problem = "the file ends inside a compressed variable";
        break;
      }
      left -= n;
      z.next_in = input.data();
      z.avail_in = n;
    }
    z.next_out = output.data();
    z.avail_out = static_cast<uInt>(output.size());
    status = inflate(&z, Z_NO_FLUSH);
    if (status == Z_BUF_ERROR && z.avail_in == 0) status = Z_OK;  // it needs more input
    if (status != Z_OK && status != Z_STREAM_END) problem = "a compressed variable is damaged";
    std::uint32_t type = 0;
    if (problem.empty() && first && output.size() - z.avail_out >= 4) {
      std::memcpy(&type, output.data(), 4);
      if (type != kMiMatrix) problem = "a compressed element is not a variable";
      first = false;
    }
    if (status == Z_STREAM_END && (z.avail_in != 0 || left != 0))
      problem = "a compressed variable is followed by stray bytes";
  }
  inflateEnd(&z);
  return problem;
}

/// Why the MAT file at `path` is not whole, or empty if it is: a 128-byte header, then
/// exactly `count` variables up to the end of the file, each compressed one a zlib stream
/// that inflates to its end. libmatio does not check its writes (fwrite), so a full disk
/// would otherwise leave a file cut short, or one with a hole, without a word.
std::string checkMatFile(const std::string& path, std::size_t count) {
  InputFile in(path);
  if (in.fd() < 0) return std::string("cannot be read back: ") + std::strerror(errno);
  char header[128];
  if (!in.read(header, sizeof header) || header[126] != 'I' || header[127] != 'M')
    return "the header is incomplete";
  std::size_t found = 0;
  for (std::uint32_t tag[2]; in.read(tag, sizeof tag); ++found) {
    if (found == count) return "there is more than was written";
    if (tag[0] == kMiCompressed) {
      if (std::string problem = checkCompressed(in, tag[1]); !problem.empty()) return problem;
    } else if (tag[0] != kMiMatrix || ::lseek(in.fd(), tag[1], SEEK_CUR) < 0) {
      return "variable " + std::to_string(found + 1) + " is damaged";
    }
  }
  struct stat st {};
  const off_t end = ::lseek(in.fd(), 0, SEEK_CUR);
  if (::fstat(in.fd(), &st) != 0)
    return std::string("cannot be read back: ") + std::strerror(errno);
  const std::size_t whole = end > st.st_size ? found - 1 : found;  // the last one is cut
  if (end != st.st_size || found != count)
    return "cut short: " + std::to_string(whole) + " of " + std::to_string(count) +
           " variables whole";
  return {};
}

/// The OS's reason why a file stopped growing: the error of appending to it (ENOSPC on a
/// full disk, EFBIG past a file size limit), or 0 if it grows now.
int reasonFileStoppedGrowing(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) return errno;
  const std::vector<char> zeros(64 * 1024);
  int reason = 0;
  for (std::size_t done = 0; done < zeros.size() && reason == 0;) {
    const ssize_t n = ::write(fd, zeros.data() + done, zeros.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      reason = n == 0 ? ENOSPC : errno;
    else
      done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return reason;
}

// --- writing the file --------------------------------------------------------------------------
/// libmatio's own messages (it says why it refused a variable); off stderr.
std::string& lastMatioMessage() {
  static std::string message;
  return message;
}

void keepMatioMessage(int /*level*/, char* message) {
  lastMatioMessage() = message ? message : "";
}

std::string matHeader() {
  int major = 0, minor = 0, release = 0;
  Mat_GetLibraryVersion(&major, &minor, &release);
  char date[64] = "";
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  if (::localtime_r(&now, &local)) std::strftime(date, sizeof date, "%a %b %e %H:%M:%S %Y", &local);
  return "MATLAB 5.0 MAT-file, Created by: CraneLab " CRANELAB_VERSION " with libmatio " +
         std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(release) +
         " on " + date;
}

/// FILE.mat.partial, created here (not by libmatio's fopen, which would follow a symbolic
/// link of that name): O_EXCL after removing a leftover, the permission bits of an existing
/// FILE.mat kept.
void createPartial(const std::string& target, const std::string& partial) {
  ::unlink(partial.c_str());
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw output::WriteError{output::writeFailure(target, errno)};
  struct stat old {};
  if (::stat(target.c_str(), &old) == 0) ::fchmod(fd, old.st_mode & 07777);
  ::close(fd);
}

void writeVariables(const std::string& target, const std::string& partial,
                    const std::vector<matvar_t*>& variables) {
  mat_t* mat = Mat_CreateVer(partial.c_str(), matHeader().c_str(), MAT_FT_MAT5);
  if (mat == nullptr) throw output::WriteError{output::writeFailure(target, errno ? errno : EIO)};
  for (matvar_t* v : variables)
    if (const int e = Mat_VarWrite(mat, v, MAT_COMPRESSION_ZLIB); e != 0) {
      Mat_Close(mat);
      throw output::WriteError{"cannot write '" + target + "': libmatio refused variable '" +
                               v->name + "' (error " + std::to_string(e) +
                               (lastMatioMessage().empty() ? "" : ": " + lastMatioMessage()) + ")"};
    }
  errno = 0;
  if (Mat_Close(mat) != 0)
    throw output::WriteError{output::writeFailure(target, errno ? errno : EIO)};
}

void checkWritten(const std::string& target, const std::string& partial, std::size_t count) {
  const std::string problem = checkMatFile(partial, count);
  if (problem.empty()) return;
  if (const int reason = reasonFileStoppedGrowing(partial); reason != 0)
    throw output::WriteError{output::writeFailure(target, reason)};
  throw output::WriteError{"cannot write '" + target + "': the file came out incomplete (" +
                           problem + ")"};
}

/// fsync through a descriptor of our own: libmatio's FILE is closed already.
void syncFile(const std::string& target, const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  const bool ok = fd >= 0 && ::fsync(fd) == 0;
  const int e = errno;
  if (fd >= 0) ::close(fd);
  if (!ok) throw output::WriteError{output::writeFailure(target, e)};
}

void syncFolderOf(const std::string& path) {
  const auto slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "."
                             : slash == 0               ? "/"
                                                        : path.substr(0, slash);
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the rename is done; only its durability is at stake
  ::fsync(fd);
  ::close(fd);
}

/// Writes `variables` to `target`: FILE.mat.partial, checked, synced, renamed. Throws
/// WriteError "cannot write 'TARGET': REASON"; the temporary is then removed and `target`
/// is as it was.
void writeMatFile(const std::string& target, const std::vector<matvar_t*>& variables) {
  const std::string partial = target + ".partial";
  createPartial(target, partial);
  try {
    writeVariables(target, partial, variables);
    checkWritten(target, partial, variables.size());
    syncFile(target, partial);
    if (::rename(partial.c_str(), target.c_str()) != 0)
      throw output::WriteError{output::writeFailure(target, errno)};
  } catch (...) {
    ::unlink(partial.c_str());
    throw;
  }
  syncFolderOf(target);
}

// --- the command -------------------------------------------------------------------------------
struct ExportOptions {
  std::string csv, format, out;
  bool help = false;
};

ArgumentParser makeParser(ExportOptions& o) {
  ArgumentParser ap("export");
  ap.option(
      "--to", "mat", "the format: mat = MATLAB, MAT version 5 (required)",
      [&](const std::string& f, const std::string& v) { o.format = parseChoice(f, v, {"mat"}); });
  ap.option("--out", "FILE.mat", "the file to write (default: the CSV's name with .mat)",
            [&](const std::string& f, const std::string& v) { o.out = parsePath(f, v); });
  ap.flag("--help", "show this help", [&] { o.help = true; });
  return ap;
}

/// The CSV file: the one argument that is neither an option nor an option's value.
std::vector<std::string> takeInput(const std::vector<std::string>& args, std::string* csv) {
  std::vector<std::string> options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("-", 0) == 0) {
      options.push_back(a);
      if ((a == "--to" || a == "--out") && i + 1 < args.size()) options.push_back(args[++i]);
    } else if (csv->empty()) {
      *csv = a;
    } else {
      throw UsageError{"expected one CSV file, got '" + *csv + "' and '" + a + "'"};
    }
  }
  return options;
}

std::string defaultOut(const std::string& csv) {
  const bool has_csv = csv.size() > 4 && csv.compare(csv.size() - 4, 4, ".csv") == 0;
  return (has_csv ? csv.substr(0, csv.size() - 4) : csv) + ".mat";
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {};
  struct stat sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

ExportOptions parseExportOptions(const std::vector<std::string>& args) {
  ExportOptions o;
  makeParser(o).parse(takeInput(args, &o.csv));
  if (o.help) return o;
  if (o.csv.empty())
    throw UsageError{"expected the CSV file to export (cranelab export FILE.csv --to mat)"};
  if (o.format.empty())
    throw UsageError{"--to is required: --to mat (MATLAB; the only format so far)"};
  if (o.out.empty()) o.out = defaultOut(o.csv);
  if (sameFile(o.out, o.csv) || sameFile(o.out, recording::RunRecorder::sidePath(o.csv)))
    throw UsageError{"--out '" + o.out + "' is the recording itself: expected another file"};
  return o;
}

void printRenamed(std::ostream& out, const recording::Recording& r,
                  const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] != r.columns[i].name)
      out << "column '" << r.columns[i].name << "' is the variable '" << names[i]
          << "' (not a MATLAB name)\n";
}

int exportMat(const ExportOptions& o, std::ostream& out, std::ostream& err) {
  // Checked before the CSV is read: a long recording is not read for nothing.
  if (const std::string problem = output::RowFile::probe(o.out); !problem.empty())
    throw output::WriteError{problem};
  recording::Recording r = recording::readRecording(o.csv);
  for (const std::string& w : r.warnings) err << "cranelab export: warning: " << w << "\n";
  checkFitsMat5(r);
  std::vector<std::string> columns;
  for (const recording::RecordingColumn& c : r.columns) columns.push_back(c.name);
  const std::vector<std::string> names = matlabNames(columns, {"metadata"});
  const MatContents contents = matContents(r, names);
  writeMatFile(o.out, contents.variables());
  printRenamed(out, r, names);
  out << "wrote '" << o.out << "': " << r.columns.size() << " columns of " << r.rows
      << " rows, and metadata "
      << (r.has_side_file ? "from '" + r.side_path + "'"
                          : "empty (no side file '" + r.side_path + "')")
      << "\n";
  return 0;
}
}  // namespace

std::string exportUsage() {
  ExportOptions o;
  const std::string usage = makeParser(o).usage();
  return "usage: cranelab export FILE.csv --to mat [--out FILE.mat]\n" +
         usage.substr(usage.find('\n') + 1) +
         "FILE.csv: a recording or a `cranelab simulate --out` file; its side file FILE.json, if\n"
         "there is one, becomes the struct `metadata`. One variable per column.\n";
}

int runExport(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  ExportOptions o;
  try {
    o = parseExportOptions(args);
    if (o.help) {
      out << exportUsage();
      return 0;
    }
    Mat_LogInitFunc("cranelab", keepMatioMessage);
    return exportMat(o, out, err);
  } catch (const UsageError& e) {
    err << "cranelab export: " << e.message << "\n";
  } catch (const recording::RecordingError& e) {
    err << "cranelab export: " << e.message << "\n";
  } catch (const output::WriteError& e) {
    err << "cranelab export: " << e.message << "\n";
  } catch (const std::bad_alloc&) {
    err << "cranelab export: cannot write '" << o.out << "': not enough memory\n";
  }
  return 2;
}

}  // namespace cranelab::cli
