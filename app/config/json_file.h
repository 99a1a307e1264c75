#pragma once
// Reading and writing the JSON files of resources/ (parameter sets, gain presets).
// Errors name the file, the field and the expected form; a failed save leaves the
// previous file intact (written to a temporary file, then renamed).
#include <string>

#include <QJsonObject>

namespace cranelab::config {

struct ConfigError {
  std::string message;
};

/// The top-level object of a JSON file; throws ConfigError if missing or not a JSON object.
QJsonObject readJsonObject(const std::string& path);
/// Writes atomically; throws ConfigError on failure.
void writeJsonObject(const std::string& path, const QJsonObject& object);

/// A finite number at `key`; throws ConfigError "FILE: field 'KEY' must be FORM".
double requireNumber(const QJsonObject& o, const QString& key, const std::string& where);
/// Rejects keys outside `known` so that a typo is not silently ignored.
void rejectUnknownKeys(const QJsonObject& o, const QStringList& known, const std::string& where);

}  // namespace cranelab::config
