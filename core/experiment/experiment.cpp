#include "experiment/experiment.h"

#include "control/controller_registry.h"

namespace cranelab {

const char* stepKindName(StepKind kind) {
  switch (kind) {
    case StepKind::kController:
      return "controller";
    case StepKind::kMove:
      return "move";
    case StepKind::kWait:
      return "wait";
    case StepKind::kSettle:
      return "settle";
    case StepKind::kPush:
      return "push";
    case StepKind::kPayload:
      return "payload";
    case StepKind::kFriction:
      return "friction";
    case StepKind::kMark:
      return "mark";
  }
  return "mark";
}

bool simulatorOnly(StepKind kind) {
  return kind == StepKind::kPush || kind == StepKind::kPayload || kind == StepKind::kFriction;
}

const ExperimentStep* Experiment::firstSimulatorOnlyStep() const {
  for (const ExperimentStep& s : steps)
    if (simulatorOnly(s.kind)) return &s;
  return nullptr;
}

std::string prepareExperiment(Experiment* experiment, const PlantModel& nominal,
                              const ControllerSettings& initial, const Vec2& initial_target) {
  ControllerSettings in_command = initial;
  Vec2 target = initial_target;
  for (ExperimentStep& s : experiment->steps) {
    if (s.kind != StepKind::kController && s.kind != StepKind::kMove) continue;
    if (s.kind == StepKind::kController) in_command = s.controller;
    if (s.kind == StepKind::kMove) target = s.target;
    s.controller = in_command;
    if (std::string problem = prepareController(nominal, &s.controller, target); !problem.empty())
      return "step " + std::to_string(s.file_step) + " (" + stepKindName(s.kind) + "): " + problem;
  }
  return {};
}

}  // namespace cranelab
