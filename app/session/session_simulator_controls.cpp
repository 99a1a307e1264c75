#include "session/session_simulator_controls.h"

#include "session/runtime_session.h"

namespace cranelab::app {

void SessionSimulatorControls::pushPayload(Coord axis, double delta_rad_per_s) {
  // Through the loop: it hands the push to the simulator and the ghost crane in one step.
  if (session_.simulated_ && session_.loop_) session_.loop_->pushPayload(axis, delta_rad_per_s);
}

bool SessionSimulatorControls::setGhost(const GhostSettings& ghost, std::string* error) {
  if (!session_.loop_) {
    if (error) *error = "not connected to the simulator";
    return false;
  }
  if (!session_.loop_->setGhost(ghost, error)) return false;
  session_.ghost_ = ghost;  // set again on the loop of every reconnection
  return true;
}

GhostSettings SessionSimulatorControls::ghost() const {
  return session_.ghost_;
}

ui::SimulatorOptions SessionSimulatorControls::options() const {
  return session_.simulator_options_;
}

bool SessionSimulatorControls::setOptions(const ui::SimulatorOptions& options, std::string* error) {
  if (!session_.simulatorMayRestart(error)) return false;
  session_.simulator_options_ = options;
  return session_.reconnect(error);  // continues from the current simulated state
}

bool SessionSimulatorControls::resetCrane(std::string* error) {
  if (!session_.simulatorMayRestart(error)) return false;
  session_.disconnect();  // keeps the simulated state as the next start: replaced just below
  session_.config_.simulator_initial = simulatorStart();
  return session_.reconnect(error);
}

}  // namespace cranelab::app
