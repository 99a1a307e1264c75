#pragma once
// Gains of the sliding surfaces, one value per actuated axis [x, theta].
// ISMC (eq. 18): s = e_a' + l1 e_a + l2 int(e_a) + alpha e_u' + l3 e_u.
// SMC  (eq. 14): s = e_a' + l1 e_a + alpha e_u' + l3 e_u  (the paper prints the
// swing gain as lambda2; it plays eq. 18's lambda3, so SMC ignores lambda2).
#include <string_view>

#include "dynamics/types.h"

namespace cranelab {

struct SlidingGains {
  Vec2 lambda1 = Vec2::Zero();
  Vec2 lambda2 = Vec2::Zero();
  Vec2 lambda3 = Vec2::Zero();
  Vec2 alpha = Vec2::Zero();
  Vec2 K = Vec2::Zero();
};

enum class ControllerType { kSmc, kIsmc };
bool parseControllerType(std::string_view text, ControllerType* out);
std::string_view controllerTypeName(ControllerType type);

/// The shipped, independently checked gain sets (resources/gains/*.json hold the same values).
SlidingGains defaultGains(ControllerType type);

/// Empty string when the gains are usable (finite and >= 0), else the offending field and
/// the expected form. (The reaching-free ISMC also needs l2 > 0; its callers check that.)
const char* validateGains(const SlidingGains& g);

}  // namespace cranelab
