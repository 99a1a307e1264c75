#pragma once
// Settings of the serial backend. The defaults follow docs/serial-protocol.md.
#include <cstdint>
#include <string>

namespace cranelab {

struct SerialBackendConfig {
  std::string port;                 ///< device path, e.g. "/dev/ttyACM0" or a pty "/dev/pts/3"
  std::int32_t baud_rate = 921600;  ///< ignored by USB CDC-ACM and ptys
  int handshake_timeout_ms = 500;   ///< configure() fails when no HelloAck came by then
  int hello_interval_ms = 100;      ///< Hello is repeated this often until answered
  int reconnect_interval_ms = 500;  ///< after a lost link, reopen attempts this often
  int heartbeat_interval_ms = 100;  ///< heartbeat when nothing else was sent for this long
  /// read() reports an error after this long (loop time) without a new sensor
  /// frame while connected; 0 disables the check.
  double stale_timeout_s = 0.1;
  int shutdown_timeout_ms = 2000;              ///< bounded wait for the port thread on cleanup()
  std::size_t max_write_backlog_bytes = 2048;  ///< ~130 commands; beyond, commands are dropped
  /// SCHED_FIFO priority of the port thread, 1..99 (0 = normal scheduling). The loop's own:
  /// under load a normally scheduled port thread left 24-149 ms gaps in the command stream
  /// while the real-time loop kept its period (docs/serial-protocol.md 7.2).
  int realtime_priority = 0;
};

}  // namespace cranelab
