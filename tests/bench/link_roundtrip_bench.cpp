// Round trips over cranelab-emulator's pseudo-terminal, measured from the host side.
//
//   link_roundtrip_bench [EMULATOR] [--seconds N] [--rate HZ] [--priority P] [-- EMULATOR-ARGS]
//
// Starts the emulator (EMULATOR, default: the one this build made), reads the pty path
// from its first stdout line, opens the pty raw with plain POSIX calls (no Qt: this
// measures the link and the device's answer, not the host's event loop), does the
// version handshake, and then for N seconds (default 10) at HZ (default 1000) writes a
// Command (zero duty) followed by a Heartbeat probe in one write, each pair at a random
// point of its period. It reports, in µs:
//
//  - link round trip (heartbeat echo): probe written -> its echo read. The device
//    answers a host Heartbeat at once (docs/serial-protocol.md 4.5).
//  - command -> next sensor frame: command written -> the first SensorData frame read
//    whose device_time_us is at or after the command's arrival on the device. The
//    arrival is estimated as the write time plus the fastest probe's host-to-device
//    transit (echo device time - probe write time), which assumes the two clocks do
//    not drift: true here, the emulator's clock is this machine's CLOCK_MONOTONIC.
//    This is bounded by the 1 ms sensor period: the device samples on its own
//    schedule, not when a command arrives. (The duty shows in the frame after that
//    one: a frame holds the encoders latched before the tick's step of the crane.)
//
// As a control it also reports how late this process woke for each send: on a busy
// machine that noise is in every figure above.
//
// --priority P runs this process under SCHED_FIFO priority P (the emulator asks for
// SCHED_FIFO itself); without it the figures include this process's wake-up delays.
// Arguments after `--` go to the emulator (e.g. `-- --delay-ms 2`).
#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <initializer_list>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "protocol/frames.h"
#include "protocol/link_statistics.h"
#include "protocol/stream_decoder.h"

namespace {

using namespace cranelab::protocol;

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr std::int64_t kDrainNs = 200'000'000;     // wait this long for late answers
constexpr std::int64_t kMaxBehindNs = 20'000'000;  // bench descheduled: restart the schedule
constexpr std::int64_t kStartupTimeoutNs = 5 * kNsPerS;
constexpr double kRequirementP99Us = 300.0;

std::int64_t monotonicNs() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerS + ts.tv_nsec;
}

timespec toTimespec(std::int64_t ns) {
  return {static_cast<time_t>(ns / kNsPerS), static_cast<long>(ns % kNsPerS)};
}

// ---------------------------------------------------------------- options

struct Options {
  std::string emulator = CRANELAB_EMULATOR_PATH;
  double seconds = 10.0;
  double rate_hz = 1000.0;
  int priority = 0;
  std::vector<std::string> emulator_args;
};

bool parseOptions(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--") {
      o->emulator_args.assign(argv + i + 1, argv + argc);
      break;
    }
    if (arg == "--seconds" && has_value) {
      o->seconds = std::atof(argv[++i]);
    } else if (arg == "--rate" && has_value) {
      o->rate_hz = std::atof(argv[++i]);
    } else if (arg == "--priority" && has_value) {
      o->priority = std::atoi(argv[++i]);
    } else if (!arg.starts_with("-")) {
      o->emulator = arg;
    } else {
      return false;
    }
  }
  return o->seconds > 0.0 && o->rate_hz > 0.0 && o->rate_hz <= 10000.0;
}

// ---------------------------------------------------------------- the emulator process

/// cranelab-emulator as a child whose stdout is a pipe: the pty path comes first, the
/// JSON summary last.
class EmulatorChild {
 public:
  ~EmulatorChild() { stop(); }
  bool start(const Options& o);
  /// One stdout line, or nullopt after the deadline or at EOF.
  std::optional<std::string> readLine(std::int64_t deadline_ns);
  /// SIGTERM, then the summary line (empty if none).
  std::string stop();

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string pending_;
};

