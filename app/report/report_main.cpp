// cranelab-report: `cranelab report` (cli/report_command.h), which cranelab executes. Its own
// executable because the figures need Qt GUI (QImage, QPainter, fonts), whose libraries would
// otherwise load with every cranelab command.
#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <QGuiApplication>

#include "cli/report_command.h"

namespace {
QtMessageHandler qt_handler = nullptr;

/// Qt's messages but one: without a login session (a CI job, a cron job, ssh without
/// systemd) Qt GUI warns that XDG_RUNTIME_DIR is unset, for a folder a report never uses.
void withoutRuntimeDirWarning(QtMsgType type, const QMessageLogContext& context,
                              const QString& message) {
  if (type == QtWarningMsg && message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR")))
    return;
  if (qt_handler) qt_handler(type, context, message);
}
}  // namespace

int main(int argc, char** argv) {
  // Our options, before Qt could take any it knows for its own.
  const std::vector<std::string> args(argv + 1, argv + argc);
  // The report draws into images only and never needs a display: the offscreen platform,
  // unless QT_QPA_PLATFORM chooses another. (With DISPLAY set, the default would connect to
  // the X server for nothing, and abort if it is unreachable, e.g. after ssh -X.)
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  qt_handler = qInstallMessageHandler(withoutRuntimeDirWarning);
  int qt_argc = 1;
  QGuiApplication app(qt_argc, argv);  // the font database of the PNGs' text
  const int status = cranelab::cli::runReport(args, std::cout, std::cerr);
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "cranelab report: cannot write to standard output: " << std::strerror(errno)
              << "\n";
    return status != 0 ? status : 2;
  }
  return status;
}
