#include "signals/stop_signals.h"

#include <atomic>
#include <csignal>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

namespace cranelab::app {
namespace {
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
std::atomic<int> g_signal{0};
int g_pipe[2] = {-1, -1};

extern "C" void onStopSignal(int signal) {
  const int saved_errno = errno;
  g_signal.store(signal);
  const char byte = 1;
  if (g_pipe[1] >= 0) [[maybe_unused]]
    const ssize_t n = ::write(g_pipe[1], &byte, 1);
  errno = saved_errno;
}

void setAll(void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (int signal : kStopSignals) sigaction(signal, &action, nullptr);
}
}  // namespace

void catchStopSignals() {
  if (g_pipe[0] < 0 && ::pipe2(g_pipe, O_NONBLOCK | O_CLOEXEC) != 0) g_pipe[0] = g_pipe[1] = -1;
  g_signal.store(0);
  setAll(onStopSignal);
}

void releaseStopSignals() {
  setAll(SIG_DFL);
}

int pendingStopSignal() {
  return g_signal.load();
}

int stopSignalFd() {
  return g_pipe[0];
}

const char* stopSignalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT (interrupt)";
    case SIGTERM:
      return "SIGTERM (terminated)";
    case SIGHUP:
      return "SIGHUP (terminal closed)";
    case SIGQUIT:
      return "SIGQUIT (quit)";
    default:
      return "a signal";
  }
}

}  // namespace cranelab::app
