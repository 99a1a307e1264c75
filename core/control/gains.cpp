#include "control/gains.h"

namespace cranelab {

bool parseControllerType(std::string_view text, ControllerType* out) {
  if (text == "smc") {
    *out = ControllerType::kSmc;
    return true;
  }
  if (text == "ismc") {
    *out = ControllerType::kIsmc;
    return true;
  }
  return false;
}

std::string_view controllerTypeName(ControllerType type) {
  return type == ControllerType::kSmc ? "smc" : "ismc";
}

SlidingGains defaultGains(ControllerType type) {
  SlidingGains g;
  g.lambda1 = {4.0, 0.6};
  g.lambda3 = {0.55, 0.18};
  g.alpha = {0.55, 1.0};
  if (type == ControllerType::kIsmc) {
    g.lambda2 = {6.26, 2.32};
    g.K = {0.0425, 0.1153};
  } else {
    g.lambda2 = {6.26, 2.32};  // unused by SMC; kept so one file format serves both
    g.K = {4.1, 10.2};
  }
  return g;
}

const char* validateGains(const SlidingGains& g) {
  auto ok = [](const Vec2& v) { return v.allFinite() && (v.array() >= 0.0).all(); };
  if (!ok(g.lambda1)) return "lambda1 must be two finite numbers >= 0";
  if (!ok(g.lambda2)) return "lambda2 must be two finite numbers >= 0";
  if (!ok(g.lambda3)) return "lambda3 must be two finite numbers >= 0";
  if (!ok(g.alpha)) return "alpha must be two finite numbers >= 0";
  if (!ok(g.K)) return "K must be two finite numbers >= 0";
  return "";
}

}  // namespace cranelab
