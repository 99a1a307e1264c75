#pragma once
// What the GUI may do with the runtime: the only way in from ui/ (implemented in app/,
// which knows the hal backends). Every call returns at once, except connecting (a serial
// handshake, bounded at 0.5 s) and disconnecting (the stop ramp, bounded at 0.8 s); none
// blocks on the loop. drainTelemetry() has one caller, the GUI thread, at frame rate.
#include <string>
#include <vector>

#include "runtime/hardware_interface.h"
#include "runtime/loop_status.h"
#include "runtime/parameter_exchange.h"
#include "runtime/telemetry_ring.h"
#include "session/experiment_controls.h"
#include "session/simulator_controls.h"

namespace cranelab::ui {

class RuntimeLink {
 public:
  virtual ~RuntimeLink() = default;

  /// Connects to the backend a URI names ("sim", "serial:PATH"; the forms are hal/'s, the
  /// GUI passes the text through); on failure returns false and a reason that names the
  /// URI.
  virtual bool connect(const std::string& backend_uri, std::string* error) = 0;
  /// Stops the loop safely (duty to zero) and releases the backend.
  virtual void disconnect() = 0;
  virtual bool connected() const = 0;
  virtual std::string backendName() const = 0;
  /// The simulator's extras while connected to a simulated crane, else nullptr. Valid
  /// until the next connect() or disconnect().
  virtual SimulatorControls* simulatorControls() = 0;
  /// Experiment files, when the link can run them (nullptr: not offered).
  virtual ExperimentControls* experimentControls() { return nullptr; }

  /// Starts the run. Refused (false, with the reason) when its recording cannot begin
  /// (an unwritable folder, a full disk) and recording has not been switched off.
  virtual bool start(std::string* why_not) = 0;
  virtual void stop() = 0;
  virtual void reset() = 0;
  virtual void emergencyStop() = 0;

  virtual void setParameters(const RuntimeParameters& p) = 0;
  virtual RuntimeParameters parameters() const = 0;
  virtual LoopStatus status() const = 0;
  virtual LinkCounters counters() const = 0;
  /// Moves every new telemetry sample into `out` (appending); returns how many.
  virtual std::size_t drainTelemetry(std::vector<TelemetrySample>* out) = 0;

  /// Where runs are recorded (a folder), for the UI to show.
  virtual std::string recordingFolder() const = 0;
  /// Records from the next run on into `folder` (created if missing); false with the reason
  /// if no file can be written there.
  virtual bool setRecordingFolder(const std::string& folder, std::string* error) = 0;
  /// Empty if a recording can be written in the folder now, else the reason.
  virtual std::string recordingFolderProblem() const = 0;
  /// Every run is recorded unless the operator chose to run without recording.
  virtual void setRecordingEnabled(bool on) = 0;
  virtual bool recordingEnabled() const = 0;
  /// The file the current run is recorded to; empty if none.
  virtual std::string currentRecording() const = 0;
  /// Non-empty once a recording stopped on a write error: what failed and how many rows
  /// the file kept. Stays until acknowledged.
  virtual std::string recordingFailure() const = 0;
  virtual void acknowledgeRecordingFailure() = 0;
};

}  // namespace cranelab::ui
