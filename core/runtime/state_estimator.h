#pragma once
// Velocities of all four coordinates from encoder positions: one alpha-beta
// observer (a position/velocity Luenberger observer for a double integrator)
// per axis. Per sample of length T, with measurement y:
//   predict  x- = x + T v
//   correct  r = y - x-,   x = x- + a r,   v = v + (b / T) r
// with a = 1 - p^2 and b = (1 - p)^2, p = exp(-w T): both observer poles at p,
// the exact discretisation of a critically damped pair at s = -w. From y to v
// this is a derivative behind a critically damped second-order low-pass,
//   v/y = w^2 s / (s + w)^2,   w = 2 pi f_c,
// so the velocity lags by 2 atan(f / f_c) and is attenuated by 1 / (1 + (f/f_c)^2).
//
// Default bandwidths f_c: 40 Hz for x and theta (fast drives; at 1 kHz the
// observer still settles in ~10 samples), 20 Hz for alpha and beta, whose
// swing is ~0.6 Hz: 3.4 deg of phase lag and 0.1 % attenuation there, while
// the noise from 1.5 mrad encoder steps is half that of a 40 Hz filter.
//
// The controller gets the measured position itself on a fresh frame (no lag)
// and the predicted position when a frame is missing.
//
// Slow motion (count-interval estimate): with a known encoder count c, a reading
// that changes by one count after dwelling D longer than e / w on the previous one
// means a speed of about c / D, while the observer alone would answer the step
// with a velocity pulse of about c w / e (0.9 mm/s for 10 um at 40 Hz). That pulse,
// times the drives' back-EMF compensation, is enough to break static friction and
// creep a resting trolley. So after such a dwell the velocity is set to c / D (unless
// the step reverses the previous one: a turn within one count says nothing about the
// speed), and while the reading dwells longer than e / w its magnitude is bounded by
// c / dwell. The loop fills the counts for x and theta only.
#include "dynamics/types.h"

namespace cranelab {

struct EstimatorConfig {
  Vec4 bandwidth_hz{40.0, 40.0, 20.0, 20.0};  ///< f_c per axis [x, theta, alpha, beta]
  /// One encoder count per axis [m, rad, rad, rad]; 0 = unknown or exact positions,
  /// then the axis uses the observer alone. The loop fills zeros from its backend.
  Vec4 count_size = Vec4::Zero();
};

class StateEstimator {
 public:
  explicit StateEstimator(const EstimatorConfig& config = {});

  /// Restart at rest at the positions q.
  void reset(const Vec4& q);
  /// A fresh frame with positions q, dt seconds after the previous step.
  const CraneState& update(const Vec4& q, double dt);
  /// No fresh frame this step: extrapolate the positions dt seconds ahead.
  const CraneState& predict(double dt);
  /// Positions and velocities as of the last update or prediction.
  const CraneState& estimate() const { return estimate_; }

 private:
  void prepareGains(double dt);
  /// The slow-motion correction of one axis after the observer's update.
  void applyCountInterval(int axis, double reading, double dt);

  EstimatorConfig config_;
  Vec4 position_ = Vec4::Zero();        ///< observer's position state x
  CraneState estimate_;                 ///< what the controller gets
  double gains_dt_ = -1.0;              ///< dt the gains below were computed for
  Vec4 position_gain_ = Vec4::Zero();   ///< a
  Vec4 velocity_gain_ = Vec4::Zero();   ///< b / T
  Vec4 slow_dwell_s_ = Vec4::Zero();    ///< e / w: beyond it a one-count step means slow motion
  Vec4 last_reading_ = Vec4::Zero();    ///< the reading the dwell is measured on
  Vec4 dwell_s_ = Vec4::Zero();         ///< time the reading has not changed
  Vec4 last_step_sign_ = Vec4::Zero();  ///< direction of the last count change; 0 = none yet
};

}  // namespace cranelab
