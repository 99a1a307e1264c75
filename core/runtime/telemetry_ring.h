#pragma once
// One telemetry sample per loop step (or per N steps), handed from the loop to a
// single consumer (recorder, plot) through a lock-free SPSC ring.
#include <cstdint>

#include "control/controller.h"
#include "dynamics/types.h"
#include "runtime/fault.h"
#include "runtime/loop_status.h"
#include "runtime/spsc_ring.h"

namespace cranelab {

struct TelemetrySample {
  double t_s = 0.0;
  std::uint64_t step = 0;
  Vec4 q = Vec4::Zero();          ///< positions the controller used [m, rad, rad, rad]
  Vec4 qd = Vec4::Zero();         ///< estimated (or true, with a velocity source) velocities
  Vec2 setpoint = Vec2::Zero();   ///< the move's target [x_d m, theta_d rad]
  Vec2 reference = Vec2::Zero();  ///< where the reference is now, q_d(t) (= setpoint for a step)
  Vec2 reference_velocity = Vec2::Zero();  ///< q_d'(t) [m/s, rad/s] (zero for a step)
  Vec2 force = Vec2::Zero();               ///< controller demand [F_x N, F_theta N m]
  Vec2 duty = Vec2::Zero();  ///< written PWM duty [U_x, U_theta] after the safety checks
  /// The controller's diagnostic signals, named by its ControllerInfo (SMC/ISMC: s_1, s_2).
  Diagnostics diagnostics = Diagnostics::Zero();
  float loop_period_us = 0.0f;  ///< wake-up to wake-up of this step
  /// A measured state: the last fresh sensor frame is at most one sensor timeout old (and
  /// one has arrived). False: q and qd are held, not measured; plots, the 3D view, metrics
  /// and recordings must not present them as measured.
  bool fresh = false;
  FaultCode fault = FaultCode::kNone;
  ControllerId controller = 0;  ///< index in controllerRegistry()
  LoopState state = LoopState::kIdle;
  // The ghost crane (ghost_run.h), on the simulator only; the rest is zero while it is off.
  bool ghost_on = false;       ///< the ghost is switched on: its fields below are its own
  bool ghost_stopped = false;  ///< it diverged (or its law failed): stopped, pose held
  ControllerId ghost_controller = 0;
  Vec4 ghost_q = Vec4::Zero();      ///< its true positions [m, rad, rad, rad]
  Vec2 ghost_force = Vec2::Zero();  ///< its controller's demand [F_x N, F_theta N m]
};

using TelemetryRing = SpscRing<TelemetrySample>;

}  // namespace cranelab
