#include "runtime/ghost_run.h"

#include <cmath>

#include "runtime/telemetry_ring.h"

namespace cranelab {
namespace {

/// The main simulator's plant, sensed ideally: the ghost reads its true state, so noise and
/// delay would only cost time.
SimulatedCraneConfig idealSensing(SimulatedCraneConfig config) {
  config.sensors = SensorModelConfig{};
  config.sensors.resolution = Vec4::Zero();
  return config;
}

}  // namespace

GhostRun::GhostRun(const SimulatedCraneConfig& plant, const PlantModel& nominal,
                   const CraneParameters& nominal_params)
    : crane_(idealSensing(plant)), actuators_(nominal_params) {
  for (std::size_t i = 0; i < controllerRegistry().size(); ++i)
    controllers_.push_back(makeController(static_cast<ControllerId>(i), nominal));
  controller_ = controllers_.front().get();
}

void GhostRun::apply(const GhostSettings& settings, const CraneState& from) {
  // Only the prepared part new (an LQR gain for a new set-point): the same run goes on.
  const bool same_run = on_ && settings.enabled && settings.controller.controller == id_ &&
                        settings.controller.values == values_;
  on_ = settings.enabled;
  if (!on_) {
    crane_.setDrivesEnabled(false);
    crane_.stopIntegratingControllerState();
    driving_ = false;
    return;
  }
  id_ = settings.controller.controller;
  values_ = settings.controller.values;
  controller_ = controllers_[static_cast<std::size_t>(id_)].get();
  controller_->configure(settings.controller);  // in place: no allocation
  if (!same_run) restart(from);
}

void GhostRun::restart(const CraneState& from) {
  crane_.setState(from);
  crane_.setDrivesEnabled(false);
  crane_.stopIntegratingControllerState();
  driving_ = false;
  stopped_ = false;
  z_.setZero();
  shown_q_ = from.q;
  force_.setZero();
}

void GhostRun::push(Coord axis, double delta_rad_per_s) {
  if (on_ && !stopped_) crane_.requestSwingImpulse(axis, delta_rad_per_s);
}

void GhostRun::advance(double dt_s, double swing_limit_rad) {
  if (!on_ || stopped_) return;
  crane_.advance(dt_s);
  const Vec4& q = crane_.state().q;
  if (!crane_.finite() || std::abs(q[kAlpha]) >= swing_limit_rad ||
      std::abs(q[kBeta]) >= swing_limit_rad) {
    if (crane_.finite()) shown_q_ = q;
    stop();
    return;
  }
  shown_q_ = q;
  ControllerStateVector z;
  if (crane_.integratedControllerState(&z)) z_ = z;
}

void GhostRun::control(double t_s, const ReferenceGenerator& reference, bool controlling,
                       double duty_factor) {
  if (!on_ || stopped_) return;
  crane_.stopIntegratingControllerState();
  if (!controlling) {
    if (driving_) crane_.setDrivesEnabled(false);
    driving_ = false;
    force_.setZero();
    return;
  }
  const CraneState& x = crane_.state();
  const Reference r = reference.at(t_s);
  if (!driving_) {  // as LoopCore::startDrives: from the initial state of a run
    crane_.setDrivesEnabled(true);
    driving_ = true;
    z_ = controller_->initialState(x, r);
  }
  const ControlOutput u = controller_->compute(x, r, z_);
  if (!u.ok()) {
    stop();
    return;
  }
  force_ = u.force;
  crane_.setDuty(actuators_.dutyFor(force_, actuated(x.qd)) * duty_factor);
  crane_.integrateControllerState(*controller_, reference, z_, t_s);
}

void GhostRun::stop() {
  stopped_ = true;
  driving_ = false;
  crane_.setDrivesEnabled(false);
  crane_.stopIntegratingControllerState();
  force_.setZero();
}

void GhostRun::fill(TelemetrySample* sample) const {
  if (!on_) {  // the sample is reused from step to step: nothing of an earlier ghost stays
    sample->ghost_on = sample->ghost_stopped = false;
    sample->ghost_controller = 0;
    sample->ghost_q.setZero();
    sample->ghost_force.setZero();
    return;
  }
  sample->ghost_on = true;
  sample->ghost_stopped = stopped_;
  sample->ghost_q = shown_q_;
  sample->ghost_force = force_;
  sample->ghost_controller = id_;
}

}  // namespace cranelab
