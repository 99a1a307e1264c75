#include "dynamics/friction.h"

namespace cranelab {

bool parseFrictionMode(std::string_view text, FrictionMode* out) {
  if (text == "off") {
    *out = FrictionMode::kOff;
  } else if (text == "coulomb") {
    *out = FrictionMode::kCoulomb;
  } else if (text == "stick-slip" || text == "on") {
    *out = FrictionMode::kStickSlip;
  } else {
    return false;
  }
  return true;
}

std::string_view frictionModeName(FrictionMode mode) {
  switch (mode) {
    case FrictionMode::kOff:
      return "off";
    case FrictionMode::kCoulomb:
      return "coulomb";
    case FrictionMode::kStickSlip:
      return "stick-slip";
  }
  return "stick-slip";  // unreachable; keeps -Wreturn-type quiet
}

}  // namespace cranelab
