// The serial backend against cranelab-emulator over a real pseudo-terminal:
// handshake, frame flow, the watchdog, counters against injected faults,
// disconnect detection, reconnection, a device that falls silent, and the messages
// that tell these apart (device text escaped, hang-up, no bytes, invalid bytes).
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/resource.h>
#include <termios.h>
#include <unistd.h>

#include <QTemporaryDir>
#include <algorithm>
#include <chrono>
#include <functional>
#include <thread>
#include <vector>

#include "emulator_process.h"
#include "scripted_device.h"
#include "serial/serial_backend.h"

namespace cranelab {
namespace {

using testing::counter;
using testing::EmulatorProcess;
using testing::ScriptedDevice;
using Clock = std::chrono::steady_clock;

SerialBackendConfig configFor(const std::string& path) {
  SerialBackendConfig config;
  config.port = path;
  return config;
}

/// For tests about something else than silence: a shared 2-core test machine can
/// stall a process for ~100 ms, which the default 100 ms stale timeout would report.
SerialBackendConfig tolerantConfigFor(const std::string& path) {
  SerialBackendConfig config = configFor(path);
  config.stale_timeout_s = 1.0;
  return config;
}

/// One step of a 1 kHz loop as the control loop would run it.
struct Step {
  double t = 0.0;
  HwResult result;
  SensorFrame frame;
  Clock::time_point when;
};

/// Drives read() (and write() while `duty` is set) at 1 ms on an absolute
/// schedule until `until` returns true or `max_s` passes. Returns the steps.
std::vector<Step> runLoop(SerialBackend& backend, double max_s,
                          const std::function<bool(const Step&)>& until,
                          const std::function<Vec2(double)>& duty = {}) {
  std::vector<Step> steps;
  steps.reserve(static_cast<std::size_t>(max_s * 1000) + 1);
  const auto start = Clock::now();
  auto next = start;
  for (int k = 0; k < static_cast<int>(max_s * 1000); ++k) {
    Step s;
    s.t = k * 1e-3;
    s.result = backend.read(s.t, 1e-3, &s.frame);
    s.when = Clock::now();
    if (duty && s.result.ok()) backend.write(s.t, 1e-3, ActuatorCommand{duty(s.t)});
    steps.push_back(s);
    if (until(steps.back())) break;
    next += std::chrono::milliseconds(1);
    // Late by more than a few periods: skip ahead as a real-time loop does, rather
    // than catch up with a burst of back-to-back steps.
    if (Clock::now() - next > std::chrono::milliseconds(5)) next = Clock::now();
    std::this_thread::sleep_until(next);
  }
  return steps;
}

bool isError(const Step& s) {
  return !s.result.ok();
}
bool never(const Step&) {
  return false;
}

std::size_t countFresh(const std::vector<Step>& steps) {
  return std::count_if(steps.begin(), steps.end(), [](const Step& s) { return s.frame.fresh; });
}

double msSince(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

TEST(SerialBackend, FailsClearlyWhenThePortDoesNotExist) {
  SerialBackend backend(configFor("/dev/cranelab-no-such-port"));
  const HwResult r = backend.configure();
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("cannot open serial port /dev/cranelab-no-such-port"), std::string::npos)
      << r.reason;
  EXPECT_EQ(backend.name(), "serial:/dev/cranelab-no-such-port");
}

TEST(SerialBackend, FailsWithinTheTimeoutWhenTheDeviceDoesNotAnswer) {
  int master = -1, slave = -1;
  char name[256] = {};
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  SerialBackend backend(configFor(name));  // nobody answers on the master side
  const auto start = Clock::now();
  const HwResult r = backend.configure();
  const double elapsed_ms = msSince(start, Clock::now());
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.reason, std::string("serial port ") + name +
                          ": no answer to the version handshake within 500 ms: no bytes received "
                          "(is a CraneLab device connected?)");
  EXPECT_GE(elapsed_ms, 450.0);
  EXPECT_LT(elapsed_ms, 1500.0);
  ::close(master);
  ::close(slave);
}

TEST(SerialBackend, RefusesADeviceWithAnotherProtocolVersion) {
  EmulatorProcess emulator({"--protocol-version", "2", "--duration", "5"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(configFor(emulator.ptyPath()));
  const HwResult r = backend.configure();
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("protocol version mismatch: host speaks 1"), std::string::npos)
      << r.reason;
  EXPECT_NE(r.reason.find("'cranelab-emulator 0.1.0'"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("speaks 2"), std::string::npos) << r.reason;
}

/// The number in "... (N bytes of invalid data)" (-1 if there is none).
long long invalidBytesIn(const std::string& reason) {
  const auto end = reason.find(" bytes of invalid data)");
  const auto begin = reason.rfind('(', end);
  if (end == std::string::npos || begin == std::string::npos) return -1;
  return std::stoll(reason.substr(begin + 1, end - begin - 1));
}

bool allPrintable(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](char c) { return c >= 0x20 && c <= 0x7E; });
}

// ESC [2J clears a terminal, CR LF starts a line the device writes: both escaped.
constexpr const char* kForgedFirmware = "\x1b[2J\r\nforged";
constexpr const char* kForgedFirmwareShown = "\\x1b[2J\\x0d\\x0aforged";

TEST(SerialBackend, VersionMismatchShowsTheFirmwareTextEscaped) {
  EmulatorProcess emulator(
      {"--protocol-version", "2", "--firmware-text", kForgedFirmware, "--duration", "5"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(configFor(emulator.ptyPath()));
  const HwResult r = backend.configure();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.reason.find(std::string("device '") + kForgedFirmwareShown + "' (id 0x454D5501)"),
            std::string::npos)
      << r.reason;
  EXPECT_TRUE(allPrintable(r.reason)) << r.reason;
}

TEST(SerialBackend, ConnectedLinkNamesTheDeviceWithItsTextEscaped) {
  EmulatorProcess emulator({"--firmware-text", kForgedFirmware, "--duration", "5"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(tolerantConfigFor(emulator.ptyPath()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  EXPECT_EQ(backend.linkReason(),
            std::string("connected: device '") + kForgedFirmwareShown + "' (id 0x454D5501)");
}

TEST(SerialBackend, ConnectedLinkNamesTheDefaultEmulator) {
  EmulatorProcess emulator({"--duration", "5"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(tolerantConfigFor(emulator.ptyPath()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  EXPECT_EQ(backend.linkReason(), "connected: device 'cranelab-emulator 0.1.0' (id 0x454D5501)");
}

TEST(SerialBackend, ADeviceSendingOnlyGarbageHasNoValidFrame) {
  EmulatorProcess emulator({"--garbage-only", "--duration", "5"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(configFor(emulator.ptyPath()));
  const HwResult r = backend.configure();
  ASSERT_FALSE(r.ok());
  const std::string prefix = "serial port " + emulator.ptyPath() + ": no valid frame in 500 ms (";
  EXPECT_EQ(r.reason.rfind(prefix, 0), 0u) << r.reason;
  // It streams 39 random bytes per ms once a Hello came: thousands in 500 ms.
  EXPECT_GT(invalidBytesIn(r.reason), 0) << r.reason;
}

TEST(SerialBackend, LifecycleMisuseIsAnError) {
  SerialBackend backend(configFor("/dev/null-crane"));
  SensorFrame frame;
  EXPECT_FALSE(backend.read(0, 1e-3, &frame).ok());
  EXPECT_FALSE(backend.write(0, 1e-3, ActuatorCommand{}).ok());
  EXPECT_FALSE(backend.activate().ok());
  EXPECT_TRUE(backend.cleanup().ok());
}

TEST(SerialBackend, HandshakeThenFramesFlowAndTheTrolleyMoves) {
  EmulatorProcess emulator({"--x0", "0.2", "--duration", "10"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(tolerantConfigFor(emulator.ptyPath()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  ASSERT_TRUE(backend.activate().ok());

  const auto steps = runLoop(backend, 1.0, never, [](double) { return Vec2(0.5, 0.0); });
  ASSERT_TRUE(std::none_of(steps.begin(), steps.end(), isError)) << backend.linkReason();
  EXPECT_GT(countFresh(steps), 500u);
  const SensorFrame& first = steps.front().frame;
  const SensorFrame& last = steps.back().frame;
  EXPECT_NEAR(first.q[kX], 0.2, 0.01);
  EXPECT_GT(last.q[kX], first.q[kX] + 0.005) << "a positive duty moves the trolley outwards";
  EXPECT_GT(last.sequence, first.sequence);
  // Commands arrive every 1 ms, so the watchdog stays quiet (but a stall of this
  // shared machine longer than 50 ms may legitimately trip it now and then).
  const auto quiet = std::count_if(steps.begin(), steps.end(), [](const Step& s) {
    return s.frame.fresh && (s.frame.flags & kDeviceWatchdog) == 0;
  });
  EXPECT_GT(static_cast<double>(quiet), 0.8 * countFresh(steps));

  const LinkCounters c = backend.counters();
  EXPECT_GT(c.frames_received, 500u);  // 1000 unless the machine stalls the emulator
  EXPECT_EQ(c.frames_lost, 0u);
  EXPECT_EQ(c.frames_corrupted, 0u);
  EXPECT_EQ(c.frames_repeated, 0u);
  EXPECT_GT(c.frames_sent, 500u);
  EXPECT_EQ(backend.commandsDropped(), 0u);
  // Connected, the loop writes its commands itself (no hop through the port thread's event
  // loop: docs/serial-protocol.md 7.2); none of them was lost on the way.
  EXPECT_GE(backend.commandsWrittenByLoop(), steps.size() - 5);
  // Each of those writes is timed: a gap between each two consecutive ones, about the
  // 1 ms period at the median (the tail is this shared machine's, and the benchmark's).
  const DurationSummary gaps = backend.commandWriteGaps();
  EXPECT_LE(gaps.count + 1, backend.commandsWrittenByLoop());
  EXPECT_GE(gaps.count + 10, backend.commandsWrittenByLoop());
  EXPECT_NEAR(gaps.p50_us, 1000.0, 200.0);
  EXPECT_GE(gaps.max_us, gaps.p99_us);

  // Drives off: no more commands, so the device's watchdog zeroes the PWM.
  ASSERT_TRUE(backend.deactivate().ok());
  const auto after = runLoop(backend, 0.5, [](const Step& s) {
    return s.frame.fresh && (s.frame.flags & kDeviceWatchdog) != 0;
  });
  EXPECT_LT(after.size(), 200u) << "watchdog flag not seen";
  EXPECT_TRUE(backend.cleanup().ok());

  const QJsonObject summary = emulator.stop();
  EXPECT_EQ(counter(summary, "commands_lost"), 0);
  EXPECT_EQ(counter(summary, "host_frames_corrupted"), 0);
  EXPECT_NEAR(static_cast<double>(counter(summary, "commands_applied")), steps.size() + 1, 3.0);
  EXPECT_GE(counter(summary, "watchdog_trips"), 1);
  EXPECT_EQ(backend.faultsReceived(), static_cast<std::uint64_t>(counter(summary, "faults_sent")));
}

TEST(SerialBackend, CleanupStopsTheDrivesWithAZeroCommand) {
  EmulatorProcess emulator({"--duration", "10"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(tolerantConfigFor(emulator.ptyPath()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  ASSERT_TRUE(backend.activate().ok());
  const auto steps = runLoop(backend, 0.2, never, [](double) { return Vec2(0.4, -0.4); });
  ASSERT_TRUE(backend.cleanup().ok());  // no deactivate() first
  EXPECT_EQ(backend.linkState(), LinkState::kIdle);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // let the emulator read it
  const QJsonObject s = emulator.stop();
  // The duties, then one zero command queued by cleanup() and sent before the close.
  EXPECT_EQ(counter(s, "commands_applied"), static_cast<qint64>(steps.size()) + 1);
  EXPECT_EQ(counter(s, "commands_lost"), 0);
}

/// Times this thread gave up the CPU itself (it waited: for I/O, a lock, a sleep).
long voluntarySwitches() {
  rusage usage{};
  ::getrusage(RUSAGE_THREAD, &usage);
  return usage.ru_nvcsw;
}

TEST(SerialBackend, ReadAndWriteReturnWithoutWaiting) {
  EmulatorProcess emulator({"--duration", "10"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(tolerantConfigFor(emulator.ptyPath()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  ASSERT_TRUE(backend.activate().ok());
  std::vector<double> us;
  long waits = 0;  // inside read() and write() only, not in the sleep between steps
  auto next = Clock::now();
  for (int k = 0; k < 1000; ++k) {
    SensorFrame frame;
    const long switches_before = voluntarySwitches();
    const auto t0 = Clock::now();
    const bool ok = backend.read(k * 1e-3, 1e-3, &frame).ok() &&
                    backend.write(k * 1e-3, 1e-3, ActuatorCommand{Vec2(0.1, 0.1)}).ok();
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    waits += voluntarySwitches() - switches_before;
    ASSERT_TRUE(ok) << backend.linkReason();
    next += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(next);
  }
  std::sort(us.begin(), us.end());
  printf("read+write: median %.1f us, p95 %.1f us, max %.1f us; %ld waits\n", us[500], us[950],
         us.back(), waits);
  // Not a timing bound (this shared machine preempts any thread now and then: that is an
  // involuntary switch, not counted): read() and write() never block. Waiting for the port
  // thread, for I/O or for a lock the port thread holds would put this thread to sleep.
  EXPECT_EQ(waits, 0);
  EXPECT_EQ(backend.commandsWrittenByLoop(), 1000u) << "each command written in its step";
  EXPECT_LT(us[500], 200.0);  // a few syscall-free us, and one write(2)
}

TEST(SerialBackend, WorksThroughADelayedLink) {
  EmulatorProcess emulator({"--delay-ms", "30", "--duration", "10"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(tolerantConfigFor(emulator.ptyPath()));
  const auto start = Clock::now();
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  EXPECT_GE(msSince(start, Clock::now()), 29.0) << "the HelloAck is delayed too";
  ASSERT_TRUE(backend.activate().ok());
  // The device applies the first command at once, but its effect (the watchdog
  // flag clearing) comes back only with sensor frames sent 30 ms later.
  const auto first_command = Clock::now();
  const auto steps = runLoop(
      backend, 1.0,
      [](const Step& s) { return s.frame.fresh && (s.frame.flags & kDeviceWatchdog) == 0; },
      [](double) { return Vec2(0.1, 0.0); });
  ASSERT_TRUE(steps.back().result.ok()) << steps.back().result.reason;
  EXPECT_GE(msSince(first_command, steps.back().when), 29.0);
  EXPECT_EQ(backend.counters().frames_lost, 0u);
}

TEST(SerialBackend, CountersMatchTheInjectedDropsAndCorruption) {
  EmulatorProcess emulator(
      {"--drop-fraction", "0.03", "--corrupt-fraction", "0.03", "--seed", "42", "--duration", "3"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(tolerantConfigFor(emulator.ptyPath()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  // The emulator exits after its duration: the lost link ends the run.
  runLoop(backend, 6.0, [&](const Step&) { return backend.linkState() == LinkState::kLost; });
  const LinkCounters c = backend.counters();
  const QJsonObject s = emulator.waitForSummary(3000);
  ASSERT_FALSE(s.isEmpty()) << emulator.standardError();
  const qint64 corrupted = counter(s, "sensor_corrupted");
  const qint64 missing = counter(s, "sensor_dropped") + corrupted + counter(s, "sensor_overflow");
  ASSERT_GT(corrupted, 30);  // 3 % of ~3000
  ASSERT_GT(counter(s, "sensor_dropped"), 30);
  // Tolerance: the last few frames may still be in the pty when the emulator closes
  // it (they never arrive), and a loss at the very end of a stream shows no gap.
  constexpr qint64 kTail = 5;
  // Every damaged frame is rejected exactly once (the damage never writes a 0x00).
  EXPECT_LE(static_cast<qint64>(c.frames_corrupted), corrupted);
  EXPECT_GE(static_cast<qint64>(c.frames_corrupted), corrupted - 1);
  // Gaps in the sequence: every frame dropped or rejected as corrupted.
  EXPECT_LE(static_cast<qint64>(c.frames_lost), missing);
  EXPECT_GE(static_cast<qint64>(c.frames_lost), missing - kTail);
  EXPECT_EQ(c.frames_repeated, 0u);
  // Received: the sensor frames that arrived intact, plus the HelloAck.
  const qint64 intact = counter(s, "sensor_sent") - corrupted + counter(s, "other_sent");
  EXPECT_LE(static_cast<qint64>(c.frames_received), intact);
  EXPECT_GE(static_cast<qint64>(c.frames_received), intact - kTail);
}

TEST(SerialBackend, ReportsADisconnectWithin50ms) {
  EmulatorProcess emulator({"--disconnect-after", "1.0"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(tolerantConfigFor(emulator.ptyPath()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  const auto steps = runLoop(backend, 4.0, isError);
  ASSERT_TRUE(isError(steps.back())) << "no error after the disconnect";
  const QJsonObject s = emulator.waitForSummary(3000);
  ASSERT_EQ(s.value("exit").toString(), "disconnect");
  // CLOCK_MONOTONIC is steady_clock on Linux: the emulator's time is comparable.
  const Clock::time_point disconnect{
      std::chrono::nanoseconds(counter(s, "disconnect_monotonic_ns"))};
  const double latency_ms = msSince(disconnect, steps.back().when);
  RecordProperty("disconnect_latency_ms", std::to_string(latency_ms));
  printf("disconnect reported %.1f ms after the pty closed\n", latency_ms);
  EXPECT_GE(latency_ms, 0.0);
  EXPECT_LT(latency_ms, 50.0);
  const std::string& reason = steps.back().result.reason;
  EXPECT_EQ(reason, "serial port " + emulator.ptyPath() + ": device closed (hang-up)");
  EXPECT_EQ(backend.linkState(), LinkState::kLost);
}

TEST(SerialBackend, AKilledDeviceIsReportedAsAHangUp) {
  EmulatorProcess emulator({"--duration", "10"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(tolerantConfigFor(emulator.ptyPath()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  runLoop(backend, 0.2, never);
  emulator.kill();  // SIGKILL: the kernel closes the pty master
  const auto steps = runLoop(backend, 3.0, isError);
  ASSERT_TRUE(isError(steps.back())) << "no error after the kill";
  EXPECT_EQ(steps.back().result.reason,
            "serial port " + emulator.ptyPath() + ": device closed (hang-up)");
  EXPECT_EQ(backend.linkState(), LinkState::kLost);
  // The port is closed: the loop no longer writes to its descriptor (which the OS may give
  // to another file).
  const std::uint64_t written = backend.commandsWrittenByLoop();
  runLoop(backend, 0.2, never);
  EXPECT_EQ(backend.commandsWrittenByLoop(), written);
}

TEST(SerialBackend, ReconnectsWhenTheDeviceComesBack) {
  QTemporaryDir dir;
  const QString link = dir.filePath("crane");
  EmulatorProcess first({"--link", link, "--disconnect-after", "0.5"});
  ASSERT_TRUE(first.started());
  SerialBackend backend(tolerantConfigFor(link.toStdString()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  ASSERT_TRUE(isError(runLoop(backend, 3.0, isError).back()));
  first.waitForSummary(3000);

  EmulatorProcess second({"--link", link, "--duration", "10"});  // the device after a reset
  ASSERT_TRUE(second.started());
  const auto steps = runLoop(backend, 3.0, [](const Step& s) { return s.frame.fresh; });
  ASSERT_TRUE(steps.back().result.ok()) << steps.back().result.reason;
  ASSERT_TRUE(steps.back().frame.fresh);
  EXPECT_LT(steps.size(), 1500u) << "reopen every 500 ms + handshake";
  EXPECT_LT(steps.back().frame.sequence, 100u) << "a new sequence after the new handshake";
  EXPECT_EQ(backend.linkState(), LinkState::kConnected);
}

TEST(SerialBackend, ReportsADeviceThatStopsAnswering) {
  EmulatorProcess emulator({"--stop-answering-after", "0.5", "--duration", "10"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(configFor(emulator.ptyPath()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  const auto steps = runLoop(backend, 3.0, isError);
  ASSERT_TRUE(isError(steps.back()));
  EXPECT_NE(steps.back().result.reason.find("no sensor frame for"), std::string::npos)
      << steps.back().result.reason;
  auto last_fresh =
      std::find_if(steps.rbegin(), steps.rend(), [](const Step& s) { return s.frame.fresh; });
  ASSERT_NE(last_fresh, steps.rend());
  const double silence_ms = (steps.back().t - last_fresh->t) * 1000;
  EXPECT_GT(silence_ms, 100.0);
  EXPECT_LT(silence_ms, 150.0);
  EXPECT_EQ(invalidBytesIn(steps.back().result.reason), -1) << "nothing arrived at all";
}

TEST(SerialBackend, ALinkThatTurnsToGarbageHasNoValidFrame) {
  EmulatorProcess emulator({"--garbage-after", "0.5", "--duration", "10"});
  ASSERT_TRUE(emulator.started());
  SerialBackendConfig config = configFor(emulator.ptyPath());
  config.stale_timeout_s = 0.3;  // a stall of this shared machine is not the garbage
  SerialBackend backend(config);
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  // The loop writes (zero) commands, as a run does: so the port thread sends no heartbeats,
  // whose echo, valid, could otherwise arrive between the last sensor frame and the garbage
  // (then the message rightly counts "1 other frames": seen once in 12 runs under load).
  const auto steps = runLoop(backend, 3.0, isError, [](double) { return Vec2(0.0, 0.0); });
  ASSERT_TRUE(isError(steps.back()));
  const std::string& reason = steps.back().result.reason;
  EXPECT_EQ(reason.rfind("serial port " + emulator.ptyPath() + ": no valid frame in ", 0), 0u)
      << reason;
  // 39 bytes per ms for 300 ms, unless the machine stalled the emulator meanwhile.
  EXPECT_GT(invalidBytesIn(reason), 1000) << reason;
  EXPECT_EQ(backend.linkState(), LinkState::kConnected) << "the port itself is fine";
}

// ---- Protocol v1 as docs/serial-protocol.md states it (issue 12, section 1) ----------

/// Runs the loop until a fresh frame came (or 1 s passed); the last step.
Step untilFresh(SerialBackend& backend) {
  return runLoop(backend, 1.0, [](const Step& s) { return s.frame.fresh || !s.result.ok(); })
      .back();
}

// Item 1: at a Hello the device forgets the last applied command sequence. A second host
// (a new backend, whose sequence starts at 0 again) is obeyed from its first command.
TEST(SerialBackend, ASecondConnectionIsObeyedFromItsFirstCommand) {
  EmulatorProcess emulator({"--x0", "0.2", "--duration", "20"});
  ASSERT_TRUE(emulator.started());
  std::size_t first_commands = 0;
  {
    SerialBackend first(tolerantConfigFor(emulator.ptyPath()));
    ASSERT_TRUE(first.configure().ok()) << first.linkReason();
    ASSERT_TRUE(first.activate().ok());
    first_commands = runLoop(first, 0.3, never, [](double) { return Vec2(0.2, 0.0); }).size();
    ASSERT_TRUE(first.cleanup().ok());  // queues and sends one more (zero) command
  }
  SerialBackend second(tolerantConfigFor(emulator.ptyPath()));
  ASSERT_TRUE(second.configure().ok()) << second.linkReason();
  ASSERT_TRUE(second.activate().ok());
  // Its sequence numbers 0, 1, 2 ... lie behind the first host's last one: a device that
  // kept that one would ignore them all as repeats and its watchdog flag would stay set.
  const auto steps = runLoop(
      second, 1.0,
      [](const Step& s) { return s.frame.fresh && (s.frame.flags & kDeviceWatchdog) == 0; },
      [](double) { return Vec2(0.2, 0.0); });
  ASSERT_TRUE(steps.back().result.ok()) << steps.back().result.reason;
  EXPECT_EQ(steps.back().frame.flags & kDeviceWatchdog, 0u) << "the device ignored the host";
  const std::size_t second_commands = steps.size();
  ASSERT_TRUE(second.cleanup().ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const QJsonObject s = emulator.stop();
  EXPECT_EQ(counter(s, "hellos"), 2);
  EXPECT_EQ(counter(s, "commands_repeated"), 0);
  EXPECT_EQ(counter(s, "commands_applied"),
            static_cast<qint64>(first_commands + 1 + second_commands + 1));
}

// Item 9: a Fault frame that arrives while the drives are on stops the run with its code.
// Here the device's own watchdog: the host stops sending commands with the drives on.
TEST(SerialBackend, TheDevicesWatchdogFaultStopsTheRunWithItsCodeAndDetail) {
  EmulatorProcess emulator({"--duration", "10"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(tolerantConfigFor(emulator.ptyPath()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  ASSERT_TRUE(backend.activate().ok());
  const auto driven = runLoop(backend, 0.1, never, [](double) { return Vec2(0.1, 0.0); });
  ASSERT_TRUE(std::none_of(driven.begin(), driven.end(), isError));
  const auto silent = runLoop(backend, 1.0, isError);  // reads only: no more commands
  ASSERT_TRUE(isError(silent.back())) << "the watchdog's Fault did not stop the run";
  const std::string& reason = silent.back().result.reason;
  const std::string prefix =
      "serial port " + emulator.ptyPath() + ": device fault WatchdogExpired (code 1, detail ";
  ASSERT_EQ(reason.rfind(prefix, 0), 0u) << reason;
  // The detail is the sequence of the last command applied: the host's last one, unless
  // this machine stalled the host for 50 ms while it was still sending.
  const long long detail = std::stoll(reason.substr(prefix.size()));
  EXPECT_LE(detail, static_cast<long long>(driven.size()) - 1) << reason;
  EXPECT_GE(detail, 0);
  EXPECT_EQ(backend.lastFaultCode(), 1u);
  const double after_ms = msSince(driven.back().when, silent.back().when);
  EXPECT_GE(after_ms, 45.0) << "50 ms of device watchdog";
  ASSERT_TRUE(backend.deactivate().ok());
  SensorFrame frame;
  EXPECT_TRUE(backend.read(0, 1e-3, &frame).ok()) << "with the drives off a fault stops nothing";
}

TEST(SerialBackend, AFaultFrameStopsOnlyARunAndNamesAnyCode) {
  ScriptedDevice device;
  ASSERT_FALSE(device.path().empty());
  SerialBackend backend(tolerantConfigFor(device.path()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  // Drives off: counted, nothing stops.
  device.send(protocol::FaultFrame{protocol::FaultCode::kAmplifierFault, 7});
  const auto idle =
      runLoop(backend, 0.3, [&](const Step&) { return backend.faultsReceived() > 0; });
  ASSERT_EQ(backend.faultsReceived(), 1u);
  EXPECT_EQ(backend.lastFaultDetail(), 7u);
  EXPECT_TRUE(untilFresh(backend).result.ok());
  // Drives on: the fault before activate() does not count, a new one stops the run.
  ASSERT_TRUE(backend.activate().ok());
  EXPECT_TRUE(untilFresh(backend).result.ok());
  device.send(protocol::FaultFrame{protocol::FaultCode::kEncoderFault, 2});
  auto steps = runLoop(backend, 1.0, isError);
  ASSERT_TRUE(isError(steps.back()));
  EXPECT_EQ(steps.back().result.reason,
            "serial port " + device.path() + ": device fault EncoderFault (code 6, detail 2)");
  ASSERT_TRUE(backend.deactivate().ok());
  EXPECT_TRUE(untilFresh(backend).result.ok());
  ASSERT_TRUE(backend.activate().ok());
  device.send(protocol::FaultFrame{static_cast<protocol::FaultCode>(99), 5});
  steps = runLoop(backend, 1.0, isError);
  ASSERT_TRUE(isError(steps.back()));
  EXPECT_EQ(
      steps.back().result.reason,
      "serial port " + device.path() + ": device fault of an unknown code (code 99, detail 5)");
  EXPECT_EQ(backend.faultsReceived(), 3u);
}

TEST(SerialBackend, ReservedSensorFlagBitsAreIgnored) {
  ScriptedDevice device;
  ASSERT_FALSE(device.path().empty());
  device.setFlags(0xFFFFFFC0u | kLimitXMin);
  SerialBackend backend(tolerantConfigFor(device.path()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  const Step s = untilFresh(backend);
  ASSERT_TRUE(s.result.ok()) << s.result.reason;
  ASSERT_TRUE(s.frame.fresh);
  EXPECT_EQ(s.frame.flags, static_cast<std::uint32_t>(kLimitXMin));
  EXPECT_NEAR(s.frame.q[kX], 0.05, 1e-12);
}

// Item 4: a frame with a valid CRC but an unknown type is not corrupted; valid frames a
// host does not expect from a device are ignored.
TEST(SerialBackend, UnknownTypesAreCountedApartFromCorruptedFrames) {
  ScriptedDevice device;
  ASSERT_FALSE(device.path().empty());
  SerialBackend backend(tolerantConfigFor(device.path()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  std::vector<std::uint8_t> bytes = ScriptedDevice::rawFrame(0x7E, {1, 2, 3});
  std::vector<std::uint8_t> bad = ScriptedDevice::rawFrame(0x20, std::vector<std::uint8_t>(12, 9));
  bad[3] ^= 0x01;  // a heartbeat with one bit flipped: CRC mismatch (never a new 0x00)
  ASSERT_NE(bad[3], 0);
  bytes.insert(bytes.end(), bad.begin(), bad.end());
  device.sendBytes(bytes);
  runLoop(backend, 1.0, [&](const Step&) {
    return backend.unknownFrameTypes() + backend.counters().frames_corrupted >= 2;
  });
  EXPECT_EQ(backend.unknownFrameTypes(), 1u);
  EXPECT_EQ(backend.counters().frames_corrupted, 1u);
}

TEST(SerialBackend, UnexpectedValidFramesFromTheDeviceAreIgnored) {
  ScriptedDevice device;
  ASSERT_FALSE(device.path().empty());
  SerialBackend backend(tolerantConfigFor(device.path()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  const std::string linked = backend.linkReason();
  ASSERT_TRUE(backend.activate().ok());
  protocol::HelloAckFrame other;
  other.protocol_version = 2;  // even another version: not an answer to this handshake
  other.setFirmwareText("late");
  device.send(other);
  device.send(protocol::CommandFrame{1, {32767, 32767}});
  device.send(protocol::HelloFrame{});
  device.send(protocol::HeartbeatFrame{5, 6});
  const auto steps = runLoop(backend, 0.3, never);
  EXPECT_TRUE(std::none_of(steps.begin(), steps.end(), isError)) << steps.back().result.reason;
  EXPECT_GT(countFresh(steps), 100u);
  EXPECT_EQ(backend.linkState(), LinkState::kConnected);
  EXPECT_EQ(backend.linkReason(), linked);
  EXPECT_EQ(backend.counters().frames_corrupted, 0u);
  EXPECT_EQ(backend.unknownFrameTypes(), 0u);
}

// A device that stops reading fills the pty's buffer: the host's writes then fail with
// EAGAIN, which is a full buffer, not a lost link (it ended runs as "disconnected:
// Resource temporarily unavailable"). Commands queue in the backlog, and then are dropped.
TEST(SerialBackend, AFullWriteBufferIsNotALostLink) {
  ScriptedDevice device;
  ASSERT_FALSE(device.path().empty());
  SerialBackend backend(tolerantConfigFor(device.path()));
  ASSERT_TRUE(backend.configure().ok()) << backend.linkReason();
  const std::string linked = backend.linkReason();
  ASSERT_TRUE(backend.activate().ok());
  const auto small_duty = [](double) { return Vec2(0.05, 0.0); };
  device.pauseReading(true);
  const auto steps =
      runLoop(backend, 2.0, never, small_duty);  // 2000 commands, ~30 kB: beyond the pty's buffer
  EXPECT_TRUE(std::none_of(steps.begin(), steps.end(), isError)) << steps.back().result.reason;
  EXPECT_EQ(backend.linkState(), LinkState::kConnected) << backend.linkReason();
  EXPECT_EQ(backend.linkReason(), linked);
  EXPECT_GT(backend.commandsDropped(), 0u) << "the backlog bound drops the newest commands";
  const std::uint64_t before = device.commandsReceived();
  device.pauseReading(false);  // the device reads again: the queued commands arrive
  const auto after = runLoop(backend, 0.5, never, small_duty);
  EXPECT_TRUE(std::none_of(after.begin(), after.end(), isError)) << after.back().result.reason;
  EXPECT_GT(device.commandsReceived(), before + 100);
}

// Item 8: a hang-up before the HelloAck is named as one too, not with the OS's text.
TEST(SerialBackend, AHangUpDuringTheHandshakeIsNamedAsSuch) {
  // No valid frame (so no HelloAck) ever goes out; the pty is closed after 200 ms, within
  // the 500 ms of the handshake.
  EmulatorProcess emulator({"--garbage-only", "--disconnect-after", "0.2"});
  ASSERT_TRUE(emulator.started());
  SerialBackend backend(configFor(emulator.ptyPath()));
  const HwResult r = backend.configure();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.reason, "serial port " + emulator.ptyPath() + ": device closed (hang-up)");
}

// Item 2: the emulator's watchdog mode is in its summary.
TEST(SerialBackend, TheEmulatorSaysWhichWatchdogItRuns) {
  EmulatorProcess wall({"--watchdog", "wall", "--duration", "0.05"});
  ASSERT_TRUE(wall.started());
  EXPECT_EQ(wall.waitForSummary(3000).value("watchdog").toString(), "wall");
  EmulatorProcess ticks({"--duration", "0.05"});
  ASSERT_TRUE(ticks.started());
  EXPECT_EQ(ticks.waitForSummary(3000).value("watchdog").toString(), "ticks");
}

// Item 8: a device whose frames are valid but none of a known type (another version).
TEST(SerialBackend, ADeviceAnsweringWithUnknownTypesIsNamedAsSuch) {
  ScriptedDevice device(ScriptedDevice::Mode::kUnknownTypesOnly);
  ASSERT_FALSE(device.path().empty());
  SerialBackend backend(configFor(device.path()));
  const HwResult r = backend.configure();
  ASSERT_FALSE(r.ok());
  const std::string prefix = "serial port " + device.path() + ": no valid frame in 500 ms (";
  EXPECT_EQ(r.reason.rfind(prefix, 0), 0u) << r.reason;
  EXPECT_NE(r.reason.find(" frames of an unknown type, the last 0x7E; 0 bytes of invalid data)"),
            std::string::npos)
      << r.reason;
}

}  // namespace
}  // namespace cranelab
