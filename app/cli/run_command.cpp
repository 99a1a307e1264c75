#include "cli/run_command.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <thread>

#include <QCoreApplication>

#include "cli/argument_parser.h"
#include "config/gains_json.h"
#include "config/json_file.h"
#include "session/runtime_session.h"

#ifndef CRANELAB_VERSION
#define CRANELAB_VERSION "unknown"
#endif

namespace cranelab::cli {
namespace {
constexpr double kDeg = M_PI / 180.0;
std::atomic<bool> g_interrupted{false};

extern "C" void onSignal(int) {
  g_interrupted.store(true);
}

struct RunOptions {
  std::string backend = "sim";
  std::string serial_path;
  RuntimeParameters params;
  std::string gains_path, record_path;
  double duration_s = 0.0;  ///< 0: until interrupted
  bool free_run = false;
  int priority = 0;
  bool help = false;
};

RunOptions parseRunOptions(const std::vector<std::string>& args) {
  RunOptions o;
  bool controller_given = false;
  ArgumentParser ap("run");
  ap.option("--backend", "sim|serial:PATH", "the simulator or a serial device (default sim)",
            [&](const std::string& f, const std::string& v) {
              if (v.rfind("serial:", 0) == 0 && v.size() > 7) {
                o.backend = "serial";
                o.serial_path = v.substr(7);
              } else if (v == "sim") {
                o.backend = "sim";
              } else {
                throw UsageError{
                    f + " expects sim or serial:PATH (e.g. serial:/dev/ttyACM0), got '" + v + "'"};
              }
            });
  ap.option("--controller", "smc|ismc", "controller (default ismc)",
            [&](const std::string& f, const std::string& v) {
              parseControllerType(parseChoice(f, v, {"smc", "ismc"}), &o.params.controller.type);
              controller_given = true;
            });
  ap.option("--gains", "FILE.json", "gains file (default: the shipped set)",
            [&](const std::string&, const std::string& v) { o.gains_path = v; });
  ap.option("--epsilon", "E", "boundary layer, >= 0 (default 2)",
            [&](const std::string& f, const std::string& v) {
              o.params.controller.epsilon = parseNumber(f, v, 0, 1e6, "a number >= 0");
            });
  ap.option("--xd", "M", "trolley target in m, [0, 1] (default 0.3)",
            [&](const std::string& f, const std::string& v) {
              o.params.setpoint[0] = parseNumber(f, v, 0, 1, "metres in [0, 1]");
            });
  ap.option("--thetad", "DEG", "jib target in degrees, [-180, 180] (default 135)",
            [&](const std::string& f, const std::string& v) {
              o.params.setpoint[1] = kDeg * parseNumber(f, v, -180, 180, "degrees in [-180, 180]");
            });
  ap.option("--duration", "S", "run time in s, (0, 86400] (default: until Ctrl-C)",
            [&](const std::string& f, const std::string& v) {
              o.duration_s = parseNumber(f, v, 1e-3, 86400, "seconds in (0, 86400]");
            });
  ap.option("--sensor-timeout-ms", "N",
            "fault after N ms without a sensor frame, [1, 1000] (default 20)",
            [&](const std::string& f, const std::string& v) {
              o.params.limits.sensor_timeout_s =
                  1e-3 * parseNumber(f, v, 1, 1000, "milliseconds in [1, 1000]");
            });
  ap.option("--priority", "N",
            "SCHED_FIFO priority of the loop thread, [0, 99]; 0 = normal (default 0)",
            [&](const std::string& f, const std::string& v) {
              o.priority = static_cast<int>(parseNumber(f, v, 0, 99, "an integer in [0, 99]"));
            });
  ap.option("--record", "FILE.csv", "record the run (CSV + .json side file)",
            [&](const std::string&, const std::string& v) { o.record_path = v; });
  ap.flag("--free-run", "simulator only: as fast as possible instead of real time",
          [&] { o.free_run = true; });
  ap.flag("--help", "show this help", [&] { o.help = true; });
  ap.parse(args);
  if (o.help) {
    throw UsageError{ap.usage()};
  }
  o.params.controller.gains = o.gains_path.empty() ? defaultGains(o.params.controller.type)
                                                   : config::loadGains(o.gains_path);
  if (o.free_run && o.backend != "sim") throw UsageError{"--free-run needs --backend sim"};
  (void)controller_given;
  return o;
}

void printStatistics(std::ostream& out, const LoopStatus& s, const LinkCounters& c) {
  char line[256];
  std::snprintf(line, sizeof line,
                "loop: %llu steps, period p50 %.0f us, p99 %.0f us, max %.0f us, %llu overruns, "
                "cpu %.1f %%\n",
                static_cast<unsigned long long>(s.steps), s.period.p50_us, s.period.p99_us,
                s.period.max_us, static_cast<unsigned long long>(s.overruns),
                s.t_s > 0 ? 100.0 * s.thread_cpu_s / s.t_s : 0.0);
  out << line;
  std::snprintf(line, sizeof line,
                "link: %llu frames received, %llu lost, %llu repeated, %llu corrupted, %llu sent\n",
                static_cast<unsigned long long>(c.frames_received),
                static_cast<unsigned long long>(c.frames_lost),
                static_cast<unsigned long long>(c.frames_repeated),
                static_cast<unsigned long long>(c.frames_corrupted),
                static_cast<unsigned long long>(c.frames_sent));
  out << line;
}

/// Drains telemetry until the duration has passed, a fault latched or a signal came.
/// Returns the last state seen.
LoopState supervise(app::RuntimeSession& session, double duration_s, TelemetrySample* last) {
  std::vector<TelemetrySample> batch;
  double t_start = -1;
  for (;;) {
    batch.clear();
    session.drainTelemetry(&batch);
    if (!batch.empty()) {
      *last = batch.back();
      if (t_start < 0) t_start = batch.front().t_s;
    }
    const LoopState state = session.status().state;
    if (state == LoopState::kFault || state == LoopState::kEstopped) return state;
    if (g_interrupted.load()) return state;
    if (duration_s > 0 && t_start >= 0 && last->t_s - t_start >= duration_s) return state;
    if (!session.status().worker_running) return state;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}
}  // namespace

int runRealTime(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  RunOptions o;
  try {
    o = parseRunOptions(args);
  } catch (const UsageError& e) {
    const bool help = e.message.rfind("usage:", 0) == 0;
    (help ? out : err) << (help ? "" : "cranelab run: ") << e.message << (help ? "" : "\n");
    return help ? 0 : 2;
  } catch (const config::ConfigError& e) {
    err << "cranelab run: --gains: " << e.message << "\n";
    return 2;
  }
  int argc = 1;
  char name[] = "cranelab";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);  // the serial backend's port thread uses Qt's event loop

