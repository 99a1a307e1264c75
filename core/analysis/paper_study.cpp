#include "analysis/paper_study.h"

#include <cstdio>
#include <stdexcept>

#include "control/sliding_mode_plugin.h"

namespace cranelab {

std::string_view controllerLabel(ControllerType type) {
  return type == ControllerType::kIsmc ? "ISMC" : "SMC";
}

std::string_view frictionLabel(FrictionMode friction) {
  return friction == FrictionMode::kCoulomb ? "coulomb (eq. 1)" : frictionModeName(friction);
}

namespace {
std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}
}  // namespace

std::string epsilonTag(double epsilon) {
  return "eps" + number(epsilon);
}

std::vector<StudyScenario> paperStudyScenarios() {
  std::vector<StudyScenario> scenarios;
  for (ControllerType type : {ControllerType::kIsmc, ControllerType::kSmc})
    for (FrictionMode friction : {FrictionMode::kCoulomb, FrictionMode::kStickSlip})
      for (double epsilon : {2.0, 0.5}) {
        std::string id = std::string(controllerTypeName(type)) + "-" + epsilonTag(epsilon) + "-" +
                         std::string(frictionModeName(friction));
        std::string title = std::string(controllerLabel(type)) + ", ε = " + number(epsilon) + ", " +
                            std::string(frictionLabel(friction));
        scenarios.push_back({std::move(id), std::move(title), type, epsilon, friction});
      }
  return scenarios;
}

const StudyScenario& studyScenario(ControllerType type, double epsilon, FrictionMode friction) {
  static const std::vector<StudyScenario> all = paperStudyScenarios();
  for (const StudyScenario& s : all)
    if (s.type == type && s.epsilon == epsilon && s.friction == friction) return s;
  throw std::out_of_range("no such scenario in the paper's study");
}

SimulationConfig studyConfig(const StudyScenario& s) {
  ControllerConfig law;
  law.type = s.type;
  law.gains = defaultGains(s.type);
  law.epsilon = s.epsilon;
  law.conditional_integration = false;  // eq. 18 as printed (SMC has no integral to hold)
  SimulationConfig c;
  c.controller = slidingSettings(law);
  c.plant.friction = s.friction;
  return c;
}

std::string studyCommand(const StudyScenario& s) {
  const bool ismc = s.type == ControllerType::kIsmc;
  return std::string("cranelab simulate --controller ") + std::string(controllerTypeName(s.type)) +
         (ismc ? " --set anti_windup=false" : "") + " --epsilon " + number(s.epsilon) +
         " --friction " + std::string(frictionModeName(s.friction)) + " --out " + s.id +
         ".csv --metrics " + s.id + ".json";
}

StudyRun runStudyScenario(const StudyScenario& s) {
  const SimulationConfig config = studyConfig(s);
  StudyRun run;
  run.scenario = s;
  run.samples.reserve(static_cast<std::size_t>(config.duration_s / config.dt_s) + 2);
  ClosedLoopSimulation sim(config);
  run.outcome = sim.run([&](const Sample& k) { run.samples.push_back(k); });
  if (run.samples.empty()) return run;
  run.metrics = computeMetrics(run.samples, actuated(config.initial.q), config.setpoint);
  run.final_error = actuated(run.samples.back().x.q) - config.setpoint;
  return run;
}

}  // namespace cranelab
