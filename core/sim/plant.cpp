#include "sim/plant.h"

#include <cmath>

#include "dynamics/forward_dynamics.h"
#include "dynamics/friction.h"

namespace cranelab {

Plant::Plant(const PlantConfig& config, const CraneParameters& params)
    : config_(config), model_(makePlantModel(config.model, params)), actuators_(params) {}

Vec2 Plant::appliedForce(const HeldInput& in, const Vec2& qd_a) const {
  if (config_.actuator == ActuatorMode::kIdeal) return in.force;
  return actuators_.forceFor(in.duty, qd_a);
}

Vec4 Plant::accelerationNotBothHeld(const CraneState& x, const HeldInput& in,
                                    const StuckAxes& stuck) const {
  const Vec2 u = appliedForce(in, actuated(x.qd));
  if (!stuck.any())
    return forwardDynamics(*model_, x.q, x.qd, u, config_.friction != FrictionMode::kOff);
  return heldForwardDynamics(*model_, x.q, x.qd, u, stuck).qdd;
}

bool Plant::candidateFromTheStart(const CraneState& start, const Vec4& start_acceleration, int i,
                                  double h) const {
  if (config_.friction != FrictionMode::kStickSlip) return false;
  const double v = start.qd[i], a0 = start_acceleration[i];
  const bool stops_within_step = sgn(a0) == -sgn(v) && std::abs(v) <= std::abs(a0) * h;
  return v == 0.0 || stops_within_step;
}

StuckAxes Plant::stuckAxes(const CraneState& start, const Vec4& start_acceleration,
                           const CraneState* free_end, const HeldInput& in, double h,
                           Vec4* held_acceleration) const {
  StuckAxes stuck;
  if (config_.friction != FrictionMode::kStickSlip) return stuck;
  for (int i = 0; i < 2; ++i)
    stuck.held[i] = candidateFromTheStart(start, start_acceleration, i, h) ||
                    (free_end != nullptr && sgn(free_end->qd[i]) != sgn(start.qd[i]));
  // Hold every candidate whose holding force is within mu; if one exceeds it, release
  // the one that exceeds it most (it slips) and ask again for the other.
  while (stuck.any()) {
    CraneState rest = start;
    for (int i = 0; i < 2; ++i)
      if (stuck.held[i]) rest.qd[i] = 0.0;
    const Vec2 u = appliedForce(in, actuated(rest.qd));
    Vec2 hold;                             // |holding force| of each axis
    if (stuck.held[0] && stuck.held[1]) {  // a crane at rest: most steps of a long run
      const BothHeldCheck both = bothHeldCheck(*model_, rest.q, rest.qd, u);
      hold = both.holding_magnitude;
      *held_acceleration = both.qdd;
    } else {
      const HeldDynamics held = heldForwardDynamics(*model_, rest.q, rest.qd, u, stuck);
      hold = held.holding_force.cwiseAbs();
      *held_acceleration = held.qdd;
    }
    int worst = -1;
    double worst_ratio = 1.0;
    for (int i = 0; i < 2; ++i) {
      const double ratio = hold[i] / coulombLevel(model_->parameters(), i);
      if (stuck.held[i] && ratio > worst_ratio) worst = i, worst_ratio = ratio;
    }
    if (worst < 0) break;
    stuck.held[worst] = false;
  }
  return stuck;
}

HeldInput Plant::holdDemand(const Vec2& demand, const CraneState& x) const {
  HeldInput in;
  in.duty = actuators_.dutyFor(demand, actuated(x.qd));
  in.force = config_.actuator == ActuatorMode::kIdeal ? demand : appliedForce(in, actuated(x.qd));
  return in;
}

CraneState Plant::step(const CraneState& x, const HeldInput& in, double h) const {
  Eigen::Matrix<double, 8, 1> y;
  y << x.q, x.qd;
  const Eigen::Matrix<double, 8, 1> next =
      stepWith<8>(y, in, h, [](double, const CraneState&, const Eigen::Matrix<double, 0, 1>&) {
        return Eigen::Matrix<double, 0, 1>();
      });
  return {next.head<4>(), next.tail<4>()};
}

}  // namespace cranelab
