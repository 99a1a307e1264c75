#include "runtime/loop_core.h"

#include <algorithm>
#include <cstring>

#include "control/controller_registry.h"
#include "runtime/simulated_hardware.h"

namespace cranelab {
namespace {

/// Whether a travel limit cut the duty of actuated axis i (0 = x, 1 = theta).
bool axisInhibited(std::uint8_t bits, int i) {
  const std::uint8_t mask = i == 0 ? (kInhibitXNegative | kInhibitXPositive)
                                   : (kInhibitThetaNegative | kInhibitThetaPositive);
  return (bits & mask) != 0;
}

/// The configured estimator, with the backend's encoder counts for x and theta where
/// none is configured. Not for alpha and beta: a swing turns round within one count,
/// where a count-interval speed would be up to 4x too small.
EstimatorConfig withBackendCounts(EstimatorConfig config, const HardwareInterface& hw) {
  const Vec4 counts = hw.encoderResolution();
  for (int i : {kX, kTheta})
    if (config.count_size[i] <= 0.0) config.count_size[i] = std::max(0.0, counts[i]);
  return config;
}

ControllerStateIntegration* coIntegration(HardwareInterface& hw) {
  auto* co = dynamic_cast<ControllerStateIntegration*>(&hw);
  return co != nullptr && co->integratesControllerState() ? co : nullptr;
}

}  // namespace

LoopCore::LoopCore(HardwareInterface& hw, const LoopConfig& config,
                   const RuntimeParameters& initial)
    : hw_(hw),
      co_integration_(coIntegration(hw)),
      stop_ramp_s_(config.stop_ramp_s),
      velocity_source_(config.velocity_source),
      switch_transfer_s_(config.switch_transfer_s),
      experiment_(config.experiment),
      simulated_(simulatedHardware(&hw)),
      nominal_(makePlantModel(config.nominal_model, config.nominal_params)),
      actuators_(config.nominal_params),
      settings_(initial.controller),
      reference_(initial.trajectory),
      setpoint_(initial.setpoint),
      estimator_(withBackendCounts(config.estimator, hw)),
      supervisor_(initial.limits, config.period_s),
      start_pending_(config.start_at_launch),
      single_run_(config.start_at_launch) {
  for (std::size_t i = 0; i < controllerRegistry().size(); ++i)
    controllers_.push_back(makeController(static_cast<ControllerId>(i), *nominal_));
  if (simulated_ != nullptr)
    ghost_ =
        std::make_unique<GhostRun>(simulated_->craneConfig(), *nominal_, config.nominal_params);
  // Off the loop: the initial set may come unprepared (e.g. straight from defaults).
  prepareController(*nominal_, &settings_, setpoint_);
  controller_ = controllers_[static_cast<std::size_t>(settings_.controller)].get();
  controller_->configure(settings_);
  reference_.plan(0.0, setpoint_, setpoint_);
}

void LoopCore::begin(double t_s) {
  supervisor_.restart(t_s);
  have_position_ = false;
}

std::uint32_t LoopCore::step(double t_s, double dt_s, ParameterExchange& parameters,
                             std::atomic<std::uint32_t>& commands) {
  forwardPushes();
  readSensors(t_s, dt_s);
  if (ghost_) ghost_->advance(dt_s, supervisor_.limits().swing_limit_rad);
  estimate(dt_s);
  integrate(t_s, dt_s);
  if (parameters.takeLatest()) applyParameters(parameters.current(), t_s);
  if (ghost_ && ghost_settings_.takeLatest())
    ghost_->apply(ghost_settings_.current(), simulated_->trueState());
  parameter_version_ = parameters.currentVersion();
  const std::uint32_t bits = commands.exchange(0, std::memory_order_acq_rel);
  handleCommands(bits, t_s);
  if (ExperimentSequencer* e = experiment_.load(std::memory_order_acquire)) runExperiment(*e, t_s);
  const Vec2 demand = controlling() ? controlDemand(t_s) : Vec2::Zero();
  // A second, late look for an emergency stop only (other commands wait for the next step).
  const std::uint32_t late =
      commands.fetch_and(~std::uint32_t{kCommandEmergencyStop}, std::memory_order_acq_rel);
  if (late & kCommandEmergencyStop) raise(FaultCode::kEmergencyStop);
  const SafetyVerdict verdict = supervisor_.check(t_s, frame_, measured_q_, demand, drives_active_);
  writeDuty(t_s, dt_s, verdict.duty);
  finishStep(t_s, verdict);
  handOverIntegration();
  controlGhost(t_s);
  return bits | (late & kCommandEmergencyStop);
}

void LoopCore::end(double t_s, double dt_s) {
  // The loop ended before the experiment.
  if (ExperimentSequencer* e = experiment_.load(std::memory_order_acquire)) {
    e->abort(t_s);
    restoreSimulatedPlant(*e);
  }
  if (!drives_active_) return;
  hw_.write(t_s, dt_s, ActuatorCommand{});
  deactivateDrives();
}

void LoopCore::readSensors(double t_s, double dt_s) {
  const HwResult result = hw_.read(t_s, dt_s, &frame_);
  if (!result.ok()) {
    frame_.fresh = false;
    since_fresh_s_ += dt_s;
    raise(FaultCode::kBackendReadError, result.reason.c_str());
    return;
  }
  if (frame_.fresh) measured_q_ = frame_.q;
  // The first frame after a gap longer than the timeout restarts the estimator: velocities
  // from a position jump across the gap would be invented.
  restart_estimator_ = frame_.fresh && have_position_ && !measured();
  since_fresh_s_ = frame_.fresh ? 0.0 : since_fresh_s_ + dt_s;
}

bool LoopCore::measured() const {
  return have_position_ && since_fresh_s_ <= supervisor_.limits().sensor_timeout_s + 1e-9;
}

void LoopCore::estimate(double dt_s) {
  if (frame_.fresh && (!have_position_ || restart_estimator_)) {
    estimator_.reset(frame_.q);
    have_position_ = true;
  } else if (frame_.fresh) {
    estimator_.update(frame_.q, dt_s);
  } else if (measured()) {
    estimator_.predict(dt_s);  // bridges single lost frames
  }
  // Beyond one sensor timeout without a frame the estimate is held, not extrapolated: a lost
  // link must not show (or drive) motion that nobody measured.
  estimate_ = estimator_.estimate();
  if (velocity_source_ != nullptr) estimate_.qd = velocity_source_->velocities();
}

void LoopCore::integrate(double t_s, double dt_s) {
  const ControllerStateVector rate = controller_->stateRate(estimate_, reference_.at(t_s), z_);
  ControllerStateVector co_z;
  const bool co = co_integration_ != nullptr && co_integration_->integratedControllerState(&co_z);
  if (controlling()) {
    const ControllerInfo& info = controller_->info();
    for (int i = 0; i < info.state_size; ++i) {
      const int axis = info.state_axis[static_cast<std::size_t>(i)];
      if (axis >= 0 && axisInhibited(inhibited_, axis)) continue;  // paused at a travel limit
      z_[i] = co ? co_z[i] : z_[i] + 0.5 * dt_s * (previous_rate_[i] + rate[i]);
    }
  }
  previous_rate_ = rate;
}

void LoopCore::handOverIntegration() {
  if (co_integration_ == nullptr) return;
  if (controlling())
    co_integration_->integrateControllerState(*controller_, reference_, z_);
  else
    co_integration_->stopIntegratingControllerState();
}

void LoopCore::applyParameters(const RuntimeParameters& next, double t_s) {
  supervisor_.setLimits(next.limits);
  if (!(next.controller == settings_)) switchController(next.controller, t_s);
  const bool new_move = next.setpoint != setpoint_ ||
                        next.trajectory.kind != reference_.config().kind ||
                        next.trajectory.shaper != reference_.config().shaper;
  setpoint_ = next.setpoint;
  if (new_move) {
    reference_ = ReferenceGenerator(next.trajectory);
    reference_.plan(t_s, controlling() ? actuated(estimate_.q) : setpoint_, setpoint_);
  }
}

void LoopCore::switchController(const ControllerSettings& next, double t_s) {
  Controller* incoming = controllers_[static_cast<std::size_t>(next.controller)].get();
  const Reference r = reference_.at(t_s);
  if (!controlling()) {
    incoming->configure(next);
    controller_ = incoming;
    settings_ = next;
    z_.setZero();  // an idle controller gets initialState() on start
    transfer_offset_.setZero();
    return;
  }
  // The force the outgoing law would apply now: what the incoming one should match.
  const ControlOutput outgoing = controller_->compute(estimate_, r, z_);
  const Vec2 target = outgoing.ok() ? outgoing.force : sample_.force;
  incoming->configure(next);
  controller_ = incoming;
  settings_ = next;
  z_ = controller_->bumplessState(estimate_, r, target);
  previous_rate_ = controller_->stateRate(estimate_, r, z_);
  const ControlOutput start = controller_->compute(estimate_, r, z_);
  transfer_offset_ = start.ok() ? Vec2(target - start.force) : Vec2::Zero();
  transfer_started_t_s_ = t_s;
}

Vec2 LoopCore::transferForce(double t_s) const {
  if (switch_transfer_s_ <= 0.0) return Vec2::Zero();
  const double left = 1.0 - (t_s - transfer_started_t_s_) / switch_transfer_s_;
  return left > 0.0 ? Vec2(left * transfer_offset_) : Vec2::Zero();
}

Vec2 LoopCore::controlDemand(double t_s) {
  const Reference r = reference_.at(t_s);
  const ControlOutput u = controller_->compute(estimate_, r, z_);
  sample_.force = u.force + transferForce(t_s);
  sample_.diagnostics = u.diagnostics;
  if (!u.ok()) {
    raise(FaultCode::kControlLawError, controlStatusMessage(u.status));
    return Vec2::Zero();
  }
  const Vec2 duty = actuators_.dutyFor(sample_.force, actuated(estimate_.qd));
  return mode_ == Mode::kStopping ? Vec2(duty * rampFactor(t_s)) : duty;
}

void LoopCore::handleCommands(std::uint32_t bits, double t_s) {
  if (bits & kCommandReset) resetLatches(t_s);
  if (bits & kCommandStart) start_pending_ = true;
  if (start_pending_) startDrives(t_s);
  if ((bits & kCommandStop) && mode_ == Mode::kRunning) {
    mode_ = Mode::kStopping;
    stop_started_t_s_ = t_s;
  }
  if (bits & kCommandEmergencyStop) raise(FaultCode::kEmergencyStop);
}

void LoopCore::startDrives(double t_s) {
  if (mode_ != Mode::kIdle || supervisor_.latched() != FaultCode::kNone ||
      (single_run_ && runs_started_ > 0)) {
    start_pending_ = false;  // start is only meaningful from a healthy idle
    return;
  }
  if (!have_position_) return;  // keep it pending until the first position arrives
  start_pending_ = false;
  const HwResult result = hw_.activate();
  if (!result.ok()) {
    raise(FaultCode::kBackendActivateError, result.reason.c_str());
    return;
  }
  drives_active_ = true;
  mode_ = Mode::kRunning;
  ++runs_started_;
  // Each run starts both cranes alike: the ghost from where the main crane is now.
  if (ghost_ && ghost_->on()) ghost_->restart(simulated_->trueState());
  reference_ = ReferenceGenerator(reference_.config());
  reference_.plan(t_s, actuated(estimate_.q), setpoint_);
  const Reference r = reference_.at(t_s);
  z_ = controller_->initialState(estimate_, r);
  previous_rate_ = controller_->stateRate(estimate_, r, z_);
  transfer_offset_.setZero();
}

void LoopCore::resetLatches(double t_s) {
  if (mode_ != Mode::kIdle) return;  // never while driving: it would bump the control
  supervisor_.reset(t_s);
  z_.setZero();
  fault_detail_[0] = '\0';
  have_position_ = frame_.fresh && frame_.q.allFinite();
  if (have_position_) estimator_.reset(frame_.q);
}

void LoopCore::writeDuty(double t_s, double dt_s, const Vec2& duty) {
  const HwResult result = hw_.write(t_s, dt_s, ActuatorCommand{duty});
  if (!result.ok()) raise(FaultCode::kBackendWriteError, result.reason.c_str());
  sample_.duty = duty;
}

void LoopCore::finishStep(double t_s, const SafetyVerdict& verdict) {
  inhibited_ = verdict.inhibited;
  if (supervisor_.latched() != FaultCode::kNone) {
    start_pending_ = false;
    deactivateDrives();
  } else if (mode_ == Mode::kStopping && rampFactor(t_s) <= 0.0) {
    deactivateDrives();  // the duty just written was zero
  }
  if (!controlling()) {
    sample_.force.setZero();
    sample_.diagnostics.setZero();
  }
  sample_.t_s = t_s;
  sample_.fresh = measured();
  sample_.q = estimate_.q;
  sample_.qd = estimate_.qd;
  sample_.setpoint = setpoint_;
  const Reference now = reference_.at(t_s);
  sample_.reference = now.position;
  sample_.reference_velocity = now.velocity;
  sample_.fault = supervisor_.latched();
  sample_.controller = settings_.controller;
  sample_.state = state();
}

void LoopCore::deactivateDrives() {
  mode_ = Mode::kIdle;
  if (!drives_active_) return;
  drives_active_ = false;
  const HwResult result = hw_.deactivate();
  if (!result.ok()) raise(FaultCode::kBackendDeactivateError, result.reason.c_str());
}

double LoopCore::rampFactor(double t_s) const {
  if (stop_ramp_s_ <= 0.0) return 0.0;
  return std::clamp(1.0 - (t_s - stop_started_t_s_) / stop_ramp_s_, 0.0, 1.0);
}

void LoopCore::raise(FaultCode code, const char* detail) {
  if (supervisor_.latched() != FaultCode::kNone) return;  // the first reason is kept
  supervisor_.latch(code);
  std::strncpy(fault_detail_, detail, sizeof fault_detail_ - 1);
  fault_detail_[sizeof fault_detail_ - 1] = '\0';
}

void LoopCore::runExperiment(ExperimentSequencer& experiment, double t_s) {
  if (mode_ != Mode::kRunning || !drives_active_ || supervisor_.latched() != FaultCode::kNone) {
    experiment.abort(t_s);  // nothing once finished or before it started
    restoreSimulatedPlant(experiment);
    return;
  }
  const bool was_started = experiment.started(), was_finished = experiment.finished();
  experiment.step(t_s, estimate_, *this);
  if (!was_started) startControllerAfresh(t_s);
  if (was_finished || !experiment.finished()) return;
  restoreSimulatedPlant(experiment);
  // The run ends with its experiment, as a stop would end it: the duty ramps to zero.
  mode_ = Mode::kStopping;
  stop_started_t_s_ = t_s;
}

void LoopCore::startControllerAfresh(double t_s) {
  // The drives came on in this step: the experiment's first controller and move start as a
  // run does (initialState for the first reference, no transfer), not as a switch from the
  // operator's controller and set-point, so every runner starts one file the same way.
  const Reference r = reference_.at(t_s);
  z_ = controller_->initialState(estimate_, r);
  previous_rate_ = controller_->stateRate(estimate_, r, z_);
  transfer_offset_.setZero();
}

void LoopCore::restoreSimulatedPlant(const ExperimentSequencer& experiment) {
  // Payload and friction steps are the experiment's: the simulated crane gets its own
  // configuration back when the experiment ends, however it ends.
  if (!experiment.finished() || !plant_changed_ || simulated_ == nullptr) return;
  simulated_->restoreConfiguredPlant();
  if (ghost_) ghost_->crane().restoreConfiguredPlant();
  plant_changed_ = false;
}

void LoopCore::selectController(const ControllerSettings& settings, double t_s) {
  if (!(settings == settings_)) switchController(settings, t_s);
}

double LoopCore::planMove(const Vec2& target, const TrajectoryConfig& trajectory, double t_s) {
  setpoint_ = target;
  reference_ = ReferenceGenerator(trajectory);
  reference_.plan(t_s, actuated(estimate_.q), setpoint_);
  return reference_.endTime();
}

void LoopCore::pushPayload(Coord axis, double rate_rad_s) {
  // Both cranes take it at their next advance, in the same step.
  if (simulated_ != nullptr) simulated_->requestSwingImpulse(axis, rate_rad_s);
  if (ghost_) ghost_->push(axis, rate_rad_s);
}

void LoopCore::setPayloadMassScale(double scale) {
  if (simulated_ == nullptr) return;
  simulated_->setPayloadMassScale(scale);
  if (ghost_) ghost_->crane().setPayloadMassScale(scale);
  plant_changed_ = true;
}

void LoopCore::setFriction(bool on) {
  if (simulated_ == nullptr) return;
  simulated_->setFriction(on);
  if (ghost_) ghost_->crane().setFriction(on);
  plant_changed_ = true;
}

void LoopCore::requestSwingImpulse(Coord axis, double delta_rad_per_s) {
  if (axis == kAlpha) push_alpha_.fetch_add(delta_rad_per_s, std::memory_order_relaxed);
  if (axis == kBeta) push_beta_.fetch_add(delta_rad_per_s, std::memory_order_relaxed);
}

void LoopCore::forwardPushes() {
  // Taken here, before the read, so that the simulator (in its read) and the ghost (in its
  // advance) apply a push posted from another thread in the same step.
  if (push_alpha_.load(std::memory_order_relaxed) != 0.0)
    pushPayload(kAlpha, push_alpha_.exchange(0.0, std::memory_order_relaxed));
  if (push_beta_.load(std::memory_order_relaxed) != 0.0)
    pushPayload(kBeta, push_beta_.exchange(0.0, std::memory_order_relaxed));
}

void LoopCore::controlGhost(double t_s) {
  if (ghost_ == nullptr) return;
  ghost_->control(t_s, reference_, controlling(), mode_ == Mode::kStopping ? rampFactor(t_s) : 1.0);
  ghost_->fill(&sample_);
}

LoopState LoopCore::state() const {
  const FaultCode latched = supervisor_.latched();
  if (latched == FaultCode::kEmergencyStop) return LoopState::kEstopped;
  if (latched != FaultCode::kNone) return LoopState::kFault;
  switch (mode_) {
    case Mode::kRunning:
      return LoopState::kRunning;
    case Mode::kStopping:
      return LoopState::kStopping;
    case Mode::kIdle:
      break;
  }
  return LoopState::kIdle;
}

void LoopCore::fillStatus(LoopStatus* status) const {
  status->state = state();
  status->fault = supervisor_.latched();
  std::memcpy(status->fault_detail, fault_detail_, sizeof fault_detail_);
  status->controller = settings_.controller;
  status->parameter_version = parameter_version_;
  status->travel_inhibited = inhibited_;
}

}  // namespace cranelab
