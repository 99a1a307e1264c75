#pragma once
// The emulator's 1 kHz loop: runs the emulated device one tick per absolute 1 ms
// deadline (the period does not drift with the work done in a tick) and sends its
// frames through the fault injector and the delay line. Between ticks it waits in
// ppoll() on the pty master rather than sleeping, so a frame from the host is
// handled (a command applied, a heartbeat echoed) as soon as it arrives instead of
// at the next tick, as a firmware's receive interrupt would. A handshake restarts the
// schedule, so that the HelloAck and sensor frame 0 still go out together.
#include <csignal>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "delay_line.h"
#include "emulated_device.h"
#include "emulator_options.h"
#include "fault_injector.h"
#include "gap_histogram.h"
#include "protocol/stream_decoder.h"
#include "pseudo_terminal.h"

namespace cranelab::emulator {

enum class ExitReason { kDuration, kDisconnect, kSignal, kIoError };

struct LoopCounters {
  std::uint64_t sensor_generated = 0;  ///< sensor frames the device produced
  std::uint64_t sensor_sent = 0;       ///< handed to the pty (corrupted ones included)
  std::uint64_t sensor_overflow = 0;   ///< not sent: the host does not read (backlog full)
  std::uint64_t sensor_silenced = 0;   ///< not sent: --stop-answering-after
  std::uint64_t other_sent = 0;        ///< HelloAck, Fault and heartbeat echo frames
  std::uint64_t overruns = 0;          ///< ticks more than 20 ms late (schedule reset)
  std::int64_t max_late_us = 0;        ///< worst lateness of a tick against its deadline
};

class EmulatorLoop {
 public:
  EmulatorLoop(const EmulatorOptions& options, PseudoTerminal* pty);
  /// Noted in the summary: whether the loop runs under SCHED_FIFO.
  void setRealtime(bool realtime) { realtime_ = realtime; }
  /// Runs until the duration, the disconnect time, a signal (stop != 0) or an I/O error.
  ExitReason run(const volatile std::sig_atomic_t& stop);
  /// One JSON line with every counter, for tests to compare with the host's.
  std::string summaryJson(ExitReason reason) const;
  const std::string& ioError() const { return io_error_; }

 private:
  /// Returns the exit reason if the loop must end at this time.
  std::optional<ExitReason> due(double t_s);
  /// Reads what the host sent, runs the device one tick, schedules the next one.
  /// False on an I/O error.
  bool runTick(std::int64_t now_ns);
  void tick(std::uint64_t now_us);
  /// Waits until the next tick is due or the host's bytes arrive; handles those.
  /// False on an I/O error.
  bool awaitInputOrTick();
  std::uint64_t deviceTimeUs(std::int64_t monotonic_ns) const;
  /// Decodes and handles everything the host has sent. False on an I/O error.
  bool readInput();
  void decode(std::span<const std::uint8_t> input, std::uint64_t now_us);
  void emit(const protocol::Frame& frame, std::uint64_t now_us);
  void flushOutput(std::uint64_t now_us);

  EmulatorOptions options_;
  PseudoTerminal* pty_;
  EmulatedDevice device_;
  FaultInjector injector_;
  DelayLine delay_;
  protocol::StreamDecoder decoder_;
  std::vector<std::uint8_t> tx_;  ///< bytes the pty has not taken yet
  std::vector<protocol::Frame> replies_;
  bool silent_ = false;
  bool garbage_ = false;  ///< --garbage-after: random bytes in place of every frame
  bool realtime_ = false;
  bool stream_restarted_ = false;  ///< a Hello linked the device: tick at once
  LoopCounters counters_;
  GapHistogram command_gaps_;  ///< between the host's commands as they arrive, per link
  std::int64_t start_ns_ = 0;
  std::int64_t next_tick_ns_ = 0;  ///< absolute deadline of the next tick (CLOCK_MONOTONIC)
  std::int64_t disconnect_ns_ = 0;
  double t_exit_s_ = 0.0;
  std::string io_error_;
};

/// CLOCK_MONOTONIC in ns: the clock of steady_clock on Linux, so a test in another
/// process can compare it with its own readings.
std::int64_t monotonicNs();

}  // namespace cranelab::emulator
