#include "sim/closed_loop_simulation.h"

#include <cmath>
#include <cstdio>


namespace cranelab {
namespace {
using Vec10 = Eigen::Matrix<double, 10, 1>;

std::string degrees(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f deg", rad * 180.0 / M_PI);
  return buf;
}
}  // namespace

ClosedLoopSimulation::ClosedLoopSimulation(const SimulationConfig& config)
    : config_(config),
      plant_(config.plant, config.params),
      nominal_(makePlantModel(config.nominal_model, config.params)),
      controller_(*nominal_, config.controller) {}

std::string ClosedLoopSimulation::stateProblem(const CraneState& x) const {
  if (!x.q.allFinite() || !x.qd.allFinite()) return "state became non-finite (simulation diverged)";
  const double lim = config_.swing_limit_rad;
  if (std::abs(x.q[kAlpha]) >= lim)
    return "swing angle alpha reached " + degrees(x.q[kAlpha]) + " (limit " + degrees(lim) + ")";
  if (std::abs(x.q[kBeta]) >= lim)
    return "swing angle beta reached " + degrees(x.q[kBeta]) + " (limit " + degrees(lim) + ")";
  return {};
}

CraneState ClosedLoopSimulation::advance(const CraneState& x, ControllerState* z,
                                         const HeldInput& in) const {
  const Vec2 setpoint = config_.setpoint;
  Vec10 y;
  y << x.q, x.qd, z->integral_error;
  const Vec10 next = plant_.stepWith<10>(y, in, config_.dt_s, [&](const CraneState& s) {
    return SlidingModeController::stateRate(s, setpoint);
  });
  z->integral_error = next.tail<2>();
  return {next.segment<4>(0), next.segment<4>(4)};
}

SimulationOutcome ClosedLoopSimulation::run(const std::function<void(const Sample&)>& on_sample) {
  SimulationOutcome out;
  const long n_steps = std::lround(config_.duration_s / config_.dt_s);
  CraneState x = config_.initial;
  ControllerState z = controller_.initialState(x, config_.setpoint);
  for (long k = 0;; ++k) {
    const double t = k * config_.dt_s;
    out.t_end_s = t;
    out.steps = k;
    if (std::string problem = stateProblem(x); !problem.empty()) {
      out.reason = x.q.allFinite() && x.qd.allFinite() ? StopReason::kSwingLimit
                                                       : StopReason::kNonFiniteState;
      out.message = problem + " at t = " + std::to_string(t) + " s";
      return out;
    }
    const ControlResult u = controller_.compute(x, config_.setpoint, z);
    if (!u.ok()) {
      out.reason = StopReason::kControlError;
      out.message =
          std::string(controlStatusMessage(u.status)) + " at t = " + std::to_string(t) + " s";
      return out;
    }
    const HeldInput in = plant_.holdDemand(u.force, x);
    if (on_sample) on_sample({t, x, plant_.appliedForce(in, actuated(x.qd)), in.duty, u.surface});
    if (k == n_steps) return out;
    x = advance(x, &z, in);
  }
}

}  // namespace cranelab
