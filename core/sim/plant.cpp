#include "sim/plant.h"

#include "dynamics/forward_dynamics.h"
#include "sim/rk4.h"

namespace cranelab {

Plant::Plant(const PlantConfig& config, const CraneParameters& params)
    : config_(config), model_(makePlantModel(config.model, params)), actuators_(params) {}

Vec2 Plant::appliedForce(const HeldInput& in, const Vec2& qd_a) const {
  if (config_.actuator == ActuatorMode::kIdeal) return in.force;
  return actuators_.forceFor(in.duty, qd_a);
}

Vec4 Plant::acceleration(const CraneState& x, const HeldInput& in) const {
  return forwardDynamics(*model_, x.q, x.qd, appliedForce(in, actuated(x.qd)), config_.friction);
}

HeldInput Plant::holdDemand(const Vec2& demand, const CraneState& x) const {
  HeldInput in;
  in.duty = actuators_.dutyFor(demand, actuated(x.qd));
  in.force = config_.actuator == ActuatorMode::kIdeal ? demand : appliedForce(in, actuated(x.qd));
  return in;
}

CraneState Plant::step(const CraneState& x, const HeldInput& in, double h) const {
  using Vec8 = Eigen::Matrix<double, 8, 1>;
  auto f = [&](double, const Vec8& y) {
    const CraneState s{y.head<4>(), y.tail<4>()};
    Vec8 dy;
    dy << s.qd, acceleration(s, in);
    return dy;
  };
  Vec8 y;
  y << x.q, x.qd;
  const Vec8 next = rk4Step<8>(f, 0.0, y, h);
  return {next.head<4>(), next.tail<4>()};
}

}  // namespace cranelab
