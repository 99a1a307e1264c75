#pragma once
// The simulator capability of a RuntimeSession (ui/session/simulator_controls.h), handed
// to the GUI by RuntimeSession::simulatorControls() only while the session drives a
// simulated backend. A push goes straight to the simulation (thread-safe); new switches
// and a reset restart the simulated backend, which the session does only while the
// drives are off.
#include "session/simulator_controls.h"

namespace cranelab::app {

class RuntimeSession;

class SessionSimulatorControls final : public ui::SimulatorControls {
 public:
  explicit SessionSimulatorControls(RuntimeSession& session) : session_(session) {}

  void pushPayload(Coord axis, double delta_rad_per_s) override;
  ui::SimulatorOptions options() const override;
  bool setOptions(const ui::SimulatorOptions& options, std::string* error) override;
  bool resetCrane(std::string* error) override;
  bool setGhost(const GhostSettings& ghost, std::string* error) override;
  GhostSettings ghost() const override;

 private:
  RuntimeSession& session_;
};

}  // namespace cranelab::app
