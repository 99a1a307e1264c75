#pragma once
// A raw pseudo-terminal pair: the emulator plays the device on the master side,
// the host opens the slave path like a serial port.
#include <string>

namespace cranelab::emulator {

class PseudoTerminal {
 public:
  /// Opens a pty in raw mode with a non-blocking master. Returns an error text on
  /// failure, empty on success.
  std::string open();
  ~PseudoTerminal() { close(); }
  PseudoTerminal() = default;
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  /// Closes both ends: the host sees a hang-up, as with a pulled cable.
  void close();
  int master() const { return master_; }
  const std::string& slavePath() const { return slave_path_; }

 private:
  int master_ = -1;
  // Held open so that reading the master does not fail with EIO while the host has
  // the slave closed (before it connects, between reconnects).
  int slave_ = -1;
  std::string slave_path_;
};

}  // namespace cranelab::emulator
