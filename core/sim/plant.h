#pragma once
// The simulated crane: a plant model, friction (off, eq. (1), or eq. (1) with a static
// hold at rest) and the drives.
// Used by the closed-loop simulation and by the simulator backend.
#include <memory>
#include <optional>

#include "dynamics/actuator.h"
#include "dynamics/friction.h"
#include "dynamics/plant_model.h"
#include "dynamics/stiction.h"
#include "sim/rk4.h"

namespace cranelab {

/// What the controller hands to the drives, held constant over one step.
struct HeldInput {
  Vec2 force = Vec2::Zero();  ///< ideal mode: applied as is
  Vec2 duty = Vec2::Zero();   ///< PWM mode: force = a U - b q_a'
};

struct PlantConfig {
  ModelKind model = ModelKind::kPaper;
  /// kStickSlip is the default (`--friction on`): the GUI's simulator needs the static
  /// hold; kCoulomb is the paper's eq. (1) as printed.
  FrictionMode friction = FrictionMode::kStickSlip;
  ActuatorMode actuator = ActuatorMode::kIdeal;
};

class Plant {
 public:
  Plant(const PlantConfig& config, const CraneParameters& params);

  /// Generalised force [F_x, F_theta] the drives apply at actuated velocity qd_a.
  Vec2 appliedForce(const HeldInput& in, const Vec2& qd_a) const;
  /// q'' at the state under the held input; the `stuck` axes are held at rest.
  Vec4 acceleration(const CraneState& x, const HeldInput& in, const StuckAxes& stuck = {}) const;
  /// Duty and force to hold for a controller demand at the current state.
  HeldInput holdDemand(const Vec2& demand, const CraneState& x) const;
  /// Advance the mechanical state by one RK4 step of h seconds under the configured
  /// friction (with kStickSlip, a step may hold an actuated axis at rest).
  CraneState step(const CraneState& x, const HeldInput& in, double h) const;
  /// The same step for y = [q; q'; z], where z holds N - 8 states integrated with the
  /// plant in the same RK4 step (e.g. the ISMC integral): z' = extra_rate(tau, state, z)
  /// at each RK4 stage, tau = the stage's time from the step's start (0, h/2, h).
  template <int N, typename ExtraRate>
  Eigen::Matrix<double, N, 1> stepWith(const Eigen::Matrix<double, N, 1>& y, const HeldInput& in,
                                       double h, const ExtraRate& extra_rate) const;

  const PlantModel& model() const { return *model_; }
  const Actuators& actuators() const { return actuators_; }
  const PlantConfig& config() const { return config_; }

 private:
  /// Actuated axes that static friction holds over a step of h seconds from `start`
  /// (where the plant, nothing held, accelerates at `start_acceleration`), given where the
  /// step ends without holding (`free_end`; null when both axes are candidates from the
  /// start). Candidates are the axes at rest, those whose velocity changed sign, and those
  /// that the deceleration at the start would stop within the step (RK4's stages straddle
  /// the stop and can end with the wrong sign of velocity). A candidate is held if its
  /// holding force is at most mu. When some axis is held, `held_acceleration` is q'' at the
  /// start with those axes held (at rest): the held step's first RK4 stage.
  /// None unless the friction mode is kStickSlip: eq. (1) alone has no static hold.
  StuckAxes stuckAxes(const CraneState& start, const Vec4& start_acceleration,
                      const CraneState* free_end, const HeldInput& in, double h,
                      Vec4* held_acceleration) const;
  /// Whether axis i is a candidate whatever the free step does: at rest at the start, or
  /// stopped within the step by the deceleration at the start (kStickSlip only).
  /// Both actuated axes exactly at rest under kStickSlip: both are candidates to hold.
  bool restsAtStart(const CraneState& start) const {
    return config_.friction == FrictionMode::kStickSlip && start.qd[kX] == 0.0 &&
           start.qd[kTheta] == 0.0;
  }
  bool candidateFromTheStart(const CraneState& start, const Vec4& start_acceleration, int i,
                             double h) const;
  /// acceleration() when at most one axis is held.
  Vec4 accelerationNotBothHeld(const CraneState& x, const HeldInput& in,
                               const StuckAxes& stuck) const;

