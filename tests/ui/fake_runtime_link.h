#pragma once
// A RuntimeLink that records what the GUI asks of it, for widget tests without a loop.
#include <vector>

#include "session/runtime_link.h"

namespace cranelab::ui::test {

class FakeRuntimeLink final : public RuntimeLink {
 public:
  bool connectSimulator(const SimulatorOptions&, std::string*) override {
    return connected_ = true;
  }
  bool connectSerial(const std::string& path, std::string*) override {
    serial_path = path;
    return connected_ = true;
  }
  void disconnect() override {
    connected_ = false;
    ++disconnects;
  }
  bool connected() const override { return connected_; }
  bool onSimulator() const override { return connected_; }
  std::string backendName() const override { return "fake"; }
  bool start(std::string* why_not) override {
    if (recording_enabled && !recording_problem.empty()) {
      *why_not = recording_problem;
      return false;
    }
    ++starts;
    return true;
  }
  void stop() override {}
  void reset() override {}
  void emergencyStop() override { ++estops; }
  void setParameters(const RuntimeParameters& p) override {
    last = p;
    ++parameter_writes;
  }
  RuntimeParameters parameters() const override { return last; }
  LoopStatus status() const override { return loop_status; }
  LinkCounters counters() const override { return {}; }
  std::size_t drainTelemetry(std::vector<TelemetrySample>*) override { return 0; }
  void pushPayload(Coord, double) override {}
  bool setSimulatorOptions(const SimulatorOptions& o, std::string* error) override {
    if (refuse_simulator_options) {
      *error = "stop the run first";
      return false;
    }
    simulator_options = o;
    return true;
  }
  bool resetSimulatedCrane(std::string*) override {
    ++crane_resets;
    return true;
  }
  std::string recordingFolder() const override { return "/tmp"; }
  bool setRecordingFolder(const std::string& folder, std::string* error) override {
    if (folder == "/refused") {
      *error = "cannot write '/refused': Permission denied";
      return false;
    }
    recording_problem.clear();
    return true;
  }
  std::string recordingFolderProblem() const override { return recording_problem; }
  void setRecordingEnabled(bool on) override { recording_enabled = on; }
  bool recordingEnabled() const override { return recording_enabled; }
  std::string currentRecording() const override { return {}; }
  std::string recordingFailure() const override { return recording_failure; }
  void acknowledgeRecordingFailure() override { recording_failure.clear(); }

  RuntimeParameters last;
  LoopStatus loop_status;   ///< what status() reports
  std::string serial_path;  ///< the last connectSerial()
  SimulatorOptions simulator_options;
  bool refuse_simulator_options = false;
  bool recording_enabled = true;
  std::string recording_problem;  ///< what recordingFolderProblem() and start() report
  std::string recording_failure;
  int parameter_writes = 0, starts = 0, estops = 0, disconnects = 0, crane_resets = 0;

 private:
  bool connected_ = false;
};

}  // namespace cranelab::ui::test
