#include "emulator_loop.h"

#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>

namespace cranelab::emulator {
namespace {

constexpr std::int64_t kPeriodNs = 1'000'000;
constexpr std::int64_t kMaxLateNs = 20'000'000;
constexpr std::size_t kMaxBacklogBytes = 16 * 1024;  // ~0.4 s of sensor frames

DeviceConfig deviceConfig(const EmulatorOptions& options) {
  DeviceConfig config;
  config.crane.model = options.model;
  config.crane.initial.q[kX] = options.x0_m;
  config.watchdog_us = static_cast<std::uint64_t>(options.watchdog_ms) * 1000;
  config.watchdog_clock = options.watchdog_wall ? WatchdogClock::kWall : WatchdogClock::kTicks;
  if (options.protocol_version != 0) config.protocol_version = options.protocol_version;
  if (options.firmware_text) config.firmware = *options.firmware_text;
  return config;
}

timespec toTimespec(std::int64_t ns) {
  return {static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

}  // namespace

std::int64_t monotonicNs() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

EmulatorLoop::EmulatorLoop(const EmulatorOptions& options, PseudoTerminal* pty)
    : options_(options),
      pty_(pty),
      device_(deviceConfig(options)),
      injector_(options.drop_fraction, options.corrupt_fraction, options.seed),
      delay_(static_cast<std::uint64_t>(options.delay_ms) * 1000) {}

ExitReason EmulatorLoop::run(const volatile std::sig_atomic_t& stop) {
  start_ns_ = monotonicNs();
  next_tick_ns_ = start_ns_;
  for (;;) {
    const std::int64_t now = monotonicNs();
    t_exit_s_ = static_cast<double>(now - start_ns_) * 1e-9;
    if (stop) return ExitReason::kSignal;
    if (const auto reason = due(t_exit_s_)) return *reason;
    if (now >= next_tick_ns_ && !runTick(now)) return ExitReason::kIoError;
    if (!awaitInputOrTick()) return ExitReason::kIoError;
  }
}

bool EmulatorLoop::runTick(std::int64_t now_ns) {
  // Bytes that came in since the wake-up are handled before the tick, as before.
  if (!readInput()) return false;
  stream_restarted_ = false;  // this tick sends the first frame of a restarted stream
  tick(deviceTimeUs(now_ns));
  next_tick_ns_ += kPeriodNs;
  const std::int64_t late = monotonicNs() - next_tick_ns_;
  counters_.max_late_us = std::max(counters_.max_late_us, late / 1000);
  if (late > kMaxLateNs) {  // starved: restart the schedule, no burst
    next_tick_ns_ = monotonicNs();
    ++counters_.overruns;
  }
  return true;
}

bool EmulatorLoop::awaitInputOrTick() {
  // ppoll, not poll: its timeout has nanosecond resolution, poll's only whole
  // milliseconds, which would cost up to a tick. A tick already due gives a zero
  // timeout (catching up after a stall, as the absolute sleep did before).
  const std::int64_t wait_ns = std::max<std::int64_t>(0, next_tick_ns_ - monotonicNs());
  const timespec timeout = toTimespec(wait_ns);
  pollfd fd{pty_->master(), POLLIN, 0};
  const int ready = ::ppoll(&fd, 1, &timeout, nullptr);
  if (ready <= 0) return true;  // the tick is due, or EINTR: the caller re-checks stop
  if ((fd.revents & POLLIN) == 0) {
    // POLLHUP/POLLERR without data would wake ppoll at once, again and again: sleep
    // to the tick as before, whose read reports an error if the pty has one.
    const timespec deadline = toTimespec(next_tick_ns_);
    ::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr);
    return true;
  }
  if (!readInput()) return false;
  if (stream_restarted_) {
    // A handshake restarts the 1 ms schedule too: tick now, so that sensor frame 0 goes
    // out in the same write as the HelloAck, as when Hellos were read at a tick (a host
    // may count on fresh data as soon as it is linked).
    next_tick_ns_ = monotonicNs();
    return true;
  }
  flushOutput(deviceTimeUs(monotonicNs()));  // the answers go out now, not at the next tick
  return true;
}

std::uint64_t EmulatorLoop::deviceTimeUs(std::int64_t monotonic_ns) const {
  return static_cast<std::uint64_t>((monotonic_ns - start_ns_) / 1000);
}

std::optional<ExitReason> EmulatorLoop::due(double t_s) {
  if (options_.disconnect_after_s && t_s >= *options_.disconnect_after_s) {
    pty_->close();
    disconnect_ns_ = monotonicNs();
    return ExitReason::kDisconnect;
  }
  if (options_.duration_s && t_s >= *options_.duration_s) return ExitReason::kDuration;
  silent_ = options_.stop_answering_after_s && t_s >= *options_.stop_answering_after_s;
  garbage_ = options_.garbage_after_s && t_s >= *options_.garbage_after_s;
  return std::nullopt;
}

void EmulatorLoop::tick(std::uint64_t now_us) {
  replies_.clear();
  const auto sensor = device_.tick(now_us, kPeriodNs * 1e-9, &replies_);
  for (const auto& reply : replies_) emit(reply, now_us);
  if (sensor) emit(*sensor, now_us);
  flushOutput(now_us);
}

bool EmulatorLoop::readInput() {
  std::uint8_t buffer[4096];
  for (;;) {
    const ssize_t n = ::read(pty_->master(), buffer, sizeof buffer);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return true;
    if (n <= 0) {
      io_error_ = std::string("read from the pty master failed: ") + std::strerror(errno);
      return false;
    }
    // Stamped when read, not when the tick began: a heartbeat echo carries the time
    // the device saw the probe, even if this process was descheduled in between.
    decode(std::span<const std::uint8_t>(buffer, static_cast<std::size_t>(n)),
           deviceTimeUs(monotonicNs()));
  }
}

void EmulatorLoop::decode(std::span<const std::uint8_t> input, std::uint64_t now_us) {
  protocol::Frame frame;
  for (;;) {
    const std::uint64_t unknown_before = decoder_.stats().unknown_types;
    const bool complete = decoder_.next(input, &frame);
    replies_.clear();
    if (decoder_.stats().unknown_types != unknown_before)
      device_.receiveUnknownType(decoder_.stats().last_unknown_type, now_us, &replies_);
    if (complete) device_.receive(frame, now_us, &replies_);
    if (complete && std::holds_alternative<protocol::HelloFrame>(frame)) command_gaps_.restart();
    if (complete && std::holds_alternative<protocol::CommandFrame>(frame))
      command_gaps_.add(now_us);
    if (complete && std::holds_alternative<protocol::HelloFrame>(frame) && device_.linked())
      stream_restarted_ = true;
    for (const auto& reply : replies_) emit(reply, now_us);
    if (!complete) return;
  }
}

void EmulatorLoop::emit(const protocol::Frame& frame, std::uint64_t now_us) {
  const bool sensor = std::holds_alternative<protocol::SensorDataFrame>(frame);
  counters_.sensor_generated += sensor;
  if (silent_) {
    counters_.sensor_silenced += sensor;
    return;
  }
  protocol::WireBuffer wire{};
  const std::size_t n = protocol::encodeFrame(frame, wire);
  if (garbage_) {
    injector_.garble(std::span(wire.data(), n));  // instead of the frame: no valid frame at all
  } else if (sensor && injector_.apply(std::span(wire.data(), n)) == FrameFate::kDrop) {
    return;
  }
  if (tx_.size() > kMaxBacklogBytes) {  // drop whole frames rather than tear one
    counters_.sensor_overflow += sensor;
    return;
  }
  (sensor ? counters_.sensor_sent : counters_.other_sent) += 1;
  if (options_.delay_ms == 0) {
    tx_.insert(tx_.end(), wire.begin(), wire.begin() + static_cast<std::ptrdiff_t>(n));
  } else {
    delay_.push(now_us, wire.data(), n);
  }
}

void EmulatorLoop::flushOutput(std::uint64_t now_us) {
  delay_.popDue(now_us, &tx_);
  while (!tx_.empty()) {
    const ssize_t n = ::write(pty_->master(), tx_.data(), tx_.size());
    if (n <= 0) return;  // EAGAIN: the host is not reading; keep the backlog
    tx_.erase(tx_.begin(), tx_.begin() + n);
  }
}

std::string EmulatorLoop::summaryJson(ExitReason reason) const {
  static constexpr const char* kReasons[] = {"duration", "disconnect", "signal", "io_error"};
  const DeviceCounters& d = device_.counters();
  const InjectedCounts& inj = injector_.counts();
  const protocol::DecoderStats& rx = decoder_.stats();
  std::ostringstream os;
  os << "{\"exit\":\"" << kReasons[static_cast<int>(reason)] << "\",\"t_exit_s\":" << t_exit_s_
     << ",\"sensor_generated\":" << counters_.sensor_generated
     << ",\"sensor_sent\":" << counters_.sensor_sent << ",\"sensor_dropped\":" << inj.dropped
     << ",\"sensor_corrupted\":" << inj.corrupted << ",\"garbage_bytes\":" << inj.garbage_bytes
     << ",\"sensor_overflow\":" << counters_.sensor_overflow
     << ",\"sensor_silenced\":" << counters_.sensor_silenced
     << ",\"sensor_delayed_at_exit\":" << delay_.pending()
     << ",\"other_sent\":" << counters_.other_sent << ",\"hellos\":" << d.hellos
     << ",\"commands_applied\":" << d.commands_applied << ",\"commands_lost\":" << d.commands_lost
     << ",\"commands_repeated\":" << d.commands_repeated << ",\"heartbeats\":" << d.heartbeats
     << ",\"heartbeats_echoed\":" << d.heartbeats_echoed
     << ",\"host_frames_received\":" << rx.frames
     << ",\"host_frames_corrupted\":" << rx.corruptedFrames()
     << ",\"host_frames_unknown_type\":" << rx.unknown_types
     << ",\"command_gaps\":" << command_gaps_.count()
     << ",\"command_gap_p50_us\":" << command_gaps_.percentileUs(0.5)
     << ",\"command_gap_p99_us\":" << command_gaps_.percentileUs(0.99)
     << ",\"command_gap_max_us\":" << command_gaps_.maxUs()
     << ",\"watchdog_trips\":" << d.watchdog_trips << ",\"faults_sent\":" << d.faults_sent
     << ",\"overruns\":" << counters_.overruns << ",\"max_late_us\":" << counters_.max_late_us
     << ",\"realtime\":" << (realtime_ ? "true" : "false") << ",\"watchdog\":\""
     << (options_.watchdog_wall ? "wall" : "ticks") << "\"";
  if (disconnect_ns_ != 0) os << ",\"disconnect_monotonic_ns\":" << disconnect_ns_;
  os << "}";
  return os.str();
}

}  // namespace cranelab::emulator
