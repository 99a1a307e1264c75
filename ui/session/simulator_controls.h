#pragma once
// What the GUI may do with a simulated crane and nothing else: push the payload, switch
// the model mismatch (friction, payload mass, encoder noise), put the crane back to rest.
// A capability: RuntimeLink::simulatorControls() returns it while the link drives a
// simulation and nullptr otherwise (a serial crane), and the GUI hides or greys its
// simulator extras when it is absent. Calls come from the GUI thread; none blocks on the
// loop.
#include <string>

#include "dynamics/types.h"
#include "runtime/ghost_run.h"

namespace cranelab::ui {

/// Teaching switches of the built-in simulator.
struct SimulatorOptions {
  bool friction = true;             ///< friction in the simulated plant
  double payload_mass_scale = 1.0;  ///< model mismatch: simulated payload / nominal payload
  bool sensor_noise = false;        ///< encoder noise on top of the quantisation
  bool operator==(const SimulatorOptions&) const = default;
};

class SimulatorControls {
 public:
  virtual ~SimulatorControls() = default;
  /// A push on the payload's swing (axis kAlpha or kBeta), rad/s, at the next step.
  virtual void pushPayload(Coord axis, double delta_rad_per_s) = 0;
  /// The switches the simulated crane runs with now.
  virtual SimulatorOptions options() const = 0;
  /// New switches, applied from the current simulated state; refused (false, with the
  /// reason) while the drives are on.
  virtual bool setOptions(const SimulatorOptions& options, std::string* error) = 0;
  /// Not while the drives are on: the crane back to its start pose at rest (a fresh
  /// connection; the loop's clock restarts).
  virtual bool resetCrane(std::string* error) = 0;
  /// The ghost crane (docs/gui.md 11.2): a second simulated crane run by another controller
  /// on the same moves and pushes, or off. False, with the reason, when refused; it stays
  /// set across the simulator's restarts (new switches, a reset).
  virtual bool setGhost(const GhostSettings& /*ghost*/, std::string* error) {
    if (error) *error = "this simulator has no ghost crane";
    return false;
  }
  virtual GhostSettings ghost() const { return {}; }
};

}  // namespace cranelab::ui
