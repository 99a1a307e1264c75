#include "session/session_experiment_controls.h"

#include <cstdio>
#include <filesystem>

#include "config/experiment_json.h"
#include "config/json_file.h"
#include "session/runtime_session.h"

namespace cranelab::app {

std::string experimentEventText(const ExperimentEvent& e) {
  char line[200];
  const bool start = e.phase == ExperimentEvent::Phase::kStart;
  if (e.wholeExperiment()) {
    std::snprintf(line, sizeof line, "%s at t %.3f s",
                  start ? "started" : eventOutcomeName(e.outcome), e.t_s);
    return line;
  }
  char pass[32] = "";
  if (e.repetition > 0) std::snprintf(pass, sizeof pass, " (pass %d)", e.repetition + 1);
  const bool mark = e.kind == StepKind::kMark;
  std::snprintf(line, sizeof line, "step %d %s%s%s%s %s at t %.3f s", e.file_step,
                stepKindName(e.kind), mark ? " " : "", mark ? e.label.data() : "", pass,
                start ? "started" : eventOutcomeName(e.outcome), e.t_s);
  return line;
}

bool SessionExperimentControls::load(const std::string& path, std::string* error) {
  if (!runs_.empty() && runs_.back()->started() && !runs_.back()->finished()) {
    if (error) *error = "an experiment is running: abort it or wait for its end";
    return false;
  }
  try {
    Experiment e = config::loadExperiment(path, session_.config_.params);
    if (e.name.empty()) e.name = std::filesystem::path(path).stem().string();
    loaded_ = std::make_unique<Experiment>(std::move(e));
  } catch (const config::ConfigError& e) {
    if (error) *error = e.message;
    return false;
  }
  last_event_.clear();
  return true;
}

bool SessionExperimentControls::run(std::string* error) {
  const auto refuse = [error](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!loaded_) return refuse("no experiment is loaded");
  if (!session_.loop_) return refuse("not connected");
  if (session_.status().state != LoopState::kIdle)
    return refuse("the drives are on (or a fault is latched): stop or reset first");
  if (const ExperimentStep* s = loaded_->firstSimulatorOnlyStep(); s && !session_.simulated_)
    return refuse("step " + std::to_string(s->file_step) + " (" + stepKindName(s->kind) +
                  ") acts on the simulated crane only; it cannot run on " + session_.backendName());
  Experiment plan = *loaded_;
  const auto nominal = makePlantModel(session_.config_.loop.nominal_model, session_.config_.params);
  const RuntimeParameters p = session_.parameters();
  if (std::string why = prepareExperiment(&plan, *nominal, p.controller, p.setpoint); !why.empty())
    return refuse(loaded_->path + ": " + why);
  runs_.push_back(std::make_unique<ExperimentSequencer>(std::move(plan)));
  session_.useExperiment(runs_.back().get());
  if (!session_.start(error)) {
    session_.useExperiment(nullptr);
    return false;
  }
  restore_parameters_ = true;
  last_event_ = "waiting for the drives";
  return true;
}

void SessionExperimentControls::abort() {
  session_.emergencyStop();
}

void SessionExperimentControls::poll(const std::vector<ExperimentEvent>& events, bool finished) {
  if (!events.empty()) last_event_ = experimentEventText(events.back());
  if (!restore_parameters_ || runs_.empty()) return;
  const LoopState state = session_.status().state;
  const bool latched = state == LoopState::kFault || state == LoopState::kEstopped;
  if (!runs_.back()->started() && latched) {
    last_event_ = "not started: a fault latched before the drives came on";
  } else if (!finished || state == LoopState::kRunning || state == LoopState::kStopping) {
    return;
  }
  restore_parameters_ = false;
  session_.useExperiment(nullptr);
  session_.setParameters(session_.parameters());
}

ui::ExperimentProgress SessionExperimentControls::progress() const {
  ui::ExperimentProgress p;
  if (!loaded_) return p;
  p.loaded = true;
  p.name = loaded_->name;
  p.path = loaded_->path;
  p.steps = static_cast<int>(loaded_->steps.size());
  p.last_event = last_event_;
  if (runs_.empty()) return p;
  const ExperimentSequencer& run = *runs_.back();
  p.finished = run.finished();
  p.running = run.started() && !p.finished;
  p.succeeded = run.succeeded();
  p.current = run.currentIndex();
  p.done = p.succeeded ? p.steps : std::max(0, p.running ? p.current : run.lastStartedIndex());
  if (p.current >= 0) {
    const ExperimentStep& s = run.plan().steps[static_cast<std::size_t>(p.current)];
    p.current_text = "step " + std::to_string(p.current + 1) + " of " + std::to_string(p.steps) +
                     ": " + stepKindName(s.kind) + " (file step " + std::to_string(s.file_step) +
                     ")";
  }
  return p;
}

}  // namespace cranelab::app
