#pragma once
// Test helper: a minimal protocol-v1 device on a pseudo-terminal, in a thread of the
// test process, for what cranelab-emulator never sends: reserved sensor flag bits, Fault
// frames of any code, frames of an unknown type, frames a device is not expected to send
// (a HelloAck while linked, a Command). It answers a Hello with a HelloAck (version 1,
// or unknown-type frames only in kUnknownTypesOnly) and then streams a sensor frame every
// 1 ms; injected bytes go out at its next tick.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "protocol/frames.h"
#include "protocol/stream_decoder.h"
#include "pseudo_terminal.h"

namespace cranelab::testing {

class ScriptedDevice {
 public:
  enum class Mode {
    kNormal,            ///< HelloAck, then sensor frames
    kUnknownTypesOnly,  ///< every frame it would send goes out as type 0x7E (valid CRC)
  };

  explicit ScriptedDevice(Mode mode = Mode::kNormal);
  ~ScriptedDevice();
  ScriptedDevice(const ScriptedDevice&) = delete;
  ScriptedDevice& operator=(const ScriptedDevice&) = delete;

  /// The pty's slave path, empty if it could not be opened.
  const std::string& path() const { return pty_.slavePath(); }
  /// The flags of every sensor frame from now on.
  void setFlags(std::uint32_t flags) { flags_.store(flags); }
  /// Sends a frame at the next tick.
  void send(const protocol::Frame& frame);
  /// Sends these bytes as they are at the next tick.
  void sendBytes(const std::vector<std::uint8_t>& bytes);
  /// A frame of type `type` with a valid CRC and `payload`, COBS-encoded and delimited.
  static std::vector<std::uint8_t> rawFrame(std::uint8_t type,
                                            const std::vector<std::uint8_t>& payload);
  /// While paused the device reads nothing from the pty (a device whose receive path
  /// stalls): the host's writes fill the pty's buffer. It keeps sending sensor frames.
  void pauseReading(bool paused) { reading_paused_.store(paused); }
  bool linked() const { return linked_.load(); }
  std::uint64_t commandsReceived() const { return commands_.load(); }

 private:
  void run();
  void tick();

  Mode mode_;
  emulator::PseudoTerminal pty_;
  std::atomic<std::uint32_t> flags_{0};
  std::atomic<bool> linked_{false};
  std::atomic<bool> stop_{false};
  std::atomic<bool> reading_paused_{false};
  std::atomic<std::uint64_t> commands_{0};
  std::mutex mutex_;
  std::vector<std::uint8_t> pending_;  ///< injected bytes, under mutex_
  protocol::StreamDecoder decoder_;    ///< the device thread's
  std::uint32_t sequence_ = 0;
  std::uint64_t time_us_ = 0;
  std::thread thread_;
};

}  // namespace cranelab::testing
