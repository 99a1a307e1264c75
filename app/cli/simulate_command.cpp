#include "cli/simulate_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <QJsonArray>
#include <QJsonObject>

#include "analysis/metrics.h"
#include "analysis/move_metrics_accumulator.h"
#include "cli/argument_parser.h"
#include "cli/controller_options.h"
#include "cli/run_command.h"
#include "cli/simulation_summary.h"
#include "config/json_file.h"
#include "config/parameters_json.h"
#include "control/controller_stability.h"
#include "output/atomic_file.h"
#include "output/report_json.h"
#include "output/row_file.h"
#include "output/trajectory_csv.h"
#include "recording/run_recorder.h"
#include "signals/stop_signals.h"
#include "units.h"

namespace cranelab::cli {
namespace {
/// The largest run `simulate` takes: 4 000 000 steps (3600 s at the default 1 ms, 400 s at
/// 0.1 ms). Every step is a CSV row (~0.2 kB): at most ~0.8 GB of CSV. The metrics are
/// streamed (MoveMetricsAccumulator), so memory does not grow with the run.
constexpr double kMaxSimulationSteps = 4'000'000;

/// Options whose effect depends on others are applied after parsing.
struct Pending {
  std::string params_path;
  ControllerOptions controller;
};

ArgumentParser makeParser(SimulateOptions& o, Pending& p) {
  SimulationConfig& c = o.sim;
  ArgumentParser ap("simulate");
  auto choice = [](std::vector<std::string> choices, auto store) {
    return [choices, store](const std::string& f, const std::string& v) {
      store(parseChoice(f, v, choices));
    };
  };
  auto number = [](double lo, double hi, std::string form, double scale, double* target) {
    return [=](const std::string& f, const std::string& v) {
      *target = scale * parseNumber(f, v, lo, hi, form);
    };
  };
  addControllerOptions(ap, p.controller);
  ap.option("--params", "FILE.json", "crane parameter set (default: built-in Table 1/2 values)",
            [&](const std::string& f, const std::string& v) { p.params_path = parsePath(f, v); });
  ap.option("--plant", "paper|lagrange", "plant model (default paper)",
            choice({"paper", "lagrange"},
                   [&](const std::string& v) { parseModelKind(v, &c.plant.model); }));
  ap.option("--model", "paper|lagrange", "controller's nominal model (default paper)",
            choice({"paper", "lagrange"},
                   [&](const std::string& v) { parseModelKind(v, &c.nominal_model); }));
  ap.option("--friction", "coulomb|stick-slip|off|on",
            "friction in the plant: coulomb = eq. 1 as printed, stick-slip = eq. 1 + static "
            "hold at rest (default on = stick-slip)",
            choice({"coulomb", "stick-slip", "off", "on"},
                   [&](const std::string& v) { parseFrictionMode(v, &c.plant.friction); }));
  ap.option("--actuator", "ideal|pwm", "drive model (default ideal)",
            choice({"ideal", "pwm"},
                   [&](const std::string& v) { parseActuatorMode(v, &c.plant.actuator); }));
  ap.option("--x0", "M", "initial trolley position in m, [0, 1] (default 0)",
            number(0, 1, "metres in [0, 1]", 1.0, &c.initial.q[kX]));
  ap.option("--theta0", "DEG", "initial jib angle in degrees, [-360, 360] (default 0)",
            number(-360, 360, "degrees in [-360, 360]", units::kDegree, &c.initial.q[kTheta]));
  addInitialMotionOptions(ap, &c.initial);
  ap.option("--xd", "M", "target trolley position in m, [0, 1] (default 0.3)",
            number(0, 1, "metres in [0, 1]", 1.0, &c.setpoint[0]));
  ap.option("--thetad", "DEG", "target jib angle in degrees, [-360, 360] (default 135)",
            number(-360, 360, "degrees in [-360, 360]", units::kDegree, &c.setpoint[1]));
  ap.option("--duration", "S", "simulated time in s, (0, 3600] (default 30)",
            number(1e-9, 3600, "seconds in (0, 3600]", 1.0, &c.duration_s));
  ap.option("--dt", "S", "integration step in s, (0, 0.01] (default 0.001)",
            number(1e-9, 0.01, "seconds in (0, 0.01]", 1.0, &c.dt_s));
  ap.option("--experiment", "FILE.json",
            "run an experiment file instead (docs/experiments.md): the loop on the simulator, "
            "free-running; --out then writes a recording (CSV + .json side file)",
            [](const std::string&, const std::string&) {});
  ap.option("--out", "FILE.csv", "write the trajectory CSV",
            [&](const std::string& f, const std::string& v) { o.out_csv = parsePath(f, v); });
  ap.option("--metrics", "FILE.json", "write metrics and the stability verdict as JSON",
            [&](const std::string& f, const std::string& v) { o.metrics_json = parsePath(f, v); });
  ap.flag("--help", "show this help", [&] { o.help = true; });
  return ap;
}

void rejectInconsistent(const SimulationConfig& c) {
  if (c.dt_s > c.duration_s) throw UsageError{"--dt must not exceed --duration"};
  if (const double steps = std::ceil(c.duration_s / c.dt_s); steps > kMaxSimulationSteps) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "--duration %g s at --dt %g s is %.3g steps; at most %.0f steps "
                  "(e.g. 3600 s at 1 ms): shorten --duration or make --dt larger",
                  c.duration_s, c.dt_s, steps, kMaxSimulationSteps);
    throw UsageError{text};
  }
}
}  // namespace

