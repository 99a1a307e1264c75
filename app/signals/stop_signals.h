#pragma once
// The signals that end a run: SIGINT (Ctrl-C), SIGTERM (kill, systemd), SIGHUP (the
// terminal or the SSH session closed) and SIGQUIT (Ctrl-\). Each stops `cranelab run` and
// the GUI the same way: the drives ramp to zero, the recording is completed, and the exit
// status is kExitInterrupted. The handler only stores the signal and writes one byte to a
// pipe (both async-signal-safe); the program acts on it from its own thread.

namespace cranelab::app {

/// Exit status of a run ended by one of the stop signals (128 + SIGINT, whichever came).
constexpr int kExitInterrupted = 130;

/// Installs the handler for all four signals (idempotent). A SIGHUP ignored by the parent
/// (`nohup`) stays ignored.
void catchStopSignals();
/// Restores the actions the four signals had before catchStopSignals().
void releaseStopSignals();
/// The signal that came since catchStopSignals(), or 0.
int pendingStopSignal();
/// Readable once a stop signal came (for a QSocketNotifier); -1 before catchStopSignals().
int stopSignalFd();
/// "SIGTERM (Terminated)" for messages.
const char* stopSignalName(int signal);

}  // namespace cranelab::app
