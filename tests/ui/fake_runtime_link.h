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
  bool connectSerial(const std::string&, std::string*) override { return connected_ = true; }
  void disconnect() override {
    connected_ = false;
    ++disconnects;
  }
  bool connected() const override { return connected_; }
  bool onSimulator() const override { return connected_; }
  std::string backendName() const override { return "fake"; }
  void start() override { ++starts; }
  void stop() override {}
  void reset() override {}
  void emergencyStop() override { ++estops; }
  void setParameters(const RuntimeParameters& p) override {
    last = p;
    ++parameter_writes;
  }
  RuntimeParameters parameters() const override { return last; }
  LoopStatus status() const override { return LoopStatus{}; }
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
  std::string recordingFolder() const override { return "/tmp"; }
  std::string currentRecording() const override { return {}; }

  RuntimeParameters last;
  SimulatorOptions simulator_options;
  bool refuse_simulator_options = false;
  int parameter_writes = 0, starts = 0, estops = 0, disconnects = 0;

 private:
  bool connected_ = false;
};

}  // namespace cranelab::ui::test