SimulateOptions parseSimulateOptions(const std::vector<std::string>& args) {
  SimulateOptions o;
  Pending p;
  makeParser(o, p).parse(args);
  try {
    if (!p.params_path.empty()) o.sim.params = config::loadParameters(p.params_path);
  } catch (const config::ConfigError& e) {
    throw UsageError{"--params: " + e.message};
  }
  o.sim.controller = resolveControllerSettings(p.controller);
  o.sim.trajectory = resolveTrajectory(p.controller, o.sim.params);
  rejectInconsistent(o.sim);
  return o;
}

std::string simulateUsage() {
  SimulateOptions o;
  Pending p;
  return makeParser(o, p).usage();
}

namespace {
/// The controller's signals, and the reference when it moves (not a plain set-point step).
output::SimulationColumns simulationColumns(const SimulationConfig& c) {
  const bool moving =
      c.trajectory.kind != TrajectoryKind::kStep || c.trajectory.shaper != ShaperKind::kNone;
  return {controllerInfo(c.controller.controller).diagnostics, moving};
}

#ifndef CRANELAB_VERSION
#define CRANELAB_VERSION "unknown"
#endif

/// The CSV's side file (FILE.json), with the keys a recording's has where they apply: what
/// ran (`parameters`: controller, gains, trajectory, set-point, plant, ...), the software
/// and `samples` = the CSV's data rows. A replay measures a step against its set-point
/// from here (a step's CSV has no x_ref columns).
QJsonObject sideFile(const SimulateOptions& opt, const SimulationOutcome& outcome,
                     std::uint64_t rows) {
  return {{"software", "CraneLab"},
          {"version", CRANELAB_VERSION},
          {"backend", "offline"},
          {"recording", "complete"},
          {"samples", static_cast<double>(rows)},
          {"parameters", output::scenarioToJson(opt.sim)},
          {"outcome", output::outcomeToJson(outcome)},
          {"events", QJsonArray{}}};
}

QJsonObject metricsFile(const SimulateOptions& opt, const SimulationOutcome& outcome,
                        const MoveMetrics& metrics, const StabilityReport& stability) {
  return {{"scenario", output::scenarioToJson(opt.sim)},
          {"outcome", output::outcomeToJson(outcome)},
          {"metrics", output::metricsToJson(metrics)},
          {"stability", output::stabilityToJson(stability)}};
}

/// Writes `object` atomically; empty on success, else the message.
std::string writeJson(const std::string& path, const QJsonObject& object) {
  try {
    config::writeJsonObject(path, object);
  } catch (const config::ConfigError& e) {
    return e.message;
  }
  return {};
}

/// `a` with the keys of `b` added (a --metrics file that is also --out's side file).
QJsonObject merged(QJsonObject a, const QJsonObject& b) {
  for (auto it = b.begin(); it != b.end(); ++it) a.insert(it.key(), it.value());
  return a;
}
}  // namespace

namespace {
/// simulate's options that also mean something for an experiment, which runs the loop on
/// the built-in simulator: the controller and reference, the simulator's initial swing, the
/// target before the first move, the duration and --out (run's --record). Anything else of
/// simulate's (the crane, its model, friction, drives, step) or of run's (--backend,
/// --priority, ...: a free-running loop must never drive a real crane) is refused.
const char* const kWithExperiment[] = {
    "--experiment", "--out",   "--duration", "--xd",         "--thetad",
    "--controller", "--gains", "--epsilon",  "--set",        "--reaching-free",
    "--trajectory", "--vmax",  "--amax",     "--jmax",       "--shaper",
    "--alpha0",     "--beta0", "--x-dot0",   "--theta-dot0", "--alpha-dot0",
    "--beta-dot0",  "--help"};

/// `simulate --experiment ...` as run's options: --out is run's --record.
std::vector<std::string> experimentRunArgs(const std::vector<std::string>& args) {
  std::vector<std::string> run_args;
  for (const std::string& a : args) {
    const std::string flag = a.substr(0, a.find('='));
    const bool is_flag = flag.rfind("--", 0) == 0;
    if (is_flag && std::find(std::begin(kWithExperiment), std::end(kWithExperiment), flag) ==
                       std::end(kWithExperiment))
      throw UsageError{flag +
                       " cannot be used with --experiment: an experiment runs the loop "
                       "on the built-in simulator (docs/experiments.md); run it on a crane with "
                       "`cranelab run --experiment`"};
    run_args.push_back(is_flag && flag == "--out" ? "--record" + a.substr(flag.size()) : a);
  }
  return run_args;
}

bool namesExperiment(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--experiment" || a.rfind("--experiment=", 0) == 0) return true;
  return false;
}
}  // namespace