bool EmulatorChild::start(const Options& o) {
  int fds[2];
  if (::pipe(fds) != 0) return false;
  std::vector<std::string> args{o.emulator};
  args.insert(args.end(), o.emulator_args.begin(), o.emulator_args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_ = ::fork();
  if (pid_ == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execv(argv[0], argv.data());
    std::perror("exec cranelab-emulator");
    ::_exit(127);
  }
  ::close(fds[1]);
  out_ = fds[0];
  return pid_ > 0;
}

std::optional<std::string> EmulatorChild::readLine(std::int64_t deadline_ns) {
  for (;;) {
    if (const auto nl = pending_.find('\n'); nl != std::string::npos) {
      std::string line = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      return line;
    }
    const std::int64_t left_ms = (deadline_ns - monotonicNs()) / 1'000'000;
    pollfd fd{out_, POLLIN, 0};
    if (left_ms <= 0 || ::poll(&fd, 1, static_cast<int>(left_ms)) <= 0) return std::nullopt;
    char buffer[512];
    const ssize_t n = ::read(out_, buffer, sizeof buffer);
    if (n <= 0) return std::nullopt;
    pending_.append(buffer, static_cast<std::size_t>(n));
  }
}

std::string EmulatorChild::stop() {
  if (pid_ <= 0) return {};
  ::kill(pid_, SIGTERM);
  std::string last;
  while (const auto line = readLine(monotonicNs() + 3 * kNsPerS)) last = *line;
  int status = 0;
  ::waitpid(pid_, &status, 0);
  ::close(out_);
  pid_ = -1;
  return last;
}

// ---------------------------------------------------------------- the link

/// The host end of the pty: raw bytes, non-blocking, frames in and out.
class Link {
 public:
  using Handler = std::function<void(const Frame&, std::int64_t read_ns)>;
  ~Link() {
    if (fd_ >= 0) ::close(fd_);
  }
  std::string open(const std::string& path);
  /// Writes frames in one write(): false if the pty did not take them all.
  bool send(std::initializer_list<Frame> frames);
  /// Handles every frame that arrives until deadline_ns; each with the time of its read.
  void receiveUntil(std::int64_t deadline_ns, const Handler& handle);
  const DecoderStats& stats() const { return decoder_.stats(); }
  /// The emulator closed its end (it exited): nothing more will arrive.
  bool hungUp() const { return hung_up_; }

 private:
  void readAvailable(const Handler& handle);
  int fd_ = -1;
  bool hung_up_ = false;
  StreamDecoder decoder_;
};

std::string Link::open(const std::string& path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd_ < 0) return "cannot open " + path + ": " + std::strerror(errno);
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) return std::string("tcgetattr: ") + std::strerror(errno);
  ::cfmakeraw(&tio);  // every byte value passes; no line discipline delays
  ::cfsetspeed(&tio, B921600);
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0)
    return std::string("tcsetattr: ") + std::strerror(errno);
  return {};
}

bool Link::send(std::initializer_list<Frame> frames) {
  std::vector<std::uint8_t> bytes;
  for (const Frame& f : frames) {
    WireBuffer wire{};
    const std::size_t n = encodeFrame(f, wire);
    bytes.insert(bytes.end(), wire.begin(), wire.begin() + static_cast<std::ptrdiff_t>(n));
  }
  return ::write(fd_, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
}

void Link::receiveUntil(std::int64_t deadline_ns, const Handler& handle) {
  for (;;) {
    const std::int64_t left = deadline_ns - monotonicNs();
    if (left <= 0) return;
    // ppoll: nanosecond timeout, poll's whole milliseconds would blur the schedule.
    const timespec timeout = toTimespec(left);
    pollfd fd{fd_, POLLIN, 0};
    if (::ppoll(&fd, 1, &timeout, nullptr) <= 0) continue;
    readAvailable(handle);
    // Without this, a closed pty would wake ppoll at once until the deadline.
    if ((fd.revents & (POLLHUP | POLLERR)) != 0) {
      hung_up_ = true;
      return;
    }
  }
}

void Link::readAvailable(const Handler& handle) {
  std::uint8_t buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n <= 0) return;
    const std::int64_t now = monotonicNs();
    std::span<const std::uint8_t> input(buffer, static_cast<std::size_t>(n));
    Frame frame;
    while (decoder_.next(input, &frame)) handle(frame, now);
  }
}

