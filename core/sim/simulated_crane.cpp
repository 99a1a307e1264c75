#include "sim/simulated_crane.h"

#include <algorithm>
#include <cmath>

#include "runtime/hardware_interface.h"
#include "sim/closed_loop_step.h"

namespace cranelab {

CraneParameters SimulatedCrane::simulatedParameters(const SimulatedCraneConfig& config) {
  CraneParameters p = config.params;
  p.payload_mass_kg *= config.payload_mass_scale;
  p.payload_inertia_kgm2 *= config.payload_mass_scale;
  return p;
}

std::string SimulatedCrane::configProblem(const SimulatedCraneConfig& config) {
  if (!(config.payload_mass_scale > 0.0)) return "payload mass scale must be > 0";
  if (!(config.max_step_s > 0.0)) return "max_step_s must be > 0";
  return {};
}

SimulatedCrane::SimulatedCrane(const SimulatedCraneConfig& config)
    : config_(config),
      configured_(config),
      plant_(PlantConfig{config.model, config.friction, ActuatorMode::kPwm},
             simulatedParameters(config)),  // as rebuildPlant()
      sensors_(config.sensors),
      state_(config.initial) {
  sensors_.reset(state_.q);
}

void SimulatedCrane::reset() {
  state_ = config_.initial;
  sensors_.reset(state_.q);
  setDrivesEnabled(false);
  pending_alpha_rate_.store(0.0, std::memory_order_relaxed);
  pending_beta_rate_.store(0.0, std::memory_order_relaxed);
}

void SimulatedCrane::setDrivesEnabled(bool on) {
  drives_enabled_ = on;
  input_ = HeldInput{};  // on: from zero until the first duty; off: zero duty, shorted drive
}

void SimulatedCrane::setDuty(const Vec2& duty) {
  if (drives_enabled_) input_.duty = duty.cwiseMax(-1.0).cwiseMin(1.0);
}

void SimulatedCrane::advance(double dt_s) {
  if (!(dt_s > 0.0)) return;
  applyPendingImpulses();
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt_s / config_.max_step_s - 1e-9)));
  const double h = dt_s / substeps;
  if (co_controller_ != nullptr) {
    ClosedLoopState s{state_, co_z_};
    for (int i = 0; i < substeps; ++i)
      s = advanceClosedLoop(plant_, *co_controller_, *co_reference_, s, co_t_s_ + i * h, input_, h);
    state_ = s.x;
    co_z_ = s.z;
    co_t_s_ += dt_s;
  } else {
    for (int i = 0; i < substeps; ++i) state_ = plant_.step(state_, input_, h);
  }
  sensors_.sample(state_.q);
}

void SimulatedCrane::integrateControllerState(const Controller& controller,
                                              const ReferenceGenerator& reference,
                                              const ControllerStateVector& z, double t0_s) {
  co_controller_ = &controller;
  co_reference_ = &reference;
  co_z_ = z;
  co_t_s_ = t0_s;
}

bool SimulatedCrane::integratedControllerState(ControllerStateVector* z) const {
  if (co_controller_ == nullptr) return false;
  *z = co_z_;
  return true;
}

void SimulatedCrane::requestSwingImpulse(Coord axis, double delta_rad_per_s) {
  if (axis == kAlpha) pending_alpha_rate_.fetch_add(delta_rad_per_s, std::memory_order_relaxed);
  if (axis == kBeta) pending_beta_rate_.fetch_add(delta_rad_per_s, std::memory_order_relaxed);
}

void SimulatedCrane::setPayloadMassScale(double scale) {
  if (!(scale > 0.0)) return;
  config_.payload_mass_scale = scale;
  rebuildPlant();
}

void SimulatedCrane::setFriction(bool on) {
  config_.friction = on ? PlantConfig{}.friction : FrictionMode::kOff;
  rebuildPlant();
}

void SimulatedCrane::restoreConfiguredPlant() {
  if (config_.payload_mass_scale == configured_.payload_mass_scale &&
      config_.friction == configured_.friction)
    return;
  config_.payload_mass_scale = configured_.payload_mass_scale;
  config_.friction = configured_.friction;
  rebuildPlant();
}

void SimulatedCrane::rebuildPlant() {
  plant_ = Plant(PlantConfig{config_.model, config_.friction, ActuatorMode::kPwm},
                 simulatedParameters(config_));
}

void SimulatedCrane::applyPendingImpulses() {
  state_.qd[kAlpha] += pending_alpha_rate_.exchange(0.0, std::memory_order_relaxed);
  state_.qd[kBeta] += pending_beta_rate_.exchange(0.0, std::memory_order_relaxed);
}

std::uint32_t SimulatedCrane::limitSwitchFlags() const {
  std::uint32_t flags = 0;
  if (state_.q[kX] <= config_.x_limit_switch_m[0]) flags |= kLimitXMin;
  if (state_.q[kX] >= config_.x_limit_switch_m[1]) flags |= kLimitXMax;
  if (state_.q[kTheta] <= config_.theta_limit_switch_rad[0]) flags |= kLimitThetaMin;
  if (state_.q[kTheta] >= config_.theta_limit_switch_rad[1]) flags |= kLimitThetaMax;
  return flags;
}

}  // namespace cranelab
