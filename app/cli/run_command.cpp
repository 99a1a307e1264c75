#include "cli/run_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <thread>

#include <QCoreApplication>

#include "cli/argument_parser.h"
#include "cli/controller_options.h"
#include "config/experiment_json.h"
#include "config/json_file.h"
#include "output/row_file.h"
#include "recording/run_recorder.h"
#include "session/runtime_session.h"
#include "signals/stop_signals.h"
#include "units.h"

#ifndef CRANELAB_VERSION
#define CRANELAB_VERSION "unknown"
#endif

namespace cranelab::cli {
namespace {
constexpr int kExitFault = 4, kExitRecordingFailed = 5, kExitExperimentAborted = 6;
using app::kExitInterrupted;
struct RunOptions {
  hal::BackendUri backend;  ///< default: the simulator
  RuntimeParameters params;
  std::string record_path;
  /// The simulator's start (the backend sim only): its swing and velocities can be set.
  CraneState simulator_initial = app::simulatorStart();
  double duration_s = 0.0;  ///< 0: until interrupted (or the experiment's end)
  std::string experiment_path;
  std::string command = "cranelab run";  ///< in messages
  bool free_run = false;
  int priority = 0;
  bool help = false;
};

RunOptions parseRunOptions(const std::vector<std::string>& args) {
  RunOptions o;
  ControllerOptions controller;
  ArgumentParser ap("run");
  ap.option("--backend", std::string(hal::backendUriForms()),
            "the simulator or a serial device (default sim)",
            [&](const std::string& f, const std::string& v) { o.backend = parseBackend(f, v); });
  addControllerOptions(ap, controller);
  addInitialMotionOptions(ap, &o.simulator_initial);
  ap.option("--xd", "M", "trolley target in m, [0, 1] (default 0.3)",
            [&](const std::string& f, const std::string& v) {
              o.params.setpoint[0] = parseNumber(f, v, 0, 1, "metres in [0, 1]");
            });
  ap.option("--thetad", "DEG", "jib target in degrees, [-180, 180] (default 135)",
            [&](const std::string& f, const std::string& v) {
              o.params.setpoint[1] =
                  units::radians(parseNumber(f, v, -180, 180, "degrees in [-180, 180]"));
            });
  ap.option("--experiment", "FILE.json",
            "run an experiment file (docs/experiments.md), or a shipped one by name (e.g. "
            "student-demo); the run ends with it",
            [&](const std::string& f, const std::string& v) {
              o.experiment_path = config::resolveExperimentPath(parsePath(f, v));
            });
  ap.option("--duration", "S",
            "run time in s, (0, 86400] (default: until Ctrl-C, or the experiment's end)",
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
            [&](const std::string& f, const std::string& v) { o.record_path = parsePath(f, v); });
  ap.flag("--free-run", "simulator only: as fast as possible instead of real time",
          [&] { o.free_run = true; });
  ap.flag("--help", "show this help", [&] { o.help = true; });
  ap.parse(args);
  if (o.help) {
    throw UsageError{ap.usage()};
  }
  o.params.controller = resolveControllerSettings(controller);
  o.params.trajectory = resolveTrajectory(controller, CraneParameters{});
  if (o.free_run && !o.backend.simulated()) throw UsageError{"--free-run needs --backend sim"};
  if (!o.backend.simulated() && !(o.simulator_initial.q == app::simulatorStart().q &&
                                  o.simulator_initial.qd == app::simulatorStart().qd))
    throw UsageError{"--alpha0, --beta0 and the initial velocities need --backend sim"};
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
                "link: %llu frames received, %llu lost, %llu repeated, %llu corrupted, "
                "%llu resynchronised, %llu sent\n",
                static_cast<unsigned long long>(c.frames_received),
                static_cast<unsigned long long>(c.frames_lost),
                static_cast<unsigned long long>(c.frames_repeated),
                static_cast<unsigned long long>(c.frames_corrupted),
                static_cast<unsigned long long>(c.frames_resynced),
                static_cast<unsigned long long>(c.frames_sent));
  out << line;
}

/// The experiment of --experiment, loaded and prepared for the run's controller and
/// target; nullptr with *problem set when it cannot run here (a simulator-only step on a
/// real crane is refused before anything moves).
std::unique_ptr<ExperimentSequencer> loadExperimentFor(const RunOptions& o,
                                                       const app::SessionConfig& config,
                                                       std::string* problem) {
  Experiment plan;
  try {
    plan = config::loadExperiment(o.experiment_path, config.params);
  } catch (const config::ConfigError& e) {
    *problem = e.message;
    return nullptr;
  }
  if (const ExperimentStep* s = plan.firstSimulatorOnlyStep(); s && !o.backend.simulated()) {
    *problem = o.experiment_path + ": step " + std::to_string(s->file_step) + " (" +
               stepKindName(s->kind) + ") acts on the simulated crane only; it cannot run on " +
               o.backend.text();
    return nullptr;
  }
  const std::unique_ptr<PlantModel> nominal =
      makePlantModel(config.loop.nominal_model, config.params);
  if (std::string why = prepareExperiment(&plan, *nominal, o.params.controller, o.params.setpoint);
      !why.empty()) {
    *problem = o.experiment_path + ": " + why;
    return nullptr;
  }
  return std::make_unique<ExperimentSequencer>(std::move(plan));
}

/// "experiment: step 3 move (pass 2) started at t 1.234 s" for the operator.
void printExperimentEvent(std::ostream& out, const ExperimentEvent& e) {
  out << "experiment: " << app::experimentEventText(e) << "\n" << std::flush;
}

/// Drains telemetry until the duration has passed, the experiment ended, a fault latched,
/// the recording failed or a signal came. Returns the last state seen.
LoopState supervise(app::RuntimeSession& session, double duration_s,
                    const ExperimentSequencer* experiment, std::ostream& out,
                    TelemetrySample* last) {
  std::vector<TelemetrySample> batch;
  double t_start = -1;
  for (;;) {
    batch.clear();
    session.drainTelemetry(&batch);
    for (const ExperimentEvent& e : session.takeExperimentEvents()) printExperimentEvent(out, e);
    if (!batch.empty()) {
      *last = batch.back();
      if (t_start < 0) t_start = batch.front().t_s;
    }
    if (experiment != nullptr && experiment->finished()) return session.status().state;
    const LoopState state = session.status().state;
    if (state == LoopState::kFault || state == LoopState::kEstopped) return state;
    if (app::pendingStopSignal() != 0) return state;
    if (!session.recordingFailure().empty()) return state;
    if (duration_s > 0 && t_start >= 0 && last->t_s - t_start >= duration_s) return state;
    if (!session.status().worker_running) return state;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}
/// Prints the end of a run and gives its exit status (docs/runtime.md, "Exit status"):
/// 4 fault, 5 recording failed, 130 interrupted by a signal, 0 done.
/// `at_end` is the loop's status when the run ended (its fault), `status` the one after
/// the stop ramp (the statistics).
int report(const RunOptions& o, const app::RuntimeSession& session, LoopState end_state,
           const LoopStatus& at_end, const LoopStatus& status, const LinkCounters& counters,
           const TelemetrySample& last, const ExperimentSequencer* experiment, std::ostream& out,
           std::ostream& err) {
  char pos[160];
  // The target in command at the end (an experiment's last move, else --xd/--thetad).
  const Vec2 target = last.t_s > 0 ? last.setpoint : o.params.setpoint;
  std::snprintf(pos, sizeof pos, "final: x %.4f m (target %.4f), theta %.3f deg (target %.3f)\n",
                last.q[kX], target[0], units::degrees(last.q[kTheta]), units::degrees(target[1]));
  out << pos;
  printStatistics(out, status, counters);
  if (const std::string timing = session.linkTimingText(); !timing.empty())
    out << o.backend.text() << ": " << timing << "\n";
  const std::string recording_failure = session.recordingFailure();
  if (!o.record_path.empty() && recording_failure.empty())
    out << "recorded: " << o.record_path << " (" << session.recorder().samplesWritten()
        << " rows)\n";
  // A failed recording is said even when the run also faulted: both are lost data.
  if (!recording_failure.empty())
    err << o.command << ": recording failed: " << recording_failure << "\n";
  // A fault that ended an experiment can stop the watch a step before the loop's status
  // shows it: the status after the stop ramp has it then.
  const LoopStatus& faulted = at_end.fault != FaultCode::kNone ? at_end : status;
  if (end_state == LoopState::kFault || end_state == LoopState::kEstopped ||
      (experiment != nullptr && faulted.fault != FaultCode::kNone)) {
    err << o.command << ": fault: " << faultMessage(faulted.fault)
        << (faulted.fault_detail[0] ? std::string(": ") + faulted.fault_detail : std::string())
        << "\n";
    return kExitFault;
  }
  if (!recording_failure.empty()) return kExitRecordingFailed;
  if (experiment != nullptr && !experiment->succeeded() && app::pendingStopSignal() == 0) {
    err << o.command
        << ": the experiment did not complete (a settle step timed out, or the "
           "run stopped before its end)\n";
    return kExitExperimentAborted;
  }
  if (const int signal = app::pendingStopSignal(); signal != 0) {
    err << o.command << ": interrupted by " << app::stopSignalName(signal)
        << ": drives ramped to zero" << (o.record_path.empty() ? "" : ", recording completed")
        << "\n";
    return kExitInterrupted;
  }
  return 0;
}
/// Parses run's options into *o; an exit status when that ended the command (help, error).
std::optional<int> parseOrExit(const std::vector<std::string>& args, const std::string& command,
                               RunOptions* o, std::ostream& out, std::ostream& err) {
  try {
    *o = parseRunOptions(args);
  } catch (const UsageError& e) {
    const bool help = e.message.rfind("usage:", 0) == 0;
    (help ? out : err) << (help ? "" : command + ": ") << e.message << (help ? "" : "\n");
    return help ? 0 : 2;
  } catch (const config::ConfigError& e) {
    err << command << ": --gains: " << e.message << "\n";
    return 2;
  }
  o->command = command;
  return std::nullopt;
}

int runLoop(const RunOptions& o, std::ostream& out, std::ostream& err) {
  // From here on a stop signal never kills the program outright: before the drives are on it
  // ends the run at the next check, after that with the stop ramp.
  app::catchStopSignals();
  int argc = 1;
  char name[] = "cranelab";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);  // the serial backend's port thread uses Qt's event loop

  app::SessionConfig config;
  config.simulator_initial = o.simulator_initial;
  config.version = CRANELAB_VERSION;
  config.auto_record = !o.record_path.empty();
  config.loop.timing = o.free_run ? LoopTiming::kFreeRun : LoopTiming::kRealTime;
  // A free-running FIFO thread would starve the machine: normal scheduling there.
  config.loop.realtime_priority = o.free_run ? 0 : o.priority;
  config.loop.free_run_waits_for_telemetry = o.free_run;  // the recording keeps every step
  // Free-running, the loop would run idle steps as fast as it can until start() below:
  // the drives start at its first step instead (so do an experiment's events, at t = 0).
  config.loop.start_at_launch = o.free_run;
  // ... and ends at the duration's last step by itself: the ring of telemetry lets it run
  // thousands of steps ahead of the thread that watches the clock.
  if (o.free_run && o.duration_s > 0)
    config.loop.max_steps =
        static_cast<std::uint64_t>(std::llround(o.duration_s / config.loop.period_s)) + 1;
  if (!o.record_path.empty()) {
    // Before anything moves: a recording that cannot be written refuses the run.
    for (const std::string& p : {o.record_path, recording::RunRecorder::sidePath(o.record_path)}) {
      if (const std::string problem = output::RowFile::probe(p); !problem.empty()) {
        app::releaseStopSignals();
        err << o.command << ": --record: " << problem << "\n";
        return 2;
      }
    }
  }
  std::unique_ptr<ExperimentSequencer> experiment;
  if (!o.experiment_path.empty()) {
    std::string problem;
    experiment = loadExperimentFor(o, config, &problem);
    if (!experiment) {
      app::releaseStopSignals();
      err << o.command << ": --experiment: " << problem << "\n";
      return 2;
    }
  }
  app::RuntimeSession session(config);
  session.setExperiment(experiment.get());
  if (!o.record_path.empty()) session.recordNextRunTo(o.record_path);
  session.setParameters(o.params);
  std::string error;
  if (!session.connect(o.backend.text(), &error)) {
    app::releaseStopSignals();
    err << o.command << ": cannot connect to " << o.backend.text() << ": " << error << "\n";
    return kExitFault;
  }
  if (const std::string link = session.linkText(); !link.empty())
    out << o.backend.text() << ": " << link << "\n";
  // Let the link settle with the drives off: idle steps send zero commands, which feed
  // the device's watchdog, so its flag is clear when the drives come on. The simulator
  // has no watchdog (and in free-run 300 ms would be minutes of idle loop time).
  const auto settle_until =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(o.backend.simulated() ? 0 : 300);
  while (std::chrono::steady_clock::now() < settle_until) {
    std::vector<TelemetrySample> discard;
    session.drainTelemetry(&discard);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (const int signal = app::pendingStopSignal(); signal != 0) {
    session.disconnect();
    err << o.command << ": interrupted by " << app::stopSignalName(signal)
        << " before the start: the drives were never on\n";
    return kExitInterrupted;
  }
  std::string why_not;
  if (!session.start(&why_not)) {
    session.disconnect();
    app::releaseStopSignals();
    err << o.command << ": " << (o.record_path.empty() ? "" : "--record: ") << why_not << "\n";
    return 2;
  }
  TelemetrySample last;
  const LoopState end_state = supervise(session, o.duration_s, experiment.get(), out, &last);
  const LoopStatus at_end = session.status();
  session.disconnect();  // ramp to zero, drives off, recording closed
  for (const ExperimentEvent& e : session.takeExperimentEvents()) printExperimentEvent(out, e);
  app::releaseStopSignals();
  // Taken after the stop ramp: the totals include it.
  const LoopStatus status = session.status();
  const LinkCounters counters = session.counters();
  return report(o, session, end_state, at_end, status, counters, last, experiment.get(), out, err);
}

}  // namespace

int runRealTime(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  RunOptions o;
  if (const std::optional<int> status = parseOrExit(args, "cranelab run", &o, out, err))
    return *status;
  return runLoop(o, out, err);
}

int runOfflineExperiment(const std::vector<std::string>& run_args, std::ostream& out,
                         std::ostream& err) {
  RunOptions o;
  if (const std::optional<int> status = parseOrExit(run_args, "cranelab simulate", &o, out, err))
    return *status;
  o.free_run = true;             // on the simulator, as fast as it computes
  if (!o.backend.simulated()) {  // experimentRunArgs refuses --backend; kept as the last guard
    err << o.command << ": an offline experiment runs on the simulator only\n";
    return 2;
  }
  return runLoop(o, out, err);
}

}  // namespace cranelab::cli
