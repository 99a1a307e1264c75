#include "runtime/state_estimator.h"

#include <cmath>

namespace cranelab {

StateEstimator::StateEstimator(const EstimatorConfig& config) : config_(config) {}

void StateEstimator::reset(const Vec4& q) {
  position_ = q;
  estimate_.q = q;
  estimate_.qd.setZero();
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
  estimate_.q = q;
  return estimate_;
}

const CraneState& StateEstimator::predict(double dt) {
  if (dt > 0.0) position_ += dt * estimate_.qd;
  estimate_.q = position_;
  return estimate_;
}

}  // namespace cranelab
