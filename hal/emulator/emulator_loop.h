#pragma once
// The emulator's 1 kHz loop: reads the host's bytes from the pty master, runs the
// emulated device one tick, sends its frames through the fault injector and the
// delay line, and sleeps to the next absolute 1 ms deadline (clock_nanosleep with
// TIMER_ABSTIME, so the period does not drift with the work done in a tick).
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
#include "protocol/stream_decoder.h"
#include "pseudo_terminal.h"

namespace cranelab::emulator {

enum class ExitReason { kDuration, kDisconnect, kSignal, kIoError };

struct LoopCounters {
  std::uint64_t sensor_generated = 0;  ///< sensor frames the device produced
  std::uint64_t sensor_sent = 0;       ///< handed to the pty (corrupted ones included)
  std::uint64_t sensor_overflow = 0;   ///< not sent: the host does not read (backlog full)
  std::uint64_t sensor_silenced = 0;   ///< not sent: --stop-answering-after
  std::uint64_t other_sent = 0;        ///< HelloAck and Fault frames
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
  void tick(std::uint64_t now_us);
  bool readInput(std::uint64_t now_us);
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
  bool realtime_ = false;
  LoopCounters counters_;
  std::int64_t start_ns_ = 0;
  std::int64_t disconnect_ns_ = 0;
  double t_exit_s_ = 0.0;
  std::string io_error_;
};

/// CLOCK_MONOTONIC in ns: the clock of steady_clock on Linux, so a test in another
/// process can compare it with its own readings.
std::int64_t monotonicNs();

}  // namespace cranelab::emulator
