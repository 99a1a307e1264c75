#pragma once
// Test helper: runs cranelab-emulator as a child process, reads the pty path it
// prints first and the JSON summary it prints on exit.
#include <QJsonObject>
#include <QProcess>
#include <QStringList>
#include <string>

namespace cranelab::testing {

class EmulatorProcess {
 public:
  /// Starts the emulator and waits (up to 5 s) for the pty path line.
  explicit EmulatorProcess(const QStringList& args);
  ~EmulatorProcess();
  EmulatorProcess(const EmulatorProcess&) = delete;
  EmulatorProcess& operator=(const EmulatorProcess&) = delete;

  bool started() const { return !path_.empty(); }
  const std::string& ptyPath() const { return path_; }
  /// Waits for the emulator to exit and parses its summary (empty on failure).
  QJsonObject waitForSummary(int timeout_ms);
  /// SIGTERM, then the summary.
  QJsonObject stop();
  /// SIGKILL (a crashed device: no summary), and waits for the exit.
  void kill();
  std::string standardError();

 private:
  QProcess process_;
  std::string path_;
};

/// The summary's counter `key` (0 if absent).
qint64 counter(const QJsonObject& summary, const char* key);

}  // namespace cranelab::testing