/// Hello every 100 ms until a HelloAck with our version, for at most 2 s.
std::string handshake(Link& link) {
  std::optional<HelloAckFrame> ack;
  const auto onFrame = [&](const Frame& f, std::int64_t) {
    if (const auto* a = std::get_if<HelloAckFrame>(&f)) ack = *a;
  };
  for (int attempt = 0; attempt < 20 && !ack && !link.hungUp(); ++attempt) {
    link.send({HelloFrame{}});
    link.receiveUntil(monotonicNs() + 100'000'000, onFrame);
  }
  if (!ack) return "no HelloAck within 2 s";
  if (ack->protocol_version != kProtocolVersion)
    return "device speaks protocol version " + std::to_string(ack->protocol_version);
  return {};
}

// ---------------------------------------------------------------- measurement

struct Probe {
  std::int64_t sent_ns = 0;
  std::int64_t echo_ns = -1;  ///< -1: no echo (yet)
  std::uint64_t device_us = 0;
};

struct SensorArrival {
  std::uint64_t device_us;
  std::int64_t read_ns;
};

struct Record {
  std::vector<Probe> probes;  ///< index = heartbeat sequence
  std::vector<std::int64_t> command_sent_ns;
  std::vector<SensorArrival> sensors;
  /// How late this process woke for each send: the machine's scheduling noise, which
  /// every round trip above includes, measured without the link.
  std::vector<std::int64_t> wake_late_ns;
  LinkStatistics sensor_sequence;
  std::uint64_t stray_echoes = 0;
  std::uint64_t faults = 0;
  std::uint64_t write_failures = 0;
  std::uint64_t schedule_resets = 0;
};

void onFrame(Record& r, const Frame& frame, std::int64_t read_ns) {
  if (const auto* s = std::get_if<SensorDataFrame>(&frame)) {
    if (r.sensor_sequence.accept(s->sequence) != SequenceVerdict::kRepeated)
      r.sensors.push_back({s->device_time_us, read_ns});
  } else if (const auto* h = std::get_if<HeartbeatFrame>(&frame)) {
    if (h->sequence >= r.probes.size() || r.probes[h->sequence].echo_ns >= 0) {
      ++r.stray_echoes;
      return;
    }
    r.probes[h->sequence].echo_ns = read_ns;
    r.probes[h->sequence].device_us = h->time_us;
  } else if (std::holds_alternative<FaultFrame>(frame)) {
    ++r.faults;
  }
}

/// One Command (zero duty) and one Heartbeat probe, written together.
void sendPair(Link& link, Record& r) {
  const auto sequence = static_cast<std::uint32_t>(r.probes.size());
  const std::int64_t now = monotonicNs();
  const auto now_us = static_cast<std::uint64_t>(now / 1000);
  if (!link.send({CommandFrame{sequence, {0, 0}}, HeartbeatFrame{sequence, now_us}})) {
    ++r.write_failures;
    return;
  }
  r.command_sent_ns.push_back(now);
  r.probes.push_back({now, -1, 0});
}

void measure(Link& link, const Options& o, Record& r) {
  const auto period = static_cast<std::int64_t>(1e9 / o.rate_hz);
  const std::int64_t end = monotonicNs() + static_cast<std::int64_t>(o.seconds * 1e9);
  const auto handle = [&](const Frame& f, std::int64_t t) { onFrame(r, f, t); };
  // Each send at a random point of its period: the emulator ticks on the same clock at
  // the same rate, so a fixed phase would measure one arbitrary offset between the two
  // schedules, not the distribution a host not synchronised to its device sees.
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<std::int64_t> phase(0, period - 1);
  std::int64_t base = monotonicNs();
  while (base < end) {
    const std::int64_t send_at = base + phase(rng);
    link.receiveUntil(send_at, handle);
    if (link.hungUp()) return;
    r.wake_late_ns.push_back(monotonicNs() - send_at);
    sendPair(link, r);
    base += period;
    if (monotonicNs() - base > kMaxBehindNs) {  // descheduled: no burst of catch-up sends
      base = monotonicNs();
      ++r.schedule_resets;
    }
  }
  link.receiveUntil(monotonicNs() + kDrainNs, handle);
}

