#include "runtime/parameter_exchange.h"

#include <cmath>

namespace cranelab {

const char* validateRuntimeParameters(const RuntimeParameters& p) {
  if (const char* gains = validateGains(p.controller.gains); gains[0] != '\0') return gains;
  if (!(std::isfinite(p.controller.epsilon) && p.controller.epsilon >= 0.0))
    return "epsilon must be a finite number >= 0";
  if (!p.setpoint.allFinite()) return "the set-points must be finite";
  const SafetyLimits& l = p.limits;
  if (!(l.x_min_m < l.x_max_m)) return "the x travel limits must satisfy x_min < x_max";
  if (!(l.theta_min_rad < l.theta_max_rad))
    return "the theta travel limits must satisfy theta_min < theta_max";
  if (!(l.swing_limit_rad > 0.0)) return "the swing limit must be > 0";
  if (!(l.sensor_timeout_s > 0.0)) return "the sensor timeout must be > 0";
  return "";
}

}  // namespace cranelab
