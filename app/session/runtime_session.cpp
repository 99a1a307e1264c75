#include "session/runtime_session.h"

#include <chrono>
#include <thread>

#include <QJsonArray>

#include "config/parameters_json.h"
#include "output/experiment_events_json.h"
#include "output/report_json.h"
#include "output/row_file.h"
#include "session/session_simulator_controls.h"

namespace cranelab::app {
namespace {
/// A recording ends this many samples (1 ms each) after the run ended.
constexpr long kRecordingTailSamples = 1000;

SimulatedCraneConfig simulatedCrane(const SessionConfig& c, const ui::SimulatorOptions& o,
                                    const CraneState& initial) {
  SimulatedCraneConfig s;
  s.params = c.params;
  // The friction switch: the plant's default friction (with its static hold), or none.
  s.friction = o.friction ? PlantConfig{}.friction : FrictionMode::kOff;
  s.payload_mass_scale = o.payload_mass_scale;
  s.initial = initial;
  if (o.sensor_noise) s.sensors.noise_stddev = sim_defaults::switchedSensorNoise();
  return s;
}

QJsonObject simulatorOptionsJson(const ui::SimulatorOptions& o) {
  return {{"friction", o.friction},
          {"payload_mass_scale", o.payload_mass_scale},
          {"sensor_noise", o.sensor_noise}};
}
}  // namespace

RuntimeSession::RuntimeSession(SessionConfig config)
    : config_(std::move(config)),
      folder_(config_.recording_folder.empty() ? recording::defaultRecordingFolder()
                                               : config_.recording_folder),
      simulator_controls_(std::make_unique<SessionSimulatorControls>(*this)),
      experiment_controls_(std::make_unique<SessionExperimentControls>(*this)),
      experiment_(config_.loop.experiment) {}

RuntimeSession::~RuntimeSession() {
  disconnect();
}

std::string RuntimeSession::backendName() const {
  return backend_ ? backend_->name() : std::string();
}

bool RuntimeSession::launch(std::unique_ptr<HardwareInterface> backend, std::string* error) {
  backend_ = std::move(backend);
  last_counters_ = {};
  last_link_timing_.clear();
  LoopConfig loop_config = config_.loop;
  loop_config.nominal_params = config_.params;
  experiment_ = config_.loop.experiment;  // the GUI's runs pick theirs at their start
  loop_ = std::make_unique<ControlLoop>(*backend_, loop_config, parameters_);
  const HwResult r = loop_->launch();
  // The ghost goes on across the simulator's restarts (new switches, a reset), not onto a
  // real crane: setGhost() refuses it there.
  if (r.ok() && ghost_.enabled && simulated_ && !loop_->setGhost(ghost_, nullptr))
    ghost_ = GhostSettings{};
  if (r.ok()) return true;
  if (error) *error = r.reason.empty() ? "the backend could not be configured" : r.reason;
  loop_.reset();
  backend_.reset();
  simulated_ = nullptr;
  return false;
}

hal::BackendContext RuntimeSession::backendContext() const {
  return {simulatedCrane(config_, simulator_options_, config_.simulator_initial),
          config_.loop.realtime_priority, parameters_.limits.sensor_timeout_s};
}

bool RuntimeSession::connect(const std::string& backend_uri, std::string* error) {
  disconnect();
  std::string why;
  std::unique_ptr<HardwareInterface> backend =
      hal::makeBackend(backend_uri, backendContext(), &why);
  if (!backend) {
    if (error) *error = why;
    return false;
  }
  backend_uri_ = backend_uri;
  simulated_ = simulatedHardware(backend.get());
  return launch(std::move(backend), error);
}

bool RuntimeSession::reconnect(std::string* error) {
  return connect(std::string(backend_uri_), error);
}

ui::ExperimentControls* RuntimeSession::experimentControls() {
  return experiment_controls_.get();
}

void RuntimeSession::useExperiment(ExperimentSequencer* experiment) {
  experiment_ = experiment;
  if (loop_) loop_->setExperiment(experiment);
}

ui::SimulatorControls* RuntimeSession::simulatorControls() {
  return simulated_ ? simulator_controls_.get() : nullptr;
}

std::string RuntimeSession::linkText() const {
  return backend_ ? hal::linkDescription(*backend_) : std::string();
}

std::string RuntimeSession::linkTimingText() const {
  return backend_ ? hal::linkTimingText(*backend_) : last_link_timing_;
}

void RuntimeSession::disconnect() {
  if (!loop_) return;
  const LoopState state = loop_->status().state;
  if (state == LoopState::kRunning || state == LoopState::kStopping) {
    // A gentle stop first: the duty ramps to zero, then the drives go off.
    loop_->stop();
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration<double>(config_.loop.stop_ramp_s + 0.3);
    while (std::chrono::steady_clock::now() < deadline) {
      const LoopState s = loop_->status().state;
      if (s != LoopState::kRunning && s != LoopState::kStopping) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  last_counters_ = backend_->counters();  // after the ramp; cleanup() may clear them
  loop_->shutdown();                      // drives off at once if the ramp did not finish
  last_status_ = loop_->status();
  last_link_timing_ = hal::linkTimingText(*backend_);  // with the stop ramp's commands
  std::vector<TelemetrySample> rest;
  drainTelemetry(&rest);
  finishRecording("disconnected");
  if (simulated_) config_.simulator_initial = simulated_->trueState();  // reconnect where it was
  loop_.reset();
  backend_.reset();
  simulated_ = nullptr;
}

bool RuntimeSession::start(std::string* why_not) {
  if (!loop_) {
    if (why_not) *why_not = "not connected";
    return false;
  }
  // A recording that failed is closed before the next run (the drives are off now): the new
  // run gets a file of its own instead of continuing one that drops every row.
  if (recorder_.active() && recorder_.failed()) finishRecording("write failed");
  // An experiment's run gets a recording of its own, and so does the run after it: a start
  // within the previous recording's tail does not continue a file of another protocol.
  if (recorder_.active() && recording_experiment_ != experiment_) finishRecording("next run");
  if (config_.auto_record && recording_enabled_ && !recorder_.active()) {
    std::string error;
    if (!beginRecording(&error)) {
      if (why_not) *why_not = error;
      return false;
    }
  }
  loop_->start();
  return true;
}

void RuntimeSession::stop() {
  if (loop_) loop_->stop();
}

void RuntimeSession::reset() {
  if (loop_) loop_->reset();
}

void RuntimeSession::emergencyStop() {
  if (loop_) loop_->emergencyStop();
}

void RuntimeSession::setParameters(const RuntimeParameters& p) {
  parameters_ = p;
  if (!loop_) return;
  // An experiment in command: the set waits (the GUI's Experiment panel sends it at the end),
  // so that a knob cannot plan a move to another target in the middle of a protocol.
  if (experiment_ != nullptr && !experiment_->finished()) return;
  if (loop_->setParameters(p) == 0) return;  // refused by the loop: nothing changed
  recorder_.note(loop_->status().t_s, "parameters", output::runtimeParametersToJson(p));
}

RuntimeParameters RuntimeSession::parameters() const {
  return parameters_;
}

LoopStatus RuntimeSession::status() const {
  return loop_ ? loop_->status() : last_status_;
}

LinkCounters RuntimeSession::counters() const {
  return backend_ ? backend_->counters() : last_counters_;
}

std::size_t RuntimeSession::drainTelemetry(std::vector<TelemetrySample>* out) {
  if (!loop_) return 0;
  const std::size_t first = out->size();
  TelemetrySample s;
  while (loop_->telemetry().pop(&s)) out->push_back(s);
  const auto fresh = std::span<const TelemetrySample>(*out).subspan(first);
  // Up to the run's recorded tail: a free-running loop hands over thousands of steps at once.
  const std::vector<TelemetrySample> recorded(fresh.begin(),
                                              fresh.begin() + recordedUntilRunEnd(fresh));
  recorder_.append(recorded);
  drainExperimentEvents();
  watchRecorder();
  if (idle_samples_since_run_ >= kRecordingTailSamples) finishRecording("run ended");
  return fresh.size();
}

void RuntimeSession::drainExperimentEvents() {
  std::vector<ExperimentEvent> fresh;
  ExperimentEvent e;
  // Read before popping: every event of a finished experiment was pushed before its flag
  // was set, so once seen here they are all popped below, and the GUI may let it go.
  const bool finished = experiment_ != nullptr && experiment_->finished();
  while (experiment_ != nullptr && experiment_->popEvent(&e)) {
    recorder_.noteEvent(output::experimentEventToJson(e));
    fresh.push_back(e);
  }
  experiment_controls_->poll(fresh, finished);
  // takeExperimentEvents() is the command line's: only its experiment's events are kept.
  if (config_.loop.experiment != nullptr)
    experiment_events_.insert(experiment_events_.end(), fresh.begin(), fresh.end());
}

void RuntimeSession::watchRecorder() {
  if (!recorder_.active() || failure_reported_ || !recorder_.failed()) return;
  // The writer stopped at its last whole row and drops what comes. Said now, once; the file
  // is closed when the run ends as usual, not here: closing joins the writer and syncs the
  // side file, which on a failing disk could hold this (GUI) thread while the crane moves.
  failure_reported_ = true;
  recording_failure_ = recorder_.failure();
}

std::ptrdiff_t RuntimeSession::recordedUntilRunEnd(std::span<const TelemetrySample> fresh) {
  if (!recorder_.active()) return 0;
  std::ptrdiff_t n = 0;
  for (const TelemetrySample& s : fresh) {
    if (idle_samples_since_run_ >= kRecordingTailSamples) break;
    ++n;
    const bool driving = s.state == LoopState::kRunning || s.state == LoopState::kStopping;
    if (driving)
      idle_samples_since_run_ = 0;
    else if (idle_samples_since_run_ >= 0)
      ++idle_samples_since_run_;
  }
  return n;
}

bool RuntimeSession::beginRecording(std::string* error) {
  std::string path = next_recording_;
  if (path.empty()) {
    try {
      path = recording::newRecordingPath(folder_, backendName());
    } catch (const std::exception& e) {
      *error = e.what();
      return false;
    }
  }
  QJsonObject meta{
      {"software", "CraneLab"},
      {"version", QString::fromStdString(config_.version)},
      {"backend", QString::fromStdString(backendName())},
      {"parameters", output::runtimeParametersToJson(parameters_)},
      {"crane", config::parametersToJson(config_.params)},
      {"loop_period_s", config_.loop.period_s},
      {"nominal_model", QString::fromUtf8(modelKindName(config_.loop.nominal_model).data())}};
  if (simulated_) meta["simulator"] = simulatorOptionsJson(simulator_options_);
  if (experiment_ != nullptr) meta["experiment"] = output::experimentToJson(experiment_->plan());
  try {
    recorder_.begin(path, meta);
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  next_recording_.clear();
  last_recording_ = path;
  idle_samples_since_run_ = 0;
  recording_experiment_ = experiment_;
  failure_reported_ = false;
  return true;  // an earlier failure stays until the operator acknowledges it
}

bool RuntimeSession::setRecordingFolder(const std::string& folder, std::string* error) {
  const std::string previous = folder_;
  folder_ = folder;
  const std::string problem = recordingFolderProblem();
  if (problem.empty()) return true;
  folder_ = previous;
  if (error) *error = problem;
  return false;
}

std::string RuntimeSession::recordingFolderProblem() const {
  try {
    return output::RowFile::probe(recording::newRecordingPath(folder_, "probe"));
  } catch (const std::exception& e) {
    return e.what();
  }
}

void RuntimeSession::finishRecording(const char* why) {
  if (!recorder_.active()) return;
  const LoopStatus s = status();
  const bool ok = recorder_.finish({{"end", recorder_.failed() ? "write failed" : why},
                                    {"final_state", loopStateName(s.state)},
                                    {"fault", faultMessage(s.fault)},
                                    {"loop_period_p99_us", s.period.p99_us},
                                    {"overruns", static_cast<double>(s.overruns)}});
  if (!ok && recording_failure_.empty()) recording_failure_ = recorder_.failure();
  idle_samples_since_run_ = -1;
}

std::string RuntimeSession::currentRecording() const {
  return recorder_.active() ? last_recording_ : std::string();
}

bool RuntimeSession::simulatorMayRestart(std::string* error) const {
  if (!simulated_) {
    if (error) *error = "not connected to the simulator";
    return false;
  }
  const LoopState s = loop_->status().state;
  if (s == LoopState::kRunning || s == LoopState::kStopping) {
    if (error) *error = "stop the run first: the simulator restarts";
    return false;
  }
  return true;
}

}  // namespace cranelab::app
