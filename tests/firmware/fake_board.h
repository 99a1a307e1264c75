#pragma once
// A Board in memory for the device core's host tests: the test sets the clock, the
// encoders, the switches and the fault lines, puts bytes into the receive side and reads
// back the frames the device sent and the drive outputs it set.
#include <cstdint>
#include <deque>
#include <vector>

#include "board.h"
#include "protocol/frames.h"
#include "protocol/stream_decoder.h"

namespace cranelab::firmware::testing {

class FakeBoard final : public Board {
 public:
  std::uint64_t nowUs() override { return now_us; }
  std::size_t uartRead(std::uint8_t* out, std::size_t capacity) override {
    std::size_t n = 0;
    while (n < capacity && !rx.empty()) {
      out[n++] = rx.front();
      rx.pop_front();
    }
    return n;
  }
  bool uartSend(const std::uint8_t* bytes, std::size_t count) override {
    if (tx_bytes.size() + count > tx_capacity) return false;
    tx_bytes.insert(tx_bytes.end(), bytes, bytes + count);
    return true;
  }
  std::array<std::int32_t, 4> readEncoders() override {
    ++encoder_reads;
    return encoders;
  }
  std::uint32_t pwmPeriod() const override { return period; }
  void setDrives(const DriveOutputs& out) override {
    drives = out;
    ++drive_writes;
  }
  std::uint32_t limitSwitches() override { return switches; }
  FaultInputs faultInputs() override { return faults; }
  void log(const LogEvent& event) override { events.push_back(event); }

  /// Queues a frame as the host would send it.
  void hostSends(const protocol::Frame& frame) {
    protocol::WireBuffer wire{};
    const std::size_t n = protocol::encodeFrame(frame, wire);
    rx.insert(rx.end(), wire.begin(), wire.begin() + static_cast<std::ptrdiff_t>(n));
  }
  void hostSendsBytes(const std::vector<std::uint8_t>& bytes) {
    rx.insert(rx.end(), bytes.begin(), bytes.end());
  }
  /// The frames the device sent since the last call (decoded as a host would).
  std::vector<protocol::Frame> sent() {
    std::vector<protocol::Frame> frames;
    std::span<const std::uint8_t> input(tx_bytes);
    protocol::Frame f;
    while (host_decoder.next(input, &f)) frames.push_back(f);
    tx_bytes.clear();
    return frames;
  }

  std::uint64_t now_us = 1'000'000;
  std::deque<std::uint8_t> rx;
  std::vector<std::uint8_t> tx_bytes;
  std::size_t tx_capacity = 1 << 20;
  std::array<std::int32_t, 4> encoders{};
  std::uint32_t period = 4500;
  DriveOutputs drives{DriveOutput{999, true}, DriveOutput{999, true}};  // not yet set
  int drive_writes = 0;
  int encoder_reads = 0;
  std::uint32_t switches = 0;
  FaultInputs faults{};
  std::vector<LogEvent> events;
  protocol::StreamDecoder host_decoder;
};

}  // namespace cranelab::firmware::testing
