// cranelab-emulator: the crane's side of the serial protocol on a pseudo-terminal.
// stdout: the pty slave path as the first line, one JSON line of counters on exit.
// Messages go to stderr. Exit codes: 0 ok, 1 runtime failure, 2 bad options.
#include <sched.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <iostream>

#include "emulator_loop.h"
#include "emulator_options.h"
#include "pseudo_terminal.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;

void onSignal(int) {
  g_stop = 1;
}

void installSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // stdout may be a pipe the test has closed
}

/// A real device keeps its 1 ms period whatever else runs; on a busy desktop only
/// a real-time policy comes close. Best effort: without the privilege it runs as is.
bool tryRealtimeScheduling(int priority) {
  if (priority <= 0) return false;
  sched_param param{};
  param.sched_priority = priority;
  return ::sched_setscheduler(0, SCHED_FIFO, &param) == 0;
}

/// Points `link` at `target`, replacing an old symlink but never a real file.
bool makeLink(const std::string& link, const std::string& target) {
  struct stat st {};
  if (::lstat(link.c_str(), &st) == 0) {
    if (!S_ISLNK(st.st_mode)) return false;
    ::unlink(link.c_str());
  }
  return ::symlink(target.c_str(), link.c_str()) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cranelab::emulator;
  EmulatorOptions options;
  if (const std::string error = parseEmulatorOptions(argc, argv, &options); !error.empty()) {
    std::cerr << "cranelab-emulator: " << error << "\n";
    return 2;
  }
  if (options.help) {
    std::cout << emulatorUsage();
    return 0;
  }
  installSignalHandlers();
  PseudoTerminal pty;
  if (const std::string error = pty.open(); !error.empty()) {
    std::cerr << "cranelab-emulator: " << error << "\n";
    return 1;
  }
  if (!options.link_path.empty() && !makeLink(options.link_path, pty.slavePath())) {
    std::cerr << "cranelab-emulator: cannot create the symlink " << options.link_path << "\n";
    return 1;
  }
  std::cout << pty.slavePath() << std::endl;  // endl: the test waits for this line
  EmulatorLoop loop(options, &pty);
  loop.setRealtime(tryRealtimeScheduling(options.priority));
  const ExitReason reason = loop.run(g_stop);
  pty.close();
  if (!options.link_path.empty()) ::unlink(options.link_path.c_str());
  std::cout << loop.summaryJson(reason) << std::endl;
  if (reason == ExitReason::kIoError) std::cerr << "cranelab-emulator: " << loop.ioError() << "\n";
  return reason == ExitReason::kIoError ? 1 : 0;
}