// ---------------------------------------------------------------- analysis

struct Distribution {
  std::size_t count = 0;
  double min_us = 0, p50_us = 0, p99_us = 0, max_us = 0;
};

Distribution distribution(std::vector<std::int64_t> ns) {
  Distribution d;
  d.count = ns.size();
  if (ns.empty()) return d;
  std::sort(ns.begin(), ns.end());
  const auto rank = [&](double q) {  // nearest-rank percentile
    const auto k = static_cast<std::size_t>(q * static_cast<double>(ns.size()) + 0.999999);
    return static_cast<double>(ns[std::clamp<std::size_t>(k, 1, ns.size()) - 1]) * 1e-3;
  };
  d.min_us = static_cast<double>(ns.front()) * 1e-3;
  d.p50_us = rank(0.50);
  d.p99_us = rank(0.99);
  d.max_us = static_cast<double>(ns.back()) * 1e-3;
  return d;
}

std::vector<std::int64_t> echoRoundTrips(const Record& r) {
  std::vector<std::int64_t> rtt;
  for (const Probe& p : r.probes)
    if (p.echo_ns >= 0) rtt.push_back(p.echo_ns - p.sent_ns);
  return rtt;
}

/// Device clock minus host clock, plus the host-to-device transit, of the fastest
/// probe: adding it to a write time gives the earliest plausible arrival on the device.
std::optional<std::int64_t> fastestTransitOffsetNs(const Record& r) {
  std::optional<std::int64_t> best;
  for (const Probe& p : r.probes) {
    if (p.echo_ns < 0) continue;
    const std::int64_t offset = static_cast<std::int64_t>(p.device_us) * 1000 - p.sent_ns;
    if (!best || offset < *best) best = offset;
  }
  return best;
}

/// Each echoed probe's round trip split at the device's arrival stamp: the way out
/// (write -> the device read it) less the fastest probe's, and the way back (the device
/// read it -> echo read) plus the fastest probe's way out. Shows on which side of the
/// pty the time went.
struct Legs {
  std::vector<std::int64_t> out_ns, back_ns;
};

Legs splitLegs(const Record& r, std::int64_t offset_ns) {
  Legs legs;
  for (const Probe& p : r.probes) {
    if (p.echo_ns < 0) continue;
    const std::int64_t arrival = static_cast<std::int64_t>(p.device_us) * 1000 - offset_ns;
    legs.out_ns.push_back(arrival - p.sent_ns);
    legs.back_ns.push_back(p.echo_ns - arrival);
  }
  return legs;
}

/// Per command: write -> read of the first sensor frame latched at or after its arrival.
std::vector<std::int64_t> commandToSensor(const Record& r, std::int64_t offset_ns,
                                          std::size_t* unmatched) {
  std::vector<std::int64_t> latency;
  *unmatched = 0;
  for (const std::int64_t sent : r.command_sent_ns) {
    const std::int64_t arrival_device_ns = sent + offset_ns;
    const auto it = std::lower_bound(r.sensors.begin(), r.sensors.end(), arrival_device_ns,
                                     [](const SensorArrival& s, auto t) {
                                       return static_cast<std::int64_t>(s.device_us) * 1000 < t;
                                     });
    if (it == r.sensors.end()) {
      ++*unmatched;
      continue;
    }
    latency.push_back(it->read_ns - sent);
  }
  return latency;
}

void printDistribution(const char* what, const Distribution& d) {
  std::printf("%-36s n %6zu   min %7.1f   p50 %7.1f   p99 %7.1f   max %8.1f  (us)\n", what, d.count,
              d.min_us, d.p50_us, d.p99_us, d.max_us);
}

