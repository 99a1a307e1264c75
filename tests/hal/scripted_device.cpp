#include "scripted_device.h"

#include <unistd.h>

#include <array>
#include <chrono>

#include "protocol/cobs.h"
#include "protocol/crc.h"

namespace cranelab::testing {

ScriptedDevice::ScriptedDevice(Mode mode) : mode_(mode) {
  if (!pty_.open().empty()) return;
  thread_ = std::thread(&ScriptedDevice::run, this);
}

ScriptedDevice::~ScriptedDevice() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

void ScriptedDevice::send(const protocol::Frame& frame) {
  protocol::WireBuffer wire{};
  const std::size_t n = protocol::encodeFrame(frame, wire);
  sendBytes(std::vector<std::uint8_t>(wire.begin(), wire.begin() + static_cast<std::ptrdiff_t>(n)));
}

void ScriptedDevice::sendBytes(const std::vector<std::uint8_t>& bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.insert(pending_.end(), bytes.begin(), bytes.end());
}

std::vector<std::uint8_t> ScriptedDevice::rawFrame(std::uint8_t type,
                                                   const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> raw{type};
  raw.insert(raw.end(), payload.begin(), payload.end());
  const std::uint32_t crc = protocol::crc32(raw);
  for (int i = 0; i < 4; ++i) raw.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
  std::vector<std::uint8_t> out(protocol::cobsMaxEncodedSize(raw.size()) + 1);
  const std::size_t n = protocol::cobsEncode(raw, out).value();
  out.resize(n + 1);
  out[n] = 0x00;
  return out;
}

void ScriptedDevice::run() {
  auto next = std::chrono::steady_clock::now();
  while (!stop_.load()) {
    tick();
    next += std::chrono::milliseconds(1);
    if (std::chrono::steady_clock::now() - next > std::chrono::milliseconds(20))
      next = std::chrono::steady_clock::now();  // stalled: no burst
    std::this_thread::sleep_until(next);
  }
}

void ScriptedDevice::tick() {
  time_us_ += 1000;
  std::vector<std::uint8_t> out;
  std::array<std::uint8_t, 4096> buffer{};
  while (!reading_paused_.load()) {
    const ssize_t n = ::read(pty_.master(), buffer.data(), buffer.size());
    if (n <= 0) break;  // EAGAIN: nothing more now
    std::span<const std::uint8_t> input(buffer.data(), static_cast<std::size_t>(n));
    protocol::Frame frame;
    while (decoder_.next(input, &frame)) {
      if (std::holds_alternative<protocol::CommandFrame>(frame)) ++commands_;
      if (!std::holds_alternative<protocol::HelloFrame>(frame)) continue;
      if (mode_ == Mode::kUnknownTypesOnly) {
        const auto unknown = rawFrame(0x7E, {1, 2, 3});
        out.insert(out.end(), unknown.begin(), unknown.end());
        continue;
      }
      protocol::HelloAckFrame ack;
      ack.device_id = 0x5C217ED;
      ack.setFirmwareText("scripted-device");
      protocol::WireBuffer wire{};
      const std::size_t size = protocol::encodeFrame(ack, wire);
      out.insert(out.end(), wire.begin(), wire.begin() + static_cast<std::ptrdiff_t>(size));
      sequence_ = 0;
      linked_.store(true);
    }
  }
  if (linked_.load()) {
    protocol::SensorDataFrame sensor;
    sensor.sequence = sequence_++;
    sensor.device_time_us = time_us_;
    sensor.counts = {5000, 0, 0, 0};  // x = 0.05 m
    sensor.flags = flags_.load();
    protocol::WireBuffer wire{};
    const std::size_t size = protocol::encodeFrame(sensor, wire);
    out.insert(out.end(), wire.begin(), wire.begin() + static_cast<std::ptrdiff_t>(size));
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    out.insert(out.end(), pending_.begin(), pending_.end());
    pending_.clear();
  }
  std::size_t at = 0;
  while (at < out.size()) {
    const ssize_t n = ::write(pty_.master(), out.data() + at, out.size() - at);
    if (n <= 0) break;  // the host does not read: drop the rest of this tick
    at += static_cast<std::size_t>(n);
  }
}

}  // namespace cranelab::testing
