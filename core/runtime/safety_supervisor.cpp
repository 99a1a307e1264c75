#include "runtime/safety_supervisor.h"

#include <algorithm>

namespace cranelab {
namespace {
constexpr std::uint32_t kLimitSwitches = kLimitXMin | kLimitXMax | kLimitThetaMin | kLimitThetaMax;
// Loop times are multiples of the period in floating point: compare with a margin
// well below any period so that exactly 20 ms of silence counts as 20 ms.
constexpr double kTimeMargin_s = 1e-9;

/// Cuts the duty u towards the outside when the position is at or beyond a limit.
double limitAxis(double position, double lo, double hi, double u, std::uint8_t below_bit,
                 std::uint8_t above_bit, std::uint8_t* inhibited) {
  if (position <= lo && u < 0.0) {
    *inhibited |= below_bit;
    return 0.0;
  }
  if (position >= hi && u > 0.0) {
    *inhibited |= above_bit;
    return 0.0;
  }
  return u;
}
}  // namespace

void SafetySupervisor::reset(double t_s) {
  tolerated_switches_ =
      latched_ == FaultCode::kLimitSwitch ? latched_switches_ & closed_switches_ : 0u;
  latched_ = FaultCode::kNone;
  last_check_t_s_ = t_s;
  silence_s_ = 0.0;
}

void SafetySupervisor::restart(double t_s) {
  latched_ = FaultCode::kNone;
  reset(t_s);
}

void SafetySupervisor::latch(FaultCode code) {
  if (latched_ == FaultCode::kNone) latched_ = code;
}

FaultCode SafetySupervisor::findFault(double t_s, const SensorFrame& frame, const Vec4& q,
                                      const Vec2& duty, bool drives_active) const {
  (void)t_s;
  if (silence_s_ >= limits_.sensor_timeout_s - kTimeMargin_s) return FaultCode::kSensorTimeout;
  if (frame.flags & kDeviceFault) return FaultCode::kDeviceFault;
  if (drives_active && (frame.flags & kDeviceWatchdog)) return FaultCode::kDeviceWatchdog;
  if (frame.flags & kLimitSwitches & ~tolerated_switches_) return FaultCode::kLimitSwitch;
  if (!q.allFinite()) return FaultCode::kNonFiniteMeasurement;
  const double swing = std::max(std::abs(q[kAlpha]), std::abs(q[kBeta]));
  if (swing > limits_.swing_limit_rad) return FaultCode::kSwingLimit;
  if (!duty.allFinite()) return FaultCode::kNonFiniteCommand;
  return FaultCode::kNone;
}

Vec2 SafetySupervisor::applyTravelLimits(const Vec4& q, const Vec2& duty,
                                         std::uint8_t* inhibited) const {
  const Vec2 u = duty.cwiseMax(-1.0).cwiseMin(1.0);  // PWM saturation to [-1, 1]
  return {limitAxis(q[kX], limits_.x_min_m, limits_.x_max_m, u[0], kInhibitXNegative,
                    kInhibitXPositive, inhibited),
          limitAxis(q[kTheta], limits_.theta_min_rad, limits_.theta_max_rad, u[1],
                    kInhibitThetaNegative, kInhibitThetaPositive, inhibited)};
}

Vec2 SafetySupervisor::applyToleratedSwitches(const Vec2& duty, std::uint8_t* inhibited) const {
  Vec2 u = duty;
  auto cut = [&](int axis, std::uint32_t flag, bool positive, std::uint8_t bit) {
    if ((tolerated_switches_ & flag) && (positive ? u[axis] > 0.0 : u[axis] < 0.0)) {
      u[axis] = 0.0;
      *inhibited |= bit;
    }
  };
  cut(0, kLimitXMin, false, kInhibitXNegative);
  cut(0, kLimitXMax, true, kInhibitXPositive);
  cut(1, kLimitThetaMin, false, kInhibitThetaNegative);
  cut(1, kLimitThetaMax, true, kInhibitThetaPositive);
  return u;
}

SafetyVerdict SafetySupervisor::check(double t_s, const SensorFrame& frame, const Vec4& q,
                                      const Vec2& duty, bool drives_active) {
  silence_s_ = frame.fresh ? 0.0 : silence_s_ + std::min(t_s - last_check_t_s_, period_s_);
  last_check_t_s_ = t_s;
  if (frame.fresh) {
    closed_switches_ = frame.flags & kLimitSwitches;
    tolerated_switches_ &= closed_switches_;  // one that opened is watched again
  }
  if (latched_ == FaultCode::kNone) {
    latch(findFault(t_s, frame, q, duty, drives_active));
    if (latched_ == FaultCode::kLimitSwitch) latched_switches_ = closed_switches_;
  }
  SafetyVerdict verdict;
  verdict.fault = latched_;
  if (latched_ == FaultCode::kNone)
    verdict.duty =
        applyToleratedSwitches(applyTravelLimits(q, duty, &verdict.inhibited), &verdict.inhibited);
  return verdict;
}

}  // namespace cranelab