void report(const Options& o, const std::string& pty, const Record& r, const Link& link) {
  const std::string policy =
      o.priority > 0 ? "SCHED_FIFO " + std::to_string(o.priority) : std::string("SCHED_OTHER");
  std::printf("link_roundtrip_bench: %.1f s at %.0f Hz, pty %s, bench %s\n", o.seconds, o.rate_hz,
              pty.c_str(), policy.c_str());
  const Distribution echo = distribution(echoRoundTrips(r));
  const std::size_t lost = r.probes.size() - echo.count;
  printDistribution("link round trip (heartbeat echo)", echo);
  std::printf("%-36s sent %zu, echoed %zu, lost %zu, stray %llu\n", "  probes", r.probes.size(),
              echo.count, lost, static_cast<unsigned long long>(r.stray_echoes));
  const auto offset = fastestTransitOffsetNs(r);
  if (offset) {
    const Legs legs = splitLegs(r, *offset);
    printDistribution("  out: write -> device read (-fast)", distribution(legs.out_ns));
    printDistribution("  back: device read -> echo (+fast)", distribution(legs.back_ns));
  }
  std::size_t unmatched = 0;
  const Distribution cmd =
      distribution(offset ? commandToSensor(r, *offset, &unmatched) : std::vector<std::int64_t>{});
  printDistribution("command -> next sensor frame", cmd);
  std::printf("%-36s sent %zu, unmatched %zu (arrival = write + fastest probe transit)\n",
              "  commands", r.command_sent_ns.size(), unmatched);
  std::printf("%-36s received %zu, sequence gaps %llu, corrupted %llu, faults %llu\n",
              "sensor stream", r.sensors.size(),
              static_cast<unsigned long long>(r.sensor_sequence.lost()),
              static_cast<unsigned long long>(link.stats().corruptedFrames()),
              static_cast<unsigned long long>(r.faults));
  printDistribution("bench wake-up lateness (no link)", distribution(r.wake_late_ns));
  if (link.hungUp()) std::printf("note: the emulator closed the pty before the end of the run\n");
  std::printf("%-36s write failures %llu, schedule resets %llu\n", "bench",
              static_cast<unsigned long long>(r.write_failures),
              static_cast<unsigned long long>(r.schedule_resets));
  std::printf("requirement: link round trip p99 %.1f us <= %.0f us: %s\n", echo.p99_us,
              kRequirementP99Us,
              echo.count > 0 && echo.p99_us <= kRequirementP99Us ? "met" : "NOT met");
}

bool setFifo(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  return ::sched_setscheduler(0, SCHED_FIFO, &param) == 0;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "link_roundtrip_bench: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parseOptions(argc, argv, &options)) {
    std::fprintf(stderr,
                 "usage: %s [EMULATOR] [--seconds N] [--rate HZ] [--priority P] [-- ARGS]\n",
                 argv[0]);
    return 2;
  }
  ::signal(SIGPIPE, SIG_IGN);
  EmulatorChild emulator;
  if (!emulator.start(options)) return fail(std::string("fork: ") + std::strerror(errno));
  const auto pty = emulator.readLine(monotonicNs() + kStartupTimeoutNs);
  if (!pty) return fail("no pty path from " + options.emulator);
  // After the fork: the emulator chooses its own scheduling, it must not inherit ours.
  if (options.priority > 0 && !setFifo(options.priority))
    return fail("SCHED_FIFO " + std::to_string(options.priority) + ": " + std::strerror(errno));
  Link link;
  if (const std::string e = link.open(*pty); !e.empty()) return fail(e);
  if (const std::string e = handshake(link); !e.empty()) return fail("handshake: " + e);
  Record record;
  record.probes.reserve(static_cast<std::size_t>(options.seconds * options.rate_hz) + 16);
  measure(link, options, record);
  report(options, *pty, record, link);
  std::printf("emulator: %s\n", emulator.stop().c_str());
  return 0;
}
