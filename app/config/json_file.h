#pragma once
// Reading and writing the JSON files of resources/ (parameter sets, gain presets).
// Errors name the file, the field and the expected form; a failed save leaves the
// previous file intact (written to a temporary file, then renamed).
#include <string>

#include <QByteArray>
#include <QJsonObject>
#include <QJsonValue>

namespace cranelab::config {

struct ConfigError {
  std::string message;
};

/// Input files (JSON, settings) are read only if they are regular files of at most this size.
constexpr qint64 kMaxInputFileBytes = 16 * 1024 * 1024;

/// The bytes of a regular file of at most kMaxInputFileBytes. Anything else (a folder, a
/// device such as /dev/zero, a FIFO, a larger file) is refused before reading, with the
/// path and the reason; `what` names the expected content for an empty path.
QByteArray readSmallRegularFile(const std::string& path, const std::string& what);
/// The top-level object of a JSON file; throws ConfigError if missing or not a JSON object.
QJsonObject readJsonObject(const std::string& path);
/// Writes atomically (temporary, fsync, rename); throws ConfigError naming the path and
/// the OS reason; on failure the previous file stays as it was.
void writeJsonObject(const std::string& path, const QJsonObject& object);

/// "a string", "an object", ... for messages about a field of the wrong type.
std::string jsonTypeName(const QJsonValue& v);
/// A finite number at `key`; throws ConfigError "FILE: field 'KEY' must be FORM".
double requireNumber(const QJsonObject& o, const QString& key, const std::string& where);
/// Rejects keys outside `known` so that a typo is not silently ignored.
void rejectUnknownKeys(const QJsonObject& o, const QStringList& known, const std::string& where);

}  // namespace cranelab::config
