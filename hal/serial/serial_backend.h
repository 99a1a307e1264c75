#pragma once
// The real crane behind the hardware interface: the serial protocol of
// docs/serial-protocol.md over a serial port (or a pty, for cranelab-emulator).
//
// Threads. The control loop calls read()/write() every 1 ms from its real-time
// thread; they never block, allocate or wait for a lock: read() takes the newest
// sensor frame from a wait-free triple buffer; write(), while connected, writes the
// command on the port itself (one non-blocking write(2) of the frame, under a mutex it
// only try_locks), else pushes it into a lock-free SPSC ring and pokes an eventfd. A
// port thread (SerialPortWorker on a QThread) owns the QSerialPort and does all other
// I/O: the handshake, heartbeats, reading the sensor frames (docs/serial-protocol.md
// 7.2 says why the loop does not read). The lifecycle calls (configure,
// activate, deactivate, cleanup) come from one non-real-time thread, not while the
// loop runs read()/write(); configure() and cleanup() wait, with a bound, for the
// port thread. counters(), linkState() and linkReason() are safe from any thread.
//
// Errors. read() returns kError with a reason while the link is down ("serial port
// /dev/pts/3: device closed (hang-up)", "serial port /dev/pts/3 disconnected: <OS
// reason>") and when no sensor frame came for stale_timeout_s ("no sensor frame for
// N ms (the device stopped answering)", or "no valid frame in N ms (M bytes of
// invalid data)" when bytes kept coming); the port thread keeps reopening the port
// every 500 ms, so read() returns kOk again once the device is back. While the drives
// are on (between activate() and deactivate()), a Fault frame from the device makes
// read() return "serial port /dev/pts/3: device fault AmplifierFault (code 5, detail 0)"
// until deactivate(): the loop latches it and stops the run. Reserved sensor flag bits
// (6-31) are cleared. Error paths may allocate.
#include <QtGlobal>
#include <memory>
#include <string>

#include "runtime/duration_histogram.h"
#include "runtime/hardware_interface.h"
#include "serial_backend_config.h"
#include "serial_link_shared.h"

QT_FORWARD_DECLARE_CLASS(QThread)

namespace cranelab {

class SerialPortWorker;

class SerialBackend final : public HardwareInterface {
 public:
  explicit SerialBackend(SerialBackendConfig config);
  ~SerialBackend() override;

  /// Opens the port and runs the version handshake (bounded by handshake_timeout_ms).
  HwResult configure() override;
  HwResult activate() override;
  /// Sends a zero command (the device stops at once instead of after its watchdog).
  HwResult deactivate() override;
  HwResult cleanup() override;
  HwResult read(double t, double dt, SensorFrame* out) override;
  HwResult write(double t, double dt, const ActuatorCommand& command) override;
  std::string name() const override { return name_; }
  LinkCounters counters() const override;
  Vec4 encoderResolution() const override;  ///< protocol v1's encoder scale

  /// Any thread: where the link stands, and its text: why it is not connected, or
  /// while connected which device answered, "connected: device 'crane-fw 2.3.1'
  /// (id 0x00000042)" (device text escaped, protocol/printable_text.h).
  LinkState linkState() const { return shared_->state.load(std::memory_order_acquire); }
  std::string linkReason() const;
  /// Any thread: sensor sequence jumps too large to be loss (more than
  /// protocol::kMaxPlausibleSequenceJump frames either way), each taken as a new
  /// base and counted here once instead of in frames_lost / frames_repeated.
  std::uint64_t sequenceResyncs() const;
  /// Any thread: commands never sent, because the queue to the port thread was full
  /// (it did not run for 64 ms) or the port did not drain its write backlog.
  std::uint64_t commandsDropped() const;
  /// Any thread: commands the loop's thread wrote on the port itself, while connected
  /// (the rest went through the port thread: before the handshake ended, or while it was
  /// closing the port).
  std::uint64_t commandsWrittenByLoop() const;
  /// Any thread: the gaps between consecutive commands the loop's thread wrote on the port
  /// (1 us bins, timed just before each write(2)): the command stream as the host hands it
  /// to the OS, to compare with the loop's own period and with what the device receives
  /// (tests/bench/link_load_bench.sh). A command that went through the port thread starts
  /// a new series; one dropped on a full buffer does not, its gap is the stream's.
  DurationSummary commandWriteGaps() const { return command_write_gaps_.summary(); }
  /// Any thread: Fault frames from the device, and the code and detail of the last one.
  std::uint64_t faultsReceived() const;
  /// After more than this many seconds without a fresh sensor frame, read() is an error.
  double staleTimeout() const { return config_.stale_timeout_s; }
  /// Whether the port thread got the SCHED_FIFO priority it was configured with.
  bool portThreadRealtime() const;
  std::uint16_t lastFaultCode() const;
  std::uint32_t lastFaultDetail() const;
  /// Any thread: frames with a valid CRC but a type protocol v1 does not know. Dropped,
  /// and not counted as corrupted (LinkCounters::frames_corrupted).
  std::uint64_t unknownFrameTypes() const;

 private:
  HwResult waitForHandshake();
  /// The link's reason as an error; never waits (falls back to a generic text).
  HwResult linkError() const;
  HwResult staleError(double silence_s) const;
  /// "serial port P: device fault WatchdogExpired (code 1, detail 41)": the last Fault frame.
  HwResult deviceFaultError() const;
  void queueCommand(const ActuatorCommand& command);
  /// Writes the command on the port from this (the loop's) thread; false when the link
  /// does not allow it now (not connected, the port thread closing it, an error): then the
  /// port thread sends it.
  bool writeDirectly(const QueuedCommand& command);
  /// A command written whole at now_ns: its gap since the previous one of the series.
  void recordWriteGap(std::int64_t now_ns);
  void stopPortThread();

  SerialBackendConfig config_;
  std::string name_;
  std::shared_ptr<SerialLinkShared> shared_;
  std::unique_ptr<QThread> thread_;
  SerialPortWorker* worker_ = nullptr;  ///< lives on thread_, deleted there
  bool configured_ = false;
  bool active_ = false;
  std::uint64_t faults_at_activate_ = 0;   ///< faultsReceived() when the drives came on
  std::uint32_t command_sequence_ = 0;     ///< loop thread
  bool link_up_ = false;                   ///< loop thread: connected at the last read()
  double silence_s_ = 0.0;                 ///< executed loop time since the last fresh frame
  double period_s_ = 1.0;                  ///< the loop's period: the smallest dt seen
  DurationHistogram command_write_gaps_;   ///< written by the loop thread (writeDirectly)
  std::int64_t last_direct_write_ns_ = 0;  ///< loop thread; 0: no series running
};

}  // namespace cranelab
