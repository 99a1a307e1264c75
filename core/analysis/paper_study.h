#pragma once
// The paper's simulation study (Section 4.1) as data: SMC and ISMC, each with the boundary
// layers epsilon = 2 and 0.5, on the plant with the paper's eq. (1) friction as printed
// (`coulomb`) and with CraneLab's static hold at rest (`stick-slip`); the paper model as
// plant and nominal model, ideal drives, x 0 -> 0.3 m, theta 0 -> 135 deg, 30 s, ode4 at 1 ms
// (SimulationConfig's defaults). The ISMC is eq. (18) as printed: its integral is never held
// (conditional integration, CraneLab's anti-windup, off).
//
// Defined once here and used by `cranelab report` (figures, report.html and the tables of
// docs/reproduction.md) and by tests/core/reproduction_test.cpp.
#include <string>
#include <string_view>
#include <vector>

#include "analysis/metrics.h"
#include "control/gains.h"
#include "dynamics/friction.h"
#include "sim/closed_loop_simulation.h"

namespace cranelab {

/// One run of the study.
struct StudyScenario {
  std::string id;     ///< stable; names files and anchors, e.g. "ismc-eps2-coulomb"
  std::string title;  ///< e.g. "ISMC, ε = 2, coulomb (eq. 1)"
  ControllerType type = ControllerType::kIsmc;
  double epsilon = 2.0;
  FrictionMode friction = FrictionMode::kCoulomb;
};

/// "SMC" or "ISMC".
std::string_view controllerLabel(ControllerType type);
/// "coulomb (eq. 1)" or "stick-slip".
std::string_view frictionLabel(FrictionMode friction);
/// "eps2", "eps0.5": the boundary layer as it appears in ids and file names.
std::string epsilonTag(double epsilon);

/// The study's runs in the order of its tables: ISMC then SMC; per controller coulomb then
/// stick-slip; per friction epsilon 2 then 0.5.
std::vector<StudyScenario> paperStudyScenarios();
/// The scenario of the matrix with these settings; throws std::out_of_range if none.
const StudyScenario& studyScenario(ControllerType type, double epsilon, FrictionMode friction);

/// The simulation the scenario stands for.
SimulationConfig studyConfig(const StudyScenario& s);
/// The `cranelab simulate` command line that computes the same run and writes it to
/// ID.csv and its metrics to ID.json.
std::string studyCommand(const StudyScenario& s);

struct StudyRun {
  StudyScenario scenario;
  SimulationOutcome outcome;
  std::vector<Sample> samples;      ///< every step boundary, t = 0 .. 30 s
  MoveMetrics metrics;              ///< computeMetrics over the samples
  Vec2 final_error = Vec2::Zero();  ///< [x - x_d m, theta - theta_d rad] at the last sample
  bool completed() const { return outcome.completed(); }
};

/// Runs the scenario offline.
StudyRun runStudyScenario(const StudyScenario& s);

}  // namespace cranelab
