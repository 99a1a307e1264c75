#include "config/json_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QFile>
#include <QJsonDocument>

#include "output/atomic_file.h"

namespace cranelab::config {

std::string jsonTypeName(const QJsonValue& v) {
  switch (v.type()) {
    case QJsonValue::Null:
      return "null";
    case QJsonValue::Bool:
      return "a boolean";
    case QJsonValue::Double:
      return "a number";
    case QJsonValue::String:
      return "a string";
    case QJsonValue::Array:
      return "an array";
    case QJsonValue::Object:
      return "an object";
    default:
      return "missing";
  }
}

QByteArray readSmallRegularFile(const std::string& path, const std::string& what) {
  if (path.empty()) throw ConfigError{"empty file name (expected the path of " + what + ")"};
  // stat() first: opening a serial device (DTR resets many boards) or a FIFO is itself an
  // action. O_NONBLOCK and O_NOCTTY guard the race between stat() and open().
  struct stat before {};
  if (::stat(path.c_str(), &before) == 0 && !S_ISREG(before.st_mode))
    throw ConfigError{path + (S_ISDIR(before.st_mode)
                                  ? std::string(": is a folder, not a file")
                                  : std::string(": not a regular file (a device, FIFO or socket "
                                                "is not read)"))};
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw ConfigError{path + ": cannot open (" + std::strerror(errno) + ")"};
  struct stat st {};
  std::string problem;
  if (::fstat(fd, &st) != 0)
    problem = std::string("cannot read (") + std::strerror(errno) + ")";
  else if (S_ISDIR(st.st_mode))
    problem = "is a folder, not a file";
  else if (!S_ISREG(st.st_mode))
    problem = "not a regular file (a device, FIFO or socket is not read)";
  else if (st.st_size > kMaxInputFileBytes)
    problem = "too large: " + std::to_string(st.st_size) + " bytes, at most " +
              std::to_string(kMaxInputFileBytes) + " (16 MiB)";
  QByteArray bytes;
  if (problem.empty()) {
    QFile file;
    if (!file.open(fd, QIODevice::ReadOnly))
      problem = "cannot read (" + file.errorString().toStdString() + ")";
    else
      // Bounded even if the file grows meanwhile (or reports no size, as /proc files do);
      // not the whole cap, which would allocate 16 MiB for every small file.
      bytes = file.read(std::min<qint64>(kMaxInputFileBytes + 1, st.st_size + 4096));
    if (file.error() != QFileDevice::NoError)
      problem = "cannot read (" + file.errorString().toStdString() + ")";
    if (bytes.size() > kMaxInputFileBytes) problem = "too large: grew past 16 MiB while read";
  }
  ::close(fd);
  if (!problem.empty()) throw ConfigError{path + ": " + problem};
  return bytes;
}

QJsonObject readJsonObject(const std::string& path) {
  const QByteArray bytes = readSmallRegularFile(path, "a JSON file");
  QJsonParseError err;
  const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
  if (err.error != QJsonParseError::NoError)
    throw ConfigError{path + ": not valid JSON (" + err.errorString().toStdString() + " at byte " +
                      std::to_string(err.offset) + ")"};
  if (!doc.isObject()) throw ConfigError{path + ": expected a JSON object {...} at the top level"};
  return doc.object();
}

void writeJsonObject(const std::string& path, const QJsonObject& object) {
  const QByteArray bytes = QJsonDocument(object).toJson(QJsonDocument::Indented);
  try {
    output::writeFileAtomically(path, std::string_view(bytes.constData(), bytes.size()));
  } catch (const output::WriteError& e) {
    throw ConfigError{e.message};
  }
}

double requireNumber(const QJsonObject& o, const QString& key, const std::string& where) {
  const QJsonValue v = o.value(key);
  if (v.isUndefined())
    throw ConfigError{where + ": missing field '" + key.toStdString() + "' (a number)"};
  if (!v.isDouble())
    throw ConfigError{where + ": field '" + key.toStdString() + "' must be a number, not " +
                      jsonTypeName(v)};
  if (!v.isDouble() || !std::isfinite(v.toDouble()))
    throw ConfigError{where + ": field '" + key.toStdString() + "' must be a finite number"};
  return v.toDouble();
}

void rejectUnknownKeys(const QJsonObject& o, const QStringList& known, const std::string& where) {
  for (const QString& key : o.keys())
    if (!known.contains(key))
      throw ConfigError{where + ": unknown field '" + key.toStdString() + "' (expected one of " +
                        known.join(", ").toStdString() + ")"};
}

}  // namespace cranelab::config
