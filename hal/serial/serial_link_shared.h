#pragma once
// What the control-loop side (SerialBackend) and the port thread (SerialPortWorker)
// share. Owned by a shared_ptr held by both, so neither outlives the other's data
// whatever the shutdown order. Every member is either atomic, single-writer/
// single-reader lock-free, or a mutex the port thread holds only to copy a string.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

#include "latest_value.h"
#include "runtime/hardware_interface.h"
#include "runtime/spsc_ring.h"
#include "wakeup_event.h"

namespace cranelab {

enum class LinkState : int {
  kIdle,         ///< port thread not started
  kHandshaking,  ///< port open, waiting for the HelloAck (configure() is waiting)
  kConnected,    ///< sensor frames flow
  kFailed,       ///< configure() failed: cannot open, no answer, wrong version
  kLost,         ///< was connected; port closed, reopening every 500 ms
};

/// A command as the loop queues it; the port thread encodes it.
struct QueuedCommand {
  std::uint32_t sequence = 0;
  std::int16_t duty_x = 0;
  std::int16_t duty_theta = 0;
};

struct SerialLinkShared {
  std::atomic<LinkState> state{LinkState::kIdle};
  LatestValue<SensorFrame> sensor;       ///< port thread -> loop
  SpscRing<QueuedCommand> commands{64};  ///< loop -> port thread (64 ms of commands)
  WakeupEvent wakeup;                    ///< loop -> port thread: commands waiting

  /// While connected: the port's file descriptor, on which the loop thread writes each
  /// command itself, whole frames in one non-blocking write(2) (docs/serial-protocol.md 7.2:
  /// handing them to the port thread's event loop added up to 1.6 ms under load); -1
  /// otherwise. The port thread sets it after the handshake and clears it before it closes
  /// the port, under the mutex; the loop only try_locks the mutex, and queues the command
  /// for the port thread when it cannot take it (so it never waits, and never writes to a
  /// closed or reused descriptor).
  std::mutex direct_write_mutex;
  int direct_fd = -1;  ///< guarded by direct_write_mutex

  // Counters, written by the port thread only unless said (relaxed: a snapshot need not be
  // exact).
  std::atomic<std::uint64_t> frames_received{0};
  std::atomic<std::uint64_t> frames_lost{0};
  std::atomic<std::uint64_t> frames_repeated{0};
  /// Corrupted frames (COBS, length, CRC; docs/serial-protocol.md 8), not unknown types.
  std::atomic<std::uint64_t> frames_corrupted{0};
  /// Frames with a valid CRC but a type this version does not know: counted apart.
  std::atomic<std::uint64_t> frames_unknown_type{0};
  /// Implausible sensor sequence jumps taken as a new base (protocol/link_statistics.h).
  std::atomic<std::uint64_t> frames_resynced{0};
  std::atomic<std::uint64_t> frames_sent{0};  ///< by the port thread and, while connected, the loop
  std::atomic<std::uint64_t> commands_dropped{0};  ///< write backlog full (or the loop's write)
  /// Commands the loop thread wrote on the port itself (written by the loop).
  std::atomic<std::uint64_t> commands_written_by_loop{0};
  /// Writes the OS refused for now (EAGAIN: its buffer full); kept in Qt's buffer.
  std::atomic<std::uint64_t> writes_would_block{0};
  /// Fault frames from the device. The last one's code and detail are stored in
  /// last_fault (code << 32 | detail) before this count is raised (release), so a reader
  /// that sees the count (acquire) sees that fault or a later one.
  std::atomic<std::uint64_t> faults_received{0};
  /// The port thread runs under SCHED_FIFO (SerialBackendConfig::realtime_priority granted).
  std::atomic<bool> realtime{false};
  std::atomic<std::uint64_t> last_fault{0};
  // Since the last accepted sensor frame (or the handshake): what the stale-frame
  // error says about a silence, "stopped answering" or "no valid frame".
  std::atomic<std::uint64_t> invalid_bytes_since_sensor{0};  ///< of corrupted frames
  /// Other frames: valid ones and those of an unknown type.
  std::atomic<std::uint64_t> frames_since_sensor{0};

  /// The link state's text: why the link is not connected, or, while connected, which
  /// device answered ("connected: device 'crane-fw 2.3.1' (id 0x00000042)"). Device
  /// text in it is escaped (protocol/printable_text.h). Written under the mutex by the
  /// port thread; the loop only try_locks it (see SerialBackend::linkError()).
  mutable std::mutex reason_mutex;
  std::string reason;

  void setState(LinkState s, std::string why) {
    {
      std::lock_guard<std::mutex> lock(reason_mutex);
      reason = std::move(why);
    }
    state.store(s, std::memory_order_release);
  }
};

}  // namespace cranelab