  PlantConfig config_;
  std::unique_ptr<PlantModel> model_;
  Actuators actuators_;
};

// Inline: the stages of a crane at rest (most of a long run) are the first branch.
inline Vec4 Plant::acceleration(const CraneState& x, const HeldInput& in,
                                const StuckAxes& stuck) const {
  // Both axes held: the input acts on the held rows only, which the constraint replaces.
  if (stuck.held[0] && stuck.held[1]) return bothHeldAcceleration(*model_, x.q, x.qd);
  return accelerationNotBothHeld(x, in, stuck);
}

template <int N, typename ExtraRate>
Eigen::Matrix<double, N, 1> Plant::stepWith(const Eigen::Matrix<double, N, 1>& y,
                                            const HeldInput& in, double h,
                                            const ExtraRate& extra_rate) const {
  using VecN = Eigen::Matrix<double, N, 1>;
  auto state = [](const VecN& v) {
    return CraneState{v.template head<4>(), v.template segment<4>(4)};
  };
  // y' at a stage whose q'' is known.
  auto rates = [&](double tau, const VecN& v, const Vec4& qdd) {
    const CraneState s = state(v);
    VecN dy;
    dy.template head<4>() = s.qd;
    dy.template segment<4>(4) = qdd;
    if constexpr (N > 8)
      dy.template tail<N - 8>() = extra_rate(tau, s, v.template tail<N - 8>().eval());
    return dy;
  };
  auto derivative = [&](const StuckAxes& stuck) {
    return [&, stuck](double tau, const VecN& v) {
      return rates(tau, v, acceleration(state(v), in, stuck));
    };
  };
  const auto unheld = derivative({});
  // The held step: the held axes start at rest and stay there; stuckAxes' last check was
  // this held plant at this state, so its q'' is the first stage.
  auto held_step = [&](const StuckAxes& stuck, const Vec4& held_a0) {
    VecN at_rest = y;
    for (int i = 0; i < 2; ++i)
      if (stuck.held[i]) at_rest[4 + i] = 0.0;
    return rk4Step<N>(derivative(stuck), 0.0, at_rest, h, rates(0.0, at_rest, held_a0)).eval();
  };
  Vec4 held_a0;
  // A crane at rest (most of a long run) is decided by the hold alone: both axes are
  // candidates whatever the acceleration at the start, so the free step's first stage is
  // evaluated only if neither holds. The same steps as below, one evaluation fewer.
  if (restsAtStart(state(y))) {
    const StuckAxes stuck = stuckAxes(state(y), Vec4::Zero(), nullptr, in, h, &held_a0);
    return stuck.any() ? held_step(stuck, held_a0) : rk4Step<N>(unheld, 0.0, y, h).eval();
  }
  // The free step's first stage holds the acceleration at the start, which stuckAxes needs
  // too: evaluated once (it was a fifth of a step's dynamics).
  const VecN k1 = unheld(0.0, y);
  const Vec4 a0 = k1.template segment<4>(4);
  // When both axes are candidates from the start (a crane at rest), the free step decides
  // nothing: it is taken only if neither axis holds. At rest that halves a step's dynamics.
  const bool start_decides =
      candidateFromTheStart(state(y), a0, 0, h) && candidateFromTheStart(state(y), a0, 1, h);
  std::optional<VecN> free_end;
  std::optional<CraneState> free_state;
  if (!start_decides) {
    free_end = rk4Step<N>(unheld, 0.0, y, h, k1).eval();
    free_state = state(*free_end);
  }
  const StuckAxes stuck =
      stuckAxes(state(y), a0, free_state ? &*free_state : nullptr, in, h, &held_a0);
  if (!stuck.any()) return free_end ? *free_end : rk4Step<N>(unheld, 0.0, y, h, k1).eval();
  return held_step(stuck, held_a0);
}

}  // namespace cranelab
