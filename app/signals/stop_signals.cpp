#include "signals/stop_signals.h"

#include <atomic>
#include <csignal>
#include <cstring>
#include <iterator>

#include <fcntl.h>
#include <unistd.h>

namespace cranelab::app {
namespace {
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
std::atomic<int> g_signal{0};
int g_pipe[2] = {-1, -1};
struct sigaction g_previous[std::size(kStopSignals)];
bool g_caught = false;

extern "C" void onStopSignal(int signal) {
  const int saved_errno = errno;
  g_signal.store(signal);
  const char byte = 1;
  if (g_pipe[1] >= 0) [[maybe_unused]]
    const ssize_t n = ::write(g_pipe[1], &byte, 1);
  errno = saved_errno;
}

}  // namespace

void catchStopSignals() {
  if (g_pipe[0] < 0 && ::pipe2(g_pipe, O_NONBLOCK | O_CLOEXEC) != 0) g_pipe[0] = g_pipe[1] = -1;
  g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (std::size_t i = 0; i < std::size(kStopSignals); ++i) {
    struct sigaction previous {};
    sigaction(kStopSignals[i], nullptr, &previous);
    if (!g_caught) g_previous[i] = previous;
    // `nohup cranelab run ...` ignores SIGHUP on purpose: keep it ignored.
    if (kStopSignals[i] == SIGHUP && previous.sa_handler == SIG_IGN) continue;
    sigaction(kStopSignals[i], &action, nullptr);
  }
  g_caught = true;
}

void releaseStopSignals() {
  if (!g_caught) return;
  for (std::size_t i = 0; i < std::size(kStopSignals); ++i)
    sigaction(kStopSignals[i], &g_previous[i], nullptr);
  g_caught = false;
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
