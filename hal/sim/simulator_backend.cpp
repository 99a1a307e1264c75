#include "sim/simulator_backend.h"

#include <algorithm>
#include <cmath>

namespace cranelab {
namespace {
PlantConfig plantConfig(const SimulatorConfig& config, ActuatorMode mode) {
  return {config.model, config.friction, mode};
}
}  // namespace

CraneParameters SimulatorBackend::simulatedParameters(const SimulatorConfig& config) {
  CraneParameters p = config.params;
  p.payload_mass_kg *= config.payload_mass_scale;
  p.payload_inertia_kgm2 *= config.payload_mass_scale;
  return p;
}

SimulatorBackend::SimulatorBackend(const SimulatorConfig& config)
    : config_(config),
      driven_(plantConfig(config, ActuatorMode::kPwm), simulatedParameters(config)),
      coasting_(plantConfig(config, ActuatorMode::kIdeal), simulatedParameters(config)),
      sensors_(config.sensors),
      state_(config.initial) {}

HwResult SimulatorBackend::configure() {
  if (!(config_.payload_mass_scale > 0.0)) return HwResult::error("payload mass scale must be > 0");
  if (!(config_.max_step_s > 0.0)) return HwResult::error("max_step_s must be > 0");
  state_ = config_.initial;
  sensors_.reset(state_.q);
  plant_t_ = 0.0;
  held_duty_.setZero();
  active_ = false;
  sequence_ = 0;
  return HwResult::okay();
}

HwResult SimulatorBackend::activate() {
  held_duty_.setZero();  // the drives start from zero until the first write
  active_ = true;
  return HwResult::okay();
}

HwResult SimulatorBackend::deactivate() {
  active_ = false;
  return HwResult::okay();
}

HwResult SimulatorBackend::cleanup() {
  active_ = false;
  return HwResult::okay();
}

HwResult SimulatorBackend::read(double t, double, SensorFrame* out) {
  advanceTo(t);
  if (!state_.q.allFinite() || !state_.qd.allFinite())
    return HwResult::error("simulated state became non-finite (the simulation diverged)");
  out->q = config_.ideal_sensing ? state_.q : sensors_.reported();
  out->flags = limitSwitchFlags();
  out->device_time_us = static_cast<std::uint64_t>(std::llround(std::max(t, 0.0) * 1e6));
  out->sequence = ++sequence_;
  out->fresh = true;  // lock-step: every step has a new frame
  return HwResult::okay();
}

HwResult SimulatorBackend::write(double t, double, const ActuatorCommand& command) {
  advanceTo(t);  // the previous duty drove the crane until now
  held_duty_ = command.duty.cwiseMax(-1.0).cwiseMin(1.0);
  return HwResult::okay();
}

void SimulatorBackend::advanceTo(double t) {
  if (!(t >= plant_t_)) {  // a new loop clock (or NaN): the crane continues from here
    if (std::isfinite(t)) plant_t_ = t;
    return;
  }
  const double dt = t - plant_t_;
  if (dt <= 0.0) return;
  applyPendingImpulses();
  HeldInput input;  // coasting: zero force in ideal mode
  if (active_) input.duty = held_duty_;
  const Plant& plant = active_ ? driven_ : coasting_;
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt / config_.max_step_s - 1e-9)));
  for (int i = 0; i < substeps; ++i) state_ = plant.step(state_, input, dt / substeps);
  plant_t_ = t;
  sensors_.sample(state_.q);
}

void SimulatorBackend::requestSwingImpulse(Coord axis, double delta_rad_per_s) {
  if (axis == kAlpha) pending_alpha_rate_.fetch_add(delta_rad_per_s, std::memory_order_relaxed);
  if (axis == kBeta) pending_beta_rate_.fetch_add(delta_rad_per_s, std::memory_order_relaxed);
}

void SimulatorBackend::applyPendingImpulses() {
  state_.qd[kAlpha] += pending_alpha_rate_.exchange(0.0, std::memory_order_relaxed);
  state_.qd[kBeta] += pending_beta_rate_.exchange(0.0, std::memory_order_relaxed);
}

std::uint32_t SimulatorBackend::limitSwitchFlags() const {
  std::uint32_t flags = 0;
  if (state_.q[kX] <= config_.x_limit_switch_m[0]) flags |= kLimitXMin;
  if (state_.q[kX] >= config_.x_limit_switch_m[1]) flags |= kLimitXMax;
  if (state_.q[kTheta] <= config_.theta_limit_switch_rad[0]) flags |= kLimitThetaMin;
  if (state_.q[kTheta] >= config_.theta_limit_switch_rad[1]) flags |= kLimitThetaMax;
  return flags;
}

}  // namespace cranelab
