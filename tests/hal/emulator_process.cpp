#include "emulator_process.h"

#include <QJsonDocument>

namespace cranelab::testing {

EmulatorProcess::EmulatorProcess(const QStringList& args) {
  process_.setProgram(QStringLiteral(CRANELAB_EMULATOR_PATH));
  process_.setArguments(args);
  process_.start();
  if (!process_.waitForStarted(5000)) return;
  while (!process_.canReadLine() && process_.waitForReadyRead(5000)) {
  }
  if (process_.canReadLine()) path_ = process_.readLine().trimmed().toStdString();
}

EmulatorProcess::~EmulatorProcess() {
  if (process_.state() == QProcess::NotRunning) return;
  process_.terminate();
  if (!process_.waitForFinished(3000)) process_.kill();
  process_.waitForFinished(1000);
}

QJsonObject EmulatorProcess::waitForSummary(int timeout_ms) {
  if (process_.state() != QProcess::NotRunning) process_.waitForFinished(timeout_ms);
  const QByteArray rest = process_.readAllStandardOutput().trimmed();
  const QByteArray last = rest.mid(rest.lastIndexOf('\n') + 1);
  return QJsonDocument::fromJson(last).object();
}

QJsonObject EmulatorProcess::stop() {
  if (process_.state() != QProcess::NotRunning) process_.terminate();
  return waitForSummary(3000);
}

void EmulatorProcess::kill() {
  if (process_.state() == QProcess::NotRunning) return;
  process_.kill();
  process_.waitForFinished(3000);
}

std::string EmulatorProcess::standardError() {
  return process_.readAllStandardError().toStdString();
}

qint64 counter(const QJsonObject& summary, const char* key) {
  return summary.value(QLatin1String(key)).toInteger();
}

}  // namespace cranelab::testing
