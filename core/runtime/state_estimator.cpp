#include "runtime/state_estimator.h"

#include <algorithm>
#include <cmath>

namespace cranelab {

StateEstimator::StateEstimator(const EstimatorConfig& config) : config_(config) {
  for (int i = 0; i < 4; ++i) slow_dwell_s_[i] = M_E / (2.0 * M_PI * config_.bandwidth_hz[i]);
}

void StateEstimator::reset(const Vec4& q) {
  position_ = q;
  estimate_.q = q;
  estimate_.qd.setZero();
  last_reading_ = q;
  dwell_s_.setZero();
  last_step_sign_.setZero();
}

void StateEstimator::prepareGains(double dt) {
  if (dt == gains_dt_) return;  // exp() only when the step length changes (e.g. after an overrun)
  gains_dt_ = dt;
  for (int i = 0; i < 4; ++i) {
    const double p = std::exp(-2.0 * M_PI * config_.bandwidth_hz[i] * dt);
    position_gain_[i] = 1.0 - p * p;
    velocity_gain_[i] = (1.0 - p) * (1.0 - p) / dt;
  }
}

const CraneState& StateEstimator::update(const Vec4& q, double dt) {
  if (dt <= 0.0) {  // a repeated time stamp carries no velocity information
    position_ = q;
    estimate_.q = q;
    return estimate_;
  }
  prepareGains(dt);
  const Vec4 predicted = position_ + dt * estimate_.qd;
  const Vec4 residual = q - predicted;
  position_ = predicted + position_gain_.cwiseProduct(residual);
  estimate_.qd += velocity_gain_.cwiseProduct(residual);
  for (int i = 0; i < 4; ++i)
    if (config_.count_size[i] > 0.0) applyCountInterval(i, q[i], dt);
  estimate_.q = q;
  return estimate_;
}

void StateEstimator::applyCountInterval(int axis, double reading, double dt) {
  const double count = config_.count_size[axis];
  double& v = estimate_.qd[axis];
  dwell_s_[axis] += dt;
  const double change = reading - last_reading_[axis];
  const bool slow = dwell_s_[axis] > slow_dwell_s_[axis];
  if (change == 0.0) {
    // Still on the same count after the observer's time constant: the axis cannot
    // be moving faster than one count per dwell.
    if (slow) v = std::clamp(v, -count / dwell_s_[axis], count / dwell_s_[axis]);
    return;
  }
  const bool one_count = std::abs(std::abs(change) - count) < 0.5 * count;
  // A reversal within one count says nothing about the speed: keep the observer's.
  const bool same_way =
      last_step_sign_[axis] == 0.0 || (change > 0.0) == (last_step_sign_[axis] > 0.0);
  if (slow && one_count && same_way) {
    v = change / dwell_s_[axis];
    position_[axis] = reading;
  }
  last_step_sign_[axis] = change > 0.0 ? 1.0 : -1.0;
  last_reading_[axis] = reading;
  dwell_s_[axis] = 0.0;
}

const CraneState& StateEstimator::predict(double dt) {
  if (dt > 0.0) position_ += dt * estimate_.qd;
  if (dt > 0.0) dwell_s_ += Vec4::Constant(dt);  // the reading is as old as this
  estimate_.q = position_;
  return estimate_;
}

}  // namespace cranelab
