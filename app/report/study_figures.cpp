#include "report/study_figures.h"

#include <optional>
#include <stdexcept>

#include "units.h"

namespace cranelab::report {
namespace {
constexpr Rgb kIsmcColour{31, 111, 180}, kSmcColour{214, 96, 28};

enum class Target { kNone, kX, kTheta, kZero };

struct Signal {
  const char* key;     ///< in the figure's id
  const char* column;  ///< of the CSV
  const char* unit_in_csv;
  const char* name;
  const char* y_label;
  double (*value)(const Sample&);
  double min_span;
  Target target;
};

const Signal kSignals[] = {
    {"x", "x", "", "x, trolley position", "x (m)", [](const Sample& s) { return s.x.q[kX]; }, 0.01,
     Target::kX},
    {"theta", "theta", "rad", "θ, jib angle", "θ (°)",
     [](const Sample& s) { return units::degrees(s.x.q[kTheta]); }, 1.0, Target::kTheta},
    {"alpha", "alpha", "rad", "α, payload swing", "α (°)",
     [](const Sample& s) { return units::degrees(s.x.q[kAlpha]); }, 0.5, Target::kZero},
    {"beta", "beta", "rad", "β, payload swing", "β (°)",
     [](const Sample& s) { return units::degrees(s.x.q[kBeta]); }, 0.5, Target::kZero},
    {"fx", "F_x", "", "F_x, trolley force", "F_x (N)", [](const Sample& s) { return s.force[0]; },
     1.0, Target::kNone},
    {"ftheta", "F_theta", "", "F_θ, jib torque", "F_θ (N·m)",
     [](const Sample& s) { return s.force[1]; }, 1.0, Target::kNone},
};

const StudyRun& find(std::span<const StudyRun> runs, ControllerType type, double eps,
                     FrictionMode f) {
  for (const StudyRun& r : runs)
    if (r.scenario.type == type && r.scenario.epsilon == eps && r.scenario.friction == f) return r;
  throw std::out_of_range("the figures need the run " + studyScenario(type, eps, f).id);
}

PlotSeries series(const StudyRun& run, const Signal& signal, const std::string& figure_id,
                  Rgb colour) {
  PlotSeries s;
  s.label = std::string(controllerLabel(run.scenario.type));
  s.id = figure_id + "-" + std::string(controllerTypeName(run.scenario.type));
  s.title = run.scenario.title + ": " + signal.y_label;
  s.colour = colour;
  s.t.reserve(run.samples.size());
  s.y.reserve(run.samples.size());
  for (const Sample& k : run.samples) {
    s.t.push_back(k.t);
    s.y.push_back(signal.value(k));
  }
  return s;
}

void setTarget(PlotSpec& plot, Target target, const Vec2& setpoint) {
  char text[64];
  switch (target) {
    case Target::kX:
      plot.target = setpoint[0];
      std::snprintf(text, sizeof text, "target %g m", setpoint[0]);
      break;
    case Target::kTheta:
      plot.target = units::degrees(setpoint[1]);
      std::snprintf(text, sizeof text, "target %g°", *plot.target);
      break;
    case Target::kZero:
      plot.target = 0.0;
      std::snprintf(text, sizeof text, "target 0°");
      break;
    case Target::kNone:
      return;
  }
  plot.target_label = text;
}

StudyFigure figure(const StudyRun& ismc, const StudyRun& smc, const Signal& signal) {
  const StudyScenario& s = ismc.scenario;
  StudyFigure f;
  f.variant_id = epsilonTag(s.epsilon) + "-" + std::string(frictionModeName(s.friction));
  f.variant =
      "ε = " + epsilonTag(s.epsilon).substr(3) + ", " + std::string(frictionLabel(s.friction));
  f.id = std::string(signal.key) + "-" + f.variant_id;
  f.caption = std::string(signal.name) + ": " + f.variant;
  f.csv_column = signal.column;
  f.csv_unit = signal.unit_in_csv;
  f.ismc = &ismc;
  f.smc = &smc;
  f.plot.title = f.caption + ": SMC against ISMC";
  f.plot.y_label = signal.y_label;
  f.plot.min_span = signal.min_span;
  f.plot.series = {series(ismc, signal, f.id, kIsmcColour), series(smc, signal, f.id, kSmcColour)};
  setTarget(f.plot, signal.target, studyConfig(s).setpoint);
  return f;
}
}  // namespace

std::vector<StudyFigure> studyFigures(std::span<const StudyRun> runs) {
  std::vector<StudyFigure> figures;
  for (FrictionMode friction : {FrictionMode::kCoulomb, FrictionMode::kStickSlip})
    for (double eps : {2.0, 0.5}) {
      const StudyRun& ismc = find(runs, ControllerType::kIsmc, eps, friction);
      const StudyRun& smc = find(runs, ControllerType::kSmc, eps, friction);
      for (const Signal& signal : kSignals) figures.push_back(figure(ismc, smc, signal));
    }
  return figures;
}

}  // namespace cranelab::report
