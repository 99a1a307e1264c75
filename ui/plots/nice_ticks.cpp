#include "plots/nice_ticks.h"

#include <algorithm>
#include <cmath>

namespace cranelab::ui {

double niceStep(double span, int max_intervals) {
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(1, max_intervals);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  // 1e-9: a span of exactly 2 x 10^k with one interval is 2, not 5.
  const double m = norm <= 1.0 + 1e-9   ? 1.0
                   : norm <= 2.0 + 1e-9 ? 2.0
                   : norm <= 5.0 + 1e-9 ? 5.0
                                        : 10.0;
  return m * magnitude;
}

int stepDecimals(double step) {
  if (!(step > 0.0)) return 0;
  return std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
}

NiceRange niceAutoRange(double low, double high, double min_span, int max_intervals) {
  min_span = min_span > 0.0 ? min_span : 1.0;
  if (!(high >= low) || !std::isfinite(low) || !std::isfinite(high)) low = high = 0.0;
  if (high - low < min_span) {
    const double centre = 0.5 * (low + high);
    low = centre - 0.5 * min_span;
    high = centre + 0.5 * min_span;
  }
  const double margin = 0.04 * (high - low);
  low -= margin;
  high += margin;
  NiceRange r;
  // Snapping to the step widens the range, which may call for the next step: twice is enough.
  for (int pass = 0; pass < 2; ++pass) {
    r.step = niceStep(high - low, max_intervals);
    r.low = std::floor(low / r.step + 1e-9) * r.step;
    r.high = std::ceil(high / r.step - 1e-9) * r.step;
    low = r.low;
    high = r.high;
  }
  return r;
}

}  // namespace cranelab::ui
