#pragma once
// SMC (eq. 14) and ISMC (eq. 18) on the reformulated dynamics (eqs. 10-11).
// The control law (derived in docs/control.md) is the unique u_a giving
// s' = -K sat(s, eps) on the nominal model:
//   u_a = A^-1 [ M1^-1 (B1 + G1) + alpha M2^-1 (B2 + G2)
//                - l1 q_a' - l2 e_a - l3 q_u' - K sat(s, eps) ],
//   A   = M1^-1 - alpha M2^-1 M21 M11^-1      (SMC: no l2 e_a term).
// The controller is const; its only state, the integral of e_a, lives in a
// separate ControllerState that the caller integrates and resets.
// Along a trajectory q_d(t) (not only a set-point) the same derivation with
// e_a = q_a - q_d gives  -l1 (q_a' - q_d') + q_d''  in place of  -l1 q_a'
// (docs/control.md); for a set-point q_d' = q_d'' = 0 and the law is the one above.
#include <cmath>

#include "control/controller.h"
#include "control/gains.h"
#include "control/reference.h"
#include "dynamics/plant_model.h"

namespace cranelab {

struct ControllerConfig {
  ControllerType type = ControllerType::kIsmc;
  SlidingGains gains = defaultGains(ControllerType::kIsmc);
  double epsilon = 2.0;  ///< boundary layer of eq. (26); 0 means sgn
  /// ISMC only: start the integral so that s(0) = 0 (Utkin & Shi's reaching-free form).
  bool reaching_free = false;
  /// ISMC only: conditional integration (integralRate()): no wind-up of s beyond the layer.
  bool conditional_integration = true;
};

struct ControllerState {
  Vec2 integral_error = Vec2::Zero();  ///< int_0^t e_a dt, [m s, rad s]
};

struct ControlResult {
  ControlStatus status = ControlStatus::kOk;
  Vec2 force = Vec2::Zero();    ///< u_a = [F_x (N), F_theta (N m)]
  Vec2 surface = Vec2::Zero();  ///< s
  bool ok() const { return status == ControlStatus::kOk; }
};

class SlidingModeController {
 public:
  SlidingModeController(const PlantModel& nominal, const ControllerConfig& config)
      : nominal_(nominal), config_(config) {}

  /// Control for the state x, reference q_d(t) and controller state z.
  ControlResult compute(const CraneState& x, const Reference& r, const ControllerState& z) const;
  /// Sliding variable s for the state (eq. 14 or 18).
  Vec2 surface(const CraneState& x, const Reference& r, const ControllerState& z) const;
  /// Controller state at the start of a run: zero, or s(0) = 0 for the reaching-free form.
  ControllerState initialState(const CraneState& x0, const Reference& r) const;
  /// Time derivative of the controller state: d/dt int(e_a) = e_a.
  static Vec2 stateRate(const CraneState& x, const Reference& r) {
    return actuated(x.q) - r.position;
  }
  /// The rate the integral is advanced with: stateRate(), except that with
  /// conditional_integration (and eps > 0) entry i is held at 0 while s_i is outside the
  /// boundary layer (|s_i| >= eps) and e_i would drive it further out. There sat(s_i) = +-1:
  /// the integral has no effect on the force, integrating on only winds s up, and once the
  /// error turns round s must first come back through (|s_i| - eps) at l2 |e_i| per second
  /// before the force changes at all (docs/control.md, "The integral state").
  Vec2 integralRate(const CraneState& x, const Reference& r, const ControllerState& z) const;

  // The same for a set-point q_d (zero velocity and acceleration).
  ControlResult compute(const CraneState& x, const Vec2& setpoint, const ControllerState& z) const {
    return compute(x, Reference::hold(setpoint), z);
  }
  Vec2 surface(const CraneState& x, const Vec2& setpoint, const ControllerState& z) const {
    return surface(x, Reference::hold(setpoint), z);
  }
  ControllerState initialState(const CraneState& x0, const Vec2& setpoint) const {
    return initialState(x0, Reference::hold(setpoint));
  }
  static Vec2 stateRate(const CraneState& x, const Vec2& setpoint) {
    return actuated(x.q) - setpoint;
  }

  const ControllerConfig& config() const { return config_; }
  const PlantModel& nominalModel() const { return nominal_; }

 private:
  bool usesIntegral() const { return config_.type == ControllerType::kIsmc; }
  const PlantModel& nominal_;
  ControllerConfig config_;
};

// Inline: the ISMC's state rate asks for both at each of a step's four RK4 stages, and the
// calls cost as much as their arithmetic.
inline Vec2 SlidingModeController::surface(const CraneState& x, const Reference& r,
                                           const ControllerState& z) const {
  const SlidingGains& g = config_.gains;
  const Vec2 e_a = actuated(x.q) - r.position;
  Vec2 s = (actuated(x.qd) - r.velocity) + g.lambda1.cwiseProduct(e_a) +
           g.alpha.cwiseProduct(unactuated(x.qd)) + g.lambda3.cwiseProduct(unactuated(x.q));
  if (usesIntegral()) s += g.lambda2.cwiseProduct(z.integral_error);
  return s;
}

inline Vec2 SlidingModeController::integralRate(const CraneState& x, const Reference& r,
                                                const ControllerState& z) const {
  Vec2 rate = stateRate(x, r);
  if (!usesIntegral() || !config_.conditional_integration || !(config_.epsilon > 0.0)) return rate;
  const Vec2 s = surface(x, r, z);
  for (int i = 0; i < 2; ++i)
    if (std::abs(s[i]) >= config_.epsilon && s[i] * config_.gains.lambda2[i] * rate[i] > 0.0)
      rate[i] = 0.0;
  return rate;
}

}  // namespace cranelab
