#pragma once
// The experiment capability of a RuntimeSession (ui/session/experiment_controls.h), for the
// GUI's Experiment panel: the loaded file, and one sequencer per run of it. The loop may
// hold a sequencer for a step after it was replaced, so every one made lives as long as
// this object, which the session destroys after its loop: a copy of the plan and a ring of
// two events per step each (about 0.9 kB per step).
#include <memory>
#include <vector>

#include "experiment/experiment_sequencer.h"
#include "session/experiment_controls.h"

namespace cranelab::app {

class RuntimeSession;

class SessionExperimentControls final : public ui::ExperimentControls {
 public:
  explicit SessionExperimentControls(RuntimeSession& session) : session_(session) {}

  bool load(const std::string& path, std::string* error) override;
  bool run(std::string* error) override;
  void abort() override;
  ui::ExperimentProgress progress() const override;

  /// GUI thread, at frame rate: the last event's text; once a run of it has ended and the
  /// drives are off, the operator's own parameters go back to the loop (the experiment
  /// moved the set-point and maybe switched the controller).
  /// `finished`: the experiment had finished before `events` were drained (all are in).
  /// A run whose start the loop dropped (a fault latched first) is disarmed here.
  void poll(const std::vector<ExperimentEvent>& events, bool finished);

 private:
  RuntimeSession& session_;
  std::unique_ptr<Experiment> loaded_;
  std::vector<std::unique_ptr<ExperimentSequencer>> runs_;
  std::string last_event_;
  bool restore_parameters_ = false;
};

/// "step 3 move started at t 1.234 s": an event as `cranelab run` prints it (without the
/// "experiment: " prefix).
std::string experimentEventText(const ExperimentEvent& e);

}  // namespace cranelab::app