int runSimulate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (namesExperiment(args)) {
    try {
      return runOfflineExperiment(experimentRunArgs(args), out, err);
    } catch (const UsageError& e) {
      err << "cranelab simulate: " << e.message << "\n";
      return 2;
    }
  }
  SimulateOptions opt;
  try {
    opt = parseSimulateOptions(args);
  } catch (const UsageError& e) {
    err << "cranelab simulate: " << e.message << "\n";
    return 2;
  }
  if (opt.help) {
    out << simulateUsage();
    return 0;
  }
  // Every target is checked before the first step: a run is not computed for nothing.
  if (!opt.metrics_json.empty())
    if (const std::string problem = output::RowFile::probe(opt.metrics_json); !problem.empty()) {
      err << "cranelab simulate: --metrics: " << problem << "\n";
      return 2;
    }
  std::unique_ptr<output::TrajectoryCsv> csv;
  try {
    // Written as FILE.csv.partial and renamed at the end: nothing half-written is ever
    // found under the final name.
    if (!opt.out_csv.empty())
      csv = std::make_unique<output::TrajectoryCsv>(opt.out_csv, simulationColumns(opt.sim),
                                                    output::RowFile::Mode::kViaTemporary);
  } catch (const output::WriteError& e) {
    err << "cranelab simulate: --out: " << e.message << "\n";
    return 2;
  }
  // The side file: its own, or the --metrics file when that takes its name (then one file
  // holds both, written once).
  const std::string side = opt.out_csv.empty() ? "" : recording::RunRecorder::sidePath(opt.out_csv);
  const bool shared_side = !side.empty() && side == opt.metrics_json;
  if (!side.empty() && !shared_side)
    if (const std::string problem = output::RowFile::probe(side); !problem.empty()) {
      err << "cranelab simulate: --out: its side file: " << problem << "\n";
      return 2;  // ~csv abandons FILE.csv.partial
    }
  // Streamed: no sample is kept, and a step allocates nothing.
  MoveMetricsAccumulator metrics_so_far(actuated(opt.sim.initial.q), opt.sim.setpoint);
  long samples = 0;
  ClosedLoopSimulation sim(opt.sim);
  // Ctrl-C (or SIGTERM, SIGHUP, SIGQUIT) ends the run at the next sample: the temporary
  // CSV is removed, no metrics are written, exit 130.
  struct Interrupted {};
  app::catchStopSignals();
  SimulationOutcome outcome;
  try {
    outcome = sim.run([&](const Sample& s) {
      if ((samples++ & 1023) == 0 && app::pendingStopSignal() != 0) throw Interrupted{};
      metrics_so_far.add(s);
      if (csv) csv->write(s);
    });
  } catch (const Interrupted&) {
    csv.reset();  // abandons FILE.csv.partial
    app::releaseStopSignals();
    err << "cranelab simulate: interrupted by " << app::stopSignalName(app::pendingStopSignal())
        << ": nothing written\n";
    return app::kExitInterrupted;
  }
  app::releaseStopSignals();
  bool write_failed = false;
  const MoveMetrics metrics = metrics_so_far.result();
  const StabilityReport stability =
      analyseControllerStability(sim.nominalModel(), opt.sim.controller, opt.sim.setpoint);
  const QJsonObject metrics_file = metricsFile(opt, outcome, metrics, stability);
  if (csv) {
    if (!csv->close()) {
      err << "cranelab simulate: --out: " << csv->error() << " (no file written)\n";
      write_failed = true;
    } else if (const std::string problem = writeJson(
                   side, shared_side
                             ? merged(sideFile(opt, outcome, csv->rowsWritten()), metrics_file)
                             : sideFile(opt, outcome, csv->rowsWritten()));
               !problem.empty()) {
      err << "cranelab simulate: --out: the CSV is written, its side file is not: " << problem
          << "\n";
      write_failed = true;
    }
  }
  printSummary(out, opt.sim, outcome, metrics, stability);
  if (!opt.metrics_json.empty() && !shared_side)
    if (const std::string problem = writeJson(opt.metrics_json, metrics_file); !problem.empty()) {
      err << "cranelab simulate: --metrics: " << problem << "\n";
      write_failed = true;
    }
  if (write_failed) return 2;
  if (!outcome.completed()) {
    err << "cranelab simulate: stopped early: " << outcome.message << "\n";
    return 3;
  }
  return 0;
}

}  // namespace cranelab::cli