  app::SessionConfig config;
  config.version = CRANELAB_VERSION;
  config.auto_record = !o.record_path.empty();
  config.loop.timing = o.free_run ? LoopTiming::kFreeRun : LoopTiming::kRealTime;
  // A free-running FIFO thread would starve the machine: normal scheduling there.
  config.loop.realtime_priority = o.free_run ? 0 : o.priority;
  config.loop.free_run_waits_for_telemetry = o.free_run;  // the recording keeps every step
  app::RuntimeSession session(config);
  if (!o.record_path.empty()) session.recordNextRunTo(o.record_path);
  session.setParameters(o.params);
  std::string error;
  const bool ok = o.backend == "sim" ? session.connectSimulator({}, &error)
                                     : session.connectSerial(o.serial_path, &error);
  if (!ok) {
    err << "cranelab run: cannot connect to "
        << (o.backend == "sim" ? "the simulator" : o.serial_path) << ": " << error << "\n";
    return 4;
  }
  // Let the link settle with the drives off: idle steps send zero commands, which feed
  // the device's watchdog, so its flag is clear when the drives come on. The simulator
  // has no watchdog (and in free-run 300 ms would be minutes of idle loop time).
  const auto settle_until =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(o.backend == "sim" ? 0 : 300);
  while (std::chrono::steady_clock::now() < settle_until) {
    std::vector<TelemetrySample> discard;
    session.drainTelemetry(&discard);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  g_interrupted.store(false);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  session.start();
  TelemetrySample last;
  const LoopState end_state = supervise(session, o.duration_s, &last);
  const LoopStatus status = session.status();
  session.disconnect();                              // ramp to zero, drives off, recording closed
  const LinkCounters counters = session.counters();  // totals, including the stop ramp
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  char pos[160];
  std::snprintf(pos, sizeof pos, "final: x %.4f m (target %.4f), theta %.3f deg (target %.3f)\n",
                last.q[kX], o.params.setpoint[0], last.q[kTheta] / kDeg,
                o.params.setpoint[1] / kDeg);
  out << pos;
  printStatistics(out, status, counters);
  if (!o.record_path.empty()) out << "recorded: " << o.record_path << "\n";
  if (end_state == LoopState::kFault || end_state == LoopState::kEstopped) {
    err << "cranelab run: fault: " << faultMessage(status.fault)
        << (status.fault_detail[0] ? std::string(": ") + status.fault_detail : std::string())
        << "\n";
    return 4;
  }
  return 0;
}

}  // namespace cranelab::cli
