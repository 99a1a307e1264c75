#pragma once
// Owns what a run needs: a backend (made by hal's factory from a URI, "sim" or
// "serial:PATH"; the session never names a backend class), the control loop driving it and
// the recorder. Implements the GUI's RuntimeLink and serves `cranelab run` too, so both
// take the same path to the hardware. Every run is recorded automatically: a recording
// starts with start() and ends one second after the loop left running/stopping (or at
// disconnect), so the stop ramp and any fault are in the file.
#include <memory>
#include <span>
#include <string>

#include "factory/backend_factory.h"
#include "recording/run_recorder.h"
#include "runtime/control_loop.h"
#include "runtime/simulated_hardware.h"
#include "session/runtime_link.h"
#include "session/session_experiment_controls.h"
#include "sim/simulated_crane_defaults.h"

namespace cranelab::app {
class SessionSimulatorControls;
}

namespace cranelab::app {

/// Normal scheduling unless the caller asks for SCHED_FIFO (LoopConfig::realtime_priority).
/// Measured on this 2-core VM: beside the GUI's software GL, FIFO 50 cut the loop's p99
/// from 6.3 ms to 1.3 ms (the GUI uses it); headless over the emulator's pty it made sensor
/// gaps after VM stalls more frequent (3 of 3 runs faulted against 1 of 3), so
/// `cranelab run` uses it only with --priority.
inline LoopConfig defaultSessionLoop() {
  return LoopConfig{};
}

/// Where the built-in simulator starts (sim/simulated_crane_defaults.h), at rest.
inline CraneState simulatorStart() {
  CraneState s;
  s.q[kX] = sim_defaults::kSessionStartX_m;
  return s;
}

struct SessionConfig {
  CraneParameters params;                  ///< simulated crane and the controller's nominal model
  LoopConfig loop = defaultSessionLoop();  ///< period, pacing, estimator, nominal model
  std::string recording_folder;            ///< empty: recording::defaultRecordingFolder()
  bool auto_record = true;
  CraneState simulator_initial = simulatorStart();
  std::string version = "unknown";
};

class RuntimeSession final : public ui::RuntimeLink {
 public:
  explicit RuntimeSession(SessionConfig config);
  ~RuntimeSession() override;  ///< disconnect()

  /// Any backend hal's factory knows (hal/factory/backend_uri.h); a bad URI is refused
  /// with a text naming it and the expected forms.
  bool connect(const std::string& backend_uri, std::string* error) override;
  void disconnect() override;
  bool connected() const override { return loop_ != nullptr; }
  std::string backendName() const override;
  ui::SimulatorControls* simulatorControls() override;
  ui::ExperimentControls* experimentControls() override;

  bool start(std::string* why_not) override;
  void stop() override;
  void reset() override;
  void emergencyStop() override;

  /// Held (kept, not sent) while an experiment is armed or in command, the safety limits
  /// with the rest; sent when it has ended (the GUI's Experiment panel).
  void setParameters(const RuntimeParameters& p) override;
  RuntimeParameters parameters() const override;
  LoopStatus status() const override;
  /// The loop's status; after disconnect(), the one it ended with (after the stop ramp).
  /// The backend's link counters; after disconnect(), those it ended with.
  LinkCounters counters() const override;
  std::size_t drainTelemetry(std::vector<TelemetrySample>* out) override;

  std::string recordingFolder() const override { return folder_; }
  bool setRecordingFolder(const std::string& folder, std::string* error) override;
  std::string recordingFolderProblem() const override;
  void setRecordingEnabled(bool on) override { recording_enabled_ = on; }
  bool recordingEnabled() const override { return recording_enabled_; }
  std::string currentRecording() const override;
  std::string recordingFailure() const override { return recording_failure_; }
  void acknowledgeRecordingFailure() override { recording_failure_.clear(); }

  /// The link's own description once connected (serial: "connected: device 'NAME' (id
  /// ...)", the device's text escaped); empty for backends without one (the simulator).
  std::string linkText() const;
  /// The command stream's timing (hal::linkTimingText), of the last backend after
  /// disconnect(); empty for the simulator.
  std::string linkTimingText() const;
  /// Restarts the loop's period statistics (benchmarks measure a phase of a run).
  void clearLoopStatistics() {
    if (loop_) loop_->clearStatistics();
  }
  /// Before connect(): the loop runs this experiment while its drives are on (not owned;
  /// it must outlive the connection). Its events go to the recording's side file and to
  /// takeExperimentEvents(); nullptr: none.
  void setExperiment(ExperimentSequencer* experiment) {
    config_.loop.experiment = experiment;
    experiment_ = experiment;
  }
  /// The experiment's events drained by drainTelemetry() since the last call.
  std::vector<ExperimentEvent> takeExperimentEvents() { return std::move(experiment_events_); }
  /// The next recording goes to this file instead of a fresh name in the folder.
  void recordNextRunTo(const std::string& csv_path) { next_recording_ = csv_path; }
  const recording::RunRecorder& recorder() const { return recorder_; }

 private:
  friend class SessionSimulatorControls;   ///< the simulator capability (its own file)
  friend class SessionExperimentControls;  ///< the experiment capability (its own file)

  bool launch(std::unique_ptr<HardwareInterface> backend, std::string* error);
  /// What the factory needs besides the URI: the simulated crane as the switches say.
  hal::BackendContext backendContext() const;
  bool beginRecording(std::string* error);
  void finishRecording(const char* why);
  void watchRecorder();
  /// The simulator restarts for new switches or a reset: only when connected to it and idle.
  bool simulatorMayRestart(std::string* error) const;
  /// Connects again to the current backend URI (the simulator continues from its state).
  bool reconnect(std::string* error);
  /// How many of `fresh` the recording takes: up to kRecordingTailSamples idle samples after
  /// the run (counting them), all of them while it goes on.
  std::ptrdiff_t recordedUntilRunEnd(std::span<const TelemetrySample> fresh);
  void drainExperimentEvents();
  /// The experiment the loop runs from its next start (the GUI's Experiment panel).
  void useExperiment(ExperimentSequencer* experiment);

  SessionConfig config_;
  std::string folder_;
  RuntimeParameters parameters_;
  ui::SimulatorOptions simulator_options_;
  GhostSettings ghost_;  ///< the ghost crane the simulator runs (SessionSimulatorControls)
  std::unique_ptr<HardwareInterface> backend_;
  std::string backend_uri_;                 ///< what backend_ was made from
  SimulatedHardware* simulated_ = nullptr;  ///< backend_'s simulation, if it is one
  std::unique_ptr<SessionSimulatorControls> simulator_controls_;
  /// Before loop_: its sequencers outlive the loop that may hold one.
  std::unique_ptr<SessionExperimentControls> experiment_controls_;
  ExperimentSequencer* experiment_ = nullptr;  ///< whose events are drained, or none
  const ExperimentSequencer* recording_experiment_ = nullptr;  ///< the recording's experiment
  std::unique_ptr<ControlLoop> loop_;
  recording::RunRecorder recorder_;
  std::string next_recording_;
  std::string last_recording_;
  long idle_samples_since_run_ = -1;  ///< -1: no run being recorded
  LinkCounters last_counters_;        ///< of the last backend, after disconnect()
  std::string last_link_timing_;      ///< of the last backend, after disconnect()
  LoopStatus last_status_;            ///< of the last loop, after disconnect() (after the ramp)
  bool recording_enabled_ = true;
  std::string recording_failure_;  ///< sticky until acknowledged
  bool failure_reported_ = false;  ///< the current recording's failure was said
  std::vector<ExperimentEvent> experiment_events_;
};

}  // namespace cranelab::app
