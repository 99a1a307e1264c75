#include "cli/simulate_command.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "analysis/metrics.h"
#include "cli/argument_parser.h"
#include "cli/simulation_summary.h"
#include "config/gains_json.h"
#include "config/json_file.h"
#include "config/parameters_json.h"
#include "control/stability.h"
#include "output/report_json.h"
#include "output/trajectory_csv.h"

namespace cranelab::cli {
namespace {
constexpr double kDeg = M_PI / 180.0;

/// Options whose effect depends on others are applied after parsing.
struct Pending {
  std::string gains_path, params_path;
  bool controller_given = false;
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
  ap.option("--controller", "smc|ismc", "controller (default ismc)",
            choice({"smc", "ismc"}, [&](const std::string& v) {
              parseControllerType(v, &c.controller.type);
              p.controller_given = true;
            }));
  ap.option("--epsilon", "E", "boundary layer of eq. 26, >= 0; 0 = sgn (default 2)",
            number(0, 1e6, "a number >= 0", 1.0, &c.controller.epsilon));
  ap.option("--gains", "FILE.json", "gains file (default: the shipped set of the controller)",
            [&](const std::string&, const std::string& v) { p.gains_path = v; });
  ap.option("--params", "FILE.json", "crane parameter set (default: built-in Table 1/2 values)",
            [&](const std::string&, const std::string& v) { p.params_path = v; });
  ap.option("--plant", "paper|lagrange", "plant model (default paper)",
            choice({"paper", "lagrange"},
                   [&](const std::string& v) { parseModelKind(v, &c.plant.model); }));
  ap.option("--model", "paper|lagrange", "controller's nominal model (default paper)",
            choice({"paper", "lagrange"},
                   [&](const std::string& v) { parseModelKind(v, &c.nominal_model); }));
  ap.option("--friction", "on|off", "friction in the plant (default on)",
            choice({"on", "off"}, [&](const std::string& v) { c.plant.friction = v == "on"; }));
  ap.option("--actuator", "ideal|pwm", "drive model (default ideal)",
            choice({"ideal", "pwm"},
                   [&](const std::string& v) { parseActuatorMode(v, &c.plant.actuator); }));
  ap.option("--x0", "M", "initial trolley position in m, [0, 1] (default 0)",
            number(0, 1, "metres in [0, 1]", 1.0, &c.initial.q[kX]));
  ap.option("--theta0", "DEG", "initial jib angle in degrees, [-360, 360] (default 0)",
            number(-360, 360, "degrees in [-360, 360]", kDeg, &c.initial.q[kTheta]));
  ap.option("--xd", "M", "target trolley position in m, [0, 1] (default 0.3)",
            number(0, 1, "metres in [0, 1]", 1.0, &c.setpoint[0]));
  ap.option("--thetad", "DEG", "target jib angle in degrees, [-360, 360] (default 135)",
            number(-360, 360, "degrees in [-360, 360]", kDeg, &c.setpoint[1]));
  ap.option("--duration", "S", "simulated time in s, (0, 3600] (default 30)",
            number(1e-9, 3600, "seconds in (0, 3600]", 1.0, &c.duration_s));
  ap.option("--dt", "S", "integration step in s, (0, 0.01] (default 0.001)",
            number(1e-9, 0.01, "seconds in (0, 0.01]", 1.0, &c.dt_s));
  ap.option("--out", "FILE.csv", "write the trajectory CSV",
            [&](const std::string&, const std::string& v) { o.out_csv = v; });
  ap.option("--metrics", "FILE.json", "write metrics and the stability verdict as JSON",
            [&](const std::string&, const std::string& v) { o.metrics_json = v; });
  ap.flag("--reaching-free", "ISMC: start the integral so that s(0) = 0 (beyond the paper)",
          [&] { c.controller.reaching_free = true; });
  ap.flag("--help", "show this help", [&] { o.help = true; });
  return ap;
}

void rejectInconsistent(const SimulationConfig& c) {
  if (c.dt_s > c.duration_s) throw UsageError{"--dt must not exceed --duration"};
  if (c.controller.reaching_free && c.controller.type != ControllerType::kIsmc)
    throw UsageError{"--reaching-free applies to --controller ismc only"};
  if (c.controller.reaching_free && (c.controller.gains.lambda2.array() <= 0.0).any())
    throw UsageError{"--reaching-free needs lambda2 > 0 on both axes"};
}
}  // namespace

SimulateOptions parseSimulateOptions(const std::vector<std::string>& args) {
  SimulateOptions o;
  Pending p;
  makeParser(o, p).parse(args);
  if (!p.params_path.empty()) o.sim.params = config::loadParameters(p.params_path);
  o.sim.controller.gains =
      p.gains_path.empty() ? defaultGains(o.sim.controller.type) : config::loadGains(p.gains_path);
  rejectInconsistent(o.sim);
  return o;
}

std::string simulateUsage() {
  SimulateOptions o;
  Pending p;
  return makeParser(o, p).usage();
}

int runSimulate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  SimulateOptions opt;
  try {
    opt = parseSimulateOptions(args);
  } catch (const UsageError& e) {
    err << "cranelab simulate: " << e.message << "\n";
    return 2;
  } catch (const config::ConfigError& e) {
    err << "cranelab simulate: --gains/--params: " << e.message << "\n";
    return 2;
  }
  if (opt.help) {
    out << simulateUsage();
    return 0;
  }
  std::unique_ptr<output::TrajectoryCsv> csv;
  try {
    if (!opt.out_csv.empty()) csv = std::make_unique<output::TrajectoryCsv>(opt.out_csv);
  } catch (const std::runtime_error& e) {
    err << "cranelab simulate: --out: " << e.what() << "\n";
    return 2;
  }
  std::vector<Sample> samples;
  samples.reserve(static_cast<size_t>(opt.sim.duration_s / opt.sim.dt_s) + 2);
  ClosedLoopSimulation sim(opt.sim);
  const SimulationOutcome outcome = sim.run([&](const Sample& s) {
    samples.push_back(s);
    if (csv) csv->write(s);
  });
  if (csv && !csv->close())
    err << "cranelab simulate: --out: writing '" << opt.out_csv << "' failed\n";

  const MoveMetrics metrics =
      computeMetrics(samples, actuated(opt.sim.initial.q), opt.sim.setpoint);
  const StabilityReport stability =
      analyseStability(sim.controller().nominalModel(), opt.sim.controller.gains,
                       opt.sim.controller.type, opt.sim.setpoint[0]);
  printSummary(out, opt.sim, outcome, metrics, stability);
  if (!opt.metrics_json.empty()) {
    try {
      config::writeJsonObject(opt.metrics_json,
                              QJsonObject{{"scenario", output::scenarioToJson(opt.sim)},
                                          {"outcome", output::outcomeToJson(outcome)},
                                          {"metrics", output::metricsToJson(metrics)},
                                          {"stability", output::stabilityToJson(stability)}});
    } catch (const config::ConfigError& e) {
      err << "cranelab simulate: --metrics: " << e.message << "\n";
      return 2;
    }
  }
  if (!outcome.completed()) {
    err << "cranelab simulate: stopped early: " << outcome.message << "\n";
    return 3;
  }
  return 0;
}

}  // namespace cranelab::cli
