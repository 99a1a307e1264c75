#include "analysis/study_format.h"

#include <cmath>
#include <cstdio>

#include "units.h"

namespace cranelab {
namespace {
const char* const kMissing = "—";

std::string printed(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

/// `magnitude` with a leading "+" or "−" (U+2212, as in the documents) when `sign`.
std::string withSign(double v, const std::string& magnitude, bool sign) {
  if (!sign) return (v < 0 ? "−" : "") + magnitude;
  return (v < 0 ? "−" : "+") + magnitude;
}
}  // namespace

std::string formatMillimetres(double metres, bool sign) {
  if (!std::isfinite(metres)) return kMissing;
  const double mm = std::abs(1e3 * metres);
  return withSign(metres, printed(mm < 1.0 ? "%.3f" : "%.2f", mm), sign) + " mm";
}

std::string formatDegrees(double radians, bool sign) {
  if (!std::isfinite(radians)) return kMissing;
  const double deg = std::abs(units::degrees(radians));
  const char* format = deg < 0.01 ? "%.4f" : deg < 1.0 ? "%.3f" : "%.2f";
  return withSign(radians, printed(format, deg), sign) + "°";
}

std::string formatFixed2(double value, const char* unit) {
  if (!std::isfinite(value)) return kMissing;
  return printed("%.2f", value) + " " + unit;
}

std::string formatPercent(double percent) {
  if (!std::isfinite(percent)) return kMissing;
  return percent == 0.0 ? std::string("0 %") : printed("%.2f", percent) + " %";
}

}  // namespace cranelab
