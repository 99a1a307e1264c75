#include "config/json_file.h"

#include <cmath>

#include <QFile>
#include <QJsonDocument>
#include <QSaveFile>

namespace cranelab::config {

QJsonObject readJsonObject(const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly))
    throw ConfigError{path + ": cannot open (" + file.errorString().toStdString() + ")"};
  QJsonParseError err;
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &err);
  if (err.error != QJsonParseError::NoError)
    throw ConfigError{path + ": not valid JSON (" + err.errorString().toStdString() + " at byte " +
                      std::to_string(err.offset) + ")"};
  if (!doc.isObject()) throw ConfigError{path + ": expected a JSON object {...} at the top level"};
  return doc.object();
}

void writeJsonObject(const std::string& path, const QJsonObject& object) {
  QSaveFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly))
    throw ConfigError{path + ": cannot write (" + file.errorString().toStdString() + ")"};
  file.write(QJsonDocument(object).toJson(QJsonDocument::Indented));
  if (!file.commit())
    throw ConfigError{path + ": cannot write (" + file.errorString().toStdString() + ")"};
}

double requireNumber(const QJsonObject& o, const QString& key, const std::string& where) {
  const QJsonValue v = o.value(key);
  if (v.isUndefined())
    throw ConfigError{where + ": missing field '" + key.toStdString() + "' (a number)"};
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
